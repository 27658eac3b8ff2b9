// The allgrasp command line (design.md section 4).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "allgrasp/app/SearchRuns.hpp"
#include "allgrasp/hand/BestConfiguration.hpp"
#include "allgrasp/hand/BoxCollision.hpp"
#include "allgrasp/hand/CollisionFilter.hpp"
#include "allgrasp/hand/CollisionScene.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/io/Checkpoint.hpp"
#include "allgrasp/io/GraspJson.hpp"
#include "allgrasp/io/GraspOfConfiguration.hpp"
#include "allgrasp/io/HandSummary.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/io/ObjectiveText.hpp"
#include "allgrasp/io/SolutionJson.hpp"
#include "allgrasp/io/ViewerPage.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/DefaultSolverOptions.hpp"
#include "allgrasp/solver/DistributedSearch.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/ProcessMemory.hpp"
#include "allgrasp/solver/SolutionPath.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/MinibexWriter.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace {

using namespace allgrasp;

// The running progress line on a terminal (overwritten in place).
void print_progress(const SolverStatistics& s) {
  std::fprintf(stderr, "\r%ld boxes, %ld open, %ld solutions, %.1f s   ", s.boxes_processed,
               s.open_boxes, s.solutions, s.seconds);
}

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
  const std::size_t count = system.reported_count();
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

// Set by SIGINT and SIGTERM: the search stops cleanly (status stopped, checkpoint written).
std::atomic<bool> stop_signal = false;
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void on_stop_signal(int) { stop_signal.store(true); }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// This process's place in an MPI job (one rank of one when started without mpirun).
const MpiSession* mpi = nullptr;
bool leading() { return !mpi || mpi->rank() == 0; }

// Checkpoint and resume files of one run, and the error of the last checkpoint write when it
// failed (a full disk; the search goes on and the file keeps its last whole checkpoint).
struct Persistence {
  std::string checkpoint, resume;
  double interval = 5;
  std::string failure;
};

// Ends a run whose last checkpoint could not be written: its result is out, but the file does
// not hold the search's end, which a user resuming from it must know.
int checkpoint_status(const Persistence& persistence) {
  if (persistence.failure.empty()) return 0;
  std::fprintf(stderr,
               "allgrasp: error: %s: %s (the file holds the search as of its last successful "
               "write)\n",
               persistence.checkpoint.c_str(), persistence.failure.c_str());
  return 2;
}

// The search, from the initial box or a checkpoint, writing checkpoints when asked, with the
// input errors it raises (no constraints, an unbounded variable) naming the file they come from.
SolveResult solve_input(const std::string& file, const LiftedSystem& lifted, SolverOptions options,
                        Persistence& persistence) {
  const std::string fingerprint = search_fingerprint(lifted, options.search.sigma);
  options.search.stop_request = &stop_signal;
  options.output.checkpoint_interval = persistence.interval;
  bool first_write = true;
  if (!persistence.checkpoint.empty())
    options.output.checkpoint = [&](const SearchState& state) {
      try {
        write_checkpoint(persistence.checkpoint, state, fingerprint, lifted.size);
        persistence.failure.clear();
      } catch (const InputError& e) {
        // The first write comes before any work: a folder it cannot be written to is an error
        // at once. Later ones (a disk filling up) must not throw the search away.
        if (first_write) throw;
        if (persistence.failure.empty())
          std::fprintf(stderr,
                       "allgrasp: warning: %s: %s; the search goes on, the file holds it as of "
                       "the last successful write\n",
                       persistence.checkpoint.c_str(), e.problem().c_str());
        persistence.failure = e.problem();
      }
      first_write = false;
    };
  install_stop_handlers();
  // Read before the search, so that its errors name the checkpoint, not the system.
  std::optional<SearchState> state;
  if (!persistence.resume.empty() && leading())
    state = read_checkpoint(persistence.resume, fingerprint, lifted.size);
  try {
    if (mpi && mpi->distributed()) return solve_distributed(lifted, options, state);
    return state ? resume(lifted, *state, options) : solve(lifted, options);
  } catch (const InputError& e) {
    if (!persistence.checkpoint.empty() && e.where() == persistence.checkpoint) throw;
    throw InputError(e.where().empty() ? file : file + ": " + e.where(), e.problem());
  }
}

// How `solve` reads and relaxes a system besides SolverOptions.
struct SolveSetup {
  MinibexOptions reading;
  bool all_trigonometry_lps = false;
};

