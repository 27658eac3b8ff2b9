// A local baseline for the grasp problem (issue #4): Levenberg-Marquardt least squares
// (Levenberg 1944; Marquardt 1963; damping updated as in Nielsen 1999 / Madsen, Nielsen and
// Tingleff 2004) from one initial configuration. It returns at most one configuration per
// start and may return none although solutions exist: this is what the complete solver is
// measured against (the paper's comparison), not a part of allgrasp's answer.
//
// Unknowns are minimal: one angle per joint of the grasp's fingers, the joints of a coupling
// (hand's and grasp's) sharing one angle, and the object pose as a translation plus a local
// rotation increment (R <- R exp([w]x)), so no constraint keeps them on a manifold. Residuals
// per contact: the fingertip contact point minus the object's contact point in the palm frame,
// divided by the hand's reach (so lengths compare with unit vectors), and the fingertip's
// outward normal plus the object's outward normal (both outward: they must be opposed).
#pragma once

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp {

struct LocalSolverOptions {
  int max_iterations = 100;
  // A result converges when grasp_residual is below both (metres, radians).
  double distance_tolerance = 1e-9;
  double angle_tolerance = 1e-9;
};

// How a random start places the object: a uniformly random rotation with the contact points'
// centroid on the fingertips' centroid, or the best-fit rigid transform of the contact points
// onto the fingertips (Kabsch 1976), which is what a sensible local planner would do.
enum class StartPose { kRandomRotation, kBestFit };

struct LocalSolveResult {
  HandConfiguration configuration;  // each joint angle taken into its limits modulo 2 pi
  GraspResidual residual;
  int iterations = 0;
  bool converged = false;      // residual below the tolerances
  bool within_limits = false;  // every joint angle inside its limits (modulo 2 pi)
  bool accepted() const { return converged && within_limits; }
};

class LocalGraspSolver {
 public:
  // The grasp must have been checked against the hand (check_grasp_against_hand).
  LocalGraspSolver(const HandModel& hand, const Grasp& grasp, LocalSolverOptions options = {});

  int unknown_count() const { return joint_unknowns_ + 6; }
  int residual_count() const { return 6 * static_cast<int>(fingers_.size()); }

  // Levenberg-Marquardt from `start` (joints per grasp finger; of coupled joints, the first of
  // each coupled group gives the start value).
  LocalSolveResult solve(const HandConfiguration& start) const;

  // Joint angles uniform within the limits (a coupled group within the intersection of its
  // joints' limits) and the object pose by `pose`.
  HandConfiguration random_start(std::mt19937_64& rng, StartPose pose) const;

  // The residual vector and its Jacobian with respect to the unknowns (joint angles, then the
  // translation increment in units of the reach, then the rotation increment), exposed so the
  // tests can check the derivatives against finite differences.
  Eigen::VectorXd residuals(const HandConfiguration& configuration) const;
  Eigen::MatrixXd jacobian(const HandConfiguration& configuration) const;
  // The configuration moved by `step` (same unknown order as the Jacobian's columns).
  HandConfiguration moved(const HandConfiguration& configuration,
                          const Eigen::VectorXd& step) const;

 private:
  struct FingerData {
    int finger = -1;                // index in the hand
    Eigen::Vector3d point, normal;  // contact in the object frame
    // Each joint's angle is ratio * (its group's unknown) + offset.
    std::vector<int> unknown;
    std::vector<double> ratio, offset;
  };
  // Sets each coupled joint equal to its group's first joint.
  HandConfiguration coupled(const HandConfiguration& configuration) const;
  // Takes every angle into its limits modulo 2 pi where possible; true if all are inside.
  bool wrap_into_limits(HandConfiguration& configuration) const;

  HandModel hand_;  // copies: the solver outlives whatever it was built from
  Grasp grasp_;
  LocalSolverOptions options_;
  double reach_ = 1;
  std::vector<FingerData> fingers_;
  int joint_unknowns_ = 0;
  std::vector<Interval> unknown_limits_;             // intersection over the group
  std::vector<std::pair<int, int>> representative_;  // (grasp finger, joint) per unknown
};

// Whether two configurations are the same solution: every joint within `joint_tolerance`
// radians, the object origin within `pose_tolerance` metres and every rotation entry within
// `pose_tolerance`.
bool same_configuration(const HandConfiguration& a, const HandConfiguration& b,
                        double joint_tolerance, double pose_tolerance);

// The configurations with the repeats (same_configuration with an earlier one) removed.
std::vector<HandConfiguration> distinct_configurations(
    const std::vector<HandConfiguration>& configurations, double joint_tolerance,
    double pose_tolerance);

}  // namespace allgrasp
