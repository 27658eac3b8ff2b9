// The Levenberg-Marquardt baseline on planted grasps: exact derivatives, convergence to the
// planted configuration from nearby, converged results that really realise the grasp, and
// misses from random starts although a solution exists (the paper's case for completeness).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "allgrasp/hand/LocalGraspSolver.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "ma1_test_support.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::Rng;
using test::uniform;

// Two couplings on four fingers: isolated solutions (dimension 0), as the MA-I experiment.
const std::vector<Coupling> kCouplings = {paper_coupling("ring", 3, 4),
                                          paper_coupling("middle", 3, 4)};

PlantedGrasp random_planted(Rng& rng) {
  return plant_grasp(random_ma1_like_hand(rng), rng, 4, kCouplings);
}

// The configuration moved by a small random amount, the couplings kept.
HandConfiguration perturbed(const HandConfiguration& c, Rng& rng, double angle, double length) {
  HandConfiguration p = c;
  for (auto& phi : p.joints)
    for (double& a : phi) a += uniform(rng, -angle, angle);
  p.joints[0][3] = p.joints[0][2];
  p.joints[1][3] = p.joints[1][2];
  const Eigen::Vector3d axis(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  p.object_pose.topLeftCorner<3, 3>() =
      c.object_pose.topLeftCorner<3, 3>() *
      Eigen::AngleAxisd(uniform(rng, -angle, angle), axis.normalized()).toRotationMatrix();
  for (int k = 0; k < 3; ++k) p.object_pose(k, 3) += uniform(rng, -length, length);
  return p;
}

double largest_joint_difference(const HandConfiguration& a, const HandConfiguration& b) {
  double d = 0;
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(a.joints[j][i] - b.joints[j][i]));
  return d;
}

TEST(LocalGraspSolver, UnknownsAreMinimal) {
  Rng rng(1);
  const PlantedGrasp p = random_planted(rng);
  const LocalGraspSolver solver(p.hand, p.grasp);
  EXPECT_EQ(solver.unknown_count(), 4 * 4 - 2 + 6);
  EXPECT_EQ(solver.residual_count(), 24);
  HandModel coupled_hand = p.hand;
  coupled_hand.couplings = {paper_coupling("index", 3, 4)};
  EXPECT_EQ(LocalGraspSolver(coupled_hand, p.grasp).unknown_count(), 4 * 4 - 3 + 6);
}

TEST(LocalGraspSolver, ResidualVanishesAtThePlantedConfiguration) {
  Rng rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const PlantedGrasp p = random_planted(rng);
    const LocalGraspSolver solver(p.hand, p.grasp);
    EXPECT_LT(solver.residuals(p.configuration).lpNorm<Eigen::Infinity>(), 1e-14);
  }
}

TEST(LocalGraspSolver, JacobianMatchesCentralDifferences) {
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const PlantedGrasp p = random_planted(rng);
    const LocalGraspSolver solver(p.hand, p.grasp);
    const HandConfiguration x = solver.random_start(rng, StartPose::kRandomRotation);
    const Eigen::MatrixXd jac = solver.jacobian(x);
    const double h = 1e-6;
    for (int u = 0; u < solver.unknown_count(); ++u) {
      Eigen::VectorXd step = Eigen::VectorXd::Zero(solver.unknown_count());
      step[u] = h;
      const Eigen::VectorXd difference =
          (solver.residuals(solver.moved(x, step)) - solver.residuals(solver.moved(x, -step))) /
          (2 * h);
      EXPECT_LT((difference - jac.col(u)).lpNorm<Eigen::Infinity>(), 1e-7)
          << "trial " << trial << " unknown " << u;
    }
  }
}

TEST(LocalGraspSolver, ConvergesToThePlantedConfigurationFromNearby) {
  Rng rng(4);
  int tested = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const PlantedGrasp p = random_planted(rng);
    const LocalGraspSolver solver(p.hand, p.grasp);
    const HandConfiguration start = perturbed(p.configuration, rng, 0.01, 0.002);
    // Near a singular configuration another solution can lie closer to the start than the
    // planted one (seen: 2e-3 rad apart at a smallest singular value of 3e-5); only
    // well-conditioned plants have a neighbourhood that must lead back to them.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(solver.jacobian(p.configuration));
    if (svd.singularValues().minCoeff() < 1e-4) continue;
    ++tested;
    const LocalSolveResult r = solver.solve(start);
    ASSERT_TRUE(r.accepted()) << "trial " << trial << ": " << r.residual.distance << " m, "
                              << r.residual.normal_angle << " rad, " << r.iterations
                              << " iterations";
    EXPECT_LT(largest_joint_difference(r.configuration, p.configuration), 1e-6) << trial;
    EXPECT_TRUE(same_configuration(r.configuration, p.configuration, 1e-6, 1e-6)) << trial;
  }
  EXPECT_GE(tested, 40) << "too few well-conditioned plants for the test to mean much";
}

