// Finite domains from constraints quadratic in a variable declared without one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "allgrasp/system/DomainBounds.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {
namespace {

Polynomial var(int i) { return Polynomial::variable(i); }

TEST(DomainBounds, PlantedRootsOfRandomQuadraticsStayInside) {
  // (a0 + y^2) x^2 + (b0 + b1 y) x + c = 0 through a planted (x0, y0), with c enclosing the
  // exact value: the bound of x must contain x0 for every seed, and be finite.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int seed = 0; seed < 500; ++seed) {
    const double y0 = 2 * unit(random), x0 = 100 * unit(random) * std::fabs(unit(random));
    const double a0 = 0.01 + std::fabs(unit(random)), b0 = 5 * unit(random), b1 = 5 * unit(random);
    PolynomialSystem s;
    const int x = s.add_variable({"x", Interval::entire(), VariableRole::kOriginal});
    const int y = s.add_variable({"y", Interval(-2, 2), VariableRole::kOriginal});
    const Interval X(x0), Y(y0);
    const Interval c = -((Interval(a0) + sqr(Y)) * sqr(X) + (Interval(b0) + Interval(b1) * Y) * X);
    Polynomial p = (Polynomial(Interval(a0)) + var(y) * var(y)) * var(x) * var(x) +
                   (Polynomial(Interval(b0)) + Polynomial(Interval(b1)) * var(y)) * var(x) +
                   Polynomial(c);
    s.add_constraint({p, Relation::kEqual, 0});
    const auto domains = domains_bounded_by_constraints(s);
    ASSERT_TRUE(domains[x].is_bounded()) << "seed " << seed;
    EXPECT_TRUE(domains[x].contains(x0)) << "seed " << seed << ": " << domains[x].to_string();
    EXPECT_EQ(domains[y], Interval(-2, 2));
  }
}

TEST(DomainBounds, LinearAndInequalityAndHopelessCases) {
  PolynomialSystem s;
  const int x = s.add_variable({"x", Interval::entire(), VariableRole::kOriginal});
  const int y = s.add_variable({"y", Interval(1, 2), VariableRole::kOriginal});
  const int z = s.add_variable({"z", Interval::entire(), VariableRole::kOriginal});
  const int w = s.add_variable({"w", Interval::entire(), VariableRole::kOriginal});
  const int u = s.add_variable({"u", Interval(-1, 1), VariableRole::kOriginal});
  // y x = 3: x in [1.5, 3].
  s.add_constraint({var(y) * var(x) - Polynomial(Interval(3.0)), Relation::kEqual, 0});
  // z^2 - 4 <= 0: z in [-2, 2].
  s.add_constraint({var(z) * var(z) - Polynomial(Interval(4.0)), Relation::kLessEqual, 0});
  // u w = 0 with u in [-1, 1]: nothing bounds w; nor w^3 = u.
  s.add_constraint({var(u) * var(w), Relation::kEqual, 0});
  s.add_constraint({var(w) * var(w) * var(w) - var(u), Relation::kEqual, 0});
  const auto d = domains_bounded_by_constraints(s);
  EXPECT_TRUE(d[x].contains(Interval(1.5, 3)));
  EXPECT_LT(d[x].width(), 1.5 + 1e-9);
  EXPECT_TRUE(d[z].contains(Interval(-2, 2)));
  EXPECT_LT(d[z].width(), 4 + 1e-9);
  EXPECT_FALSE(d[w].is_bounded());
}

TEST(DomainBounds, ChainsThroughVariablesBoundedInTurn) {
  // x has no domain but y bounds it; z is bounded through x once x is.
  PolynomialSystem s;
  const int z = s.add_variable({"z", Interval::entire(), VariableRole::kOriginal});
  const int x = s.add_variable({"x", Interval::entire(), VariableRole::kOriginal});
  const int y = s.add_variable({"y", Interval(0, 1), VariableRole::kOriginal});
  s.add_constraint({var(x) * var(x) - var(y), Relation::kEqual, 0});  // x in [-1, 1]
  s.add_constraint(
      {(Polynomial(Interval(2.0)) + var(x) * var(x)) * var(z) - Polynomial(Interval(1.0)),
       Relation::kEqual, 0});  // z = 1 / (2 + x^2) in [1/3, 1/2]
  const auto d = domains_bounded_by_constraints(s);
  EXPECT_TRUE(d[x].contains(Interval(-1, 1)));
  EXPECT_TRUE(d[z].is_bounded());
  EXPECT_TRUE(d[z].contains(Interval(1.0 / 3 + 1e-9, 0.5)));
  // The normal form carries the bounds (its auxiliaries' domains are computed from them).
  const NormalForm form = to_normal_form(s);
  EXPECT_TRUE(form.system.variable(z).domain.is_bounded());
  EXPECT_TRUE(form.system.variable(x).domain.is_bounded());
}

TEST(DomainBounds, LongChainsStopAfterAFewRounds) {
  // y_k = y_{k+1} + 1, only the last bounded: each round bounds one more (variables are taken
  // in index order), so after the 50 rounds the far end is still unbounded, and the solver
  // will name it; thousands of variables take no time.
  PolynomialSystem s;
  const int n = 3000;
  for (int k = 0; k < n; ++k)
    s.add_variable({"y" + std::to_string(k), k + 1 == n ? Interval(0, 1) : Interval::entire(),
                    VariableRole::kOriginal});
  for (int k = 0; k + 1 < n; ++k)
    s.add_constraint({var(k) - var(k + 1) - Polynomial(Interval(1.0)), Relation::kEqual, 0});
  const auto d = domains_bounded_by_constraints(s);
  EXPECT_TRUE(d[n - 2].contains(Interval(1, 2)));
  EXPECT_TRUE(d[n - 50].is_bounded());
  EXPECT_FALSE(d[0].is_bounded());
}

}  // namespace
}  // namespace allgrasp
