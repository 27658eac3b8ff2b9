#include "allgrasp/hand/HandModel.hpp"

#include <cmath>

namespace allgrasp {

double Units::radians_per_angle() const { return angle == "deg" ? M_PI / 180.0 : 1.0; }

int HandModel::find(const std::string& finger) const {
  for (std::size_t i = 0; i < fingers.size(); ++i)
    if (fingers[i].name == finger) return static_cast<int>(i);
  return -1;
}

JointIndex HandModel::find_joint(const std::string& name) const {
  for (std::size_t f = 0; f < fingers.size(); ++f)
    for (std::size_t j = 0; j < fingers[f].joints.size(); ++j)
      if (fingers[f].joints[j].name == name) return {static_cast<int>(f), static_cast<int>(j)};
  return {};
}

double HandModel::reach() const {
  // Each link turns about its joint: the fingertip lies within the sum of the distances from
  // one joint's point to the next and from the last to the contact point.
  double r = 0;
  for (const auto& f : fingers) {
    if (f.paper) {
      const PaperFinger& p = *f.paper;
      r = std::max(r, p.base.norm() + p.proximal + p.middle + p.tip.norm());
      continue;
    }
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    double length = 0;
    for (const auto& joint : f.joints) {
      length += (joint.point - previous).norm();
      previous = joint.point;
    }
    length += (f.tip_frame * f.tip - previous).norm();
    r = std::max(r, length);
  }
  return r;
}

FingerModel paper_finger_model(const std::string& name, const PaperFinger& p) {
  FingerModel f;
  f.name = name;
  f.paper = p;
  const Eigen::Vector3d& r0 = p.zero_flexion_axis;
  const Eigen::Vector3d& r1 = p.abduction_axis;
  const Eigen::Vector3d points[4] = {p.base, p.base, p.base + p.proximal * r1,
                                     p.base + (p.proximal + p.middle) * r1};
  for (int i = 0; i < 4; ++i)
    f.joints.push_back({name + "_phi" + std::to_string(i + 1), points[i], i == 0 ? r1 : r0,
                        p.limits[i]});
  f.tip_frame.linear() << r0, r1, r0.cross(r1);
  f.tip_frame.translation() = points[3];
  f.tip = p.tip;
  f.tip_normal = p.tip_normal;
  return f;
}

Eigen::Isometry3d finger_motion(const FingerModel& f, const std::vector<double>& theta,
                                int joints) {
  // exp(xi_1 theta_1) ... exp(xi_k theta_k): each factor turns about a zero-configuration line.
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  const int count = joints < 0 ? f.joint_count() : joints;
  for (int i = 0; i < count; ++i) {
    const FingerJoint& joint = f.joints[static_cast<std::size_t>(i)];
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(theta[static_cast<std::size_t>(i)], joint.axis).matrix();
    turn.translation() = joint.point - turn.linear() * joint.point;
    motion = motion * turn;
  }
  return motion;
}

FingertipContact finger_contact(const FingerModel& f, const std::vector<double>& theta) {
  const Eigen::Isometry3d tip = finger_motion(f, theta) * f.tip_frame;
  return {tip * f.tip, tip.linear() * f.tip_normal};
}

std::vector<Eigen::Vector3d> finger_joint_points(const FingerModel& f,
                                                 const std::vector<double>& theta) {
  std::vector<Eigen::Vector3d> points;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  for (int i = 0; i < f.joint_count(); ++i) {
    const FingerJoint& joint = f.joints[static_cast<std::size_t>(i)];
    points.push_back(motion * joint.point);
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(theta[static_cast<std::size_t>(i)], joint.axis).matrix();
    turn.translation() = joint.point - turn.linear() * joint.point;
    motion = motion * turn;
  }
  points.push_back(motion * f.tip_frame * f.tip);
  return points;
}

}  // namespace allgrasp
