// The steps around the search of `allgrasp solve` and `allgrasp grasp` (app/main.cpp), for
// programs that run the search their own way (the Python module runs it with the interpreter's
// lock released and polls for Ctrl-C): the system and options before, the JSON result after,
// so that they write what the command line writes for the same input and settings.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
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
// What `allgrasp grasp` writes: curves traced every path_spacing of arc length (0: sigma).
nlohmann::json grasp_search_json(const HandModel& hand, const Grasp& grasp,
                                 const GraspSearch& search, const SolveResult& result,
                                 double path_spacing = 0);

}  // namespace allgrasp
