// General fingers (design.md section 2, "General fingers"; issue 23): a finger as any chain of
// revolute joints, formulated through its joints' cosines and sines (chain_kinematics in
// GraspFormulation.cpp). The paper's finger is one such chain: with its paper parameters
// removed it goes through the general formulation and must give the same configurations.
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/LocalGraspSolver.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::Rng;

// The hand with every finger as a general chain (the paper's parameters dropped).
HandModel as_general_chains(HandModel hand) {
  for (auto& finger : hand.fingers) finger.paper.reset();
  return hand;
}

// The paper's forward kinematics (design.md section 2), written out independently: r2 is r0
// turned about r1 by phi1, p2 is r1 turned about r2 by phi2, p3 and p4 turn on by phi3, phi4.
Eigen::Vector3d paper_contact(const PaperFinger& m, const std::vector<double>& phi) {
  auto turn = [](const Eigen::Vector3d& v, const Eigen::Vector3d& axis, double a) {
    return Eigen::AngleAxisd(a, axis) * v;
  };
  const Eigen::Vector3d r2 = turn(m.zero_flexion_axis, m.abduction_axis, phi[0]);
  const Eigen::Vector3d p2 = turn(m.abduction_axis, r2, phi[1]), p3 = turn(p2, r2, phi[2]),
                        p4 = turn(p3, r2, phi[3]);
  Eigen::Matrix3d distal;
  distal << r2, p4, r2.cross(p4);
  return m.base + m.proximal * p2 + m.middle * p3 + distal * m.tip;
}

TEST(GeneralFinger, PaperChainHasThePaperKinematics) {
  Rng rng(5);
  const HandModel hand = random_ma1_like_hand(rng);
  for (const FingerModel& f : hand.fingers)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> phi;
      for (const auto& j : f.joints)
        phi.push_back(std::uniform_real_distribution<double>(j.limits.lo(), j.limits.hi())(rng));
      EXPECT_LT((finger_contact(f, phi).point - paper_contact(*f.paper, phi)).norm(), 1e-15);
    }
}

struct Solved {
  std::vector<HandConfiguration> configurations;
  std::vector<bool> certified;
  SolveStatus status = SolveStatus::kStopped;
};

// The search over the object poses within `pose_width` of the planted one (every joint over its
// whole range): the general formulation has no closed-form finger contractor, so a search over
// every pose takes minutes where the paper's takes seconds.
Solved solve_planted(const HandModel& hand, const PlantedGrasp& p, double pose_width) {
  GraspFormulation f = formulate_grasp(hand, p.grasp);
  EXPECT_EQ(f.expected_dimension, 0);
  // The planted configuration satisfies every equation of the formulation.
  const std::vector<double> x = configuration_point(f, hand, p.configuration);
  const std::vector<Interval> values = f.system.evaluate(x);
  for (std::size_t c = 0; c < values.size(); ++c)
    EXPECT_TRUE(f.system.constraints()[c].may_hold(values[c] + Interval(-1e-12, 1e-12)))
        << "constraint " << c;
  for (int i = 0; i < 9; ++i) {
    auto& variable = f.system.variables()[static_cast<std::size_t>(i)];
    variable.domain = intersect(variable.domain, Interval(x[i] - pose_width, x[i] + pose_width));
  }
  SolverOptions options;
  options.search.threads = 2;
  options.search.time_limit = 300;
  options = grasp_search_options(hand, p.grasp, f, options);
  const SolveResult r = solve(lift(to_normal_form(f.system)), options);
  Solved s;
  s.status = r.status;
  for (const auto& box : r.solutions) {
    s.configurations.push_back(decode_configuration(f, box.box));
    s.certified.push_back(box.certified);
    const GraspResidual residual = grasp_residual(hand, p.grasp, s.configurations.back());
    EXPECT_LT(residual.distance, 1e-9);
    EXPECT_LT(residual.normal_angle, 1e-9);
  }
  return s;
}

// The same configuration: every joint within 1e-6 rad (modulo a turn) and the pose within 1e-6.
bool same(const HandConfiguration& a, const HandConfiguration& b) {
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    for (std::size_t i = 0; i < a.joints[j].size(); ++i)
      if (std::abs(std::remainder(a.joints[j][i] - b.joints[j][i], 2 * M_PI)) > 1e-6) return false;
  return (a.object_pose - b.object_pose).cwiseAbs().maxCoeff() < 1e-6;
}

bool contains(const std::vector<HandConfiguration>& all, const HandConfiguration& c) {
  for (const auto& a : all)
    if (same(a, c)) return true;
  return false;
}

// Four fingers, two couplings (isolated configurations), poses near the planted one.
TEST(GeneralFinger, PaperFingersAsChainsGiveTheSameConfigurations) {
  Rng rng(11);
  for (int trial = 0; trial < 2; ++trial) {
    const HandModel hand = random_ma1_like_hand(rng);
    const PlantedGrasp p =
        plant_grasp(hand, rng, 4, {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4)});
    const Solved paper = solve_planted(hand, p, 0.01);
    const Solved chain = solve_planted(as_general_chains(hand), p, 0.01);
    ASSERT_EQ(paper.status, SolveStatus::kComplete);
    ASSERT_EQ(chain.status, SolveStatus::kComplete);
    EXPECT_TRUE(contains(chain.configurations, p.configuration)) << "trial " << trial;
    EXPECT_EQ(chain.configurations.size(), paper.configurations.size()) << "trial " << trial;
    for (const auto& c : paper.configurations) EXPECT_TRUE(contains(chain.configurations, c));
    for (bool certified : chain.certified) EXPECT_TRUE(certified) << "trial " << trial;
  }
}

}  // namespace
}  // namespace allgrasp
