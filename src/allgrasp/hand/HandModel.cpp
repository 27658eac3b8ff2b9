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
    f.joints.push_back(
        {name + "_phi" + std::to_string(i + 1), points[i], i == 0 ? r1 : r0, p.limits[i]});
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

std::optional<PaperFinger> paper_finger_of_chain(const FingerModel& f, double tolerance) {
  if (f.joint_count() != 4) return std::nullopt;
  const FingerJoint* j = f.joints.data();
  const Eigen::Vector3d r1 = j[0].axis, r0 = j[1].axis;
  for (int i = 2; i < 4; ++i)
    if (j[i].axis.cross(r0).norm() > tolerance || j[i].axis.dot(r0) < 0) return std::nullopt;
  if (std::abs(r1.dot(r0)) > tolerance) return std::nullopt;
  // The first two axis lines meet at the base: the second's point moved along it to the first.
  const Eigen::Vector3d e = r0.cross(r1).normalized();
  const Eigen::Vector3d gap = j[1].point - j[0].point;
  const double length = (f.tip_frame * f.tip - j[0].point).norm() + gap.norm();
  if (std::abs(gap.dot(e)) > tolerance * std::max(length, 1.0)) return std::nullopt;
  const Eigen::Vector3d base = j[1].point - gap.dot(r0) * r0;
  // Each phalanx, across the flexion axis, along +r1.
  auto across = [&](const Eigen::Vector3d& v) { return v - v.dot(r0) * r0; };
  const Eigen::Vector3d proximal = across(j[2].point - base),
                        middle = across(j[3].point - j[2].point);
  for (const Eigen::Vector3d& phalanx : {proximal, middle})
    if (phalanx.cross(r1).norm() > tolerance * std::max(length, 1.0) || phalanx.dot(r1) <= 0)
      return std::nullopt;
  PaperFinger p;
  p.base = base;
  p.abduction_axis = r1;
  p.zero_flexion_axis = r0;
  p.proximal = proximal.norm();
  p.middle = middle.norm();
  // The distal frame (r0, r1, r0 x r1) at the last flexion axis, moved along r0 into the
  // phalanges' plane: what lies along r0 (offsets along the flexion axes) goes into tip.x.
  Eigen::Matrix3d distal;
  distal << r0, r1, r0.cross(r1);
  const Eigen::Vector3d origin = base + (p.proximal + p.middle) * r1;
  p.tip = distal.transpose() * (f.tip_frame * f.tip - origin);
  p.tip_normal = distal.transpose() * (f.tip_frame.linear() * f.tip_normal);
  for (int i = 0; i < 4; ++i) p.limits[i] = j[i].limits;
  return p;
}

}  // namespace allgrasp
