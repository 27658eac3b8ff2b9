// The polynomial system of a precision grasp (design.md section 2, paper section IV): unit
// vectors per finger and for the object frame, the contact position and opposed-normal
// equations, joint angles through cosine and sine variables (paper eqs. 9-16) with exact
// limits, and couplings. Every equation is linear, square or bilinear (the paper's form).
#pragma once

#include <array>
#include <vector>

#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// Where each unknown of the formulation lives in the system.
struct FingerVariables {
  int finger = -1;  // index in the hand
  std::array<int, 3> r2{}, p2{}, p3{}, p4{};
  std::array<int, 4> cosine{}, sine{};  // c_{j,i}, s_{j,i} for phi_1 .. phi_4
};

struct GraspFormulation {
  PolynomialSystem system;
  std::vector<FingerVariables> fingers;  // in the order of the grasp's contacts
  std::array<int, 3> o1{}, o2{}, origin{};
  // Lengths in the system are metres divided by this (the hand's reach), so that positions
  // and unit vectors have comparable ranges.
  double length_scale = 1;
  // 6 - n - couplings among the grasp's fingers (negative: over-constrained).
  int expected_dimension = 0;
};

// The grasp must have been checked against the hand (check_grasp_against_hand).
GraspFormulation formulate_grasp(const HandModel& hand, const Grasp& grasp);

// A configuration: joint angles per grasp finger (radians) and the object pose T_ho (metres).
struct HandConfiguration {
  std::vector<std::array<double, 4>> joints;
  Eigen::Matrix4d object_pose = Eigen::Matrix4d::Identity();
};

// The values of every system variable at a configuration (by forward kinematics), e.g. to
// check a planted configuration against the equations.
std::vector<double> configuration_point(const GraspFormulation& formulation, const HandModel& hand,
                                        const HandConfiguration& configuration);

// Forward kinematics of one finger: the unit vectors r2, p2, p3, p4 (palm frame) for angles phi.
struct FingerFrames {
  Eigen::Vector3d r2, p2, p3, p4;
};
FingerFrames finger_frames(const FingerModel& finger, const std::array<double, 4>& phi);

// Residuals of a configuration: the largest fingertip-to-contact distance (metres) and the
// largest angle between the fingertip normal and the opposed object normal (radians).
struct GraspResidual {
  double distance = 0, normal_angle = 0;
};
GraspResidual grasp_residual(const HandModel& hand, const Grasp& grasp,
                             const HandConfiguration& configuration);

}  // namespace allgrasp

namespace allgrasp {

// The configuration at the centre of a solution box: angles by atan2 of the cosine and sine
// intervals' midpoints, the object frame re-orthonormalised (o3 = o1 x o2), lengths in metres.
HandConfiguration decode_configuration(const GraspFormulation& formulation, const Box& box);

}  // namespace allgrasp
