// The constant description of a hand and of a grasp (design.md sections 2 and 4), in metres
// and radians whatever the file's units. Algorithms take these as read-only models.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "allgrasp/interval/Interval.hpp"

namespace allgrasp {

// The units a file was written in; values in the models are always metres and radians.
struct Units {
  std::string length = "m";   // "m" or "mm"
  std::string angle = "rad";  // "rad" or "deg"
  double metres_per_length() const { return length == "mm" ? 1e-3 : 1.0; }
  double radians_per_angle() const;
};

// A finger of four revolute joints: abduction about r1 (fixed in the palm), then three
// parallel flexion joints about r2 (design.md section 2).
struct FingerModel {
  std::string name;
  Eigen::Vector3d base;               // q_{j,1}
  Eigen::Vector3d abduction_axis;     // r_{j,1}, unit
  Eigen::Vector3d zero_flexion_axis;  // r_{j,0}, unit, orthogonal to r_{j,1}
  double proximal = 0, middle = 0;    // l_{j,2}, l_{j,3}
  Eigen::Vector3d tip;                // q^_{j,4}, distal frame (r, p4, t4)
  Eigen::Vector3d tip_normal;         // m^_j, distal frame, unit
  std::array<Interval, 4> limits;     // phi_1 .. phi_4
};

// phi_{finger, first} = phi_{finger, second} (joints numbered 1 to 4).
struct Coupling {
  std::string finger;
  int first = 0, second = 0;
};

struct HandModel {
  std::string name;
  std::vector<FingerModel> fingers;
  std::vector<Coupling> couplings;  // mechanical couplings of the hand
  Units units;                      // of the file, for reporting
  std::string file;

  // Index of the finger named `name`, or -1.
  int find(const std::string& name) const;
  // A bound on the distance from the palm origin of any point a finger can reach.
  double reach() const;
};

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
  Units units;
  std::string file;
};

}  // namespace allgrasp
