// Each finger's inverse kinematics over a box of object poses, as a contractor on the grasp
// formulation's box.
//
// Given the object pose, a finger's contact is a point x = o0 + O x^ and a fingertip normal
// nu = -O n^ (design.md section 2). The normal fixes the finger's orientation: its component
// along r2 gives the abduction phi_1 (two branches), the rest the absolute flexion
// theta = phi_2 + phi_3 + phi_4. The point, less the fingertip offset, must lie in the flexion
// plane (one condition on the pose per finger), and its in-plane coordinates give phi_3 by the
// law of cosines (two branches: elbow up and down) and phi_2, phi_4 by angle differences. So
// once the pose is narrow every joint is, as in the forward kinematics of parallel platforms
// searched over the platform's pose (Merlet, "Solving the forward kinematics of a Gough-type
// parallel manipulator with interval analysis", IJRR 23(3), 2004). Over a wide pose box the
// same steps in interval arithmetic give enclosures of every joint that the box allows, branch
// by branch, and an empty box when no branch survives the joint limits, the couplings or the
// flexion-plane condition.
//
// The polynomial constraints relate the same quantities, but propagation over them loses the
// geometry (the unit vectors' dependencies); this contractor is the closed form of one finger
// and runs in microseconds. All steps round outward (Interval), so it never removes a
// configuration of the box.
#pragma once

#include <array>
#include <vector>

#include "allgrasp/hand/ChainInverseKinematics.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/solver/Contractor.hpp"

namespace allgrasp {

class FingerInverseKinematics : public Contractor {
 public:
  // The formulation's variable indices must be those of the boxes (its normal form keeps
  // them: the formulation is in normal form already).
  FingerInverseKinematics(const HandModel& hand, const Grasp& grasp,
                          const GraspFormulation& formulation);
  void contract(Box& box) override;

 private:
  using Vector = std::array<Interval, 3>;
  struct Finger {
    FingerVariables variables;
    bool paper = false;         // the paper's finger, with the closed form below; else `chain`'s
    int chain = -1;             // index in chains_ of a general finger
    Eigen::Vector3d r0, r1, e;  // zero-flexion axis, abduction axis, e = r0 x r1
    Vector base;                // q1, scaled
    Interval proximal, middle;  // l2, l3, scaled
    Vector tip;                 // q^ in the distal frame, scaled
    Eigen::Vector3d tip_normal;
    std::array<Interval, 4> limits;     // per joint, intersected over coupled partners
    Interval flexion_range;             // of theta = phi_2 + phi_3 + phi_4
    Vector contact_point;               // x^, scaled
    Eigen::Vector3d object_normal;      // n^
    double coordinate_error = 0;        // of coordinates() relative to their size
    Interval tip_normal_norm2;          // |m^|^2
    Interval normal_scale;              // lambda in N = lambda v
    Interval normal_yz, normal_offset;  // (m_y, m_z) in polar form
    Interval tip_yz, tip_offset;        // (t_y, t_z) in polar form
  };
  // The coordinates of y in the basis (r0, e, r1), rigorously (the axes are doubles).
  Vector coordinates(const Finger& finger, const Vector& y) const;
  // The fingertip point and opposed normal from the object pose. False when empty.
  bool place_contact(const Finger& finger, Box& box) const;
  // False when no configuration of this finger fits the box.
  bool contract_finger(const Finger& finger, Box& box) const;
  // The object frame from the fingertips: O maps contact differences x^_i - x^_0 to P_i - P_0
  // and normals n^_j to -v_j, so three independent ones give O = B A^-1. False when empty.
  bool contract_pose(Box& box) const;

  // A column of O A = B: the object-frame vector A and what it maps to (a fingertip difference
  // or an opposed normal, by contact index).
  struct Column {
    Eigen::Vector3d object;         // rounded, to choose triples and invert
    std::array<Interval, 3> exact;  // encloses the vector of the equations
    int contact = 0;
    bool normal = false;
  };
  struct PoseSolve {
    std::array<Column, 3> columns;
    Eigen::Matrix3d inverse;                          // approximately A^-1
    std::array<std::array<Interval, 3>, 3> residual;  // I - A inverse, enclosed
  };
  std::vector<PoseSolve> pose_solves_;
  std::vector<Finger> fingers_;
  std::vector<ChainInverseKinematics> chains_;
  std::array<int, 3> o1_{}, o2_{}, o3_{}, origin_{};
};

}  // namespace allgrasp
