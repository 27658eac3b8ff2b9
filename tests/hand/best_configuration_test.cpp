// The best configuration of a grasp (BestConfiguration, issue 26) against answers known in
// advance: on the MA-I grasp with two isolated configurations, the objective nearest to one of
// them returns that one (value ~0), nearest to a point near the other returns the other, and the
// limit margin returns the one whose margin, computed here, is larger; on a planted curve, the
// value is no worse than the planted configuration's or any path point's (within the
// tolerance) and lies within the tolerance above the proven bound; an unreachable grasp has no
// best configuration, completely. Samples of the curve are distinct grasps within the limits.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "allgrasp/hand/BestConfiguration.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspObjective.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/hand/SampleConfigurations.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/SolutionPath.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "hand/ma1_test_support.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using Targets = std::map<std::string, GraspObjective::Target>;

// Every joint of the grasp's fingers at the configuration's angle, weight 1.
Targets targets_of(const HandModel& hand, const GraspFormulation& f, const HandConfiguration& c) {
  Targets t;
  for (std::size_t i = 0; i < f.fingers.size(); ++i) {
    const FingerModel& m = hand.fingers[f.fingers[i].finger];
    for (int q = 0; q < m.joint_count(); ++q) t[m.joints[q].name] = {c.joints[i][q], 1};
  }
  return t;
}

// The configuration's angles taken into their limits (atan2 gives (-pi, pi]).
HandConfiguration in_limits(const HandModel& hand, const GraspFormulation& f, HandConfiguration c) {
  for (std::size_t i = 0; i < f.fingers.size(); ++i) {
    const FingerModel& m = hand.fingers[f.fingers[i].finger];
    for (int q = 0; q < m.joint_count(); ++q) {
      double& phi = c.joints[i][q];
      if (phi < m.joints[q].limits.lo()) phi += 2 * M_PI;
      if (phi > m.joints[q].limits.hi()) phi -= 2 * M_PI;
    }
  }
  return c;
}

double largest_joint_difference(const HandConfiguration& a, const HandConfiguration& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.joints.size(); ++i)
    for (std::size_t q = 0; q < a.joints[i].size(); ++q)
      d = std::max(d, std::abs(std::remainder(a.joints[i][q] - b.joints[i][q], 2 * M_PI)));
  return d;
}

double squared_distance(const HandConfiguration& c, const Targets& t, const HandModel& hand,
                        const GraspFormulation& f) {
  double d = 0;
  for (std::size_t i = 0; i < f.fingers.size(); ++i) {
    const FingerModel& m = hand.fingers[f.fingers[i].finger];
    for (int q = 0; q < m.joint_count(); ++q)
      d += std::pow(c.joints[i][q] - t.at(m.joints[q].name).angle, 2);
  }
  return d;
}

// The smallest margin to the joint limits as a fraction of each range, written out here.
double smallest_margin(const HandConfiguration& c, const HandModel& hand,
                       const GraspFormulation& f) {
  double margin = INFINITY;
  for (std::size_t i = 0; i < f.fingers.size(); ++i) {
    const FingerModel& m = hand.fingers[f.fingers[i].finger];
    for (int q = 0; q < m.joint_count(); ++q) {
      const Interval& l = m.joints[q].limits;
      margin = std::min(
          margin, std::min(c.joints[i][q] - l.lo(), l.hi() - c.joints[i][q]) / (l.hi() - l.lo()));
    }
  }
  return margin;
}

HandConfiguration decoded(const GraspFormulation& f, const HandModel& hand,
                          const std::vector<double>& point) {
  return in_limits(hand, f,
                   decode_configuration(f, Box(std::vector<Interval>(point.begin(), point.end()))));
}

// The MA-I grasp with two isolated configurations, searched once.
class IsolatedBest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(test::kMa1Data)) return;
    g_ = new test::Ma1Grasp(test::read_ma1_grasp("grasp-points"));
    f_ = new GraspFormulation(formulate_grasp(g_->hand, g_->grasp));
    lifted_ = new LiftedSystem(lift(to_normal_form(f_->system)));
    SolverOptions options;
    options.search.sigma = 1e-6;
    options.search.threads = 2;
    options_ = new SolverOptions(grasp_search_options(g_->hand, g_->grasp, *f_, options));
    result_ = new SolveResult(solve(*lifted_, *options_));
  }
  void SetUp() override {
    if (!g_) GTEST_SKIP() << "no MA-I data at " << test::kMa1Data;
    ASSERT_EQ(result_->status, SolveStatus::kComplete);
    ASSERT_EQ(result_->solutions.size(), 2u);
  }
  static inline test::Ma1Grasp* g_ = nullptr;
  static inline GraspFormulation* f_ = nullptr;
  static inline LiftedSystem* lifted_ = nullptr;
  static inline SolverOptions* options_ = nullptr;
  static inline SolveResult* result_ = nullptr;
};

