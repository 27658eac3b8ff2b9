// Planted grasps through the complete solver (issue #4): for random hands and configurations
// inside the limits, with couplings that leave isolated solutions, the planted configuration
// must be among the solutions returned, and every solution must be a true grasp.
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

// The same limits on the three flexion joints of every (paper) finger.
void set_flexion_limits(HandModel& hand, const Interval& limits) {
  for (auto& finger : hand.fingers) {
    PaperFinger paper = *finger.paper;
    paper.limits[1] = paper.limits[2] = paper.limits[3] = limits;
    finger = paper_finger_model(finger.name, paper);
  }
}

using test::Rng;

struct Outcome {
  SolveResult result;
  bool planted_found = false;
  double worst_distance = 0, worst_angle = 0;
  int certified = 0;
};

Outcome solve_grasp(const HandModel& hand, const PlantedGrasp& p) {
  const GraspFormulation f = formulate_grasp(hand, p.grasp);
  EXPECT_EQ(f.expected_dimension, 0);
  const LiftedSystem lifted = lift(to_normal_form(f.system));
  SolverOptions options;
  options.search.threads = 2;
  options.search.time_limit = 300;
  options = grasp_search_options(hand, p.grasp, f, options);  // as `allgrasp grasp` does
  Outcome o;
  o.result = solve(lifted, options);
  for (const auto& s : o.result.solutions) {
    const HandConfiguration c = decode_configuration(f, s.box);
    const GraspResidual r = grasp_residual(hand, p.grasp, c);
    o.worst_distance = std::max(o.worst_distance, r.distance);
    o.worst_angle = std::max(o.worst_angle, r.normal_angle);
    o.certified += s.certified;
    double worst_joint = 0;
    for (std::size_t j = 0; j < c.joints.size(); ++j)
      for (int i = 0; i < 4; ++i)
        worst_joint = std::max(
            worst_joint,
            std::fabs(std::remainder(c.joints[j][i] - p.configuration.joints[j][i], 2 * M_PI)));
    if (worst_joint < 1e-6) o.planted_found = true;
  }
  return o;
}

void expect_complete_and_planted(const Outcome& o, int trial) {
  EXPECT_EQ(o.result.status, SolveStatus::kComplete) << "trial " << trial;
  EXPECT_TRUE(o.planted_found) << "trial " << trial;
  EXPECT_LT(o.worst_distance, 1e-9) << "trial " << trial << ": metres";
  EXPECT_LT(o.worst_angle, 1e-9) << "trial " << trial << ": radians";
  EXPECT_EQ(o.certified, static_cast<int>(o.result.solutions.size())) << "trial " << trial;
}

TEST(GraspSolve, FourFingersTwoCouplingsReturnThePlantedConfiguration) {
  Rng rng(2024);
  for (int trial = 0; trial < 3; ++trial) {
    const HandModel hand = random_ma1_like_hand(rng);
    const PlantedGrasp p =
        plant_grasp(hand, rng, 4, {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4)});
    expect_complete_and_planted(solve_grasp(hand, p), trial);
  }
}

TEST(GraspSolve, ThreeFingersThreeCouplingsReturnThePlantedConfiguration) {
  Rng rng(77);
  for (int trial = 0; trial < 3; ++trial) {
    const HandModel hand = random_ma1_like_hand(rng);
    const PlantedGrasp p =
        plant_grasp(hand, rng, 3,
                    {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4),
                     paper_coupling("index", 3, 4)});
    expect_complete_and_planted(solve_grasp(hand, p), trial);
  }
}

TEST(GraspSolve, TwoFingersFourCouplingsReturnThePlantedConfiguration) {
  Rng rng(78);
  for (int trial = 0; trial < 3; ++trial) {
    HandModel hand = random_ma1_like_hand(rng);
    // phi_2 = phi_3 = phi_4 needs ranges that overlap.
    set_flexion_limits(hand, Interval(0.0, 1.2));
    const PlantedGrasp p =
        plant_grasp(hand, rng, 2,
                    {paper_coupling("ring", 2, 3), paper_coupling("ring", 3, 4),
                     paper_coupling("middle", 2, 3), paper_coupling("middle", 3, 4)});
    expect_complete_and_planted(solve_grasp(hand, p), trial);
  }
}

// Contacts spread four times wider than the planted ones: no configuration of the hand spans
// them. Not an error: a complete, empty answer, and a quick one.
TEST(GraspSolve, UnreachableGraspIsCompleteAndEmpty) {
  Rng rng(80);
  for (int trial = 0; trial < 2; ++trial) {
    const HandModel hand = random_ma1_like_hand(rng);
    PlantedGrasp p =
        plant_grasp(hand, rng, 4, {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4)});
    for (auto& c : p.grasp.contacts) c.point *= 4.0;
    const Outcome o = solve_grasp(hand, p);
    EXPECT_EQ(o.result.status, SolveStatus::kComplete) << "trial " << trial;
    EXPECT_TRUE(o.result.solutions.empty()) << "trial " << trial;
    EXPECT_LT(o.result.statistics.seconds, 30) << "trial " << trial;
  }
}

// Roots on the boundary of a variable's natural range: an object frame parallel to the palm's
// (o1 = (1, 0, 0): components of exactly 1) and an abduction of exactly 0 (cosine 1). Both
// are inside the problem's domain, so both must be certified, not left as loose boxes.
TEST(GraspSolve, ObjectParallelToThePalmAndZeroAbductionAreCertified) {
  Rng rng(79);
  HandModel hand = random_ma1_like_hand(rng);
  set_flexion_limits(hand, Interval(0.0, 1.2));
  PlantedGrasp p = plant_grasp(hand, rng, 2,
                               {paper_coupling("ring", 2, 3), paper_coupling("ring", 3, 4),
                                paper_coupling("middle", 2, 3), paper_coupling("middle", 3, 4)});
  p.configuration.object_pose.topLeftCorner<3, 3>().setIdentity();
  p.configuration.joints[0][0] = 0.0;
  const auto couplings = p.grasp.couplings;
  p.grasp = grasp_of_configuration(hand, p.configuration, 2);
  p.grasp.couplings = couplings;
  const Outcome o = solve_grasp(hand, p);
  expect_complete_and_planted(o, 0);
  EXPECT_GE(o.certified, 1);
}

}  // namespace
}  // namespace allgrasp
