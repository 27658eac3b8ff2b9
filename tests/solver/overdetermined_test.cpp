// Over-determined systems (more equations than variables, isolated solutions): Krawczyk's
// operator on a square subsystem chosen at the box certifies their roots, and the equations it
// leaves out rule out the subsystem's other roots. Planted families: square systems with extra
// equations that are combinations of theirs (the same roots), and with extra equations that
// only the planted point satisfies (one root left).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/Krawczyk.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

std::vector<Polynomial> equations_of(const PolynomialSystem& system) {
  std::vector<Polynomial> out;
  for (const auto& c : system.constraints())
    if (c.relation == Relation::kEqual) out.push_back(c.polynomial);
  return out;
}

// Gauss-Newton on every equation from `start`: the point where the steps and the residual
// vanish (to rounding), or nothing. A certified box must hold such a point (to the rounding
// of the floating-point iteration, near_box).
std::optional<std::vector<double>> gauss_newton(const std::vector<Polynomial>& equations,
                                                std::vector<double> x) {
  const auto m = static_cast<long>(equations.size()), n = static_cast<long>(x.size());
  for (int it = 0; it < 40; ++it) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
    Eigen::VectorXd f(m);
    for (long i = 0; i < m; ++i) {
      f[i] = equations[i].evaluate(x).mid();
      for (long j = 0; j < n; ++j)
        J(i, j) = derivative(equations[i], static_cast<int>(j)).evaluate(x).mid();
    }
    const Eigen::VectorXd step = J.colPivHouseholderQr().solve(f);
    if (!step.allFinite()) return std::nullopt;
    for (long j = 0; j < n; ++j) x[j] -= step[j];
    if (step.lpNorm<Eigen::Infinity>() <
        1e-14 * (1 + Eigen::Map<Eigen::VectorXd>(x.data(), n).lpNorm<Eigen::Infinity>())) {
      double residual = 0;
      for (const auto& e : equations) residual = std::max(residual, std::fabs(e.evaluate(x).mid()));
      if (residual < 1e-9) return x;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

// The box holds the point, or misses it by no more than floating-point Gauss-Newton's own error
// (1e-9 relative: far below any other root's distance).
bool near_box(const Box& box, const std::vector<double>& x) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!(box[i].lo() - 1e-9 * (1 + std::fabs(x[i])) <= x[i] &&
          x[i] <= box[i].hi() + 1e-9 * (1 + std::fabs(x[i]))))
      return false;
  return true;
}

// Every certified box of `result` holds a point solving all of `equations` (Gauss-Newton from
// its midpoint over the first n variables lands in it); returns how many certified boxes hold
// `planted`.
int expect_certified_boxes_hold_roots(const SolveResult& result,
                                      const std::vector<Polynomial>& equations, std::size_t n,
                                      const std::vector<double>& planted,
                                      const std::string& label) {
  int holding_planted = 0;
  for (const auto& s : result.solutions) {
    if (!s.certified) continue;
    const auto root = gauss_newton(equations, test::head(s.box, n).midpoint());
    EXPECT_TRUE(root) << label << "certified box " << s.box << " holds no solution";
    if (!root) continue;
    EXPECT_TRUE(near_box(s.box, *root)) << label << s.box << " " << test::describe_point(*root);
    if (test::head_contains(s.box, planted)) ++holding_planted;
  }
  return holding_planted;
}

// The planted square system with `extra` equations added: combinations sum_k (a_k + b_k x_r) f_k
// of its equations (every root of the square system solves them), or, when `planted_only`,
// fresh random equations g(x) - g(p) that the planted point alone is known to solve.
test::Planted overdetermined(Rng& rng, const test::PlantedOptions& o, int extra,
                             bool planted_only) {
  test::Planted planted = test::planted_system(rng, o);
  const std::vector<Polynomial> square = equations_of(planted.system);
  for (int e = 0; e < extra; ++e) {
    Polynomial f;
    if (planted_only) {
      const Polynomial g = test::random_polynomial(rng, o.variables, o.degree, 2);
      f = g - Polynomial(g.evaluate(planted.point));
    } else {
      for (const auto& fk : square) {
        Polynomial multiplier(Interval(static_cast<double>(test::uniform_int(rng, -3, 3))));
        if (test::uniform_int(rng, 0, 1))
          multiplier += Polynomial(Interval(static_cast<double>(test::uniform_int(rng, -2, 2)))) *
                        Polynomial::variable(test::uniform_int(rng, 0, o.variables - 1));
        f += multiplier * fk;
      }
    }
    planted.system.add_constraint({std::move(f), Relation::kEqual, 0});
  }
  return planted;
}

