#include "allgrasp/hand/LocalGraspSolver.hpp"

#include <cmath>
#include <numeric>

#include "allgrasp/hand/CouplingGroups.hpp"

namespace allgrasp {

namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// exp([w]x): the rotation by |w| about w.
Eigen::Matrix3d rotation_exponential(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

struct FingerPose {
  Eigen::Vector3d tip, normal;               // contact point and outward normal of the fingertip
  std::vector<Eigen::Vector3d> axis, pivot;  // each joint's axis and a point on it, now
};

FingerPose finger_pose(const FingerModel& m, const std::vector<double>& theta) {
  const FingertipContact contact = finger_contact(m, theta);
  FingerPose pose;
  pose.tip = contact.point;
  pose.normal = contact.normal;
  // The chain is serial: joint i turns everything after it about its axis as the joints before
  // it have placed it.
  for (int i = 0; i < m.joint_count(); ++i) {
    const Eigen::Isometry3d before = finger_motion(m, theta, i);
    pose.axis.push_back(before.linear() * m.joints[static_cast<std::size_t>(i)].axis);
    pose.pivot.push_back(before * m.joints[static_cast<std::size_t>(i)].point);
  }
  return pose;
}

}  // namespace

LocalGraspSolver::LocalGraspSolver(const HandModel& hand, const Grasp& grasp,
                                   LocalSolverOptions options)
    : hand_(hand), grasp_(grasp), options_(options), reach_(hand.reach()) {
  const int n = static_cast<int>(grasp_.contacts.size());
  int independent = 0;
  const CouplingGroups groups = grasp_coupling_groups(hand_, grasp_, independent);
  for (int j = 0; j < n; ++j) {
    FingerData data;
    data.finger = hand_.find(grasp_.contacts[j].finger);
    data.point = grasp_.contacts[j].point;
    data.normal = grasp_.contacts[j].normal;
    fingers_.push_back(data);
  }
  // One unknown per group, numbered in joint order, so the first joint of a group represents it.
  for (int j = 0; j < n; ++j) {
    FingerData& data = fingers_[j];
    const FingerModel& m = hand_.fingers[data.finger];
    for (int i = 0; i < m.joint_count(); ++i) {
      const JointTie tie = groups.find(j, i);
      const Interval& limit = m.joints[i].limits;
      data.ratio.push_back(tie.ratio);
      data.offset.push_back(tie.offset);
      if (tie.root_finger == j && tie.root_joint == i) {
        data.unknown.push_back(joint_unknowns_++);
        unknown_limits_.push_back(limit);
        representative_.emplace_back(j, i);
      } else {
        const int u = fingers_[tie.root_finger].unknown[tie.root_joint];
        data.unknown.push_back(u);
        // theta = ratio u + offset within the limit: u within (limit - offset) / ratio.
        const Interval mapped = (limit - Interval(tie.offset)) * Interval(tie.ratio);
        Interval& group = unknown_limits_[u];
        group = Interval(std::max(group.lo(), mapped.lo()), std::min(group.hi(), mapped.hi()));
      }
    }
  }
}

HandConfiguration LocalGraspSolver::coupled(const HandConfiguration& configuration) const {
  HandConfiguration c = configuration;
  for (std::size_t j = 0; j < fingers_.size(); ++j)
    for (std::size_t i = 0; i < fingers_[j].unknown.size(); ++i) {
      const auto [finger, joint] = representative_[fingers_[j].unknown[i]];
      c.joints[j][i] =
          fingers_[j].ratio[i] * configuration.joints[finger][joint] + fingers_[j].offset[i];
    }
  return c;
}

Eigen::VectorXd LocalGraspSolver::residuals(const HandConfiguration& configuration) const {
  Eigen::VectorXd r(residual_count());
  const Eigen::Matrix3d rotation = configuration.object_pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d origin = configuration.object_pose.topRightCorner<3, 1>();
  for (std::size_t j = 0; j < fingers_.size(); ++j) {
    const FingerData& f = fingers_[j];
    const FingerPose pose = finger_pose(hand_.fingers[f.finger], configuration.joints[j]);
    r.segment<3>(6 * j) = (pose.tip - origin - rotation * f.point) / reach_;
    r.segment<3>(6 * j + 3) = pose.normal + rotation * f.normal;
  }
  return r;
}

Eigen::MatrixXd LocalGraspSolver::jacobian(const HandConfiguration& configuration) const {
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(residual_count(), unknown_count());
  const Eigen::Matrix3d rotation = configuration.object_pose.topLeftCorner<3, 3>();
  const int t = joint_unknowns_, w = joint_unknowns_ + 3;
  for (std::size_t j = 0; j < fingers_.size(); ++j) {
    const FingerData& f = fingers_[j];
    const FingerPose pose = finger_pose(hand_.fingers[f.finger], configuration.joints[j]);
    const int row = 6 * static_cast<int>(j);
    // A revolute joint moves a point p at axis x (p - pivot) and turns a vector v at axis x v;
    // coupled joints share an unknown, so their columns add.
    for (std::size_t i = 0; i < f.unknown.size(); ++i) {
      jac.block<3, 1>(row, f.unknown[i]) +=
          f.ratio[i] * pose.axis[i].cross(pose.tip - pose.pivot[i]) / reach_;
      jac.block<3, 1>(row + 3, f.unknown[i]) += f.ratio[i] * pose.axis[i].cross(pose.normal);
    }
    // Object: origin += reach * dt; R exp([w]x) x ~ R x - R [x]x w.
    jac.block<3, 3>(row, t) = -Eigen::Matrix3d::Identity();
    jac.block<3, 3>(row, w) = rotation * cross_matrix(f.point) / reach_;
    jac.block<3, 3>(row + 3, w) = -rotation * cross_matrix(f.normal);
  }
  return jac;
}

HandConfiguration LocalGraspSolver::moved(const HandConfiguration& configuration,
                                          const Eigen::VectorXd& step) const {
  HandConfiguration c = configuration;
  for (std::size_t j = 0; j < fingers_.size(); ++j)
    for (std::size_t i = 0; i < fingers_[j].unknown.size(); ++i)
      c.joints[j][i] += fingers_[j].ratio[i] * step[fingers_[j].unknown[i]];
  c.object_pose.topRightCorner<3, 1>() += reach_ * step.segment<3>(joint_unknowns_);
  const Eigen::Matrix3d turned = configuration.object_pose.topLeftCorner<3, 3>() *
                                 rotation_exponential(step.segment<3>(joint_unknowns_ + 3));
  // Re-orthonormalise, so that rounding does not accumulate over many steps.
  c.object_pose.topLeftCorner<3, 3>() = Eigen::Quaterniond(turned).normalized().toRotationMatrix();
  return c;
}

bool LocalGraspSolver::wrap_into_limits(HandConfiguration& configuration) const {
  bool inside = true;
  for (std::size_t j = 0; j < fingers_.size(); ++j)
    for (std::size_t i = 0; i < fingers_[j].unknown.size(); ++i) {
      const Interval& limit = hand_.fingers[fingers_[j].finger].joints[i].limits;
      double& phi = configuration.joints[j][i];
      // The representative of phi in [lo, lo + 2 pi): the same joint position.
      phi = limit.lo() + std::fmod(std::fmod(phi - limit.lo(), 2 * M_PI) + 2 * M_PI, 2 * M_PI);
      if (phi > limit.hi()) inside = false;
    }
  return inside;
}

LocalSolveResult LocalGraspSolver::solve(const HandConfiguration& start) const {
  // Levenberg-Marquardt on F = |r|^2 / 2 with the gain-ratio damping update of Nielsen (1999)
  // (Madsen, Nielsen, Tingleff 2004, algorithm 3.16).
  LocalSolveResult result;
  HandConfiguration x = coupled(start);
  Eigen::VectorXd r = residuals(x);
  Eigen::MatrixXd jac = jacobian(x);
  Eigen::MatrixXd normal = jac.transpose() * jac;
  Eigen::VectorXd gradient = jac.transpose() * r;
  double mu = 1e-3 * normal.diagonal().maxCoeff();
  double nu = 2;
  const auto small_enough = [&](const GraspResidual& g) {
    // A margin below the tolerances: one more step costs little and leaves room for rounding.
    return g.distance < 1e-3 * options_.distance_tolerance &&
           g.normal_angle < 1e-3 * options_.angle_tolerance;
  };
  int iteration = 0;
  for (; iteration < options_.max_iterations; ++iteration) {
    if (small_enough(grasp_residual(hand_, grasp_, x))) break;
    const Eigen::MatrixXd damped =
        normal + mu * Eigen::MatrixXd::Identity(normal.rows(), normal.cols());
    const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
    if (!step.allFinite() || step.norm() < 1e-16) break;  // stalled: no further progress
    const HandConfiguration candidate = moved(x, step);
    const Eigen::VectorXd candidate_r = residuals(candidate);
    const double predicted = 0.5 * step.dot(mu * step - gradient);
    const double rho = (0.5 * r.squaredNorm() - 0.5 * candidate_r.squaredNorm()) / predicted;
    if (predicted > 0 && rho > 0) {
      x = candidate;
      r = candidate_r;
      jac = jacobian(x);
      normal = jac.transpose() * jac;
      gradient = jac.transpose() * r;
      mu *= std::max(1.0 / 3.0, 1 - std::pow(2 * rho - 1, 3));
      nu = 2;
    } else {
      mu *= nu;
      nu *= 2;
      if (!std::isfinite(mu)) break;
    }
  }
  result.iterations = iteration;
  result.residual = grasp_residual(hand_, grasp_, x);
  result.converged = result.residual.distance < options_.distance_tolerance &&
                     result.residual.normal_angle < options_.angle_tolerance;
  result.within_limits = wrap_into_limits(x);
  result.configuration = x;
  return result;
}

HandConfiguration LocalGraspSolver::random_start(std::mt19937_64& rng, StartPose pose) const {
  HandConfiguration c;
  std::vector<double> angle(joint_unknowns_);
  for (int u = 0; u < joint_unknowns_; ++u)
    angle[u] = std::uniform_real_distribution<double>(unknown_limits_[u].lo(),
                                                      unknown_limits_[u].hi())(rng);
  const int n = static_cast<int>(fingers_.size());
  Eigen::Matrix3Xd tips(3, n), points(3, n);
  for (int j = 0; j < n; ++j) {
    std::vector<double> phi;
    for (std::size_t i = 0; i < fingers_[j].unknown.size(); ++i)
      phi.push_back(fingers_[j].ratio[i] * angle[fingers_[j].unknown[i]] + fingers_[j].offset[i]);
    c.joints.push_back(phi);
    tips.col(j) = finger_pose(hand_.fingers[fingers_[j].finger], phi).tip;
    points.col(j) = fingers_[j].point;
  }
  const Eigen::Vector3d tip_centroid = tips.rowwise().mean();
  const Eigen::Vector3d point_centroid = points.rowwise().mean();
  Eigen::Matrix3d rotation;
  if (pose == StartPose::kRandomRotation) {
    // Four Gaussian components make a quaternion uniform over the rotations.
    std::normal_distribution<double> normal;
    rotation = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                   .normalized()
                   .toRotationMatrix();
  } else {
    // Kabsch: the rotation minimising sum |R (x_j - x) - (t_j - t)|^2 over the contacts.
    const Eigen::Matrix3d covariance =
        (points.colwise() - point_centroid) * (tips.colwise() - tip_centroid).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                                Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
    reflection(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    rotation = svd.matrixV() * reflection * svd.matrixU().transpose();
  }
  c.object_pose.topLeftCorner<3, 3>() = rotation;
  c.object_pose.topRightCorner<3, 1>() = tip_centroid - rotation * point_centroid;
  return c;
}

bool same_configuration(const HandConfiguration& a, const HandConfiguration& b,
                        double joint_tolerance, double pose_tolerance) {
  if (a.joints.size() != b.joints.size()) return false;
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    for (std::size_t i = 0; i < a.joints[j].size() && i < b.joints[j].size(); ++i)
      if (std::abs(a.joints[j][i] - b.joints[j][i]) > joint_tolerance) return false;
  return (a.object_pose.topRows<3>() - b.object_pose.topRows<3>()).cwiseAbs().maxCoeff() <=
         pose_tolerance;
}

std::vector<HandConfiguration> distinct_configurations(
    const std::vector<HandConfiguration>& configurations, double joint_tolerance,
    double pose_tolerance) {
  std::vector<HandConfiguration> distinct;
  for (const HandConfiguration& c : configurations) {
    bool repeat = false;
    for (const HandConfiguration& d : distinct)
      if (same_configuration(c, d, joint_tolerance, pose_tolerance)) repeat = true;
    if (!repeat) distinct.push_back(c);
  }
  return distinct;
}

}  // namespace allgrasp
