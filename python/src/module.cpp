// allgrasp._core: the extension under the `allgrasp` package (python/allgrasp/__init__.py
// wraps its JSON results in classes with numpy arrays).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <optional>
#include <thread>

#include "allgrasp/app/SearchRuns.hpp"
#include "allgrasp/io/ObjectiveText.hpp"
#include "allgrasp/solver/ProcessMemory.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "hand_bindings.hpp"
#include "interruptible_search.hpp"

namespace py = pybind11;
using namespace allgrasp;
using namespace allgrasp::python;

namespace {

// The settings the command line takes, from keyword arguments (None: the command's default).
SolverOptions search_options(std::optional<double> sigma, std::optional<int> threads,
                             std::optional<double> time_limit, std::optional<long> max_boxes) {
  SolverOptions options;
  if (sigma) {
    if (!(*sigma > 0)) throw InputError("sigma", "must be positive");
    options.search.sigma = *sigma;
  }
  options.search.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads) {
    if (*threads < 1) throw InputError("threads", "must be at least 1");
    options.search.threads = *threads;
  }
  if (time_limit) {
    if (!(*time_limit >= 0)) throw InputError("time_limit", "must be non-negative");
    options.search.time_limit = *time_limit;
  }
  if (max_boxes) {
    if (*max_boxes < 0) throw InputError("max_boxes", "must be non-negative");
    options.search.max_boxes = *max_boxes;
  }
  return options;
}

// The search, with the input errors it raises (no constraints, an unbounded variable) naming
// the file they come from, as the command line does.
SolveResult search_input(const std::string& file, const LiftedSystem& system,
                         const SolverOptions& options, const py::object& progress,
                         std::atomic<bool>* interrupted = nullptr) {
  try {
    return interruptible_solve(system, options, progress, interrupted);
  } catch (const InputError& e) {
    throw InputError(e.where().empty() ? file : file + ": " + e.where(), e.problem());
  }
}

// The JSON text the command line writes.
std::string json_text(const nlohmann::json& json) { return json.dump(1) + "\n"; }

std::string solve_system(const std::string& text_or_path, bool is_path, std::optional<double> sigma,
                         std::optional<int> threads, std::optional<double> time_limit,
                         std::optional<long> max_boxes, const py::object& progress) {
  const std::string file = is_path ? text_or_path : "<system>";
  const PolynomialSystem system =
      is_path ? read_minibex_file(text_or_path) : read_minibex(text_or_path, file);
  const SystemSearch search =
      prepare_system_search(system, search_options(sigma, threads, time_limit, max_boxes));
  const SolveResult result = search_input(file, search.lifted, search.options, progress);
  return json_text(system_search_json(search, result));
}

// What the command line's --best, --best-tolerance, --best-max-boxes and --samples take.
PlannerQueries planner_queries(const std::optional<std::string>& best,
                               std::optional<double> best_tolerance,
                               std::optional<long> best_max_boxes, long samples) {
  PlannerQueries queries;
  if (best) {
    if (best->empty())
      throw InputError("best", "expected an objective (nearest:..., limits or object:X,Y,Z)");
    queries.best = *best;
  }
  if (best_tolerance) {
    if (!best) throw InputError("best_tolerance", "needs best");
    if (!(*best_tolerance > 0)) throw InputError("best_tolerance", "must be positive");
    queries.best_options.tolerance = *best_tolerance;
  }
  if (best_max_boxes) {
    if (!best) throw InputError("best_max_boxes", "needs best");
    if (*best_max_boxes < 1) throw InputError("best_max_boxes", "must be positive");
    queries.best_options.max_boxes = *best_max_boxes;
  }
  if (samples < 0) throw InputError("samples", "must be non-negative");
  queries.samples = static_cast<std::size_t>(samples);
  return queries;
}

std::string solve_grasp(const PythonGrasp& grasp, std::optional<double> sigma,
                        std::optional<int> threads, std::optional<double> time_limit,
                        std::optional<long> max_boxes, std::optional<double> path_spacing,
                        const std::optional<std::string>& best,
                        std::optional<double> best_tolerance, std::optional<long> best_max_boxes,
                        long samples, const py::object& progress) {
  if (path_spacing && !(*path_spacing > 0)) throw InputError("path_spacing", "must be positive");
  PlannerQueries queries = planner_queries(best, best_tolerance, best_max_boxes, samples);
  const GraspSearch search = prepare_grasp_search(
      *grasp.hand, grasp.grasp, search_options(sigma, threads, time_limit, max_boxes),
      sigma.has_value());
  // Read before the search, so that a bad objective is reported at once.
  std::optional<GraspObjective> objective;
  if (!queries.best.empty())
    objective =
        parse_grasp_objective(queries.best, *grasp.hand, grasp.grasp, search.formulation, "best");
  // Set by Ctrl-C in the search or in the refinement of the best, which it stops.
  std::atomic<bool> stop{false};
  const SolveResult result =
      search_input(grasp.grasp.file, search.lifted, search.options, progress, &stop);
  nlohmann::json json =
      grasp_search_json(*grasp.hand, grasp.grasp, search, result, path_spacing.value_or(0));
  if (objective || queries.samples > 0) {
    // The refinement of the best runs as long as a search: Ctrl-C stops it as it does one.
    queries.best_options.stop_request = &stop;
    interruptible_run(
        [&] {
          add_planner_answers(json, *grasp.hand, grasp.grasp, search.formulation, search.lifted,
                              search.options, result, objective ? &*objective : nullptr, queries);
        },
        stop);
  }
  return json_text(json);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The C++ core of allgrasp (use the allgrasp package, which wraps its results).";
  // Bad input is a ValueError carrying the command line's message (file, field, what is wrong).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  bind_hand(m);

  m.def("solve_system", &solve_system, py::arg("text_or_path"), py::arg("is_path"),
        py::arg("sigma") = py::none(), py::arg("threads") = py::none(),
        py::arg("time_limit") = py::none(), py::arg("max_boxes") = py::none(),
        py::arg("progress") = py::none(),
        "The JSON text `allgrasp solve` writes for a Minibex system (text, or a file's path).");
  m.def("solve_grasp", &solve_grasp, py::arg("grasp"), py::arg("sigma") = py::none(),
        py::arg("threads") = py::none(), py::arg("time_limit") = py::none(),
        py::arg("max_boxes") = py::none(), py::arg("path_spacing") = py::none(),
        py::arg("best") = py::none(), py::arg("best_tolerance") = py::none(),
        py::arg("best_max_boxes") = py::none(), py::arg("samples") = 0,
        py::arg("progress") = py::none(),
        "The JSON text `allgrasp grasp` writes for a grasp (with --best and --samples).");
  m.def("keep_freed_memory_for_reuse", &keep_freed_memory_for_reuse,
        R"(Keeps freed memory in the process for reuse instead of returning it to the system at
once (glibc's malloc settings, process-wide), as the command line does: the LP solver
allocates anew at each refactorization (docs/benchmarks.md, "Allocator"). Returns False where
the allocator has no such setting.)");
}
