// Reading a URDF robot description (ROS's Unified Robot Description Format) into a
// RobotDescription, through urdfdom (Debian liburdfdom-dev).
//
// A tinyxml2 pass first gives malformed XML, a missing or duplicate name, an unknown link, a
// link with two parents and a cycle their file line; urdfdom then reads the numbers (its own
// complaints, logged through console_bridge, become the InputError's message); finally the
// values urdfdom accepts but the model cannot use are refused: a zero or non-finite axis, a
// non-finite origin, lower > upper, a mimic of an unknown joint. Axes are normalised (URDF axes
// are often written unnormalised, e.g. "0 0 2").
#pragma once

#include <string>

#include "allgrasp/hand/RobotDescription.hpp"

namespace allgrasp {

// Reads the URDF file at `path`; InputError(path, "cannot open the file") when unreadable.
RobotDescription read_urdf(const std::string& path);
// Parses URDF `text`; `file` names it in errors and is stored in RobotDescription::file.
RobotDescription parse_urdf(const std::string& text, const std::string& file);

}  // namespace allgrasp
