// The polynomial system of a precision grasp (design.md section 2, paper section IV), in a
// compact square form. The paper's unknown unit vectors of each phalanx are not variables here:
// every phalanx direction lies in the finger's flexion plane, spanned by the abduction axis r1
// and w = r2 x r1, so p_i = a_i r1 + b_i w with (a_i, b_i) the cosine and sine of the absolute
// flexion angle, and r2, w are linear in the abduction cosine and sine. The contact position
// and opposed-normal equations then stay bilinear with a fraction of the paper's variables.
// Coupled joints share one cosine/sine pair, and the opposed normals are written N = lambda v
// (v = -O n^, lambda a scalar in [0, 2]): both are unit vectors, so of the three components
// only two are independent, and lambda (= 1 at every solution) takes up the third. With both,
// a grasp with isolated solutions gives as many equations as unknowns, which lets Krawczyk's
// operator contract and certify its solutions. Every equation is linear, square or bilinear.
#pragma once

#include <array>
#include <vector>

#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// Where each unknown of the formulation lives in the system.
struct FingerVariables {
  int finger = -1;  // index in the hand
  // c_{j,i}, s_{j,i} for phi_1 .. phi_4; a coupled joint has the indices of its partner.
  std::array<int, 4> cosine{}, sine{};
  // Auxiliary: cosine and sine of the absolute flexion phi_2 + phi_3 and phi_2 + phi_3 + phi_4,
  // the fingertip's lever along w (position and normal), lambda and v = -O n^.
  std::array<int, 2> absolute_cosine{}, absolute_sine{};
  int position_lever = -1, normal_lever = -1, normal_scale = -1;
  std::array<int, 3> opposed_normal{};
  std::array<int, 3> fingertip{};  // the contact point P_j on the fingertip (palm frame)
};

struct GraspFormulation {
  PolynomialSystem system;
  std::vector<FingerVariables> fingers;  // in the order of the grasp's contacts
  std::array<int, 3> o1{}, o2{}, origin{};
  std::array<int, 3> o3{};                      // auxiliary: o1 x o2
  std::vector<Eigen::Vector3d> object_normals;  // n^_j of each contact (defines v = -O n^)
  std::vector<std::array<int, 3>> fingertip_differences;  // auxiliary: P_i - P_j for i < j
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

// The fingertip's contact point and outward normal in the palm frame, from the distal frame
// (r2, p4, r2 x p4): q1 + l2 p2 + l3 p3 + (r2, p4, t4) q^ and (r2, p4, t4) m^.
struct FingertipContact {
  Eigen::Vector3d point, normal;
};
FingertipContact fingertip_contact(const FingerModel& finger, const FingerFrames& frames);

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
