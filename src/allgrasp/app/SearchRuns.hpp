// The steps around the search of `allgrasp solve` and `allgrasp grasp` (app/main.cpp), for
// programs that run the search their own way (the Python module runs it with the interpreter's
// lock released and polls for Ctrl-C): the system and options before, the JSON result after
// (with the planner's answers, --best and --samples), so that they write what the command line
// writes for the same input and settings.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "allgrasp/hand/BestConfiguration.hpp"
#include "allgrasp/hand/CollisionScene.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspObjective.hpp"
#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// The solution boxes of a result, in its order.
std::vector<Box> solution_boxes(const SolveResult& result);

// A Minibex system ready to search as `allgrasp solve` searches it: its lifted normal form and
// the options with the LPs an angle makes redundant left out (unless all_trigonometry_lps).
struct SystemSearch {
  LiftedSystem lifted;
  SolverOptions options;
};
SystemSearch prepare_system_search(const PolynomialSystem& system, SolverOptions options,
                                   bool all_trigonometry_lps = false);
// What `allgrasp solve` writes: solution_json with the components.
nlohmann::json system_search_json(const SystemSearch& search, const SolveResult& result);

// A grasp ready to search as `allgrasp grasp` searches it: the grasp kind's sigma
// (default_solver_options) unless sigma_given, then grasp_search_options, which keeps the
// search and output groups of `options` and takes the kind's settings for the others.
struct GraspSearch {
  GraspFormulation formulation;
  LiftedSystem lifted;
  SolverOptions options;
};
GraspSearch prepare_grasp_search(const HandModel& hand, const Grasp& grasp, SolverOptions options,
                                 bool sigma_given);
// What `allgrasp grasp` writes: curves traced every path_spacing of arc length (0: sigma);
// with `collisions`, every configuration and path point classified against that scene.
nlohmann::json grasp_search_json(const HandModel& hand, const Grasp& grasp,
                                 const GraspSearch& search, const SolveResult& result,
                                 double path_spacing = 0,
                                 const CollisionScene* collisions = nullptr);

// What a planner asks of a grasp besides every configuration (`grasp --best`, `--samples`).
struct PlannerQueries {
  std::string best;  // the objective as --best takes it ("": none)
  BestOptions best_options;
  std::size_t samples = 0;  // configurations spread over the set (0: none)
};
// Adds to a grasp result `json` (grasp_json's, whose solutions' components label the samples)
// "best" when `objective` is given (queries.best read by parse_grasp_objective, before the
// search so that a bad one is reported at once) and "samples" when queries.samples > 0, as
// `allgrasp grasp` writes them; returns the best configuration when asked for. `lifted`,
// `options` and `result` are the grasp's search (the refinement of the best searches as it,
// within what the search left of options.search.time_limit).
std::optional<BestConfiguration> add_planner_answers(
    nlohmann::json& json, const HandModel& hand, const Grasp& grasp,
    const GraspFormulation& formulation, const LiftedSystem& lifted, const SolverOptions& options,
    const SolveResult& result, const GraspObjective* objective, const PlannerQueries& queries);

}  // namespace allgrasp
