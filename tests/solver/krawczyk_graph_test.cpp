// Krawczyk's operator on under-determined systems (KrawczykOperator::certify_graph): a box
// around a regular piece of a curve or surface is proven a graph over its parameters, the
// narrowed box keeps every solution, and boxes where the solutions are not one graph (two
// branches, a crossing) are never certified.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/Krawczyk.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

PolynomialSystem circle() {
  PolynomialSystem s;
  for (const char* name : {"x", "y"})
    s.add_variable({name, Interval(-2, 2), VariableRole::kOriginal});
  const auto x = Polynomial::variable(0), y = Polynomial::variable(1);
  s.add_constraint({x * x + y * y - Polynomial(Interval(1.0)), Relation::kEqual, 0});
  return s;
}

Box box2(double xlo, double xhi, double ylo, double yhi) {
  return Box(std::vector<Interval>{Interval(xlo, xhi), Interval(ylo, yhi)});
}

TEST(KrawczykGraph, CirclePieceIsAGraphOverItsLongerSide) {
  const KrawczykOperator k(circle());
  EXPECT_FALSE(k.applies());
  EXPECT_TRUE(k.contracts());
  // Near (0.6, 0.8) the circle falls with slope -3/4: over x in [0.59, 0.61], y in
  // [0.792, 0.807] (the box a relaxation would give, a little wider than the arc).
  const Box box = box2(0.59, 0.61, 0.7915, 0.8075);
  const auto graph = k.certify_graph(box);
  ASSERT_TRUE(graph.has_value());
  ASSERT_EQ(graph->parameters, std::vector<int>{0});
  EXPECT_TRUE(box.contains(graph->image));
  EXPECT_LT(graph->image[1].width(), box[1].width());
  // Every point of the arc over P lies in the image.
  for (int i = 0; i <= 1000; ++i) {
    const double x = 0.59 + 0.02 * i / 1000;
    const double y = std::sqrt(1 - x * x);
    EXPECT_TRUE(graph->image[1].contains(y)) << x;
  }
}

TEST(KrawczykGraph, NearAVerticalTangentTheOtherVariableIsTheParameter) {
  const KrawczykOperator k(circle());
  // Around (1, 0) x = sqrt(1 - y^2) is a graph over y, y is no function of x.
  const Box box = box2(0.9995, 1.0003, -0.02, 0.02);
  const auto graph = k.certify_graph(box);
  ASSERT_TRUE(graph.has_value());
  EXPECT_EQ(graph->parameters, std::vector<int>{1});
  for (int i = 0; i <= 1000; ++i) {
    const double y = -0.02 + 0.04 * i / 1000;
    EXPECT_TRUE(graph->image[0].contains(std::sqrt(1 - y * y))) << y;
  }
}

TEST(KrawczykGraph, TwoBranchesOrACrossingAreNoGraph) {
  const KrawczykOperator k(circle());
  // Both the top and the bottom of the circle over x near 0.
  EXPECT_FALSE(k.certify_graph(box2(-0.01, 0.01, -1.01, 1.01)).has_value());
  // Two lines crossing at the origin: x y = 0.
  PolynomialSystem cross;
  for (const char* name : {"x", "y"})
    cross.add_variable({name, Interval(-1, 1), VariableRole::kOriginal});
  cross.add_constraint({Polynomial::variable(0) * Polynomial::variable(1), Relation::kEqual, 0});
  const KrawczykOperator kc(cross);
  EXPECT_FALSE(kc.certify_graph(box2(-0.01, 0.01, -0.01, 0.01)).has_value());
  EXPECT_FALSE(kc.certify_graph(box2(-0.001, 0.02, -0.01, 0.01)).has_value());
  // Away from the crossing, the line y = 0 is a graph over x.
  EXPECT_TRUE(kc.certify_graph(box2(0.5, 0.6, -0.01, 0.01)).has_value());
}

