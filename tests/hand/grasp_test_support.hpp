// Random hands with jittered MA-I-like geometry and grasps planted by forward kinematics,
// shared by the hand layer's tests.
#pragma once

#include <cmath>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "support/random.hpp"

namespace allgrasp::test {

inline Eigen::Vector3d random_unit(Rng& rng) {
  Eigen::Vector3d v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  return v.normalized();
}

// A four-finger hand with jittered MA-I-like geometry (metres, radians).
inline HandModel random_hand(Rng& rng) {
  HandModel hand;
  hand.name = "random";
  const char* names[] = {"ring", "middle", "index", "thumb"};
  for (int j = 0; j < 4; ++j) {
    FingerModel f;
    f.name = names[j];
    f.base = Eigen::Vector3d(0.01, -0.067 + 0.067 * j, 0.2) + 0.01 * random_unit(rng);
    f.abduction_axis = random_unit(rng);
    f.zero_flexion_axis = f.abduction_axis.unitOrthogonal();
    f.zero_flexion_axis =
        Eigen::AngleAxisd(uniform(rng, -M_PI, M_PI), f.abduction_axis) * f.zero_flexion_axis;
    f.proximal = uniform(rng, 0.05, 0.08);
    f.middle = uniform(rng, 0.04, 0.06);
    f.tip = Eigen::Vector3d(0, uniform(rng, 0.02, 0.03), uniform(rng, 0.01, 0.02));
    f.tip_normal =
        Eigen::Vector3d(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), 1).normalized();
    f.limits = {Interval(-0.3, 0.3), Interval(-1.6, 0.0), Interval(0.0, 1.6), Interval(0.0, 1.6)};
    if (j == 3) f.limits[1] = Interval(1.5, 4.7);  // a range wider than pi, as the MA-I thumb
    hand.fingers.push_back(f);
  }
  return hand;
}

struct Planted {
  Grasp grasp;
  HandConfiguration configuration;
};

// The grasp that a configuration makes (contacts by forward kinematics).
inline Grasp regrasp(const HandModel& hand, const HandConfiguration& c) {
  Grasp g;
  const Eigen::Matrix3d O = c.object_pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d o0 = c.object_pose.topRightCorner<3, 1>();
  for (std::size_t j = 0; j < c.joints.size(); ++j) {
    const FingerModel& m = hand.fingers[j];
    const FingerFrames fr = finger_frames(m, c.joints[j]);
    Eigen::Matrix3d distal;
    distal << fr.r2, fr.p4, fr.r2.cross(fr.p4);
    const Eigen::Vector3d tip = m.base + m.proximal * fr.p2 + m.middle * fr.p3 + distal * m.tip;
    g.contacts.push_back(
        {m.name, O.transpose() * (tip - o0), -(O.transpose() * (distal * m.tip_normal))});
  }
  return g;
}

// Contacts made by forward kinematics from random angles inside the limits.
inline Planted plant(const HandModel& hand, Rng& rng, int fingers) {
  Planted p;
  const Eigen::Matrix3d O =
      Eigen::AngleAxisd(uniform(rng, -M_PI, M_PI), random_unit(rng)).toRotationMatrix();
  const Eigen::Vector3d o0(uniform(rng, 0.05, 0.1), uniform(rng, -0.02, 0.02),
                           uniform(rng, 0.15, 0.25));
  p.configuration.object_pose.topLeftCorner<3, 3>() = O;
  p.configuration.object_pose.topRightCorner<3, 1>() = o0;
  for (int j = 0; j < fingers; ++j) {
    const FingerModel& m = hand.fingers[j];
    std::array<double, 4> phi{};
    for (int i = 0; i < 4; ++i) phi[i] = uniform(rng, m.limits[i].lo(), m.limits[i].hi());
    p.configuration.joints.push_back(phi);
  }
  p.grasp = regrasp(hand, p.configuration);
  return p;
}

}  // namespace allgrasp::test
