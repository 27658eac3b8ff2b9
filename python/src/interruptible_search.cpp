#include "interruptible_search.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace py = pybind11;

namespace allgrasp::python {

namespace {

// The latest statistics the workers reported, handed to the calling thread.
class LatestStatistics {
 public:
  void put(const SolverStatistics& statistics) {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = statistics;
  }
  std::optional<SolverStatistics> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<SolverStatistics> out;
    out.swap(latest_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::optional<SolverStatistics> latest_;
};

py::dict statistics_dict(const SolverStatistics& s) {
  py::dict d;
  d["boxes_processed"] = s.boxes_processed;
  d["boxes_split"] = s.boxes_split;
  d["open_boxes"] = s.open_boxes;
  d["solutions"] = s.solutions;
  d["lp_solved"] = s.lp_solved;
  d["seconds"] = s.seconds;
  return d;
}

// The calling thread wakes this often while the search runs (Ctrl-C answers within it).
constexpr double kPollSeconds = 0.05;

}  // namespace

SolveResult interruptible_solve(const LiftedSystem& system, SolverOptions options,
                                const py::object& progress, std::atomic<bool>* interrupted) {
  LatestStatistics latest;
  const bool reports = !progress.is_none();
  if (reports) options.output.progress = [&latest](const SolverStatistics& s) { latest.put(s); };
  Box initial = initial_search_box(system);
  Search search(system, options);
  if (!initial.is_empty()) search.add_open({std::move(initial)});
  search.start();
  // Stops the workers and waits for them, without the lock (they never take it).
  auto stop_and_join = [&search] {
    py::gil_scoped_release release;
    search.stop();
    search.join();
  };
  for (;;) {
    bool ended;
    {
      py::gil_scoped_release release;
      ended = search.wait_for_end(kPollSeconds);
    }
    if (ended) break;
    try {
      // Runs the Python signal handlers (main thread only): SIGINT raises KeyboardInterrupt.
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (reports)
        if (auto s = latest.take()) progress(statistics_dict(*s));
    } catch (py::error_already_set& e) {
      stop_and_join();
      if (e.matches(PyExc_KeyboardInterrupt)) {
        if (interrupted) *interrupted = true;
        return search.result();
      }
      throw;
    }
  }
  {
    py::gil_scoped_release release;
    search.join();
  }
  return search.result();
}

void interruptible_run(const std::function<void()>& work, std::atomic<bool>& stop) {
  std::mutex mutex;
  std::condition_variable changed;
  bool ended = false;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ended = true;
    changed.notify_all();
  });
  auto join = [&worker] {
    py::gil_scoped_release release;
    worker.join();
  };
  for (;;) {
    bool done;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mutex);
      done = changed.wait_for(lock, std::chrono::duration<double>(kPollSeconds),
                              [&ended] { return ended; });
    }
    if (done) break;
    // Runs the Python signal handlers (main thread only): SIGINT raises KeyboardInterrupt.
    if (PyErr_CheckSignals() != 0) {
      py::error_already_set error;
      stop = true;
      if (!error.matches(PyExc_KeyboardInterrupt)) {
        join();
        throw error;
      }
    }
  }
  join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace allgrasp::python