// Random curves and surfaces through a planted point: small boxes around it are proven graphs,
// and the narrowed box keeps the solutions found by Newton from random parameter values.
TEST(KrawczykGraph, PlantedCurvesAndSurfacesKeepTheirPoints) {
  Rng rng(77);
  int certified = 0, tried = 0;
  for (int k = 0; k < 60; ++k) {
    test::PlantedOptions o;
    o.variables = 3 + k % 3;
    o.equations = o.variables - 1 - (k / 3) % 2;  // curves and surfaces
    o.degree = 2;
    const test::Planted planted = test::planted_system(rng, o);
    const KrawczykOperator op(planted.system);
    ASSERT_TRUE(op.contracts());
    for (double width : {1e-3, 1e-2}) {
      std::vector<Interval> v;
      for (double p : planted.point) {
        const double a = test::uniform(rng, 0.1, 0.9) * width;
        v.emplace_back(p - a, p + width - a);
      }
      const Box box(v);
      ++tried;
      const auto graph = op.certify_graph(box);
      if (!graph) continue;
      ++certified;
      ASSERT_EQ(graph->parameters.size(), static_cast<std::size_t>(o.variables - o.equations));
      ASSERT_TRUE(graph->image.contains(planted.point)) << k << ": the plant is lost";
      // Fix the parameters at random values in the box, solve for the rest by Newton from the
      // plant: the solution (when it stays in the box) must lie in the image.
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> x = planted.point;
        for (int j : graph->parameters) x[j] = test::uniform(rng, box[j].lo(), box[j].hi());
        const std::vector<int> dependent =
            test::dependent_variables(o.variables, graph->parameters);
        const auto solution = test::solve_for_dependent(planted.system, x, dependent, 40, 1e-13);
        if (!solution || !box.contains(*solution)) continue;
        x = *solution;
        for (int j : dependent) {
          const Interval near(graph->image[j].lo() - 1e-12, graph->image[j].hi() + 1e-12);
          EXPECT_TRUE(near.contains(x[j])) << k << ": a solution outside the narrowed box";
        }
      }
    }
  }
  // Small boxes around regular points are graphs (all but nearly singular ones).
  EXPECT_GT(certified, tried / 2) << certified << " of " << tried;
}

// The search: boxes proven graphs need no LP, and the cover still holds every point of the
// circle (sigma 0.005: 1 500 solution boxes).
TEST(KrawczykGraph, SearchCoversTheCircleWithFewLps) {
  const PolynomialSystem system = circle();
  SolveResult result[2];
  for (int graphs = 0; graphs < 2; ++graphs) {
    SolverOptions options;
    options.search.sigma = 0.005;
    options.certification.graph_boxes = graphs == 1;
    result[graphs] = test::solve_system(system, options);
    const SolveResult& r = result[graphs];
    ASSERT_EQ(r.status, SolveStatus::kComplete);
    for (int k = 0; k < 3600; ++k) {
      const double t = 2 * std::numbers::pi * k / 3600;
      const double x = std::cos(t), y = std::sin(t);
      const bool covered = std::any_of(r.solutions.begin(), r.solutions.end(), [&](auto& s) {
        return Interval(s.box[0].lo() - 1e-12, s.box[0].hi() + 1e-12).contains(x) &&
               Interval(s.box[1].lo() - 1e-12, s.box[1].hi() + 1e-12).contains(y);
      });
      ASSERT_TRUE(covered) << "graphs " << graphs << ": (" << x << ", " << y << ") in no box";
    }
    for (const auto& s : r.solutions) EXPECT_LT(s.box.max_width(2), options.search.sigma);
  }
  EXPECT_EQ(result[0].statistics.boxes_as_graphs, 0);
  EXPECT_GT(result[1].statistics.boxes_as_graphs, result[1].statistics.boxes_processed / 2);
  EXPECT_LT(result[1].statistics.lp_solved * 3, result[0].statistics.lp_solved)
      << result[1].statistics.lp_solved << " LPs against " << result[0].statistics.lp_solved;
}

// Viviani's curve (bench/curves/viviani-curve.mbx) crosses itself at (2, 0, 0), where no box
// is a graph: the cover must still hold every point of its parametrisation, around the
// crossing too.
TEST(KrawczykGraph, SearchCoversVivianisCurveThroughItsCrossing) {
  PolynomialSystem s;
  for (const char* name : {"x", "y", "z"})
    s.add_variable({name, Interval(-3, 3), VariableRole::kOriginal});
  const auto x = Polynomial::variable(0), y = Polynomial::variable(1), z = Polynomial::variable(2);
  const Polynomial one(Interval(1.0));
  s.add_constraint({x * x + y * y + z * z - Polynomial(Interval(4.0)), Relation::kEqual, 0});
  s.add_constraint({(x - one) * (x - one) + y * y - one, Relation::kEqual, 0});
  SolverOptions options;
  options.search.sigma = 0.01;
  const SolveResult r = test::solve_system(s, options);
  ASSERT_EQ(r.status, SolveStatus::kComplete);
  EXPECT_GT(r.statistics.boxes_as_graphs, 0);
  for (int k = 0; k < 4000; ++k) {
    // x = 1 + cos t, y = sin t, z = 2 sin(t / 2) for t in [0, 4 pi).
    const double t = 4 * std::numbers::pi * k / 4000;
    const double p[3] = {1 + std::cos(t), std::sin(t), 2 * std::sin(t / 2)};
    const bool covered = std::any_of(r.solutions.begin(), r.solutions.end(), [&](auto& b) {
      for (int i = 0; i < 3; ++i)
        if (!Interval(b.box[i].lo() - 1e-12, b.box[i].hi() + 1e-12).contains(p[i])) return false;
      return true;
    });
    ASSERT_TRUE(covered) << "t = " << t << ": (" << p[0] << ", " << p[1] << ", " << p[2]
                         << ") in no box";
  }
}

}  // namespace
}  // namespace allgrasp