TEST_F(IsolatedBest, NearestToEachConfigurationReturnsIt) {
  const HandConfiguration plant = in_limits(g_->hand, *f_, g_->plant);
  for (const auto& s : result_->solutions) {
    ASSERT_TRUE(s.certified);
    const HandConfiguration c = in_limits(g_->hand, *f_, decode_configuration(*f_, s.box));
    const GraspObjective objective =
        GraspObjective::nearest(g_->hand, *f_, targets_of(g_->hand, *f_, c));
    const BestConfiguration best = best_configuration(*lifted_, *options_, *result_, objective);
    ASSERT_TRUE(best.found);
    EXPECT_TRUE(best.certified);
    EXPECT_TRUE(best.complete);
    EXPECT_LT(best.value, 1e-12);
    EXPECT_LE(best.bound, best.value);
    EXPECT_LE(best.residual, 1e-9);
    EXPECT_LT(largest_joint_difference(decoded(*f_, g_->hand, best.point), c), 1e-7);
  }
  // And the planted one is one of the two.
  const GraspObjective objective =
      GraspObjective::nearest(g_->hand, *f_, targets_of(g_->hand, *f_, plant));
  const BestConfiguration best = best_configuration(*lifted_, *options_, *result_, objective);
  ASSERT_TRUE(best.found);
  EXPECT_LT(largest_joint_difference(decoded(*f_, g_->hand, best.point), plant), 1e-7);
}

TEST_F(IsolatedBest, NearestToAPointNearTheOtherReturnsTheOther) {
  const HandConfiguration plant = in_limits(g_->hand, *f_, g_->plant);
  // The configuration that is not the plant, moved by 2 degrees on three joints: still far
  // nearer it than the plant.
  HandConfiguration other;
  for (const auto& s : result_->solutions) {
    const HandConfiguration c = in_limits(g_->hand, *f_, decode_configuration(*f_, s.box));
    if (largest_joint_difference(c, plant) > 1e-3) other = c;
  }
  ASSERT_FALSE(other.joints.empty());
  Targets targets = targets_of(g_->hand, *f_, other);
  targets["index_phi2"].angle += 2 * M_PI / 180;
  targets["ring_phi1"].angle -= 2 * M_PI / 180;
  targets["thumb_phi3"].angle += 2 * M_PI / 180;
  const GraspObjective objective = GraspObjective::nearest(g_->hand, *f_, targets);
  const BestConfiguration best = best_configuration(*lifted_, *options_, *result_, objective);
  ASSERT_TRUE(best.found);
  EXPECT_TRUE(best.certified);
  const HandConfiguration returned = decoded(*f_, g_->hand, best.point);
  EXPECT_LT(largest_joint_difference(returned, other), 1e-7);
  const double expected = squared_distance(other, targets, g_->hand, *f_);
  EXPECT_NEAR(best.value, expected, 1e-9);
  EXPECT_LE(best.bound, best.value);
  EXPECT_GE(best.bound, best.value - 1e-3);
}

TEST_F(IsolatedBest, LimitsReturnsTheLargerSmallestMargin) {
  double larger = -INFINITY;
  for (const auto& s : result_->solutions)
    larger = std::max(
        larger,
        smallest_margin(in_limits(g_->hand, *f_, decode_configuration(*f_, s.box)), g_->hand, *f_));
  const GraspObjective objective = GraspObjective::limits(g_->hand, *f_);
  const BestConfiguration best = best_configuration(*lifted_, *options_, *result_, objective);
  ASSERT_TRUE(best.found);
  EXPECT_TRUE(best.certified);
  // Maximised: reported as the margin, the bound above it.
  EXPECT_NEAR(objective.reported(best.value), larger, 1e-9);
  EXPECT_GE(objective.reported(best.bound), objective.reported(best.value));
}

