// Components of solution boxes: the grid-hashed touch pairs against an all-pairs scan, the
// point/curve/surface classification on box covers of known sets, the ordering of a curve
// into a path, and Newton projection onto the equations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include "allgrasp/solver/Components.hpp"
#include "allgrasp/solver/SolutionPath.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::Rng;
using test::uniform;
using test::uniform_int;

std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<Box>& boxes,
                                                   std::size_t count) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      if (boxes[i].is_empty() || boxes[j].is_empty()) continue;
      bool touch = true;
      for (std::size_t k = 0; k < count; ++k) touch = touch && boxes[i][k].intersects(boxes[j][k]);
      if (touch) pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  return pairs;
}

// The sigma-grid cells a curve (or any sampled set) passes through, as boxes: the kind of
// cover branch-and-prune leaves of a positive-dimensional set.
std::vector<Box> grid_cover(const std::vector<std::vector<double>>& samples, double sigma) {
  std::set<std::vector<long>> cells;
  for (const auto& p : samples) {
    std::vector<long> k;
    for (double x : p) k.push_back(static_cast<long>(std::floor(x / sigma)));
    cells.insert(k);
  }
  std::vector<Box> boxes;
  for (const auto& k : cells) {
    std::vector<Interval> v;
    for (long i : k) v.emplace_back(i * sigma, (i + 1) * sigma);
    boxes.emplace_back(std::move(v));
  }
  return boxes;
}

std::vector<std::vector<double>> sample(const std::function<std::vector<double>(double)>& f,
                                        double from, double to, int steps) {
  std::vector<std::vector<double>> out;
  for (int k = 0; k <= steps; ++k) out.push_back(f(from + (to - from) * k / steps));
  return out;
}

TEST(TouchingPairs, AgreeWithAllPairsOnRandomSets) {
  Rng rng(7);
  std::size_t total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int dimension = uniform_int(rng, 1, 5);
    const int size = uniform_int(rng, 0, 150);
    std::vector<Box> boxes;
    for (int b = 0; b < size; ++b) {
      std::vector<Interval> v;
      for (int k = 0; k < dimension; ++k) {
        const int kind = uniform_int(rng, 0, 19);
        // Mostly small boxes on a coarse lattice (so that many touch exactly at a face),
        // some wide ones, some points, a few unbounded and empty intervals.
        const double lo = uniform_int(rng, 0, 8) * 0.125;
        if (kind == 0) {
          v.push_back(Interval(lo, lo + uniform(rng, 0.5, 3.0)));
        } else if (kind == 1) {
          v.emplace_back(lo);
        } else if (kind == 2 && trial % 3 == 0) {
          v.push_back(Interval(-Interval::entire().hi(), lo));
        } else if (kind == 3 && trial % 5 == 0) {
          v.push_back(Interval::empty());
        } else {
          v.push_back(Interval(lo, lo + 0.125 * uniform_int(rng, 0, 2)));
        }
      }
      boxes.emplace_back(std::move(v));
    }
    const std::size_t count = dimension > 1 && trial % 2 ? dimension - 1 : dimension;
    const auto expected = brute_force_pairs(boxes, count);
    total += expected.size();
    EXPECT_EQ(touching_pairs(boxes, count), expected)
        << "trial " << trial << ", " << size << " boxes in dimension " << dimension;
  }
  EXPECT_GT(total, 2000u);  // the sets are dense enough to test something
}

TEST(TouchingPairs, FacesAndCornersTouchGapsDoNot) {
  const std::vector<Box> boxes{Box({Interval(0, 1), Interval(0, 1)}),
                               Box({Interval(1, 2), Interval(1, 2)}),  // corner of the first
                               Box({Interval(2.5, 3), Interval(0, 1)})};
  EXPECT_EQ(touching_pairs(boxes), (std::vector<std::pair<int, int>>{{0, 1}}));
}

TEST(Components, SeparateClustersAreSeparatePoints) {
  std::vector<Box> boxes;
  for (double centre : {0.0, 5.0, 9.0})
    for (double d : {0.0, 0.001})  // two touching boxes per root
      boxes.emplace_back(
          std::vector<Interval>{Interval(centre + d, centre + d + 0.001), Interval(1, 1.001)});
  const auto components = find_components(boxes);
  ASSERT_EQ(components.size(), 3u);
  for (const auto& c : components) {
    EXPECT_EQ(c.kind, ComponentKind::kPoint);
    EXPECT_EQ(c.boxes.size(), 2u);
  }
}

