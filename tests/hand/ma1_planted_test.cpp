// The MA-I reference grasps (../shared/data/ma1) against their planted configurations: the
// formulation's conventions must agree with the data's forward kinematics.
#include <gtest/gtest.h>

#include <filesystem>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "ma1_test_support.hpp"

namespace allgrasp {
namespace {

class Ma1Planted : public ::testing::TestWithParam<const char*> {};

TEST_P(Ma1Planted, PlantSatisfiesTheFormulation) {
  if (!std::filesystem::exists(test::kMa1Data)) GTEST_SKIP() << test::kMa1Data << " is absent";
  const std::string name = GetParam();
  const auto [grasp, hand, plant] = test::read_ma1_grasp(name);
  const GraspResidual residual = grasp_residual(hand, grasp, plant);
  EXPECT_LT(residual.distance, 1e-9) << "metres";
  EXPECT_LT(residual.normal_angle, 1e-7) << "radians";
  const GraspFormulation f = formulate_grasp(hand, grasp);
  EXPECT_EQ(f.expected_dimension, name == std::string("grasp-points") ? 0 : 1);
  const std::vector<double> x = configuration_point(f, hand, plant);
  EXPECT_TRUE(f.system.domain().contains(x));
  for (std::size_t c = 0; c < f.system.constraints().size(); ++c) {
    const Constraint& k = f.system.constraints()[c];
    EXPECT_TRUE(k.may_hold(k.polynomial.evaluate(x) + Interval(-1e-9, 1e-9)))
        << "constraint " << c << " = " << k.polynomial.evaluate(x);
  }
}

INSTANTIATE_TEST_SUITE_P(Grasps, Ma1Planted, ::testing::Values("grasp-points", "grasp-curve"));

}  // namespace
}  // namespace allgrasp
