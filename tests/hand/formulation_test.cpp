// The grasp formulation against configurations made by forward kinematics: every equation must
// vanish (and every limit hold) at the planted configuration, for random hands and grasps.
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::Rng;

// A planted grasp without couplings (the tests add their own).
PlantedGrasp plant(const HandModel& hand, Rng& rng, int fingers) {
  return plant_grasp(hand, rng, fingers, {});
}
using test::uniform;

TEST(Formulation, PlantedConfigurationSatisfiesEveryConstraint) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const HandModel hand = random_ma1_like_hand(rng);
    const int fingers = 2 + trial % 3;
    const PlantedGrasp p = plant(hand, rng, fingers);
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
  const HandModel hand = random_ma1_like_hand(rng);
  PlantedGrasp p = plant(hand, rng, 4);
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
  for (int trial = 0; trial < 50; ++trial) {
    const HandModel hand = random_ma1_like_hand(rng);
    PlantedGrasp p = plant(hand, rng, 4);
    p.grasp.couplings = {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4)};
    const GraspFormulation f = formulate_grasp(hand, p.grasp);
    EXPECT_EQ(f.expected_dimension, 0);
    // Coupled joints share their variables, which makes the system square.
    EXPECT_EQ(f.fingers[0].cosine[2], f.fingers[0].cosine[3]);
    EXPECT_EQ(f.fingers[1].sine[2], f.fingers[1].sine[3]);
    EXPECT_NE(f.fingers[2].cosine[2], f.fingers[2].cosine[3]);
    std::size_t equations = 0;
    for (const Constraint& k : f.system.constraints()) equations += k.relation == Relation::kEqual;
    EXPECT_EQ(equations, f.system.size());
    auto violations = [&](const HandConfiguration& c) {
      const std::vector<double> x = configuration_point(f, hand, c);
      int count = 0;
      for (const Constraint& k : f.system.constraints())
        count += !k.may_hold(k.polynomial.evaluate(x) + Interval(-1e-12, 1e-12));
      return count;
    };
    // A configuration meeting the couplings, made into a grasp by forward kinematics, holds.
    PlantedGrasp q = p;
    for (int j = 0; j < 2; ++j) q.configuration.joints[j][3] = q.configuration.joints[j][2];
    q.grasp = grasp_of_configuration(hand, q.configuration, 4);
    q.grasp.couplings = p.grasp.couplings;
    const GraspFormulation g = formulate_grasp(hand, q.grasp);
    const std::vector<double> x = configuration_point(g, hand, q.configuration);
    for (const Constraint& k : g.system.constraints())
      EXPECT_TRUE(k.may_hold(k.polynomial.evaluate(x) + Interval(-1e-12, 1e-12)))
          << "trial " << trial;
    // The planted configuration of p breaks both couplings (its angles differ): it violates.
    EXPECT_GT(violations(p.configuration), 0) << "trial " << trial;
  }
}

}  // namespace
}  // namespace allgrasp