std::vector<double> helix(double t) {
  return {std::cos(t), std::sin(t), 0.2 * t, 0.5 + 0.1 * std::sin(3 * t)};
}

TEST(Components, HelixCoverIsOneCurve) {
  const auto boxes = grid_cover(sample(helix, 0, 6, 20000), 0.02);
  const auto components = find_components(boxes);
  ASSERT_EQ(components.size(), 1u);
  EXPECT_EQ(components[0].kind, ComponentKind::kCurve);
  EXPECT_EQ(components[0].boxes.size(), boxes.size());
}

TEST(Components, PlaneCoverIsASurface) {
  std::vector<std::vector<double>> samples;
  for (int i = 0; i <= 300; ++i)
    for (int j = 0; j <= 300; ++j) {
      const double u = i / 300.0, v = j / 300.0;
      samples.push_back({u, v, 0.3 * u + 0.2 * v + 0.05});
    }
  const auto components = find_components(grid_cover(samples, 0.04));
  ASSERT_EQ(components.size(), 1u);
  EXPECT_EQ(components[0].kind, ComponentKind::kSurface);
}

TEST(CurveOrder, OpenHelixRunsEndToEndInOrder) {
  const auto boxes = grid_cover(sample(helix, 0, 6, 20000), 0.02);
  const TouchGraph graph = touch_graph(boxes);
  const auto components = find_components(boxes);
  ASSERT_EQ(components.size(), 1u);
  const CurveOrder order = order_curve(boxes, graph, components[0].boxes);
  EXPECT_FALSE(order.closed);
  EXPECT_TRUE(order.branch_sections.empty());
  ASSERT_GT(order.sections.size(), 50u);
  // The third coordinate (0.2 t) grows or shrinks monotonically along the path.
  auto height = [&](const std::vector<int>& section) { return boxes[section.front()][2].mid(); };
  const double first = height(order.sections.front()), last = height(order.sections.back());
  EXPECT_GT(std::abs(last - first), 1.0);
  const double direction = last > first ? 1 : -1;
  for (std::size_t k = 1; k < order.sections.size(); ++k)
    EXPECT_GE(direction * (height(order.sections[k]) - height(order.sections[k - 1])), -0.045)
        << "section " << k;
}

TEST(CurveOrder, CircleIsClosedAndCrossHasABranchPoint) {
  auto circle = [](double t) { return std::vector<double>{std::cos(t), std::sin(t)}; };
  const auto ring = grid_cover(sample(circle, 0, 2 * M_PI, 20000), 0.03);
  const auto ring_order = order_curve(ring, touch_graph(ring), find_components(ring)[0].boxes);
  EXPECT_TRUE(ring_order.closed);
  EXPECT_GT(ring_order.sections.size(), 100u);

  // Two segments crossing at the origin, one ending there: a "T", one junction.
  auto samples = sample([](double t) { return std::vector<double>{t, 0.001}; }, -1, 1, 4000);
  const auto stem = sample([](double t) { return std::vector<double>{0.001, t}; }, 0, 1, 4000);
  samples.insert(samples.end(), stem.begin(), stem.end());
  const auto tee = grid_cover(samples, 0.03);
  const auto components = find_components(tee);
  ASSERT_EQ(components.size(), 1u);
  const auto tee_order = order_curve(tee, touch_graph(tee), components[0].boxes);
  EXPECT_FALSE(tee_order.closed);
  EXPECT_EQ(tee_order.branch_sections.size(), 1u);
}

PolynomialSystem circle_system() {
  // x^2 + y^2 - 1 = 0, z - x y = 0: a closed curve in three variables.
  PolynomialSystem s;
  for (const char* name : {"x", "y", "z"}) s.add_variable({name, Interval(-2, 2)});
  const Polynomial x = Polynomial::variable(0), y = Polynomial::variable(1),
                   z = Polynomial::variable(2);
  s.add_constraint({x * x + y * y - Polynomial(Interval(1.0)), Relation::kEqual});
  s.add_constraint({z - x * y, Relation::kEqual});
  return s;
}

