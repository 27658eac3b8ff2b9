// The constant description of a hand and of a grasp (design.md sections 2 and 4), in metres
// and radians whatever the file's units. Algorithms take these as read-only models.
//
// A finger is a serial chain of revolute joints from the palm to a tip link (design.md section
// 2, "General fingers"), described at the zero configuration (every joint angle 0) in the palm
// frame: each joint turns everything after it about its axis line, so the forward kinematics
// is a product of exponentials (Brockett 1984; Murray, Li and Sastry, "A Mathematical
// Introduction to Robotic Manipulation", 1994, ch. 3). A finger with the paper's structure
// (abduction, then three parallel flexions) also carries the paper's parameters, which the
// formulation and the closed-form finger inverse kinematics use.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "allgrasp/hand/Solid.hpp"
#include "allgrasp/interval/Interval.hpp"

namespace allgrasp {

// The units a file was written in; values in the models are always metres and radians.
struct Units {
  std::string length = "m";   // "m" or "mm"
  std::string angle = "rad";  // "rad" or "deg"
  double metres_per_length() const { return length == "mm" ? 1e-3 : 1.0; }
  double radians_per_angle() const;
};

// The paper's finger: abduction about r1 (fixed in the palm), then three parallel flexion
// joints about r2 (design.md section 2). Its angles phi_1..phi_4 are the chain's joint angles.
struct PaperFinger {
  Eigen::Vector3d base;               // q_{j,1}
  Eigen::Vector3d abduction_axis;     // r_{j,1}, unit
  Eigen::Vector3d zero_flexion_axis;  // r_{j,0}, unit, orthogonal to r_{j,1}
  double proximal = 0, middle = 0;    // l_{j,2}, l_{j,3}
  Eigen::Vector3d tip;                // q^_{j,4}, distal frame (r, p4, t4)
  Eigen::Vector3d tip_normal;         // m^_j, distal frame, unit
  std::array<Interval, 4> limits;     // phi_1 .. phi_4
};

// A revolute joint at the zero configuration, in the palm frame.
struct FingerJoint {
  std::string name;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // a point of the axis line
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit; positive angles turn by the right hand
  Interval limits = Interval(-M_PI, M_PI);          // radians
};

// The radius of a finger's link capsules when the hand file gives none (metres): about a human
// finger's.
inline constexpr double kDefaultLinkRadius = 0.01;

struct FingerModel {
  std::string name;
  std::vector<FingerJoint> joints;  // from the palm to the tip
  // The tip link's frame at the zero configuration (palm frame), and the contact point and
  // outward normal on the fingertip in that frame.
  Eigen::Isometry3d tip_frame = Eigen::Isometry3d::Identity();
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_normal = Eigen::Vector3d::UnitZ();
  std::optional<PaperFinger> paper;  // set when the finger is the paper's (same angles)
  // Collision geometry (LinkGeometry.hpp): a capsule of this radius along each link.
  double link_radius = kDefaultLinkRadius;

  int joint_count() const { return static_cast<int>(joints.size()); }
};

// The chain of the paper's finger: joint 1 about r1 through q1, joints 2-4 about r0 through q1,
// q1 + l2 r1 and q1 + (l2 + l3) r1 (every phalanx along r1 at phi = 0), the distal frame
// (r0, r1, r0 x r1) at the last of them. Joint names are `name`_phi1 .. _phi4.
FingerModel paper_finger_model(const std::string& name, const PaperFinger& paper);

// The paper's parameters of a chain that has the paper's structure with the same angles: four
// joints, the last three axes parallel (same direction) and orthogonal to the first, the first
// two axis lines meeting (the base), and every phalanx along the abduction axis at the zero
// configuration (so phi_i = theta_i). Within `tolerance` (radians, and metres relative to the
// finger's length); none otherwise.
std::optional<PaperFinger> paper_finger_of_chain(const FingerModel& finger,
                                                 double tolerance = 1e-9);

// theta_second = ratio * theta_first + offset, joints by name (design.md section 4). A file may
// also number the joints of one finger ({finger, joints: [a, b]}, 1-based, in chain order):
// then `finger`, `first_joint` and `second_joint` hold them until resolve_coupling_names
// gives the names. `field` is where the file gave it, for messages.
struct Coupling {
  std::string first, second;
  double ratio = 1, offset = 0;
  std::string finger;
  int first_joint = 0, second_joint = 0;
  std::string field;
};

struct JointIndex {
  int finger = -1, joint = -1;  // -1: no such joint
  bool found() const { return finger >= 0; }
};

struct HandModel {
  std::string name;
  std::vector<FingerModel> fingers;
  std::vector<Coupling> couplings;  // mechanical couplings of the hand
  Units units;                      // of the file, for reporting
  std::string file;
  std::string description;    // the URDF or MJCF file the hand was read from ("" for YAML)
  std::optional<Solid> palm;  // the palm's collision solid (palm frame), when the file gives one

  // Index of the finger named `name`, or -1.
  int find(const std::string& name) const;
  // The finger and chain position of the joint named `name`.
  JointIndex find_joint(const std::string& name) const;
  // A bound on the distance from the palm origin of any point a finger can reach.
  double reach() const;
};

// Forward kinematics of a finger at joint angles `theta` (one per joint): the fingertip contact
// point and outward normal in the palm frame.
struct FingertipContact {
  Eigen::Vector3d point, normal;
};
FingertipContact finger_contact(const FingerModel& finger, const std::vector<double>& theta);
// The rigid motion of the tip link from the zero configuration (palm frame).
Eigen::Isometry3d finger_motion(const FingerModel& finger, const std::vector<double>& theta,
                                int joints = -1);

// One contact of a grasp: the finger and its point and outward normal in the object frame.
struct Contact {
  std::string finger;
  Eigen::Vector3d point;   // x^_j
  Eigen::Vector3d normal;  // n^_j, unit, out of the object
};

struct Grasp {
  std::string hand;  // path of the hand file, resolved against the grasp file ("" if none)
  std::vector<Contact> contacts;
  std::vector<Coupling> couplings;                 // added to the hand's for this problem
  std::optional<Eigen::Matrix4d> object_in_world;  // T_wo (metres)
  std::optional<Solid> object;                     // the object's solid (object frame)
  Units units;
  std::string file;
};

}  // namespace allgrasp
