// The grasp formulation against configurations made by forward kinematics: every equation must
// vanish (and every limit hold) at the planted configuration, for random hands and grasps.
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::Rng;
using test::uniform;

Eigen::Vector3d random_unit(Rng& rng) {
  Eigen::Vector3d v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  return v.normalized();
}

// A four-finger hand with jittered MA-I-like geometry (metres, radians).
HandModel random_hand(Rng& rng) {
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

// Contacts made by forward kinematics from random angles inside the limits.
Planted plant(const HandModel& hand, Rng& rng, int fingers) {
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
    const FingerFrames fr = finger_frames(m, phi);
    Eigen::Matrix3d distal;
    distal << fr.r2, fr.p4, fr.r2.cross(fr.p4);
    const Eigen::Vector3d tip = m.base + m.proximal * fr.p2 + m.middle * fr.p3 + distal * m.tip;
    p.grasp.contacts.push_back(
        {m.name, O.transpose() * (tip - o0), -(O.transpose() * (distal * m.tip_normal))});
  }
  return p;
}

TEST(Formulation, PlantedConfigurationSatisfiesEveryConstraint) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const HandModel hand = random_hand(rng);
    const int fingers = 2 + trial % 3;
    const Planted p = plant(hand, rng, fingers);
    const GraspFormulation f = formulate_grasp(hand, p.grasp);
    EXPECT_EQ(f.expected_dimension, 6 - fingers);
    const std::vector<double> x = configuration_point(f, hand, p.configuration);
    ASSERT_EQ(x.size(), f.system.size());
    EXPECT_TRUE(f.system.domain().contains(x)) << "trial " << trial;
    for (std::size_t c = 0; c < f.system.constraints().size(); ++c) {
      const Constraint& k = f.system.constraints()[c];
      const Interval value = k.polynomial.evaluate(x);
      // Forward kinematics in doubles: equations hold to rounding.
      const Interval slack(-1e-12, 1e-12);
      EXPECT_TRUE(k.may_hold(value + slack))
          << "trial " << trial << " constraint " << c << " = " << value;
      ASSERT_LE(k.polynomial.degree(), 2);
    }
    const GraspResidual r = grasp_residual(hand, p.grasp, p.configuration);
    EXPECT_LT(r.distance, 1e-12);
    EXPECT_LT(r.normal_angle, 1e-7);
  }
}

TEST(Formulation, WrongConfigurationViolatesTheContactEquations) {
  Rng rng(11);
  const HandModel hand = random_hand(rng);
  Planted p = plant(hand, rng, 4);
  const GraspFormulation f = formulate_grasp(hand, p.grasp);
  p.configuration.joints[2][2] += 0.05;  // bend the index finger's middle joint
  const std::vector<double> x = configuration_point(f, hand, p.configuration);
  bool violated = false;
  for (const Constraint& k : f.system.constraints())
    if (!k.may_hold(k.polynomial.evaluate(x) + Interval(-1e-9, 1e-9))) violated = true;
  EXPECT_TRUE(violated);
  EXPECT_GT(grasp_residual(hand, p.grasp, p.configuration).distance, 1e-4);
}

TEST(Formulation, CouplingsReduceTheDimensionAndHoldAtCoupledConfigurations) {
  Rng rng(5);
  const HandModel hand = random_hand(rng);
  Planted p = plant(hand, rng, 4);
  p.grasp.couplings = {{"ring", 3, 4}, {"middle", 3, 4}};
  const GraspFormulation f = formulate_grasp(hand, p.grasp);
  EXPECT_EQ(f.expected_dimension, 0);
  HandConfiguration coupled = p.configuration;
  coupled.joints[0][3] = coupled.joints[0][2];
  const std::vector<double> x = configuration_point(f, hand, coupled);
  // The ring coupling holds, the middle one (angles differ) does not.
  bool ring_ok = true, middle_violated = false;
  for (const Constraint& k : f.system.constraints()) {
    const auto vars = k.polynomial.variables();
    if (vars.size() != 2 || k.polynomial.degree() != 1) continue;
    const bool ring = vars[0] == f.fingers[0].cosine[2] || vars[0] == f.fingers[0].sine[2];
    const bool middle = vars[0] == f.fingers[1].cosine[2] || vars[0] == f.fingers[1].sine[2];
    const bool holds = k.may_hold(k.polynomial.evaluate(x) + Interval(-1e-12, 1e-12));
    if (ring && !holds) ring_ok = false;
    if (middle && !holds) middle_violated = true;
  }
  EXPECT_TRUE(ring_ok);
  EXPECT_TRUE(middle_violated);
}

}  // namespace
}  // namespace allgrasp