TEST(EquationProjector, LandsOnTheCurveNearTheStart) {
  const EquationProjector projector(circle_system());
  const auto r = projector.project({1.1, 0.2, 0.0});
  ASSERT_TRUE(r.converged) << r.residual;
  EXPECT_NEAR(r.point[0] * r.point[0] + r.point[1] * r.point[1], 1.0, 1e-12);
  EXPECT_NEAR(r.point[2], r.point[0] * r.point[1], 1e-12);
  EXPECT_LT(std::hypot(r.point[0] - 1.1, r.point[1] - 0.2), 0.2);
}

TEST(TraceCurve, ClosedCurveResampledOnTheEquations) {
  auto curve = [](double t) {
    return std::vector<double>{std::cos(t), std::sin(t), std::cos(t) * std::sin(t)};
  };
  const double sigma = 0.05;
  const auto boxes = grid_cover(sample(curve, 0, 2 * M_PI, 20000), sigma);
  const TouchGraph graph = touch_graph(boxes);
  const auto components = classify_components(boxes, graph);
  ASSERT_EQ(components.size(), 1u);
  ASSERT_EQ(components[0].kind, ComponentKind::kCurve);
  const EquationProjector projector(circle_system());
  const double spacing = 0.1;
  const SolutionPath path = trace_curve(projector, boxes, graph, components[0], spacing);
  EXPECT_TRUE(path.closed);
  EXPECT_LT(path.largest_residual, 1e-9);
  const auto fine = sample(curve, 0, 2 * M_PI, 100000);
  double length = 0;
  for (std::size_t k = 1; k < fine.size(); ++k)
    length += std::hypot(fine[k][0] - fine[k - 1][0], fine[k][1] - fine[k - 1][1],
                         fine[k][2] - fine[k - 1][2]);
  EXPECT_NEAR(path.length, length, 0.02 * length);
  EXPECT_NEAR(static_cast<double>(path.points.size()), path.length / spacing, 3);
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    const auto& a = path.points[k];
    const auto& b = path.points[(k + 1) % path.points.size()];
    const double gap = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    EXPECT_LT(gap, 2 * spacing) << "point " << k;
    EXPECT_GT(gap, 0.3 * spacing) << "point " << k;
  }
  // Within every bound: one piece, the whole loop.
  EXPECT_EQ(std::count(path.admissible.begin(), path.admissible.end(), 1),
            static_cast<long>(path.points.size()));
  ASSERT_EQ(path.pieces.size(), 1u);
  EXPECT_EQ(path.pieces[0], std::make_pair(0, static_cast<int>(path.points.size()) - 1));
  // The same loop outside every bound (y in [1.5, 2]): no piece, and nothing inserted.
  PolynomialSystem above = circle_system();
  above.variables()[1].domain = Interval(1.5, 2);
  const SolutionPath outside =
      trace_curve(EquationProjector(above), boxes, graph, components[0], spacing);
  EXPECT_TRUE(outside.pieces.empty());
  EXPECT_EQ(outside.points.size(), path.points.size());
  EXPECT_EQ(std::count(outside.admissible.begin(), outside.admissible.end(), 0),
            static_cast<long>(outside.points.size()));
}

