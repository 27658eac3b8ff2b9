// Reading a MuJoCo MJCF model (MuJoCo's XML) into a RobotDescription, through tinyxml2.
//
// What is read, with MuJoCo's semantics (XML reference, "compiler", "default", "body",
// "joint", "equality"): <compiler angle eulerseq autolimits>; nested <default> classes with
// inheritance, `class` on joints and `childclass` on bodies and frames (inherited down the
// tree); body and frame `pos` with one of `quat` (w x y z), `axisangle`, `euler`, `xyaxes`,
// `zaxis`; joint `type` (hinge, slide, ball, free; <freejoint/>), `pos`, `axis`, `range`,
// `limited`, `ref`; <equality><joint joint1 joint2 polycoef> with a linear polynomial as a
// Mimic on joint1. Tendons are not couplings and are ignored, as are geoms, sites, actuators.
//
// Mapping onto the URDF-like tree: the world body is the link "world"; each body is a link; a
// body without joints hangs from its parent by a fixed joint "BODY#fixed". A body with joints
// J1..Jk (in file order) is reached through them in order: Ji rotates (or slides) about its own
// axis line, through its `pos`, fixed in the body, as in MuJoCo's kinematics (each joint turns
// the body frame about its anchor). Ji's child is the virtual link "BODY#Ji" except the last
// one when its `pos` is 0, whose child is the body itself; otherwise a fixed joint "BODY#frame"
// takes the last virtual link back to the body frame. A joint's `ref` is folded into its origin
// so that position 0 is the zero configuration (MuJoCo's file frames are at position = ref).
// Equality polycoef relate positions relative to the refs (y - y0 = a0 + a1 (x - x0)), which
// the Mimic offset absorbs.
//
// Refused with an InputError naming the file, line and element: malformed XML, unknown class,
// wrong number counts, NaN or infinite numbers, a zero axis, lower > upper, two orientations
// on one element, a bad eulerseq, duplicate body or joint names, an equality with a nonlinear
// polycoef or an unknown joint, <include>, <attach>, <replicate> (not read), a joint inside a
// <frame>.
#pragma once

#include <string>

#include "allgrasp/hand/RobotDescription.hpp"

namespace allgrasp {

// Reads the MJCF file at `path`; InputError(path, "cannot open the file") when unreadable.
RobotDescription read_mjcf(const std::string& path);
// Parses MJCF `text`; `file` names it in errors and is stored in RobotDescription::file.
RobotDescription parse_mjcf(const std::string& text, const std::string& file);

}  // namespace allgrasp