TEST(LocalGraspSolver, ConvergesOnTheMa1PlantFromNearby) {
  if (!std::filesystem::exists(test::kMa1Data)) GTEST_SKIP() << test::kMa1Data << " is absent";
  const auto [grasp, hand, planted] = test::read_ma1_grasp("grasp-points");
  const LocalGraspSolver solver(hand, grasp);
  Rng rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const LocalSolveResult r = solver.solve(perturbed(planted, rng, 0.01, 0.002));
    ASSERT_TRUE(r.accepted()) << trial;
    EXPECT_LT(largest_joint_difference(r.configuration, planted), 1e-6) << trial;
  }
}

TEST(LocalGraspSolver, ConvergedResultsRealiseTheGraspWithinLimits) {
  Rng rng(6);
  int converged = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const PlantedGrasp p = random_planted(rng);
    const LocalGraspSolver solver(p.hand, p.grasp);
    for (int start = 0; start < 10; ++start) {
      const LocalSolveResult r = solver.solve(solver.random_start(rng, StartPose::kBestFit));
      if (!r.converged) continue;
      ++converged;
      const GraspResidual g = grasp_residual(p.hand, p.grasp, r.configuration);
      EXPECT_LT(g.distance, 1e-9);
      EXPECT_LT(g.normal_angle, 1e-9);
      EXPECT_EQ(r.configuration.joints[0][2], r.configuration.joints[0][3]);  // coupled
      EXPECT_EQ(r.configuration.joints[1][2], r.configuration.joints[1][3]);
      if (!r.within_limits) continue;
      for (std::size_t j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          EXPECT_TRUE(p.hand.fingers[j].joints[i].limits.contains(r.configuration.joints[j][i]));
    }
  }
  EXPECT_GT(converged, 0);
}

// The paper's point: from one start, a local method finds nothing on a sizeable fraction of
// grasps that do have a solution (the planted one).
TEST(LocalGraspSolver, OneRandomStartMissesSomePlantedGrasps) {
  Rng rng(7);
  int missed = 0;
  const int cases = 50;
  for (int trial = 0; trial < cases; ++trial) {
    const PlantedGrasp p = random_planted(rng);
    const LocalGraspSolver solver(p.hand, p.grasp);
    if (!solver.solve(solver.random_start(rng, StartPose::kBestFit)).accepted()) ++missed;
  }
  EXPECT_GT(missed, 0);
  EXPECT_LT(missed, cases) << "the solver should succeed on some grasps";
}

// Both start poses put the contact points' centroid on the fingertips' centroid; the best fit
// (Kabsch) leaves the smaller position residual for the same joint angles.
TEST(LocalGraspSolver, StartPosesCentreTheObjectAndBestFitFitsBetter) {
  Rng rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const PlantedGrasp p = random_planted(rng);
    const LocalGraspSolver solver(p.hand, p.grasp);
    Rng copy = rng;
    const HandConfiguration fit = solver.random_start(rng, StartPose::kBestFit);
    const HandConfiguration turned = solver.random_start(copy, StartPose::kRandomRotation);
    ASSERT_EQ(fit.joints, turned.joints);  // the joints are drawn first, from the same state
    double fit_error = 0, turned_error = 0;
    for (const HandConfiguration* c : {&fit, &turned}) {
      const Eigen::VectorXd r = solver.residuals(*c);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      double squares = 0;
      for (int j = 0; j < 4; ++j) {
        mean += r.segment<3>(6 * j) / 4;
        squares += r.segment<3>(6 * j).squaredNorm();
      }
      EXPECT_LT(mean.norm(), 1e-12) << trial;
      (c == &fit ? fit_error : turned_error) = squares;
      const Eigen::Matrix3d rotation = c->object_pose.topLeftCorner<3, 3>();
      EXPECT_LT((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(rotation.determinant(), 1, 1e-12);
    }
    EXPECT_LE(fit_error, turned_error + 1e-15) << trial;
  }
}

TEST(LocalGraspSolver, DistinctConfigurationsMergeRepeats) {
  Rng rng(8);
  const PlantedGrasp p = random_planted(rng);
  HandConfiguration close = p.configuration, far = p.configuration;
  close.joints[2][1] += 1e-8;
  far.joints[2][1] += 1e-3;
  const auto distinct = distinct_configurations({p.configuration, close, far}, 1e-6, 1e-6);
  ASSERT_EQ(distinct.size(), 2u);
  EXPECT_EQ(distinct[1].joints[2][1], far.joints[2][1]);
  HandConfiguration moved = p.configuration;
  moved.object_pose(0, 3) += 1e-5;
  EXPECT_FALSE(same_configuration(p.configuration, moved, 1e-6, 1e-6));
}

}  // namespace
}  // namespace allgrasp
