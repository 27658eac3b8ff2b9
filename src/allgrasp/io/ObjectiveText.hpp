// The objective of `allgrasp grasp --best` as written on the command line (docs/cli.md):
// `nearest:NAME=VALUE[@WEIGHT],...` (joint values in the grasp file's angle unit),
// `nearest:FILE.json` (a JSON file with "joint_positions" {name: value} or "joints" {finger:
// [values]}, optional "units" and "weights" {name: weight}), `limits`, or `object:X,Y,Z` (a
// point in the palm frame, the grasp file's length unit).
#pragma once

#include <string>

#include "allgrasp/hand/GraspObjective.hpp"

namespace allgrasp {

// Throws InputError naming `option` (e.g. "--best") and what is wrong.
GraspObjective parse_grasp_objective(const std::string& text, const HandModel& hand,
                                     const Grasp& grasp, const GraspFormulation& formulation,
                                     const std::string& option = "--best");

}  // namespace allgrasp
