// The objective of `allgrasp grasp --best` as written on the command line (docs/cli.md):
// `nearest:NAME=VALUE[@WEIGHT],...` (joint values in the grasp file's angle unit),
// `nearest:FILE.json` (a JSON file with "joint_positions" {name: value} or "joints" {finger:
// [values]}, optional "units" and "weights" {name: weight}), `limits`, `object:X,Y,Z` (a
// point in the palm frame, the grasp file's length unit), `object:X,Y,Z,RX,RY,RZ[@RADIUS]` (a
// pose, its rotation as a rotation vector in the grasp file's angle unit) or
// `object:FILE.json` (a JSON file with "object_pose" 4x4, optional "units" and "radius").
#pragma once

#include <string>

#include "allgrasp/hand/GraspObjective.hpp"

namespace allgrasp {

// Throws InputError naming `option` (e.g. "--best") and what is wrong.
GraspObjective parse_grasp_objective(const std::string& text, const HandModel& hand,
                                     const Grasp& grasp, const GraspFormulation& formulation,
                                     const std::string& option = "--best");

}  // namespace allgrasp