// The object pose nearest the pose of one configuration (its rotation turned 3 degrees about
// an axis) returns that configuration, with the value computed here: sqrt(|dp|^2 + (2 r
// sin(angle / 2))^2).
TEST_F(IsolatedBest, ObjectPoseNearestReturnsTheConfigurationOfThatPose) {
  for (std::size_t k = 0; k < 2; ++k) {
    const HandConfiguration c = decode_configuration(*f_, result_->solutions[k].box);
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(3 * M_PI / 180, Eigen::Vector3d(1, 2, -1).normalized())
            .toRotationMatrix();
    const Eigen::Matrix3d target = c.object_pose.topLeftCorner<3, 3>() * turn;
    const Eigen::Vector3d point =
        c.object_pose.topRightCorner<3, 1>() + Eigen::Vector3d(1e-3, 0, 0);
    const double radius = 0.05;
    const GraspObjective objective = GraspObjective::object_pose(*f_, target, point, radius, 1e-3);
    const BestConfiguration best = best_configuration(*lifted_, *options_, *result_, objective);
    ASSERT_TRUE(best.found);
    EXPECT_TRUE(best.certified);
    EXPECT_LE(best.bound, best.value);
    const HandConfiguration b = decoded(*f_, g_->hand, best.point);
    EXPECT_LT(largest_joint_difference(b, in_limits(g_->hand, *f_, c)), 1e-6) << k;
    // In mm: 1 mm from the origin, 2 * 50 mm * sin(1.5 degrees) from the turn.
    const double expected = std::hypot(1.0, 2 * 50 * std::sin(1.5 * M_PI / 180));
    EXPECT_NEAR(best.value, expected, 1e-6) << k;
    // The origin alone: the same configuration, 1 mm away.
    const BestConfiguration origin =
        best_configuration(*lifted_, *options_, *result_, GraspObjective::object(*f_, point, 1e-3));
    EXPECT_NEAR(origin.value, 1.0, 1e-6) << k;
  }
}

// A planted four-finger grasp with one coupling (a curve), searched over the poses near the
// plant (as grasp_curve_test does), at a coarse sigma.
struct PlantedCurve {
  PlantedGrasp p;
  GraspFormulation f;
  LiftedSystem lifted;
  SolverOptions options;
  SolveResult result;
  SolutionAnalysis analysis;
};

PlantedCurve search_planted_curve(unsigned seed) {
  test::Rng rng(seed);
  const HandModel hand = random_ma1_like_hand(rng);
  PlantedCurve s{plant_grasp(hand, rng, 4, {paper_coupling("ring", 3, 4)}), {}, {}, {}, {}, {}};
  s.f = formulate_grasp(s.p.hand, s.p.grasp);
  const NormalForm form = to_normal_form(s.f.system);
  s.lifted = lift(form);
  const std::vector<double> x = configuration_point(s.f, s.p.hand, s.p.configuration);
  Box region = initial_search_box(s.lifted);
  for (const auto* index : {&s.f.o1, &s.f.o2, &s.f.origin})
    for (int i : *index) region[i] = intersect(region[i], Interval(x[i] - 0.05, x[i] + 0.05));
  SolverOptions options;
  options.search.sigma = 0.05;
  options.search.threads = 2;
  s.options = grasp_search_options(s.p.hand, s.p.grasp, s.f, options);
  SearchState state;
  state.open_boxes = {region};
  s.result = resume(s.lifted, state, s.options);
  std::vector<Box> boxes;
  for (const auto& b : s.result.solutions) boxes.push_back(b.box);
  s.analysis = analyse_solutions(s.f.system, boxes, s.lifted.original_count, true, 0.05);
  return s;
}

// The objective at every traced configuration within the limits is at least `value`.
void expect_no_path_point_better(const PlantedCurve& s, const GraspObjective& objective,
                                 double value) {
  int points = 0;
  for (const auto& path : s.analysis.paths)
    for (std::size_t k = 0; k < path.points.size(); ++k) {
      if (k < path.admissible.size() && !path.admissible[k]) continue;
      const auto at = objective.at(path.points[k]);
      if (!at) continue;
      ++points;
      EXPECT_LE(value, *at) << "path point " << k;
    }
  EXPECT_GT(points, 2);
}

