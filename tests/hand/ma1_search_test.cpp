// The paper's isolated-solution experiment end to end (issue #4): MA-I grasp-points through the
// complete solver with the options `allgrasp grasp` uses. Complete, exactly two
// configurations, both certified and real grasps, the planted one among them, and the same
// answer at another sigma. The box count guards the relaxation's tightness: with CLP's
// default scaling (looser safe bounds) the same search took 577 boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/LocalGraspSolver.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "ma1_test_support.hpp"

namespace allgrasp {
namespace {

// Every joint within `tolerance` radians (the object pose follows from the joints).
bool same_joints(const HandConfiguration& a, const HandConfiguration& b, double tolerance) {
  return same_configuration(a, b, tolerance, INFINITY);
}

TEST(Ma1Search, GraspPointsGivesTwoCertifiedConfigurationsWithThePlant) {
  if (!std::filesystem::exists(test::kMa1Data)) GTEST_SKIP() << test::kMa1Data << " is absent";
  const auto [grasp, hand, plant] = test::read_ma1_grasp("grasp-points");
  const GraspFormulation f = formulate_grasp(hand, grasp);
  const LiftedSystem lifted = lift(to_normal_form(f.system));

  std::vector<std::vector<HandConfiguration>> answers;
  for (double sigma : {1e-6, 1e-3}) {
    SolverOptions options;
    options.search.threads = 2;
    options.search.sigma = sigma;
    options.search.time_limit = 300;
    options = grasp_search_options(hand, grasp, f, options);
    const SolveResult r = solve(lifted, options);
    ASSERT_EQ(r.status, SolveStatus::kComplete) << "sigma " << sigma;
    EXPECT_LE(r.statistics.boxes_processed, 80) << "sigma " << sigma;
    ASSERT_EQ(r.solutions.size(), 2u) << "sigma " << sigma;
    std::vector<HandConfiguration> found;
    bool planted = false;
    for (const auto& s : r.solutions) {
      EXPECT_TRUE(s.certified) << "sigma " << sigma;
      const HandConfiguration c = decode_configuration(f, s.box);
      const GraspResidual residual = grasp_residual(hand, grasp, c);
      EXPECT_LT(residual.distance, 1e-9) << "metres";
      EXPECT_LT(residual.normal_angle, 1e-9) << "radians";
      planted = planted || same_joints(c, plant, 1e-6);
      found.push_back(c);
    }
    EXPECT_TRUE(planted) << "sigma " << sigma << ": the planted configuration is missing";
    // Two different configurations, not one found twice.
    EXPECT_FALSE(same_joints(found[0], found[1], 1e-3));
    answers.push_back(found);
  }
  // The same two configurations at both sigmas (certified: both are the exact solutions).
  for (const auto& a : answers[0]) {
    bool matched = false;
    for (const auto& b : answers[1]) matched = matched || same_joints(a, b, 1e-6);
    EXPECT_TRUE(matched);
  }
}

}  // namespace
}  // namespace allgrasp
