// A robot's kinematic tree as read from a URDF or MuJoCo MJCF file (design.md section 4), and
// the serial chain from a palm link to a tip link that a finger of the general model is
// (design.md section 2, "General fingers").
//
// The tree follows URDF's convention whatever the file: a joint's frame is fixed in its parent
// link at `origin`, the joint moves its child about (or along) `axis` in that frame, and the
// child link's frame is the joint frame after the motion. The MJCF reader maps MuJoCo bodies
// onto this (io/MjcfReader.hpp). Angles are radians, lengths metres.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "allgrasp/interval/Interval.hpp"

namespace allgrasp {

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed, kFloating, kPlanar, kBall };

// "revolute", "continuous", ... (for messages).
std::string joint_type_name(JointType type);

// A joint driven by another: this joint = multiplier * joint + offset (radians, or metres for
// prismatic joints). An empty `joint` with multiplier 0 is a joint locked at `offset`.
struct Mimic {
  std::string joint;
  double multiplier = 1;
  double offset = 0;
};

struct DescriptionJoint {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent, child;  // link (URDF) or body (MJCF) names
  // The joint frame in the parent link's frame at joint position 0.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  Interval limits = Interval::entire();             // entire for continuous or unlimited joints
  // MJCF `ref`: the file draws the model at position = reference (already folded into
  // `origin`, which is at position 0; kept for reporting).
  double reference = 0;
  std::optional<Mimic> mimic;
  int line = 0;  // line of the joint's element in the file (0 when unknown)
};

struct RobotDescription {
  std::string file, name;
  std::vector<std::string> links;        // every link / body (MJCF: plus its virtual links)
  std::vector<DescriptionJoint> joints;  // a tree: each link is the child of at most one joint
};

// "file:line" (or "file" when the line is unknown): the `where` of an InputError.
std::string description_where(const RobotDescription& description, int line);

// Checks what every reader must guarantee, throwing an InputError that names the file, the
// joint or link and its line: unique link and joint names; each joint's parent and child are
// links; no link is the child of two joints; no cycle; every moving joint's axis is finite and
// unit (to 1e-12); finite origins; limits not empty (lower <= upper) and without NaN; every
// mimic names another joint of the description with finite multiplier and offset.
void check_robot_description(const RobotDescription& description);

// One revolute (or continuous) joint on a palm -> tip path, at the zero configuration (every
// joint position 0), in the palm frame.
struct ChainJoint {
  std::string name;
  Eigen::Vector3d point;  // a point on the joint axis: the joint frame's origin
  Eigen::Vector3d axis;   // unit
  Interval limits;
  double reference = 0;
  std::optional<Mimic> mimic;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // the whole joint frame
  int line = 0;
};

struct DescriptionChain {
  std::vector<ChainJoint> joints;  // palm to tip; empty when only fixed joints lie between
  Eigen::Isometry3d tip_frame = Eigen::Isometry3d::Identity();  // tip link frame, palm frame
};

// The path palm -> tip_link: its revolute and continuous joints in order, fixed joints folded
// into the transforms. InputError (naming the file and the link or joint, with its line) when
// either link is missing, the tip is the palm or is not below it, or a prismatic, floating,
// planar or ball joint lies on the path.
DescriptionChain chain_between(const RobotDescription& description, const std::string& palm,
                               const std::string& tip_link);

}  // namespace allgrasp
