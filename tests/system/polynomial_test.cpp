#include "allgrasp/system/Polynomial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include "system_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;
using test::same_polynomial;

Polynomial x() { return Polynomial::variable(0); }
Polynomial y() { return Polynomial::variable(1); }
Polynomial z() { return Polynomial::variable(2); }

Monomial mono(std::vector<Monomial::Factor> f) { return Monomial(std::move(f)); }

// The coefficient of `m` in `p`, or an empty interval when the term is absent.
Interval coefficient(const Polynomial& p, const Monomial& m) {
  const auto it = p.terms().find(m);
  return it == p.terms().end() ? Interval::empty() : it->second;
}

TEST(Monomial, ConstructorSortsMergesAndDropsZeroExponents) {
  const Monomial m = mono({{2, 1}, {0, 3}, {2, 2}, {1, 0}});
  ASSERT_EQ(m.factors().size(), 2u);
  EXPECT_EQ(m.factors()[0], (Monomial::Factor{0, 3}));
  EXPECT_EQ(m.factors()[1], (Monomial::Factor{2, 3}));
  EXPECT_EQ(m.degree(), 6);
  EXPECT_EQ(m.exponent_of(0), 3);
  EXPECT_EQ(m.exponent_of(1), 0);
  EXPECT_EQ(m.exponent_of(2), 3);
  EXPECT_FALSE(m.is_constant());
  EXPECT_TRUE(Monomial().is_constant());
  EXPECT_EQ(Monomial().degree(), 0);
  EXPECT_TRUE(mono({{4, 0}}).is_constant());
}

TEST(Monomial, ProductAddsExponents) {
  const Monomial a = mono({{0, 2}, {3, 1}});
  const Monomial b = mono({{1, 1}, {3, 4}});
  const Monomial ab = a * b;
  EXPECT_EQ(ab, mono({{0, 2}, {1, 1}, {3, 5}}));
  EXPECT_EQ(ab.degree(), 8);
  EXPECT_EQ(a * Monomial(), a);
  EXPECT_EQ(Monomial::variable(1, 3), mono({{1, 3}}));
}

TEST(Monomial, EvaluateUsesPowersNotRepeatedProducts) {
  // x^2 over [-1, 2] is [0, 4] (x*x would give [-2, 4]).
  const Box box(std::vector<Interval>{Interval(-1.0, 2.0), Interval(-3.0, -2.0)});
  EXPECT_EQ(Monomial::variable(0, 2).evaluate(box), Interval(0.0, 4.0));
  EXPECT_EQ(Monomial::variable(1, 3).evaluate(box), Interval(-27.0, -8.0));
  EXPECT_EQ(mono({{0, 1}, {1, 1}}).evaluate(box), Interval(-6.0, 3.0));
  EXPECT_EQ(Monomial().evaluate(box), Interval(1.0));
  EXPECT_EQ(mono({{0, 3}, {1, 2}}).evaluate(std::vector<double>{2.0, -3.0}), Interval(72.0));
}

TEST(Polynomial, ConstructionAndConstants) {
  EXPECT_TRUE(Polynomial().is_zero());
  EXPECT_TRUE(Polynomial(Interval(0.0)).is_zero());
  EXPECT_TRUE(Polynomial(Interval(0.0)).is_constant());
  const Polynomial c(Interval(2.0, 3.0));
  EXPECT_FALSE(c.is_zero());
  EXPECT_TRUE(c.is_constant());
  EXPECT_EQ(c.constant(), Interval(2.0, 3.0));
  EXPECT_EQ(c.degree(), 0);
  // An interval around zero is not the zero polynomial.
  EXPECT_FALSE(Polynomial(Interval(-1.0, 1.0)).is_zero());
  EXPECT_FALSE(x().is_constant());
  EXPECT_EQ(x().constant(), Interval(0.0));
  EXPECT_EQ((x() + Polynomial(Interval(5.0))).constant(), Interval(5.0));
  EXPECT_TRUE(Polynomial::term(Interval(0.0), Monomial::variable(0)).is_zero());
  const Polynomial t = Polynomial::term(Interval(-2.5), mono({{1, 2}}));
  EXPECT_EQ(t.size(), 1u);
  EXPECT_EQ(coefficient(t, mono({{1, 2}})), Interval(-2.5));
}