// The circle with y >= -0.999 in its domain: the bottom arc (|x| < 0.045) lies past the limit,
// inside the boxes of the cover's bottom row, which also hold admissible points on either
// side, so the cover is one loop walked through the stretch the limit forbids. Its points there
// are marked, and the path's pieces are the runs within the limit, each from and to the limit:
// one for the loop (started where the path comes back), two once x <= 0.9 also cuts it open.
TEST(TraceCurve, StretchesPastALimitAreNotPieces) {
  auto curve = [](double t) {
    return std::vector<double>{std::cos(t), std::sin(t), std::cos(t) * std::sin(t)};
  };
  const double sigma = 0.05, spacing = 0.01, bottom = -0.999;
  for (bool open : {false, true}) {
    PolynomialSystem limited = circle_system();
    limited.variables()[1].domain = Interval(bottom, 2);
    if (open) limited.variables()[0].domain = Interval(-2, 0.9);
    std::vector<std::vector<double>> samples;
    for (const auto& p : sample(curve, 0, 2 * M_PI, 20000))
      if (!open || p[0] <= 0.9) samples.push_back(p);
    const auto boxes = grid_cover(samples, sigma);
    const TouchGraph graph = touch_graph(boxes);
    const auto components = classify_components(boxes, graph);
    ASSERT_EQ(components.size(), 1u);
    const EquationProjector projector(limited);
    const SolutionPath path = trace_curve(projector, boxes, graph, components[0], spacing);
    EXPECT_EQ(path.closed, !open);
    const std::size_t n = path.points.size();
    ASSERT_EQ(path.admissible.size(), n);
    std::size_t past = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const bool below = path.points[k][1] < bottom - 1e-9;
      EXPECT_EQ(path.admissible[k] == 0, below) << "point " << k << " y " << path.points[k][1];
      past += below;
    }
    // The arc past the limit is some 0.09 long (in x, y and z): several points at 0.01.
    EXPECT_GE(past, 4u);
    EXPECT_LE(past, 15u);
    ASSERT_EQ(path.pieces.size(), open ? 2u : 1u);
    std::size_t in_pieces = 0;
    for (const auto& [first, last] : path.pieces) {
      ASSERT_LE(first, last);
      in_pieces += static_cast<std::size_t>(last - first + 1);
      for (int k = first; k <= last; ++k) EXPECT_TRUE(path.admissible[k]) << "point " << k;
    }
    EXPECT_EQ(in_pieces + past, n);
    // Each piece begins and ends on the limit that cuts it off (the crossings are inserted).
    auto on_bottom = [&](int k) { return std::fabs(path.points[k][1] - bottom) < 1e-6; };
    if (!open) {
      // Rotated: from where the loop comes back within the limit to where it leaves it.
      EXPECT_EQ(path.pieces[0].first, 0);
      EXPECT_FALSE(path.admissible[n - 1]);
      EXPECT_TRUE(on_bottom(path.pieces[0].first)) << path.points[path.pieces[0].first][1];
      EXPECT_TRUE(on_bottom(path.pieces[0].second)) << path.points[path.pieces[0].second][1];
    } else {
      // The ends clipped onto x = 0.9, each piece running from one end to the bottom.
      EXPECT_EQ(path.pieces[0].first, 0);
      EXPECT_EQ(path.pieces[1].second, static_cast<int>(n) - 1);
      EXPECT_NEAR(path.points.front()[0], 0.9, 1e-6);
      EXPECT_NEAR(path.points.back()[0], 0.9, 1e-6);
      EXPECT_TRUE(on_bottom(path.pieces[0].second)) << path.points[path.pieces[0].second][1];
      EXPECT_TRUE(on_bottom(path.pieces[1].first)) << path.points[path.pieces[1].first][1];
    }
    for (const auto& p : path.points) EXPECT_LT(projector.residual(p), 1e-9);
  }
}

// Three boxes on the circle are too few for their shape to show; the equations are regular
// there, so they are a piece of a curve, not a point. At the origin of x^2 + y^2 = 0 (one
// equation, two variables, but an isolated real solution) the Jacobian vanishes: a point.
TEST(AnalyseSolutions, ShortPieceOfARegularCurveIsACurve) {
  const double w = 0.01;
  std::vector<Box> boxes;
  for (int k = 0; k < 3; ++k) {
    const double t = 0.3 + k * w;
    const double x = std::cos(t), y = std::sin(t);
    boxes.push_back(Box(std::vector<Interval>{Interval(x - w, x + w), Interval(y - w, y + w),
                                              Interval(x * y - w, x * y + w)}));
  }
  const SolutionAnalysis analysis = analyse_solutions(circle_system(), boxes, 3, false, w);
  ASSERT_EQ(analysis.components.size(), 1u);
  EXPECT_EQ(analysis.components[0].kind, ComponentKind::kCurve);
  EXPECT_EQ(analysis.components[0].local_dimension, 1);

  PolynomialSystem origin;
  for (const char* name : {"x", "y"})
    origin.add_variable({name, Interval(-1, 1), VariableRole::kOriginal});
  const auto x = Polynomial::variable(0), y = Polynomial::variable(1);
  origin.add_constraint({x * x + y * y, Relation::kEqual});
  const std::vector<Box> around{
      Box(std::vector<Interval>{Interval(-1e-3, 1e-3), Interval(-1e-3, 1e-3)})};
  const SolutionAnalysis single = analyse_solutions(origin, around, 2, false, 2e-3);
  ASSERT_EQ(single.components.size(), 1u);
  EXPECT_EQ(single.components[0].kind, ComponentKind::kPoint);
}

}  // namespace
}  // namespace allgrasp