int run_solve(const std::string& file, const SolverOptions& base, const SolveSetup& setup,
              const std::string& json_path, bool table, Persistence& persistence) {
  const SystemSearch search = prepare_system_search(read_minibex_file(file, setup.reading), base,
                                                    setup.all_trigonometry_lps);
  SolverOptions options = search.options;
  const bool terminal = isatty(STDERR_FILENO);
  if (terminal) options.output.progress = print_progress;
  const SolveResult result = solve_input(file, search.lifted, options, persistence);
  if (!leading()) return 0;
  const auto json = system_search_json(search, result);
  if (table) {
    std::cout << solution_table(search.lifted.form.system, result);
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
  return checkpoint_status(persistence);
}

// A configuration's cells of a table row: each finger's joint angles and the object origin.
std::string configuration_cells(const nlohmann::json& configuration) {
  std::ostringstream out;
  for (const auto& [finger, joints] : configuration["joints"].items()) {
    out << " " << finger << " [";
    for (std::size_t i = 0; i < joints.size(); ++i) {
      char v[32];
      std::snprintf(v, sizeof v, "%s%8.3f", i ? " " : "", joints[i].get<double>());
      out << v;
    }
    out << "]";
  }
  char origin[96];
  const auto& T = configuration["object_pose"];
  std::snprintf(origin, sizeof origin, "  o0 [%8.3f %8.3f %8.3f]", T[0][3].get<double>(),
                T[1][3].get<double>(), T[2][3].get<double>());
  return out.str() + origin;
}

// One row per configuration: the joint angles of each finger (in the grasp file's angle unit)
// and the object origin in the palm frame (its length unit), from the grasp JSON; then the
// best configuration and the samples, where asked for.
std::string grasp_table(const nlohmann::json& result) {
  std::ostringstream out;
  const std::string angle = result["units"]["angle"], length = result["units"]["length"];
  const auto& solutions = result["solutions"];
  out << solutions.size() << " configuration" << (solutions.size() == 1 ? "" : "s") << " ("
      << result["status"].get<std::string>() << "), joints in " << angle << ", object origin in "
      << length << "\n";
  int k = 0;
  for (const auto& s : solutions) {
    char head[64];
    std::snprintf(head, sizeof head, "#%-3d %-11s", ++k,
                  s["certified"] ? "certified" : "uncertified");
    out << head << configuration_cells(s) << "\n";
  }
  if (result.contains("best")) {
    const auto& b = result["best"];
    out << "best " << b["objective"].get<std::string>() << " (" << b["sense"].get<std::string>()
        << ", " << b["unit"].get<std::string>() << "): ";
    char line[256];
    if (b["found"]) {
      std::snprintf(line, sizeof line, "value %.9g, bound %.9g, gap %.3g (tolerance %g), %s",
                    b["value"].get<double>(), b["bound"].get<double>(), b["gap"].get<double>(),
                    b["tolerance"].get<double>(), b["certified"] ? "certified" : "not certified");
      out << line << "\n     " << configuration_cells(b) << "\n";
    } else {
      out << (b["complete"] ? "no configuration (complete)" : "none found (not complete)") << "\n";
    }
  }
  if (result.contains("samples")) {
    const auto& samples = result["samples"];
    out << samples.size() << " sample" << (samples.size() == 1 ? "" : "s") << "\n";
    int n = 0;
    for (const auto& s : samples) {
      char head[64];
      std::snprintf(head, sizeof head, "s%-3d component %-3d", ++n, s["component"].get<int>());
      out << head << configuration_cells(s) << "\n";
    }
  }
  return out.str();
}

struct PathOptions {
  double spacing = 0;           // arc length between path points (0: the solution box width)
  std::string csv;              // write the paths here as CSV ("" : do not)
  bool collisions = false;      // classify every configuration and path point (issue 29)
  bool collision_free = false;  // ... and discard the boxes proven colliding
};

int run_grasp(const std::string& grasp_file, const std::string& hand_file, SolverOptions options,
              bool sigma_given, std::optional<double> lp_productive, const std::string& json_path,
              const PathOptions& paths, const PlannerQueries& planner, bool table,
              Persistence& persistence) {
  const GraspProblem p = read_grasp_problem(grasp_file, hand_file);
  GraspSearch search = prepare_grasp_search(p.hand, p.grasp, options, sigma_given);
  const GraspFormulation& f = search.formulation;
  // Read before the search, so that a bad objective is reported at once.
  std::optional<GraspObjective> objective;
  if (!planner.best.empty())
    objective = parse_grasp_objective(planner.best, p.hand, p.grasp, f, "--best");
  if (lp_productive) search.options.relaxation.productive_fraction = *lp_productive;
  if (paths.collision_free)
    search.options = discard_colliding_boxes(search.options, p.hand, p.grasp, f);
  if (isatty(STDERR_FILENO)) search.options.output.progress = print_progress;
  SolveResult result = solve_input(grasp_file, search.lifted, search.options, persistence);
  if (!leading()) return 0;
  std::optional<CollisionScene> scene;
  if (paths.collisions || paths.collision_free) scene.emplace(p.hand, p.grasp);
  // A certified solution is recorded from the box Newton started in, which the filter may not
  // have proven colliding: its own box is judged here.
  if (paths.collision_free)
    std::erase_if(result.solutions, [&](const SolutionBox& s) {
      return classify_box(*scene, f, s.box) == CollisionClass::kColliding;
    });
  auto json =
      grasp_search_json(p.hand, p.grasp, search, result, paths.spacing, scene ? &*scene : nullptr);
  PlannerQueries queries = planner;
  queries.best_options.stop_request = &stop_signal;
  if (const auto best = add_planner_answers(json, p.hand, p.grasp, f, search.lifted, search.options,
                                            result, objective ? &*objective : nullptr, queries))
    std::fprintf(stderr, "%s: best %s: %s, %ld boxes in %d rounds\n", grasp_file.c_str(),
                 planner.best.c_str(),
                 best->found ? (best->certified ? "certified" : "not certified")
                             : (best->complete ? "no configuration" : "none found"),
                 best->boxes_processed, best->rounds);
  if (table) std::cout << grasp_table(json);
  if (!table || !json_path.empty()) write_output(json_path, json.dump(1) + "\n");
  if (!paths.csv.empty()) write_output(paths.csv, path_csv(json));
  std::fprintf(stderr, "%s: %s, dimension %d, %zu solution boxes, %ld boxes, %ld LPs, %.3f s\n",
               grasp_file.c_str(), result.status == SolveStatus::kComplete ? "complete" : "stopped",
               f.expected_dimension, result.solutions.size(), result.statistics.boxes_processed,
               result.statistics.lp_solved, result.statistics.seconds);
  return checkpoint_status(persistence);
}

}  // namespace