TEST(Polynomial, SumAndDifference) {
  const Polynomial p = Polynomial(Interval(2.0)) * x() + y() - Polynomial(Interval(1.0));
  EXPECT_EQ(p.size(), 3u);
  EXPECT_EQ(coefficient(p, Monomial::variable(0)), Interval(2.0));
  EXPECT_EQ(coefficient(p, Monomial::variable(1)), Interval(1.0));
  EXPECT_EQ(p.constant(), Interval(-1.0));
  const Polynomial q = p - x();
  EXPECT_EQ(coefficient(q, Monomial::variable(0)), Interval(1.0));
  const Polynomial n = -p;
  EXPECT_EQ(coefficient(n, Monomial::variable(0)), Interval(-2.0));
  EXPECT_EQ(coefficient(n, Monomial::variable(1)), Interval(-1.0));
  EXPECT_EQ(n.constant(), Interval(1.0));
  Polynomial r = x();
  r += y();
  r -= x();
  EXPECT_EQ(r.size(), 1u);
  EXPECT_EQ(coefficient(r, Monomial::variable(1)), Interval(1.0));
}

TEST(Polynomial, ExactCancellationRemovesTerms) {
  const Polynomial p = (x() + y()) * (x() - y());  // x^2 - y^2, the xy terms cancel
  EXPECT_EQ(p.size(), 2u);
  EXPECT_EQ(coefficient(p, mono({{0, 2}})), Interval(1.0));
  EXPECT_EQ(coefficient(p, mono({{1, 2}})), Interval(-1.0));
  EXPECT_TRUE(coefficient(p, mono({{0, 1}, {1, 1}})).is_empty());
  EXPECT_EQ(p.degree(), 2);
  const Polynomial q = (x() + Polynomial(Interval(1.0))) * (x() - Polynomial(Interval(1.0)));
  EXPECT_EQ(q.size(), 2u);
  EXPECT_TRUE(coefficient(q, Monomial::variable(0)).is_empty());
  EXPECT_TRUE((q - q).is_zero());
  Rng rng(11);
  for (int k = 0; k < 50; ++k) {
    // Point coefficients only (integers, so that repeated monomials add exactly): p - p then
    // vanishes exactly.
    Polynomial r;
    for (int t = 0; t < 6; ++t)
      r.add_term(Interval(test::uniform_int(rng, -9, 9)),
                 test::random_monomial(rng, 3, test::uniform_int(rng, 0, 4)));
    for (const auto& [m, c] : r.terms()) ASSERT_TRUE(c.is_point());
    EXPECT_TRUE((r - r).is_zero());
    EXPECT_TRUE((r + (-r)).is_zero());
  }
}

TEST(Polynomial, IntervalCoefficientsDoNotCancelToZero) {
  // [0.1] - [0.1] contains 0 but is not known to be 0: the term stays.
  const Interval tenth(std::nextafter(0.1, 0.0), 0.1);
  const Polynomial p = Polynomial::term(tenth, Monomial::variable(0));
  const Polynomial d = p - p;
  ASSERT_EQ(d.size(), 1u);
  const Interval c = coefficient(d, Monomial::variable(0));
  EXPECT_TRUE(c.contains(0.0));
  EXPECT_GT(c.width(), 0.0);
}

TEST(Polynomial, ProductsAndPowers) {
  const Polynomial one(Interval(1.0));
  const Polynomial s = x() + y();
  // Binomial coefficients of (x + y)^5.
  const Polynomial p5 = s.pow(5);
  EXPECT_EQ(p5.size(), 6u);
  EXPECT_EQ(p5.degree(), 5);
  const int binomial[] = {1, 5, 10, 10, 5, 1};
  for (int k = 0; k <= 5; ++k)
    EXPECT_EQ(coefficient(p5, mono({{0, 5 - k}, {1, k}})), Interval(binomial[k])) << k;
  EXPECT_TRUE(same_polynomial(s.pow(0), one));
  EXPECT_TRUE(same_polynomial(s.pow(1), s));
  EXPECT_TRUE(same_polynomial(s.pow(7), s * s * s * s * s * s * s));
  EXPECT_TRUE(same_polynomial(Polynomial().pow(0), one));
  EXPECT_TRUE(Polynomial().pow(3).is_zero());
  // (x - 1)^3 = x^3 - 3 x^2 + 3 x - 1
  const Polynomial c = (x() - one).pow(3);
  EXPECT_EQ(c.size(), 4u);
  EXPECT_EQ(coefficient(c, mono({{0, 3}})), Interval(1.0));
  EXPECT_EQ(coefficient(c, mono({{0, 2}})), Interval(-3.0));
  EXPECT_EQ(coefficient(c, mono({{0, 1}})), Interval(3.0));
  EXPECT_EQ(c.constant(), Interval(-1.0));
  // (x + y + z)^4 has C(6, 2) = 15 terms, coefficients summing to 3^4.
  const Polynomial t = (x() + y() + z()).pow(4);
  EXPECT_EQ(t.size(), 15u);
  double sum = 0;
  for (const auto& [m, coef] : t.terms()) {
    EXPECT_EQ(m.degree(), 4);
    EXPECT_TRUE(coef.is_point());
    sum += coef.lo();
  }
  EXPECT_EQ(sum, 81.0);
  Polynomial m = x();
  m *= y();
  EXPECT_TRUE(same_polynomial(m, Polynomial::term(Interval(1.0), mono({{0, 1}, {1, 1}}))));
  // Multiplying by zero or one.
  EXPECT_TRUE((s * Polynomial()).is_zero());
  EXPECT_TRUE(same_polynomial(s * one, s));
}