TEST(CurveBest, NearestIsNoWorseThanThePlantOrAnyPathPoint) {
  const PlantedCurve s = search_planted_curve(2031);
  ASSERT_EQ(s.f.expected_dimension, 1);
  ASSERT_EQ(s.result.status, SolveStatus::kComplete);
  ASSERT_FALSE(s.result.solutions.empty());
  const HandConfiguration plant = in_limits(s.p.hand, s.f, s.p.configuration);
  // Joint values off the curve: the plant's, moved by 0.03 rad on a few joints.
  Targets targets = targets_of(s.p.hand, s.f, plant);
  targets["ring_phi2"].angle += 0.03;
  targets["middle_phi3"].angle -= 0.03;
  targets["thumb_phi1"].angle += 0.03;
  const GraspObjective objective = GraspObjective::nearest(s.p.hand, s.f, targets);
  BestOptions o;
  o.tolerance = 1e-6;
  const BestConfiguration best = best_configuration(s.lifted, s.options, s.result, objective, o);
  ASSERT_TRUE(best.found);
  // At sigma 0.05 the enclosures are far looser than 1e-6: the refinement must have run.
  EXPECT_GT(best.rounds, 0);
  EXPECT_TRUE(best.certified) << "gap " << best.value - best.bound;
  EXPECT_LE(best.bound, best.value);
  EXPECT_LE(best.value, best.bound + o.tolerance);
  EXPECT_LE(best.value, squared_distance(plant, targets, s.p.hand, s.f) + o.tolerance);
  const GraspResidual r = grasp_residual(s.p.hand, s.p.grasp, decoded(s.f, s.p.hand, best.point));
  EXPECT_LT(r.distance, 1e-9);
  EXPECT_LT(r.normal_angle, 1e-9);
  expect_no_path_point_better(s, objective, best.value + o.tolerance);
  // Nearest the plant itself: the plant, to within the tolerance.
  const GraspObjective at_plant =
      GraspObjective::nearest(s.p.hand, s.f, targets_of(s.p.hand, s.f, plant));
  const BestConfiguration on = best_configuration(s.lifted, s.options, s.result, at_plant, o);
  ASSERT_TRUE(on.found);
  EXPECT_LE(on.value, o.tolerance);
  EXPECT_LE(on.bound, on.value);
}

// The linear minorants the refinement bounds with lie below their objective at every traced
// configuration of the curve, over boxes of several widths around it (wrong ones would cut the
// minimum off).
TEST(CurveBest, LinearMinorantsLieBelowTheObjectiveAtEveryConfiguration) {
  const PlantedCurve s = search_planted_curve(2031);
  const HandConfiguration plant = in_limits(s.p.hand, s.f, s.p.configuration);
  Targets targets = targets_of(s.p.hand, s.f, plant);
  targets["ring_phi2"].angle += 0.3;
  targets["index_phi3"].angle -= 0.2;
  const Eigen::Vector3d point =
      plant.object_pose.topRightCorner<3, 1>() + Eigen::Vector3d(0.01, -0.02, 0);
  const Eigen::Matrix3d rotation =
      plant.object_pose.topLeftCorner<3, 3>() *
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const std::vector<GraspObjective> objectives{
      GraspObjective::nearest(s.p.hand, s.f, targets), GraspObjective::object(s.f, point, 1),
      GraspObjective::object_pose(s.f, rotation, point, 0.04, 1)};
  test::Rng rng(5);
  int checked = 0;
  for (const auto& path : s.analysis.paths)
    for (const auto& x : path.points)
      for (double width : {1e-4, 1e-2, 0.1, 0.5}) {
        Box box(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
          const double offset = test::uniform(rng, -0.5, 0.5) * width;
          box[i] = Interval(x[i] + offset - width / 2, x[i] + offset + width / 2);
        }
        for (std::size_t o = 0; o < objectives.size(); ++o) {
          const auto value = objectives[o].at(x);
          const auto minorant = objectives[o].linear_minorant(box);
          if (!value || !minorant) continue;
          double linear = minorant->constant;
          for (const auto& [j, a] : minorant->terms) linear += a * x[static_cast<std::size_t>(j)];
          // For the object the minorant is of the squared distance.
          const double g = o == 0 ? *value : *value * *value;
          EXPECT_LE(linear, g + 1e-12 * (1 + std::abs(g)))
              << "objective " << o << " width " << width;
          ++checked;
        }
      }
  EXPECT_GT(checked, 100);
}

