// The allgrasp command line (design.md section 4).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "allgrasp/io/SolutionJson.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/MinibexWriter.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace {

using namespace allgrasp;

void write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot write the file");
  out << text;
}

// A readable table: one row per solution, each variable as midpoint +- radius.
std::string solution_table(const PolynomialSystem& system, const SolveResult& result) {
  std::string out;
  char cell[96];
  const std::size_t count = system.original_count();
  out += "  #  certified";
  for (const auto& a : system.angles()) {
    std::snprintf(cell, sizeof cell, "  %22s", a.name.c_str());
    out += cell;
  }
  if (system.angles().empty())
    for (std::size_t i = 0; i < count; ++i) {
      std::snprintf(cell, sizeof cell, "  %22s", system.name_of(static_cast<int>(i)).c_str());
      out += cell;
    }
  out += "\n";
  int index = 0;
  for (const auto& s : result.solutions) {
    std::snprintf(cell, sizeof cell, "%3d  %9s", ++index, s.certified ? "yes" : "no");
    out += cell;
    auto add = [&](const Interval& x) {
      std::snprintf(cell, sizeof cell, "  %13.9f +- %.1e", x.mid(), x.radius());
      out += cell;
    };
    if (system.angles().empty())
      for (std::size_t i = 0; i < count; ++i) add(s.box[i]);
    for (const auto& a : system.angles())
      add(angle_enclosure(s.box[a.cosine], s.box[a.sine], a.domain));
    out += "\n";
  }
  return out;
}

int run_solve(const std::string& file, const SolverOptions& base, const std::string& json_path,
              bool table) {
  const PolynomialSystem system = read_minibex_file(file);
  if (system.constraints().empty()) throw InputError(file, "the system has no constraints");
  const NormalForm form = to_normal_form(system);
  const LiftedSystem lifted = lift(form);
  SolverOptions options = base;
  const bool terminal = isatty(STDERR_FILENO);
  if (terminal)
    options.progress = [](const SolverStatistics& s) {
      std::fprintf(stderr, "\r%ld boxes, %ld open, %ld solutions, %.1f s   ", s.boxes_processed,
                   s.open_boxes, s.solutions, s.seconds);
    };
  const SolveResult result = [&] {
    try {
      return solve(lifted, options);
    } catch (const InputError& e) {
      throw InputError(file + ": " + e.where(), e.problem());  // name the file too
    }
  }();
  const auto json = solution_json(form.system, result);
  if (table) {
    std::cout << solution_table(form.system, result);
    if (!json_path.empty()) write_output(json_path, json.dump(1) + "\n");
  } else {
    write_output(json_path, json.dump(1) + "\n");
  }
  const auto& st = result.statistics;
  std::fprintf(stderr, "%s%s: %s, %zu solutions (%ld certified), %ld boxes, %ld LPs, %.3f s\n",
               terminal ? "\r" : "", file.c_str(),
               result.status == SolveStatus::kComplete ? "complete" : "stopped",
               result.solutions.size(), json["stats"]["certified"].get<long>(), st.boxes_processed,
               st.lp_solved, st.seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "allgrasp: every configuration of a robot hand for a precision grasp, and a complete "
      "solver for polynomial systems"};
  app.require_subcommand(1);

  SolverOptions options;
  std::string file, json_path;
  int threads = 1;
  bool table = false;
  auto* solve_cmd =
      app.add_subcommand("solve", "find every real solution of a Minibex system in its domain");
  solve_cmd->add_option("system", file, "the system (.mbx / .bch, Minibex)")->required();
  solve_cmd->add_option("--sigma", options.sigma, "width of solution boxes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  solve_cmd
      ->add_option("--min-reduction", options.min_reduction,
                   "shrink again while a pass narrows a variable by this fraction")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  solve_cmd->add_option("--json", json_path, "write the result here instead of standard output");
  solve_cmd
      ->add_option("--max-boxes", options.max_boxes, "stop after this many boxes (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  solve_cmd
      ->add_option("--time-limit", options.time_limit, "stop after this many seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  solve_cmd->add_flag("--table", table,
                      "print a table of the solutions (angles in radians) instead of JSON");
  solve_cmd->add_option("--threads", threads, "worker threads (this version runs one)")
      ->check(CLI::PositiveNumber);

  auto* normal_cmd =
      app.add_subcommand("normal-form", "print a Minibex system in the solver's normal form");
  std::string normal_file;
  normal_cmd->add_option("system", normal_file, "the system (Minibex)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*solve_cmd) {
      if (threads > 1)
        std::fprintf(stderr, "allgrasp: note: --threads %d: this version runs on one thread\n",
                     threads);
      return run_solve(file, options, json_path, table);
    }
    if (*normal_cmd) {
      const NormalForm form = to_normal_form(read_minibex_file(normal_file));
      std::cout << to_minibex(form.system, "normal form of " + normal_file);
      return 0;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "allgrasp: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "allgrasp: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