TEST(Polynomial, ProductCoefficientsEncloseRealProducts) {
  // [0.1] * [0.1]: the coefficient must contain 1/100 (so be wider than the point 0.01).
  const Interval tenth(std::nextafter(0.1, 0.0), 0.1);
  const Polynomial p = Polynomial::term(tenth, Monomial::variable(0));
  const Interval c = coefficient(p * p, mono({{0, 2}}));
  EXPECT_LE(c.lo(), tenth.lo() * tenth.lo());
  EXPECT_GE(c.hi(), tenth.hi() * tenth.hi());
  EXPECT_LT(c.lo(), 0.01);  // 1/100 lies below the double 0.01
  EXPECT_GT(c.hi(), c.lo());
}

TEST(Polynomial, ProductByOneKeepsCoefficientsExact) {
  // Coefficient times variable, the reader's way of building a term: no widening, even for
  // magnitudes where interval products cannot tell exact results (below 2^-969).
  for (const double c : {7.25e-300, -2.4e-310, 4.9e-324, 0.1, -1e300}) {
    const Interval k(c, std::nextafter(c, 1e308));
    const Polynomial t = Polynomial(k) * x() * y();
    EXPECT_EQ(coefficient(t, mono({{0, 1}, {1, 1}})), k) << c;
    EXPECT_EQ(coefficient(x() * Polynomial(k), Monomial::variable(0)), k) << c;
    EXPECT_EQ(coefficient(Polynomial::term(k, Monomial::variable(0)).pow(1), Monomial::variable(0)),
              k);
  }
}

TEST(Polynomial, DegreeAndVariables) {
  EXPECT_EQ(Polynomial().degree(), 0);
  EXPECT_TRUE(Polynomial().variables().empty());
  EXPECT_TRUE(Polynomial(Interval(3.0)).variables().empty());
  const Polynomial p = Polynomial::term(Interval(1.0), mono({{3, 2}, {7, 3}})) +
                       Polynomial::term(Interval(2.0), mono({{1, 1}})) +
                       Polynomial::term(Interval(-1.0), mono({{7, 1}, {1, 2}})) +
                       Polynomial(Interval(4.0));
  EXPECT_EQ(p.degree(), 5);
  EXPECT_EQ(p.variables(), (std::vector<int>{1, 3, 7}));
  // A cancelled variable no longer occurs.
  const Polynomial q = x() + y() - x();
  EXPECT_EQ(q.variables(), (std::vector<int>{1}));
  EXPECT_EQ(q.degree(), 1);
  Rng rng(5);
  for (int k = 0; k < 100; ++k) {
    const Polynomial r = test::random_polynomial(rng, 5, 6, 6);
    int degree = 0;
    std::set<int> vars;
    for (const auto& [m, c] : r.terms()) {
      degree = std::max(degree, m.degree());
      for (const auto& f : m.factors()) vars.insert(f.first);
    }
    EXPECT_EQ(r.degree(), degree);
    EXPECT_EQ(r.variables(), std::vector<int>(vars.begin(), vars.end()));
  }
}

// Exact evaluation where every intermediate is an integer well inside 2^53.
std::int64_t exact_value(const std::map<std::vector<int>, std::int64_t>& terms,
                         const std::vector<std::int64_t>& x) {
  std::int64_t sum = 0;
  for (const auto& [exponents, c] : terms) {
    std::int64_t v = c;
    for (std::size_t i = 0; i < exponents.size(); ++i)
      for (int e = 0; e < exponents[i]; ++e) v *= x[i];
    sum += v;
  }
  return sum;
}

