// Neumaier-Shcherbina safe bounds: for any multipliers the bound is at most the true minimum of
// the LP over the box, and for the exact duals it equals it; a Farkas certificate proves an
// infeasible set infeasible, and no multipliers prove a feasible set infeasible.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "allgrasp/solver/SafeBound.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

constexpr double kInf = std::numeric_limits<double>::infinity();
const Interval kEqual(0.0);
const Interval kAtMostZero(-kInf, 0.0);
const Interval kAtLeastZero(0.0, kInf);

// sum a_j x_j + constant (allowed)
LinearRow row(const std::vector<double>& a, double constant, const Interval& allowed) {
  LinearRow r;
  for (std::size_t j = 0; j < a.size(); ++j)
    if (a[j] != 0) r.terms.emplace_back(static_cast<int>(j), Interval(a[j]));
  r.constant = Interval(constant);
  r.allowed = allowed;
  return r;
}

// A small LP: min c.x over the box with the rows, point coefficients only.
struct Lp {
  std::vector<LinearRow> rows;
  std::vector<double> objective;
  Box box;
};

double coefficient(const LinearRow& r, int j) {
  for (const auto& [k, a] : r.terms)
    if (k == j) return a.mid();
  return 0.0;
}

bool feasible(const Lp& lp, const std::vector<double>& x, double tolerance) {
  for (std::size_t j = 0; j < x.size(); ++j)
    if (x[j] < lp.box[j].lo() - tolerance || x[j] > lp.box[j].hi() + tolerance) return false;
  for (const auto& r : lp.rows) {
    double v = r.constant.mid();
    for (const auto& [j, a] : r.terms) v += a.mid() * x[static_cast<std::size_t>(j)];
    if (v < r.allowed.lo() - tolerance || v > r.allowed.hi() + tolerance) return false;
  }
  return true;
}

struct Optimum {
  double value;
  std::vector<double> point;
  std::vector<double> duals;  // one per row
};

