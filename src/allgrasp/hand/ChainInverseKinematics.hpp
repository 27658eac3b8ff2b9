// A general finger's inverse kinematics over a box, as a contractor on the grasp formulation's
// box: the counterpart, for any chain of revolute joints, of the paper finger's closed form in
// FingerInverseKinematics.
//
// The formulation writes the fingertip backwards from the tip, run of parallel joints by run
// (chain_kinematics in GraspFormulation.cpp): Q_r = o_first + sum_l T(u, d_l, Theta_l) +
// T(u, Q_{r+1} - o_last, Theta_last), the same for the normal without the offsets, with P = Q_1
// and lambda v = N_1. Two passes over the runs contract the box:
//  - forward, from the tip: enclosures of every Q_r and N_r from the joints' angles. A turn
//    about an axis is exact in polar form, A p + B q = |(p, q)| cos(Theta - atan2(q, p)), so a
//    wide angle costs no wrapping within a run;
//  - backward, from the palm: at run r the fingertip point and normal carried back through the
//    runs before it (Y_r, enclosed) and the chain beyond it (from the forward pass) must be one
//    turn apart, so Theta_last lies in the difference of their angles across the axis, and
//    each joint's absolute angle in the difference of the angles of what it turns (the joint
//    sweep of Chabert and Jaulin's "Contractor programming", Artificial Intelligence 173, 2009,
//    on the kinematic graph). The coordinates across the axis come from the formulation's own
//    frame (u, e1, e2), solved rigorously (x = R y + (I - R M) x for R ~ M^-1).
// Every step rounds outward and follows from the formulation's equations, so no configuration
// of the box is removed. With the pose narrow and the joints wide it contracts little by
// itself: ChainInverseKinematics::contract slices the chain's first joint and contracts each
// slice (a constructive disjunction, Trombettoni and Chabert, CP 2007), which gives the joints
// from the pose.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

class ChainInverseKinematics {
 public:
  using Vector = std::array<Interval, 3>;

  // The finger of `variables` (a general one: its runs recorded by the formulation).
  ChainInverseKinematics(const FingerModel& finger, const FingerVariables& variables,
                         double length_scale, const Eigen::Vector3d& object_normal);

  // Narrows the finger's joint cosines and sines, its runs' absolute cosines and sines and
  // coordinates, its fingertip point and opposed normal. False when no configuration of the
  // finger fits the box. `slices`: pieces of the first joint's range contracted apart (1: none).
  bool contract(Box& box, int slices) const;

 private:
  // y = M x solved for x within a prior box: x in R y + (I - R M) x, R ~ M^-1.
  struct LinearInverse {
    Eigen::Matrix3d approximate;                      // R
    std::array<std::array<Interval, 3>, 3> residual;  // I - R M
    Vector solve(const Vector& y, const Vector& prior) const;
  };
  struct Run {
    ChainRunVariables variables;
    Eigen::Vector3d axis, e1, e2;    // the formulation's frame of the run
    std::vector<double> signs;       // Theta_l = Theta_{l-1} + sign_l theta_l
    std::vector<Vector> offsets;     // d_l = o_{l+1} - o_l (scaled), l = first .. last - 1
    Vector first_point, last_point;  // o_first, o_last (scaled)
    std::vector<Interval> ranges;    // of Theta_l
    LinearInverse from_frame;        // palm vector = (u, e1, e2) (alpha, f, g)
    LinearInverse to_frame;          // (alpha, beta, gamma) = (u, e1, e2)^T x
  };
  // Angles of the box: each joint's and each run's absolute ones.
  struct Angles {
    std::vector<Interval> joint;
    std::vector<std::vector<Interval>> absolute;
  };
  // The chain beyond each run (relative to its last joint) and the normal beyond it, and the
  // fingertip point and normal, from the angles (forward pass).
  struct Forward {
    std::vector<Vector> beyond, normal_beyond;  // per run
    Vector point, normal;
  };
  bool read_angles(const Box& box, Angles& angles) const;
  bool consistent(Angles& angles) const;
  Forward forward(const Box& box, const Angles& angles) const;
  bool backward(Box& box, const Forward& ahead, Angles& angles, Vector point, Vector normal) const;
  bool contract_once(Box& box, Angles& angles) const;

  FingerVariables variables_;
  std::vector<Run> runs_;  // palm to tip
  std::vector<Interval> limits_;
  Vector tip_point_, tip_normal_;  // at the zero configuration (palm frame; the point scaled)
  Interval normal_scale_;          // lambda = |N| / |v|, over the formulation's near-rotations
};

}  // namespace allgrasp
