// Reading a robot description of either format: URDF or MuJoCo MJCF.
#pragma once

#include <string>

#include "allgrasp/hand/RobotDescription.hpp"

namespace allgrasp {

// .urdf -> URDF, .xml or .mjcf -> MJCF; otherwise by the root element (<robot> or <mujoco>).
// InputError naming the file when it cannot be read or is neither.
RobotDescription read_robot_description(const std::string& path);

// The file's whole text; InputError(path, "cannot open the file") when unreadable.
std::string read_description_text(const std::string& path);

}  // namespace allgrasp
