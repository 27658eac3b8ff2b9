// Planted curves: a random MA-I-like hand, a random configuration inside its limits, the
// four-finger grasp it realises with one coupling, or the five-finger one without (so the
// solution set is a curve either way), searched
// by the complete solver over the object poses near the plant (within 0.05 of it in every
// pose coordinate, units of the hand's reach; the joints over their whole ranges). The cover
// must form one curve component through the plant, ordered into a path whose resampled
// points are real grasps. The whole pose domain takes minutes (see the README), this region
// seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/SolutionPath.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {
namespace {

// The largest distance, over the original variables, from x to the box (0 inside).
double distance_to(const Box& box, const std::vector<double>& x, std::size_t count) {
  double d = 0;
  for (std::size_t i = 0; i < count; ++i) d = std::max({d, box[i].lo() - x[i], x[i] - box[i].hi()});
  return d;
}

void expect_curve_through_plant(const PlantedGrasp& p, unsigned seed) {
  const double sigma = 0.05, region = 0.05;
  const GraspFormulation f = formulate_grasp(p.hand, p.grasp);
  ASSERT_EQ(f.expected_dimension, 1);
  const std::vector<double> x = configuration_point(f, p.hand, p.configuration);
  const LiftedSystem lifted = lift(to_normal_form(f.system));
  Box region_box = initial_search_box(lifted);
  for (const auto* index : {&f.o1, &f.o2, &f.origin})
    for (int i : *index)
      region_box[i] = intersect(region_box[i], Interval(x[i] - region, x[i] + region));
  SolverOptions options;
  options.sigma = sigma;
  options.threads = 2;
  options = grasp_search_options(p.hand, p.grasp, f, options);
  Search search(lifted, options);
  search.add_open({region_box});
  search.start();
  search.join();
  const SolveResult result = search.result();
  ASSERT_EQ(result.status, SolveStatus::kComplete) << "seed " << seed;
  std::vector<Box> boxes;
  for (const auto& s : result.solutions) boxes.push_back(s.box);
  ASSERT_FALSE(boxes.empty()) << "seed " << seed << ": no solution box near the plant";

  const SolutionAnalysis analysis =
      analyse_solutions(f.system, boxes, lifted.original_count, true, sigma);
  // The plant within sigma of a curve component's box.
  double nearest = INFINITY;
  std::size_t through = analysis.components.size();
  for (std::size_t c = 0; c < analysis.components.size(); ++c)
    for (int b : analysis.components[c].boxes) {
      const double d = distance_to(boxes[b], x, lifted.original_count);
      if (d < nearest) {
        nearest = d;
        through = c;
      }
    }
  ASSERT_LT(nearest, sigma) << "seed " << seed;
  ASSERT_LT(through, analysis.components.size());
  EXPECT_EQ(analysis.components[through].kind, ComponentKind::kCurve) << "seed " << seed;
  const SolutionPath& path = analysis.paths[through];
  ASSERT_GT(path.points.size(), 2u) << "seed " << seed;
  // Every resampled point a real grasp: fingertips on the contacts, normals opposed.
  for (const auto& point : path.points) {
    std::vector<Interval> v(point.begin(), point.end());
    const GraspResidual r = grasp_residual(p.hand, p.grasp, decode_configuration(f, Box(v)));
    EXPECT_LT(r.distance, 1e-9) << "seed " << seed << ": metres";
    EXPECT_LT(r.normal_angle, 1e-9) << "seed " << seed << ": radians";
  }
}

TEST(PlantedCurve, FourFingersOneCouplingGiveACurveThroughThePlant) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    const HandModel hand = random_ma1_like_hand(rng);
    expect_curve_through_plant(plant_grasp(hand, rng, 4, {{"ring", 3, 4}}), seed);
  }
}

TEST(PlantedCurve, FiveFingersWithoutCouplingGiveACurveThroughThePlant) {
  for (unsigned seed : {1u, 2u}) {
    std::mt19937_64 rng(seed);
    const HandModel hand = random_ma1_like_hand(rng, 5);
    expect_curve_through_plant(plant_grasp(hand, rng, 5, {}), seed);
  }
}

}  // namespace
}  // namespace allgrasp
