// What `allgrasp plant` writes: the grasp that a given hand configuration realises (contacts by
// the hand's own forward kinematics), as a grasp file, so that a user can make a grasp whose
// answer holds a known configuration.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp {

// `configuration`: {"joint_positions": {joint: angle}, "object_pose": T_ho (4x4), "units":
// {length, angle} (default: the hand file's), "couplings": [[joint a, joint b], ...] (optional,
// copied into the grasp: theta_b = theta_a)}. The grasp's fingers are the hand's fingers whose
// every joint is given, in the hand's order. The grasp file names the hand by `hand_path` and
// is written in the configuration's units. InputError naming `file` and the field.
std::string grasp_of_configuration_yaml(const HandModel& hand, const std::string& hand_path,
                                        const nlohmann::json& configuration,
                                        const std::string& file);

}  // namespace allgrasp