TEST(Overdetermined, KrawczykOnASubsystemProvesTheRootUnique) {
  // x^2 + y^2 = 2, x - y = 0, x y = 1: the root (1, 1), three equations in two variables.
  PolynomialSystem system;
  const int x = system.add_variable({"x", Interval(0, 2)});
  const int y = system.add_variable({"y", Interval(0, 2)});
  const Polynomial X = Polynomial::variable(x), Y = Polynomial::variable(y);
  system.add_constraint({X * X + Y * Y - Polynomial(Interval(2.0)), Relation::kEqual, 0});
  system.add_constraint({X - Y, Relation::kEqual, 0});
  system.add_constraint({X * Y - Polynomial(Interval(1.0)), Relation::kEqual, 0});
  const KrawczykOperator k(system);
  EXPECT_TRUE(k.applies());
  EXPECT_TRUE(k.overdetermined());
  const auto point = k.newton({1.3, 0.8});
  ASSERT_TRUE(point);
  EXPECT_NEAR((*point)[0], 1.0, 1e-12);
  EXPECT_NEAR((*point)[1], 1.0, 1e-12);
  const KrawczykOperator::Result r = k.apply(Box({Interval(0.9, 1.1), Interval(0.9, 1.1)}));
  EXPECT_TRUE(r.unique);
  EXPECT_EQ(r.equations.size(), 2u);
  EXPECT_TRUE(r.image[0].contains(1.0) && r.image[1].contains(1.0));
  const auto certificate = k.certify_near(*point);
  ASSERT_TRUE(certificate);
  EXPECT_TRUE(k.may_vanish(certificate->enclosure));
  EXPECT_LT(certificate->enclosure.max_width(), 1e-12);
}

TEST(Overdetermined, AnExtraEquationThatCannotVanishEmptiesTheSearch) {
  // x^2 = 2, y = 1, x y = 1.4142 (not sqrt 2 to 5 digits): the square part's root fails the
  // third equation, so nothing is reported.
  PolynomialSystem system;
  const int x = system.add_variable({"x", Interval(0, 2)});
  const int y = system.add_variable({"y", Interval(0, 2)});
  const Polynomial X = Polynomial::variable(x), Y = Polynomial::variable(y);
  system.add_constraint({X * X - Polynomial(Interval(2.0)), Relation::kEqual, 0});
  system.add_constraint({Y - Polynomial(Interval(1.0)), Relation::kEqual, 0});
  system.add_constraint({X * Y - Polynomial(Interval(1.4142)), Relation::kEqual, 0});
  SolverOptions options;
  options.search.time_limit = 20;
  const SolveResult result = test::solve_system(system, options);
  EXPECT_EQ(result.status, SolveStatus::kComplete);
  EXPECT_TRUE(result.solutions.empty());
}

// Every root of the square part is certified in the over-determined system, and every
// certified box holds a point that solves all its equations (Gauss-Newton lands in it).
TEST(Overdetermined, CombinationsOfTheEquationsKeepEveryRootCertified) {
  Rng rng(4242);
  int roots = 0;
  for (int k = 0; k < 24; ++k) {
    test::PlantedOptions o;
    o.variables = 2 + k % 3;
    o.equations = o.variables;
    o.degree = 2 + (k / 3) % 2;
    const int extra = 1 + k % 3;
    const test::Planted planted = overdetermined(rng, o, extra, false);
    const std::string label =
        "system " + std::to_string(k) + "\n" + test::describe_system(planted.system);
    SolverOptions options;
    options.search.time_limit = 20;
    const SolveResult full = test::solve_system(planted.system, options);
    ASSERT_EQ(full.status, SolveStatus::kComplete) << label;
    // The square part alone, for its roots.
    PolynomialSystem square;
    for (const auto& v : planted.system.variables()) square.add_variable(v);
    for (int i = 0; i < o.equations; ++i) square.add_constraint(planted.system.constraints()[i]);
    const SolveResult alone = test::solve_system(square, options);
    ASSERT_EQ(alone.status, SolveStatus::kComplete) << label;
    EXPECT_TRUE(test::result_contains(full, planted.point)) << label;
    const auto n = static_cast<std::size_t>(o.variables);
    for (const auto& s : alone.solutions) {
      if (!s.certified) continue;
      ++roots;
      const auto root = gauss_newton(equations_of(square), test::head(s.box, n).midpoint());
      ASSERT_TRUE(root) << label;
      bool held = false;
      for (const auto& f : full.solutions)
        if (f.certified && near_box(f.box, *root)) held = true;
      EXPECT_TRUE(held) << label << "the root " << test::describe_point(*root)
                        << " is not certified in the over-determined system";
    }
    expect_certified_boxes_hold_roots(full, equations_of(planted.system), n, planted.point, label);
  }
  EXPECT_GE(roots, 24);
}

// Extra equations that only the planted point is known to solve: it is certified, and no box
// around another root of the square part is.
TEST(Overdetermined, ExtraEquationsThroughThePlantedPointLeaveOnlyIt) {
  Rng rng(777);
  int certified = 0;
  for (int k = 0; k < 24; ++k) {
    test::PlantedOptions o;
    o.variables = 2 + k % 3;
    o.equations = o.variables;
    o.degree = 2 + (k / 3) % 2;
    const test::Planted planted = overdetermined(rng, o, 1 + k % 2, true);
    const std::string label =
        "system " + std::to_string(k) + "\n" + test::describe_system(planted.system);
    SolverOptions options;
    options.search.time_limit = 20;
    const SolveResult result = test::solve_system(planted.system, options);
    ASSERT_EQ(result.status, SolveStatus::kComplete) << label;
    EXPECT_TRUE(test::result_contains(result, planted.point)) << label;
    const auto n = static_cast<std::size_t>(o.variables);
    certified += expect_certified_boxes_hold_roots(result, equations_of(planted.system), n,
                                                   planted.point, label);
  }
  EXPECT_GE(certified, 22);
}

}  // namespace
}  // namespace allgrasp