// The optimum by enumeration of every basis (n of the rows' hyperplanes and box faces): the
// minimum over feasible vertices, with the duals of a basis that is also dual feasible.
// nullopt when no vertex is feasible (the set is empty: the box is bounded).
std::optional<Optimum> brute_force(const Lp& lp) {
  const int n = static_cast<int>(lp.box.size());
  const int m = static_cast<int>(lp.rows.size());
  const int planes = m + 2 * n;  // rows, then x_j = lo, x_j = hi
  std::optional<Optimum> best;
  std::optional<std::vector<double>> best_duals;
  const double tolerance = 1e-9;
  std::vector<int> choice(n);
  for (int k = 0; k < n; ++k) choice[k] = k;
  while (true) {
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd b(n);
    for (int k = 0; k < n; ++k) {
      const int p = choice[k];
      for (int j = 0; j < n; ++j)
        A(k, j) = p < m ? coefficient(lp.rows[p], j) : ((p - m) / 2 == j ? 1.0 : 0.0);
      if (p < m) {
        b(k) = -lp.rows[p].constant.mid();
      } else {
        const Interval& d = lp.box[(p - m) / 2];
        b(k) = (p - m) % 2 == 0 ? d.lo() : d.hi();
      }
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
    if (lu.isInvertible() && lu.rcond() > 1e-10) {
      const Eigen::VectorXd v = lu.solve(b);
      std::vector<double> x(v.data(), v.data() + n);
      if (feasible(lp, x, tolerance)) {
        double value = 0;
        for (int j = 0; j < n; ++j) value += lp.objective[j] * x[j];
        if (!best || value < best->value) best = Optimum{value, x, {}};
        // Duals: c = A^T lambda with the signs of a minimum.
        Eigen::VectorXd c(n);
        for (int j = 0; j < n; ++j) c(j) = lp.objective[j];
        const Eigen::VectorXd lambda = A.transpose().fullPivLu().solve(c);
        bool dual_feasible = true;
        std::vector<double> duals(m, 0.0);
        for (int k = 0; k < n; ++k) {
          const int p = choice[k];
          const double l = lambda(k);
          Interval allowed =
              p < m ? lp.rows[p].allowed : ((p - m) % 2 == 0 ? kAtLeastZero : kAtMostZero);
          if (allowed.lo() == -kInf && allowed.hi() == 0 && l > tolerance) dual_feasible = false;
          if (allowed.lo() == 0 && allowed.hi() == kInf && l < -tolerance) dual_feasible = false;
          if (p < m) duals[p] = l;
        }
        if (dual_feasible) best_duals = duals;
      }
    }
    // Next n-subset of [0, planes).
    int k = n - 1;
    while (k >= 0 && choice[k] == planes - n + k) --k;
    if (k < 0) break;
    ++choice[k];
    for (int i = k + 1; i < n; ++i) choice[i] = choice[i - 1] + 1;
  }
  if (best) {
    EXPECT_TRUE(best_duals.has_value()) << "no dual feasible basis found";
    if (best_duals) best->duals = *best_duals;
  }
  return best;
}

Lp random_lp(Rng& rng, int n, int m) {
  Lp lp;
  lp.box = Box(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const double a = test::uniform(rng, -5, 5), b = test::uniform(rng, -5, 5);
    lp.box[j] = Interval(std::min(a, b), std::max(a, b) + 0.5);
    lp.objective.push_back(test::uniform_int(rng, 0, 4) == 0 ? 0.0 : test::uniform(rng, -3, 3));
  }
  // Rows through a point of the box keep the LP feasible more often than not.
  const std::vector<double> centre = lp.box.midpoint();
  for (int i = 0; i < m; ++i) {
    std::vector<double> a(n);
    double at_centre = 0;
    for (int j = 0; j < n; ++j) {
      a[j] = test::uniform_int(rng, 0, 5) == 0 ? 0.0 : test::uniform(rng, -3, 3);
      at_centre += a[j] * centre[j];
    }
    const int kind = test::uniform_int(rng, 0, 2);
    const Interval allowed = kind == 0 ? kEqual : kind == 1 ? kAtMostZero : kAtLeastZero;
    lp.rows.push_back(row(a, -at_centre + test::uniform(rng, -2, 2), allowed));
  }
  return lp;
}

TEST(SafeBound, HandMadeExactDuals) {
  // min x + 2y, x + y >= 2, x - y <= 1, (x, y) in [0, 4]^2: optimum 2.5 at (1.5, 0.5) with
  // duals 1.5 and -0.5.
  const std::vector<LinearRow> rows = {row({1, 1}, -2, kAtLeastZero),
                                       row({1, -1}, -1, kAtMostZero)};
  const Box box(2, Interval(0, 4));
  const std::vector<double> c = {1, 2};
  // The minimum over a fine grid (the optimum is a grid point).
  double grid_min = kInf;
  for (int i = 0; i <= 400; ++i)
    for (int k = 0; k <= 400; ++k) {
      const double x = i / 100.0, y = k / 100.0;
      if (x + y >= 2 - 1e-12 && x - y <= 1 + 1e-12) grid_min = std::min(grid_min, x + 2 * y);
    }
  ASSERT_NEAR(grid_min, 2.5, 1e-12);
  EXPECT_EQ(safe_lower_bound(rows, c, {1.5, -0.5}, box), 2.5);
  // Other multipliers: valid but weaker bounds.
  EXPECT_LE(safe_lower_bound(rows, c, {0, 0}, box), 2.5);
  EXPECT_EQ(safe_lower_bound(rows, c, {0, 0}, box), 0.0);  // min over the box alone
  EXPECT_LE(safe_lower_bound(rows, c, {1, 0}, box), 2.5);
  EXPECT_LE(safe_lower_bound(rows, c, {2, -1}, box), 2.5);
  // Wrong signs (y > 0 on a <= row) cannot use that row: still a valid bound.
  EXPECT_LE(safe_lower_bound(rows, c, {1.5, 0.5}, box), 2.5);
  EXPECT_LE(safe_lower_bound(rows, c, {-1.5, -0.5}, box), 2.5);
  // Non-finite multipliers are ignored.
  EXPECT_LE(safe_lower_bound(rows, c, {std::nan(""), -0.5}, box), 2.5);
  EXPECT_LE(safe_lower_bound(rows, c, {kInf, -0.5}, box), 2.5);
  // The maximum: max x + 2y = 12 at (4, 4); -max = min of -(x + 2y) >= -12.
  EXPECT_EQ(safe_lower_bound(rows, {-1, -2}, {0, 0}, box), -12.0);
}

TEST(SafeBound, EqualityRowAndUnboundedBox) {
  // min x with x - 1 = 0, x unbounded: y = 1 leaves a zero reduced cost, so the unbounded
  // box does not matter and the bound is exactly 1.
  const std::vector<LinearRow> rows = {row({1}, -1, kEqual)};
  const Box box(1, Interval::entire());
  EXPECT_EQ(safe_lower_bound(rows, {1}, {1}, box), 1.0);
  EXPECT_EQ(safe_lower_bound(rows, {-1}, {-1}, box), -1.0);  // max x = 1
  // Any other multiplier leaves a term over the unbounded box: -oo, never more than 1.
  EXPECT_EQ(safe_lower_bound(rows, {1}, {0.9}, box), -kInf);
  EXPECT_EQ(safe_lower_bound(rows, {1}, {0}, box), -kInf);
}

TEST(SafeBound, IntervalCoefficients) {
  // a x - 1 >= 0 with a in [1, 2], x in [0, 4]: the rows stand for every a in [1, 2], so the
  // minimum of x is 1/2 (a = 2) and y = 1/2 reaches it exactly.
  LinearRow r;
  r.terms = {{0, Interval(1, 2)}};
  r.constant = Interval(-1.0);
  r.allowed = kAtLeastZero;
  const std::vector<LinearRow> rows = {r};
  const Box box(1, Interval(0, 4));
  EXPECT_EQ(safe_lower_bound(rows, {1}, {0.5}, box), 0.5);
  Rng rng(7);
  for (int k = 0; k < 1000; ++k) {
    const double y = test::uniform(rng, -3, 3);
    EXPECT_LE(safe_lower_bound(rows, {1}, {y}, box), 0.5) << "y = " << y;
  }
  // A constant known to an interval: x - [0.9, 1.1] = 0 -> min x = 0.9.
  LinearRow e;
  e.terms = {{0, Interval(1.0)}};
  e.constant = Interval(-1.1, -0.9);
  e.allowed = kEqual;
  EXPECT_EQ(safe_lower_bound({e}, {1}, {1}, box), 0.9);
  EXPECT_EQ(safe_lower_bound({e}, {-1}, {-1}, box), -1.1);
}

TEST(SafeBound, RandomLpsAgainstBruteForce) {
  Rng rng(11);
  int optimal = 0, infeasible = 0, tight = 0;
  for (int k = 0; k < 600; ++k) {
    const int n = test::uniform_int(rng, 1, 3);
    const int m = test::uniform_int(rng, 1, 4);
    const Lp lp = random_lp(rng, n, m);
    const auto opt = brute_force(lp);
    if (!opt) {
      ++infeasible;
      continue;
    }
    ++optimal;
    // The brute force optimum is computed in floating point (errors ~1e-14 here).
    const double slack = 1e-9;
    const double exact = safe_lower_bound(lp.rows, lp.objective, opt->duals, lp.box);
    EXPECT_LE(exact, opt->value + slack) << "case " << k;
    EXPECT_GE(exact, opt->value - slack) << "case " << k << ": the exact duals should give the "
                                         << "optimum " << opt->value;
    if (std::fabs(exact - opt->value) <= slack) ++tight;
    // Any multipliers give a bound no larger than the minimum.
    for (double noise : {1e-12, 1e-6, 1e-2, 1.0, 10.0}) {
      for (int t = 0; t < 10; ++t) {
        std::vector<double> y(m);
        for (int i = 0; i < m; ++i)
          y[i] = (opt->duals.empty() ? 0.0 : opt->duals[i]) +
                 noise * std::normal_distribution<double>(0, 1)(rng);
        const double bound = safe_lower_bound(lp.rows, lp.objective, y, lp.box);
        EXPECT_LE(bound, opt->value + slack)
            << "case " << k << ", noise " << noise << ": bound above the minimum";
      }
    }
  }
  EXPECT_GT(optimal, 300);
  EXPECT_GT(infeasible, 0);
  EXPECT_EQ(tight, optimal);
}

TEST(SafeBound, ProvesInfeasiblePair) {
  // x + y <= 1 and x + y >= 3: y = (-1, 1) sums them to 0 >= 2.
  const std::vector<LinearRow> rows = {row({1, 1}, -1, kAtMostZero), row({1, 1}, -3, kAtLeastZero)};
  const Box box(2, Interval(-10, 10));
  EXPECT_TRUE(proves_infeasible(rows, {-1, 1}, box));
  EXPECT_TRUE(proves_infeasible(rows, {-2, 2}, box));
  EXPECT_TRUE(proves_infeasible(rows, {-1, 1.0001}, box));  // inexact but still a proof
  // Wrong multipliers prove nothing.
  EXPECT_FALSE(proves_infeasible(rows, {1, -1}, box));
  EXPECT_FALSE(proves_infeasible(rows, {0, 0}, box));
  EXPECT_FALSE(proves_infeasible(rows, {-1, 0}, box));
  // Nearly parallel: x + y <= 1 and x + (1 + 2^-30) y >= 1 + 2^-20 would need y >= 2^10,
  // outside [0, 1]; y = (-1, 1) leaves 2^-20 - 2^-30 y > 0 over the box.
  const std::vector<LinearRow> close = {
      row({1, 1}, -1, kAtMostZero),
      row({1, 1 + std::ldexp(1, -30)}, -1 - std::ldexp(1, -20), kAtLeastZero)};
  EXPECT_TRUE(proves_infeasible(close, {-1, 1}, Box(2, Interval(0, 1))));
}

TEST(SafeBound, ProvesInfeasibleFromTheBox) {
  // x + y >= 3 over [0, 1]^2: one row and the box.
  const std::vector<LinearRow> rows = {row({1, 1}, -3, kAtLeastZero)};
  EXPECT_TRUE(proves_infeasible(rows, {1}, Box(2, Interval(0, 1))));
  EXPECT_TRUE(proves_infeasible(rows, {1e-3}, Box(2, Interval(0, 1))));
  EXPECT_FALSE(proves_infeasible(rows, {1}, Box(2, Interval(0, 2))));
  EXPECT_FALSE(proves_infeasible(rows, {-1}, Box(2, Interval(0, 1))));
  // An equality out of reach: x = 5 in [0, 1].
  EXPECT_TRUE(proves_infeasible({row({1}, -5, kEqual)}, {1}, Box(1, Interval(0, 1))));
  EXPECT_TRUE(proves_infeasible({row({1}, 5, kEqual)}, {-1}, Box(1, Interval(0, 1))));
}

TEST(SafeBound, RandomFeasibleSetsAreNeverProvedInfeasible) {
  Rng rng(13);
  for (int k = 0; k < 2000; ++k) {
    const int n = test::uniform_int(rng, 1, 4);
    const int m = test::uniform_int(rng, 1, 6);
    Lp lp = random_lp(rng, n, m);
    // Move every row through a random point of the box (active there): feasible.
    std::vector<double> x;
    for (const auto& d : lp.box) x.push_back(test::uniform(rng, d.lo(), d.hi()));
    for (auto& r : lp.rows) {
      Interval v(0.0);
      for (const auto& [j, a] : r.terms) v += a * Interval(x[static_cast<std::size_t>(j)]);
      r.constant = -v;  // an interval: x satisfies one of the rows it stands for
    }
    for (int t = 0; t < 20; ++t) {
      std::vector<double> y(m);
      const double size = std::pow(10.0, test::uniform(rng, -6, 6));
      for (int i = 0; i < m; ++i) y[i] = size * std::normal_distribution<double>(0, 1)(rng);
      ASSERT_FALSE(proves_infeasible(lp.rows, y, lp.box))
          << "case " << k << ": a feasible set 'proved' infeasible";
    }
  }
}

TEST(SafeBound, RandomInfeasibleSetsWithFarkasMultipliers) {
  // a.x <= b1 and a.x >= b2 with b2 > b1 (plus unrelated rows with zero multipliers).
  Rng rng(17);
  for (int k = 0; k < 500; ++k) {
    const int n = test::uniform_int(rng, 1, 4);
    std::vector<double> a(n);
    for (auto& v : a) v = test::uniform(rng, -3, 3);
    const double b1 = test::uniform(rng, -5, 5), gap = std::pow(10.0, test::uniform(rng, -6, 1));
    std::vector<LinearRow> rows = {row(a, -b1, kAtMostZero), row(a, -(b1 + gap), kAtLeastZero)};
    Lp extra = random_lp(rng, n, 2);
    for (auto& r : extra.rows) rows.push_back(r);
    const Box box(static_cast<std::size_t>(n), Interval(-10, 10));
    const double s = std::pow(10.0, test::uniform(rng, -3, 3));
    EXPECT_TRUE(proves_infeasible(rows, {-s, s, 0, 0}, box)) << "case " << k;
    EXPECT_FALSE(proves_infeasible(rows, {s, -s, 0, 0}, box)) << "case " << k;
  }
}

}  // namespace
}  // namespace allgrasp
