// The search run from Python: the workers search while the interpreter's lock is released, and
// the calling thread wakes now and then to take Ctrl-C (KeyboardInterrupt) and to call the
// progress callback, so that other Python threads run meanwhile and an interrupt stops the
// search cleanly (status stopped, the solutions found so far kept).
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>

#include "allgrasp/solver/BranchAndPrune.hpp"

namespace allgrasp::python {

// Like solve(system, options). `progress` (None or a callable taking a dict of the running
// statistics) is called in the calling thread, at most about four times a second. A
// KeyboardInterrupt, from Ctrl-C or raised by `progress`, stops the search and the stopped
// result is returned, and sets `interrupted` where given (so that the steps after the search
// stop too, as the command line's do after SIGINT); any other exception from `progress` stops
// it and is raised.
SolveResult interruptible_solve(const LiftedSystem& system, SolverOptions options,
                                const pybind11::object& progress,
                                std::atomic<bool>* interrupted = nullptr);

// Runs `work` on a thread of its own while the calling thread, without the interpreter's lock,
// wakes as often to take Ctrl-C: a KeyboardInterrupt sets `stop`, which `work` heeds by
// returning what it has so far (as the command line's SIGINT does), and is not raised. `work`
// must not touch Python objects; an exception it throws is rethrown here.
void interruptible_run(const std::function<void()>& work, std::atomic<bool>& stop);

}  // namespace allgrasp::python
