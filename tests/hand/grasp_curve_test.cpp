// Planted curves and surfaces: a random MA-I-like hand, a random configuration inside its
// limits, the four-finger grasp it realises with one coupling, or the five-finger one without
// (so the solution set is a curve either way), or the four-finger one without coupling (a
// surface), searched by the complete solver over the object poses near the plant (within 0.05
// of it in every pose coordinate, units of the hand's reach; the joints over their whole
// ranges). The cover must form one component of the expected kind through the plant; a curve's
// is ordered into a path whose resampled points are real grasps. The whole pose domain takes
// minutes (see the README), this region seconds.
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

// A complete search of the poses within `region` of the plant, its components, and the one
// whose boxes come nearest the plant.
struct PlantSearch {
  GraspFormulation formulation;
  NormalForm form;            // the formulation's, as searched
  std::vector<double> plant;  // the planted configuration's original variables
  std::vector<Box> boxes;     // the solution boxes
  SolutionAnalysis analysis;
  std::size_t through = 0;  // the nearest component (components.size(): none)
  double nearest = INFINITY;
};

void search_near_plant(const PlantedGrasp& p, double sigma, double region, int dimension,
                       unsigned seed, PlantSearch& s) {
  s.formulation = formulate_grasp(p.hand, p.grasp);
  const GraspFormulation& f = s.formulation;
  ASSERT_EQ(f.expected_dimension, dimension);
  s.plant = configuration_point(f, p.hand, p.configuration);
  const std::vector<double>& x = s.plant;
  s.form = to_normal_form(f.system);
  const LiftedSystem lifted = lift(s.form);
  Box region_box = initial_search_box(lifted);
  for (const auto* index : {&f.o1, &f.o2, &f.origin})
    for (int i : *index)
      region_box[i] = intersect(region_box[i], Interval(x[i] - region, x[i] + region));
  SolverOptions options;
  options.search.sigma = sigma;
  options.search.threads = 2;
  options = grasp_search_options(p.hand, p.grasp, f, options);
  Search search(lifted, options);
  search.add_open({region_box});
  search.start();
  search.join();
  const SolveResult result = search.result();
  ASSERT_EQ(result.status, SolveStatus::kComplete) << "seed " << seed;
  for (const auto& solution : result.solutions) s.boxes.push_back(solution.box);
  ASSERT_FALSE(s.boxes.empty()) << "seed " << seed << ": no solution box near the plant";
  s.analysis = analyse_solutions(f.system, s.boxes, lifted.original_count, dimension == 1, sigma);
  s.through = s.analysis.components.size();
  for (std::size_t c = 0; c < s.analysis.components.size(); ++c)
    for (int b : s.analysis.components[c].boxes) {
      const double d = distance_to(s.boxes[b], x, lifted.original_count);
      if (d < s.nearest) {
        s.nearest = d;
        s.through = c;
      }
    }
  ASSERT_LT(s.nearest, sigma) << "seed " << seed;
  ASSERT_LT(s.through, s.analysis.components.size());
}

void expect_curve_through_plant(const PlantedGrasp& p, unsigned seed) {
  PlantSearch s;
  search_near_plant(p, 0.05, 0.05, 1, seed, s);
  if (::testing::Test::HasFatalFailure()) return;
  const GraspFormulation& f = s.formulation;
  EXPECT_EQ(s.analysis.components[s.through].kind, ComponentKind::kCurve) << "seed " << seed;
  const SolutionPath& path = s.analysis.paths[s.through];
  ASSERT_GT(path.points.size(), 2u) << "seed " << seed;
  // Every resampled point a real grasp: fingertips on the contacts, normals opposed.
  for (const auto& point : path.points) {
    std::vector<Interval> v(point.begin(), point.end());
    const GraspResidual r = grasp_residual(p.hand, p.grasp, decode_configuration(f, Box(v)));
    EXPECT_LT(r.distance, 1e-9) << "seed " << seed << ": metres";
    EXPECT_LT(r.normal_angle, 1e-9) << "seed " << seed << ": radians";
  }
}

// A surface (four fingers, no coupling) at a coarse sigma: the component through the plant is
// a surface, it spans more than a few boxes in two directions, and every box of it holds a real
// grasp nearby (its midpoint projects onto the equations within the box's width).
void expect_surface_through_plant(const PlantedGrasp& p, unsigned seed) {
  const double sigma = 0.1;
  PlantSearch s;
  search_near_plant(p, sigma, 0.05, 2, seed, s);
  if (::testing::Test::HasFatalFailure()) return;
  const Component& component = s.analysis.components[s.through];
  EXPECT_EQ(component.kind, ComponentKind::kSurface) << "seed " << seed;
  EXPECT_EQ(component.local_dimension, 2) << "seed " << seed;
  EXPECT_GE(component.boxes.size(), 8u) << "seed " << seed;
  const EquationProjector projector(s.form.system);
  for (int b : component.boxes) {
    const Box& box = s.boxes[b];
    const auto projected = projector.project(box.midpoint());
    ASSERT_TRUE(projected.converged) << "seed " << seed << ": box " << b;
    EXPECT_LT(distance_to(box, projected.point, s.formulation.system.original_count()), sigma)
        << "seed " << seed << ": box " << b;
  }
}

TEST(PlantedCurve, FourFingersOneCouplingGiveACurveThroughThePlant) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    const HandModel hand = random_ma1_like_hand(rng);
    expect_curve_through_plant(plant_grasp(hand, rng, 4, {paper_coupling("ring", 3, 4)}), seed);
  }
}

TEST(PlantedCurve, FiveFingersWithoutCouplingGiveACurveThroughThePlant) {
  for (unsigned seed : {1u, 2u}) {
    std::mt19937_64 rng(seed);
    const HandModel hand = random_ma1_like_hand(rng, 5);
    expect_curve_through_plant(plant_grasp(hand, rng, 5, {}), seed);
  }
}

TEST(PlantedSurface, FourFingersWithoutCouplingGiveASurfaceThroughThePlant) {
  for (unsigned seed : {1u, 2u}) {
    std::mt19937_64 rng(seed);
    const HandModel hand = random_ma1_like_hand(rng);
    expect_surface_through_plant(plant_grasp(hand, rng, 4, {}), seed);
  }
}

}  // namespace
}  // namespace allgrasp