// Bad input or a failure on one rank ends the whole job (the others would wait for it).
int fail(int code) {
  if (mpi && mpi->distributed()) mpi->abort(code);
  return code;
}

constexpr const char* kExpandPoweredSumsHelp =
    "expand every power of a sum, instead of naming a squared sum over several variables "
    "where the constraint is a sum of such squares";
constexpr const char* kLpProductiveHelp =
    "after a box's first LP pass, only redo the LPs that narrowed their bound by this fraction of "
    "its width (0: all)";

int main(int argc, char** argv) {
  allgrasp::keep_freed_memory_for_reuse();
  const MpiSession session(argc, argv);
  mpi = &session;
  CLI::App app{
      "allgrasp: every configuration of a robot hand for a precision grasp, and a complete "
      "solver for polynomial systems"};
  app.require_subcommand(1);

  SolverOptions options = default_solver_options(ProblemKind::kSystem);
  std::string file, json_path;
  bool table = false;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.search.threads = cores;
  auto* solve_cmd =
      app.add_subcommand("solve", "find every real solution of a Minibex system in its domain");
  solve_cmd->add_option("system", file, "the system (.mbx / .bch, Minibex)")->required();
  solve_cmd->add_option("--sigma", options.search.sigma, "width of solution boxes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  solve_cmd
      ->add_option("--min-reduction", options.contraction.min_reduction,
                   "shrink again while a pass narrows a variable by this fraction")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  solve_cmd->add_option("--json", json_path, "write the result here instead of standard output");
  solve_cmd
      ->add_option("--max-boxes", options.search.max_boxes,
                   "stop after this many boxes (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  solve_cmd
      ->add_option("--time-limit", options.search.time_limit,
                   "stop after this many seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  solve_cmd
      ->add_option("--lp-productive", options.relaxation.productive_fraction, kLpProductiveHelp)
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  solve_cmd
      ->add_option("--square-tangents", options.relaxation.square_tangents,
                   "tangent cuts under each square in the LPs: at the bounds and evenly between "
                   "(more tighten wide squares, at the price of larger LPs)")
      ->capture_default_str()
      ->check(CLI::Range(2, 64));
  solve_cmd->add_flag("--split-by-smear", options.splitting.by_smear,
                      "split the variable with the largest relative smear, not the widest");
  solve_cmd->add_flag("--table", table,
                      "print a table of the solutions (angles in radians) instead of JSON");
  solve_cmd->add_option("--threads", options.search.threads, "worker threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  SolveSetup setup;
  bool expand_powered_sums = false;
  solve_cmd->add_flag("--expand-powered-sums", expand_powered_sums, kExpandPoweredSumsHelp);
  bool keep_defined_variables = false;
  solve_cmd->add_flag("--keep-defined-variables", keep_defined_variables,
                      "judge, split and bound by LP also the variables that an equation defines "
                      "from the others (v = p(w)), as any other");
  solve_cmd->add_flag("--all-trigonometry-lps", setup.all_trigonometry_lps,
                      "also bound by LP an angle's cosine (sine) where its sine (cosine) is "
                      "monotone over the box's arc (angles, and pairs on a circle x^2 + y^2 = 1)");

  auto* normal_cmd =
      app.add_subcommand("normal-form", "print a Minibex system in the solver's normal form");
  std::string normal_file;
  normal_cmd->add_option("system", normal_file, "the system (Minibex)")->required();
  bool normal_expand_powered_sums = false;
  normal_cmd->add_flag("--expand-powered-sums", normal_expand_powered_sums, kExpandPoweredSumsHelp);

  auto* export_cmd =
      app.add_subcommand("export", "print the polynomial system of a grasp as Minibex");
  std::string grasp_file, hand_file;
  export_cmd->add_option("grasp", grasp_file, "the grasp (YAML)")->required();
  export_cmd->add_option("--hand", hand_file, "the hand (YAML); default: the grasp file's 'hand:'");

  auto* hand_cmd = app.add_subcommand(
      "hand", "print a hand as read: fingers, joints with limits, couplings, paper fingers");
  std::string hand_summary_file;
  hand_cmd->add_option("hand", hand_summary_file, "the hand (YAML)")->required();

  auto* plant_cmd = app.add_subcommand(
      "plant", "print the grasp a hand configuration realises (contacts by forward kinematics)");
  std::string plant_hand, plant_configuration;
  plant_cmd->add_option("hand", plant_hand, "the hand (YAML)")->required();
  plant_cmd
      ->add_option("configuration", plant_configuration, "joint_positions and object_pose (JSON)")
      ->required();

  auto* grasp_cmd = app.add_subcommand("grasp", "find every hand configuration realising a grasp");
  // The search group only (sigma, workers, limits): run_grasp adds the grasp kind's settings.
  SolverOptions grasp_options;
  grasp_options.search.threads = cores;
  grasp_cmd->add_option("grasp", grasp_file, "the grasp (YAML)")->required();
  grasp_cmd->add_option("--hand", hand_file, "the hand (YAML); default: the grasp file's 'hand:'");
  auto* grasp_sigma = grasp_cmd
                          ->add_option("--sigma", grasp_options.search.sigma,
                                       "width of solution boxes (default: from the dimension)")
                          ->check(CLI::PositiveNumber);
  grasp_cmd
      ->add_option("--threads", grasp_options.search.threads, "worker threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  grasp_cmd->add_option("--json", json_path, "write the result here instead of standard output");
  bool grasp_table_flag = false;
  grasp_cmd->add_flag("--table", grasp_table_flag,
                      "print a table of the configurations instead of JSON (JSON still to --json)");
  grasp_cmd->add_option("--max-boxes", grasp_options.search.max_boxes, "stop after this many boxes")
      ->check(CLI::NonNegativeNumber);
  grasp_cmd
      ->add_option("--time-limit", grasp_options.search.time_limit, "stop after this many seconds")
      ->check(CLI::NonNegativeNumber);
  std::optional<double> grasp_lp_productive;
  char grasp_productive[32];
  std::snprintf(grasp_productive, sizeof grasp_productive, "%g",
                default_solver_options(ProblemKind::kIsolatedGrasp).relaxation.productive_fraction);
  grasp_cmd
      ->add_option("--lp-productive", grasp_lp_productive,
                   std::string(kLpProductiveHelp) + "; default " + grasp_productive + " for grasps")
      ->check(CLI::Range(0.0, 1.0));

  PathOptions path_options;
  grasp_cmd
      ->add_option("--path-spacing", path_options.spacing,
                   "arc length between the points of a curve's path (default: sigma)")
      ->check(CLI::PositiveNumber);
  grasp_cmd->add_option("--path-csv", path_options.csv, "also write the curves' paths as CSV");
  grasp_cmd->add_flag("--collisions", path_options.collisions,
                      "classify every configuration and path point as free, colliding or unknown "
                      "(link capsules, palm, object)");
  grasp_cmd->add_flag("--collision-free", path_options.collision_free,
                      "discard the boxes in which every configuration collides (implies "
                      "--collisions)");
  PlannerQueries planner;
  grasp_cmd->add_option("--best", planner.best,
                        "also find the best configuration: nearest:NAME=VALUE[@WEIGHT],..., "
                        "nearest:FILE.json, limits or object:X,Y,Z");
  grasp_cmd
      ->add_option("--best-tolerance", planner.best_options.tolerance,
                   "stop --best once its value is within this of the proven bound")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  grasp_cmd
      ->add_option("--best-max-boxes", planner.best_options.max_boxes,
                   "boxes the refinement of --best may process")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  grasp_cmd
      ->add_option("--samples", planner.samples,
                   "also give this many configurations spread over the set")
      ->check(CLI::NonNegativeNumber);

  auto* view_cmd = app.add_subcommand(
      "view", "write a self-contained HTML page that shows a grasp result (three.js, offline)");
  std::string view_file, page_path, three_path = default_three_js_path();
  view_cmd->add_option("result", view_file, "the result of 'allgrasp grasp --json'")->required();
  view_cmd->add_option("-o,--output", page_path, "the HTML page to write")->required();
  view_cmd->add_option("--three", three_path, "three.min.js to inline")->capture_default_str();

  Persistence persistence;
  for (auto* command : {solve_cmd, grasp_cmd}) {
    SolverOptions& o = command == solve_cmd ? options : grasp_options;
    command
        ->add_option("--max-open-boxes", o.search.max_open_boxes,
                     "above this many open boxes, search depth-first so that they stop growing")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option(
        "--checkpoint", persistence.checkpoint,
        "write the open boxes and solutions to this file now and then (atomically)");
    command
        ->add_option("--checkpoint-interval", persistence.interval, "seconds between checkpoints")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option("--resume", persistence.resume,
                        "continue the search saved in this checkpoint file");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*solve_cmd) {
      setup.reading.name_powered_sums = !expand_powered_sums;
      setup.reading.defined_variables = !keep_defined_variables;
      return run_solve(file, options, setup, json_path, table, persistence);
    }
    if (*export_cmd) {
      const GraspProblem p = read_grasp_problem(grasp_file, hand_file);
      const GraspFormulation f = formulate_grasp(p.hand, p.grasp);
      std::cout << to_minibex(
          f.system, "grasp " + grasp_file + " on hand " + p.hand.name + " (lengths in units of " +
                        std::to_string(f.length_scale) + " m), expected dimension " +
                        std::to_string(f.expected_dimension));
      return 0;
    }
    if (*hand_cmd) {
      std::cout << hand_summary(read_hand_yaml(hand_summary_file));
      return 0;
    }
    if (*plant_cmd) {
      const HandModel hand = read_hand_yaml(plant_hand);
      std::ifstream in(plant_configuration);
      if (!in) throw InputError(plant_configuration, "cannot open the file");
      nlohmann::json configuration;
      try {
        configuration = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception& e) {
        throw InputError(plant_configuration, std::string("malformed JSON: ") + e.what());
      }
      std::cout << grasp_of_configuration_yaml(hand, plant_hand, configuration,
                                               plant_configuration);
      return 0;
    }
    if (*grasp_cmd)
      return run_grasp(grasp_file, hand_file, grasp_options, grasp_sigma->count() > 0,
                       grasp_lp_productive, json_path, path_options, planner, grasp_table_flag,
                       persistence);
    if (*view_cmd) {
      write_output(page_path, viewer_page_from_file(view_file, three_path));
      return 0;
    }
    if (*normal_cmd) {
      MinibexOptions reading;
      reading.name_powered_sums = !normal_expand_powered_sums;
      const NormalForm form = to_normal_form(read_minibex_file(normal_file, reading));
      std::cout << to_minibex(form.system, "normal form of " + normal_file);
      return 0;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "allgrasp: error: %s\n", e.what());
    return fail(2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "allgrasp: internal error: %s\n", e.what());
    return fail(3);
  }
  return 0;
}