// The object pose nearest a pose off the curve: certified, the proven bound below the value,
// and the value no worse than any traced configuration's.
TEST(CurveBest, ObjectPoseIsNoWorseThanAnyPathPoint) {
  const PlantedCurve s = search_planted_curve(2031);
  const HandConfiguration plant = in_limits(s.p.hand, s.f, s.p.configuration);
  const Eigen::Vector3d point =
      plant.object_pose.topRightCorner<3, 1>() + Eigen::Vector3d(0.004, -0.003, 0.002);
  const Eigen::Matrix3d rotation =
      plant.object_pose.topLeftCorner<3, 3>() *
      Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 0, 1).normalized()).toRotationMatrix();
  const GraspObjective objective = GraspObjective::object_pose(s.f, rotation, point, 0.03, 1e-3);
  BestOptions o;
  o.tolerance = 1e-4;  // mm
  const BestConfiguration best = best_configuration(s.lifted, s.options, s.result, objective, o);
  ASSERT_TRUE(best.found);
  EXPECT_TRUE(best.certified) << "gap " << best.value - best.bound;
  EXPECT_LE(best.bound, best.value);
  expect_no_path_point_better(s, objective, best.value + o.tolerance);
}

TEST(CurveBest, ABudgetTooSmallIsNotCertifiedAndKeepsItsBound) {
  const PlantedCurve s = search_planted_curve(2031);
  ASSERT_FALSE(s.result.solutions.empty());
  const GraspObjective objective = GraspObjective::limits(s.p.hand, s.f);
  BestOptions o;
  o.tolerance = 1e-9;
  o.max_boxes = 3;
  const BestConfiguration best = best_configuration(s.lifted, s.options, s.result, objective, o);
  ASSERT_TRUE(best.found);
  EXPECT_FALSE(best.certified);
  EXPECT_FALSE(best.complete);
  EXPECT_LE(best.bound, best.value);
  // The minimised objective (the margin's negative) at every path point is at least the bound.
  for (const auto& path : s.analysis.paths)
    for (const auto& point : path.points) {
      const auto value = objective.at(point);
      if (value) {
        EXPECT_GE(*value, best.bound);
      }
    }
}

TEST(CurveSamples, SpreadDistinctRefinedConfigurationsWithinLimits) {
  const PlantedCurve s = search_planted_curve(2031);
  std::vector<Box> boxes;
  for (const auto& b : s.result.solutions) boxes.push_back(b.box);
  ASSERT_GE(boxes.size(), 8u);
  const auto samples =
      sample_configurations(s.lifted.form.system, s.lifted.original_count, boxes, 8);
  ASSERT_EQ(samples.size(), 8u);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    EXPECT_LE(samples[k].residual, 1e-9);
    const HandConfiguration c = decoded(s.f, s.p.hand, samples[k].point);
    const GraspResidual r = grasp_residual(s.p.hand, s.p.grasp, c);
    EXPECT_LT(r.distance, 1e-9);
    EXPECT_GE(smallest_margin(c, s.p.hand, s.f), -1e-9);
    for (std::size_t j = 0; j < k; ++j)
      EXPECT_GT(largest_joint_difference(c, decoded(s.f, s.p.hand, samples[j].point)), 1e-7);
  }
}

TEST(UnreachableBest, NoConfigurationCompletely) {
  test::Rng rng(80);
  const HandModel hand = random_ma1_like_hand(rng);
  PlantedGrasp p =
      plant_grasp(hand, rng, 4, {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4)});
  for (auto& c : p.grasp.contacts) c.point *= 4.0;
  const GraspFormulation f = formulate_grasp(hand, p.grasp);
  const LiftedSystem lifted = lift(to_normal_form(f.system));
  SolverOptions options;
  options.search.threads = 2;
  options = grasp_search_options(hand, p.grasp, f, options);
  const SolveResult result = solve(lifted, options);
  ASSERT_EQ(result.status, SolveStatus::kComplete);
  const BestConfiguration best =
      best_configuration(lifted, options, result, GraspObjective::limits(hand, f));
  EXPECT_FALSE(best.found);
  EXPECT_TRUE(best.complete);
  EXPECT_FALSE(best.certified);
  EXPECT_EQ(best.bound, BestConfiguration::kInfinity);
}

}  // namespace
}  // namespace allgrasp
