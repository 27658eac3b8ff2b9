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

// A general finger's run of consecutive parallel joints (chain_kinematics), which turns by its
// absolute angles Theta_l (cosine and sine A_l, B_l; joint `first`'s own at l = first), and the
// coordinates (beta, gamma) across the run's axis of the chain beyond it, point and normal (-1
// in the tip's run, whose chain beyond is rigid).
struct ChainRunVariables {
  int first = 0, last = 0;
  std::vector<int> absolute_cosine, absolute_sine;  // for l = first .. last
  int beta = -1, gamma = -1, normal_beta = -1, normal_gamma = -1;
};

// Where each unknown of the formulation lives in the system.
struct FingerVariables {
  int finger = -1;  // index in the hand
  // c_{j,i}, s_{j,i} per joint of the chain; a joint coupled 1:1 to another has its indices, a
  // joint coupled with another ratio or an offset has auxiliary ones (linear in its partner's).
  std::vector<int> cosine, sine;
  // The paper's finger only (FingerModel::paper): cosine and sine of the absolute flexion
  // phi_2 + phi_3 and phi_2 + phi_3 + phi_4 and the fingertip's lever along w (position and
  // normal). Every finger: lambda and v = -O n^.
  std::array<int, 2> absolute_cosine{-1, -1}, absolute_sine{-1, -1};
  int position_lever = -1, normal_lever = -1, normal_scale = -1;
  std::array<int, 3> opposed_normal{};
  std::array<int, 3> fingertip{};       // the contact point P_j on the fingertip (palm frame)
  std::vector<ChainRunVariables> runs;  // a general finger's, from the palm to the tip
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
  // Joint freedoms of the grasp's fingers (less one per independent coupling) + 6 - 5 n
  // (negative: over-constrained).
  int expected_dimension = 0;
  // Auxiliary variables of general fingers with their definitions (variable = polynomial of
  // earlier ones), in the order they were added: configuration_point evaluates them in turn.
  std::vector<std::pair<int, Polynomial>> definitions;
};

// The grasp must have been checked against the hand (check_grasp_against_hand).
GraspFormulation formulate_grasp(const HandModel& hand, const Grasp& grasp);

// A configuration: joint angles per grasp finger, in chain order (radians), and the object
// pose T_ho (metres).
struct HandConfiguration {
  std::vector<std::vector<double>> joints;
  Eigen::Matrix4d object_pose = Eigen::Matrix4d::Identity();
};

// The values of every system variable at a configuration (by forward kinematics), e.g. to
// check a planted configuration against the equations.
std::vector<double> configuration_point(const GraspFormulation& formulation, const HandModel& hand,
                                        const HandConfiguration& configuration);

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