TEST(Polynomial, EvaluationAtIntegerPointsIsExact) {
  Rng rng(2024);
  for (int trial = 0; trial < 200; ++trial) {
    std::map<std::vector<int>, std::int64_t> terms;
    Polynomial p;
    for (int t = 0; t < 6; ++t) {
      std::vector<int> exponents(3);
      std::vector<Monomial::Factor> factors;
      for (int i = 0; i < 3; ++i) {
        exponents[i] = test::uniform_int(rng, 0, 3);
        factors.emplace_back(i, exponents[i]);
      }
      const int c = test::uniform_int(rng, -20, 20);
      terms[exponents] += c;
      p.add_term(Interval(c), Monomial(factors));
    }
    const std::vector<std::int64_t> xi = {test::uniform_int(rng, -9, 9),
                                          test::uniform_int(rng, -9, 9),
                                          test::uniform_int(rng, -9, 9)};
    const std::vector<double> xd(xi.begin(), xi.end());
    const Interval value = p.evaluate(xd);
    const double exact = static_cast<double>(exact_value(terms, xi));
    EXPECT_TRUE(value.is_point()) << value;
    EXPECT_EQ(value.lo(), exact);
    // The point box gives the same.
    EXPECT_EQ(p.evaluate(Box(std::vector<Interval>(xd.begin(), xd.end()))), value);
  }
}

TEST(Polynomial, BoxEvaluationContainsPointEvaluations) {
  Rng rng(42);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = test::uniform_int(rng, 1, 4);
    const Polynomial p = test::random_polynomial(rng, n, test::uniform_int(rng, 1, 8), 6);
    const Box box = test::random_box(rng, n);
    const Interval over_box = p.evaluate(box);
    ASSERT_FALSE(over_box.is_empty());
    for (int k = 0; k < 20; ++k) {
      const std::vector<double> point = test::random_point(rng, box);
      ASSERT_TRUE(box.contains(point));
      const Interval at_point = p.evaluate(point);
      ASSERT_FALSE(at_point.is_empty());
      EXPECT_TRUE(over_box.contains(at_point))
          << p.to_string([](int i) { return "x" + std::to_string(i); }) << " over " << box << ": "
          << over_box << " vs " << at_point;
      // The point evaluation is tight: a few ulps relative to the sum of term magnitudes.
      double scale = 0;
      for (const auto& [m, c] : p.terms()) scale += c.magnitude() * m.evaluate(point).magnitude();
      EXPECT_LE(at_point.width(), 1e-13 * scale + 1e-300) << at_point;
      // And it brackets the plain floating-point evaluation up to rounding.
      double plain = 0;
      for (const auto& [m, c] : p.terms()) {
        double v = c.mid();
        for (const auto& [var, e] : m.factors()) v *= std::pow(point[var], e);
        plain += v;
      }
      EXPECT_NEAR(at_point.mid(), plain, 1e-12 * scale + 1e-300);
    }
  }
}

TEST(Polynomial, BoxEvaluationOfIntervalCoefficients) {
  // [1, 2] x + [-1, 1] over x in [1, 3]: [1 - 1, 6 + 1].
  const Polynomial p =
      Polynomial::term(Interval(1.0, 2.0), Monomial::variable(0)) + Polynomial(Interval(-1.0, 1.0));
  EXPECT_EQ(p.evaluate(Box(std::vector<Interval>{Interval(1.0, 3.0)})), Interval(0.0, 7.0));
  EXPECT_EQ(p.evaluate(std::vector<double>{2.0}), Interval(1.0, 5.0));
  EXPECT_EQ(Polynomial().evaluate(std::vector<double>{2.0}), Interval(0.0));
  // Unbounded domains give unbounded enclosures.
  const Interval e = (x() * x()).evaluate(Box(std::vector<Interval>{Interval::entire()}));
  EXPECT_TRUE(e.contains(Interval(0.0, 1e300)));
}

TEST(Polynomial, ToStringNamesTermsAndSigns) {
  const auto name = [](int i) { return std::string(1, static_cast<char>('x' + i)); };
  EXPECT_EQ(Polynomial().to_string(name), "0");
  const Polynomial p = Polynomial::term(Interval(2.0), mono({{0, 2}})) -
                       Polynomial::term(Interval(0.5), mono({{0, 1}, {1, 1}})) +
                       Polynomial(Interval(1.0));
  const std::string s = p.to_string(name);
  EXPECT_NE(s.find("2*x^2"), std::string::npos) << s;
  EXPECT_NE(s.find("- 0.5*x*y"), std::string::npos) << s;
  EXPECT_NE(s.find('1'), std::string::npos) << s;
  EXPECT_EQ((x() - y()).to_string(name), "x - y");
  EXPECT_EQ((-x()).to_string(name), "-x");
  const std::string i = Polynomial::term(Interval(1.0, 2.0), Monomial::variable(1)).to_string(name);
  EXPECT_EQ(i, "[1, 2]*y");
}

}  // namespace
}  // namespace allgrasp
