// Bench runner: solves every Minibex system named on the command line (or every .mbx/.bch
// file of a folder) and prints, per system, the solutions found and certified, boxes, LPs,
// LPs per box and seconds, next to the expected count when one is known. Expected counts
// come from a line "// expected-solutions: N" in the file, or from --expect NAME=N.
//
//   bench_systems [--time-limit T] [--threads N] [--split-by-smear] [--lp-productive F]
//                 [--no-objective-bases] [--min-reduction R] [--sigma S] [--no-graph-boxes]
//                 [--expand-powered-sums] [--keep-defined-variables] [--all-trigonometry-lps]
//                 [--steepest-edge] [--square-tangents K]
//                 [--expect Kin1.bch=16 ...]
//   FILE_OR_FOLDER...
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/DefaultSolverOptions.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/ProcessMemory.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace fs = std::filesystem;
using namespace allgrasp;

namespace {

std::string expected_in_file(const fs::path& path) {
  const auto n = expected_solutions_in_file(path.string());
  return n ? std::to_string(*n) : "?";
}

}  // namespace

int main(int argc, char** argv) {
  allgrasp::keep_freed_memory_for_reuse();
  const SolverOptions defaults = default_solver_options(ProblemKind::kSystem);
  double time_limit = 300;
  int threads = 1;
  bool split_by_smear = false;
  bool objective_bases = true;
  bool graph_boxes = true;
  bool steepest_edge = false;
  int square_tangents = defaults.relaxation.square_tangents;
  MinibexOptions reading;
  bool all_trigonometry_lps = false;
  double sigma = defaults.search.sigma;
  double min_reduction = defaults.contraction.min_reduction;
  double lp_productive = defaults.relaxation.productive_fraction;
  bool inherit_bases = true;
  long max_open_boxes = defaults.search.max_open_boxes;
  std::map<std::string, std::string> expected;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) {
      threads = std::stoi(argv[++i]);
    } else if (a == "--split-by-smear") {
      split_by_smear = true;
    } else if (a == "--min-reduction" && i + 1 < argc) {
      min_reduction = std::stod(argv[++i]);
    } else if (a == "--no-objective-bases") {
      objective_bases = false;
    } else if (a == "--no-graph-boxes") {
      graph_boxes = false;
    } else if (a == "--steepest-edge") {
      steepest_edge = true;
    } else if (a == "--square-tangents" && i + 1 < argc) {
      square_tangents = std::stoi(argv[++i]);
    } else if (a == "--all-trigonometry-lps") {
      all_trigonometry_lps = true;
    } else if (a == "--keep-defined-variables") {
      reading.defined_variables = false;
    } else if (a == "--expand-powered-sums") {
      reading.name_powered_sums = false;
    } else if (a == "--sigma" && i + 1 < argc) {
      sigma = std::stod(argv[++i]);
    } else if (a == "--lp-productive" && i + 1 < argc) {
      lp_productive = std::stod(argv[++i]);
    } else if (a == "--no-inherited-bases") {
      inherit_bases = false;
    } else if (a == "--max-open-boxes" && i + 1 < argc) {
      max_open_boxes = std::stol(argv[++i]);
    } else if (a == "--time-limit" && i + 1 < argc) {
      time_limit = std::stod(argv[++i]);
    } else if (a == "--expect" && i + 1 < argc) {
      const std::string e = argv[++i];
      const auto eq = e.find('=');
      if (eq != std::string::npos) expected[e.substr(0, eq)] = e.substr(eq + 1);
    } else if (fs::is_directory(a)) {
      for (const auto& entry : fs::directory_iterator(a))
        if (entry.path().extension() == ".mbx" || entry.path().extension() == ".bch")
          files.push_back(entry.path());
    } else {
      files.emplace_back(a);
    }
  }
  std::sort(files.begin(), files.end());
  std::printf("%-28s %8s %6s %9s %9s %9s %7s %9s %9s %9s %9s\n", "system", "expected", "found",
              "certified", "status", "boxes", "graphs", "LPs", "LPs/box", "pivots/LP", "seconds");
  for (const auto& file : files) {
    const std::string name = file.filename().string();
    const std::string want = expected.count(name) ? expected[name] : expected_in_file(file);
    try {
      const NormalForm form = to_normal_form(read_minibex_file(file.string(), reading));
      const LiftedSystem lifted = lift(form);
      SolverOptions options = defaults;
      options.search.time_limit = time_limit;
      options.search.threads = threads;
      options.splitting.by_smear = split_by_smear;
      options.relaxation.productive_fraction = lp_productive;
      options.relaxation.objective_bases = objective_bases;
      options.contraction.min_reduction = min_reduction;
      options.search.max_open_boxes = max_open_boxes;
      options.relaxation.inherit_objective_bases = inherit_bases;
      options.search.sigma = sigma;
      options.certification.graph_boxes = graph_boxes;
      options.relaxation.dantzig_pricing = !steepest_edge;
      options.relaxation.square_tangents = square_tangents;
      // As `allgrasp solve` does.
      if (!all_trigonometry_lps) options.relaxation.angles = trigonometric_pairs(form.system);
      const SolveResult r = solve(lifted, options);
      const long certified = std::count_if(r.solutions.begin(), r.solutions.end(),
                                           [](const SolutionBox& s) { return s.certified; });
      const auto& st = r.statistics;
      std::printf("%-28s %8s %6zu %9ld %9s %9ld %7ld %9ld %9.1f %9.1f %9.3f\n", name.c_str(),
                  want.c_str(), r.solutions.size(), certified,
                  r.status == SolveStatus::kComplete ? "complete" : "stopped", st.boxes_processed,
                  st.boxes_as_graphs, st.lp_solved,
                  st.boxes_processed ? double(st.lp_solved) / st.boxes_processed : 0.0,
                  st.lp_solved ? double(st.lp_pivots) / st.lp_solved : 0.0, st.seconds);
    } catch (const InputError& e) {
      std::printf("%-28s %8s  refused: %s\n", name.c_str(), want.c_str(), e.what());
    }
    std::fflush(stdout);
  }
  return 0;
}
