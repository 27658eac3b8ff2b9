// Interval + - * / sqr pow against MPFR: point intervals must be the correctly rounded bounds,
// interval operands must enclose the exact result for every sampled member, and the empty
// set and unbounded intervals follow the set semantics.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "allgrasp/interval/Interval.hpp"
#include "test_support.hpp"

namespace allgrasp::test {
namespace {

constexpr int kPointSamples = 200000;
constexpr int kIntervalSamples = 40000;
constexpr int kMembersPerSample = 5;

// ---------------------------------------------------------------------------------------------
// Point operands: the result is the pair of directed roundings of the exact result.

template <typename Op, typename Exact, typename Tight>
void check_points(const char* name, std::uint64_t seed, Op op, Exact exact_of, Tight tight) {
  Sampler sampler(seed);
  Failures unsound, loose;
  int tight_count = 0;
  for (int i = 0; i < kPointSamples; ++i) {
    const auto [a, b] = sampler.pair();
    if (name[0] == '/' && b == 0) continue;
    const Interval r = op(Interval(a), Interval(b));
    const Rounded e = exact_of(a, b);
    unsound.check(encloses(r, e), [&] {
      return hex(a) + " " + name + " " + hex(b) + " = " + hex(r) + ", exact in " + hex(e);
    });
    if (tight(a, b, e)) {
      ++tight_count;
      loose.check(equals(r, e), [&] {
        return hex(a) + " " + name + " " + hex(b) + " = " + hex(r) + ", should be " + hex(e);
      });
    }
  }
  EXPECT_EQ(unsound.count(), 0) << "unsound " << unsound.report();
  EXPECT_EQ(loose.count(), 0) << "not tight " << loose.report();
  EXPECT_GT(tight_count, kPointSamples / 2);  // the tightness check is not vacuous
}

bool above_floor(double v) { return v == 0 || std::fabs(v) >= kTightFloor; }

TEST(IntervalPoints, SumIsCorrectlyRounded) {
  // TwoSum is exact everywhere, even in gradual underflow and at overflow.
  check_points(
      "+", 101, [](Interval x, Interval y) { return x + y; }, exact_add,
      [](double, double, const Rounded&) { return true; });
}

TEST(IntervalPoints, DifferenceIsCorrectlyRounded) {
  check_points(
      "-", 102, [](Interval x, Interval y) { return x - y; }, exact_sub,
      [](double, double, const Rounded&) { return true; });
}

TEST(IntervalPoints, ProductIsCorrectlyRoundedAboveTheUnderflowRange) {
  check_points(
      "*", 103, [](Interval x, Interval y) { return x * y; }, exact_mul,
      [](double, double, const Rounded& e) { return above_floor(e.down) && above_floor(e.up); });
}

TEST(IntervalPoints, QuotientIsCorrectlyRoundedAboveTheUnderflowRange) {
  // The FMA remainder a - q b is exact only when the numerator a is not tiny either.
  check_points(
      "/", 104, [](Interval x, Interval y) { return x / y; }, exact_div,
      [](double a, double, const Rounded& e) {
        return above_floor(a) && above_floor(e.down) && above_floor(e.up);
      });
}

TEST(IntervalPoints, SquareIsCorrectlyRoundedAboveTheUnderflowRange) {
  check_points(
      "sqr", 105, [](Interval x, Interval) { return sqr(x); },
      [](double a, double) { return exact_mul(a, a); },
      [](double, double, const Rounded& e) { return above_floor(e.down) && above_floor(e.up); });
}

TEST(IntervalPoints, PowersAreWithinAFewUlps) {
  Sampler sampler(106);
  Failures unsound, loose;
  for (int n = -3; n <= 7; ++n) {
    for (int i = 0; i < kPointSamples / 20; ++i) {
      const double a = sampler.any();
      if (n < 0 && a == 0) continue;
      const Interval r = pow(Interval(a), n);
      const Rounded e = exact_pow(a, n);
      unsound.check(encloses(r, e), [&] {
        return "pow(" + hex(a) + ", " + std::to_string(n) + ") = " + hex(r) + ", exact in " +
               hex(e);
      });
      // Repeated directed products lose at most about one ulp each.
      const int slack = 2 * std::abs(n) + 2;
      const double m = std::fabs(e.down);
      if (m >= 0x1p-900 && m <= 0x1p900) {
        loose.check(r.lo() >= step(e.down, -slack) && r.hi() <= step(e.up, slack), [&] {
          return "pow(" + hex(a) + ", " + std::to_string(n) + ") = " + hex(r) + ", exact in " +
                 hex(e);
        });
      }
    }
  }
  EXPECT_EQ(unsound.count(), 0) << "unsound " << unsound.report();
  EXPECT_EQ(loose.count(), 0) << "too wide " << loose.report();
  EXPECT_EQ(pow(Interval(3.0), 3), Interval(27.0));
  EXPECT_EQ(pow(Interval(-2.0), 5), Interval(-32.0));
  EXPECT_EQ(pow(Interval(2.0), -2), Interval(0.25));
  EXPECT_EQ(pow(Interval(7.0), 0), Interval(1.0));
  EXPECT_EQ(pow(Interval(0.0, 0.0), 0), Interval(1.0));
}

// ---------------------------------------------------------------------------------------------
// Interval operands (bounded, half-lines, entire): every real member's image is enclosed.

template <typename Op, typename Exact>
void check_members(const char* name, std::uint64_t seed, Op op, Exact exact_of,
                   bool skip_zero_divisor = false) {
  Sampler sampler(seed);
  Failures failures;
  for (int i = 0; i < kIntervalSamples; ++i) {
    const Interval x = sampler.interval(), y = sampler.interval();
    const Interval r = op(x, y);
    for (int j = 0; j < kMembersPerSample; ++j) {
      const double a = sampler.member(x), b = sampler.member(y);
      if (skip_zero_divisor && b == 0) continue;
      const Rounded e = exact_of(a, b);
      failures.check(encloses(r, e), [&] {
        return hex(x) + " " + name + " " + hex(y) + " = " + hex(r) + " misses " + hex(a) + " " +
               name + " " + hex(b) + " in " + hex(e);
      });
    }
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
}

TEST(IntervalMembers, SumEnclosesEveryMemberSum) {
  check_members(
      "+", 201, [](Interval x, Interval y) { return x + y; }, exact_add);
}
TEST(IntervalMembers, DifferenceEnclosesEveryMemberDifference) {
  check_members(
      "-", 202, [](Interval x, Interval y) { return x - y; }, exact_sub);
}
TEST(IntervalMembers, ProductEnclosesEveryMemberProduct) {
  check_members(
      "*", 203, [](Interval x, Interval y) { return x * y; }, exact_mul);
}
TEST(IntervalMembers, QuotientEnclosesEveryMemberQuotient) {
  check_members(
      "/", 204, [](Interval x, Interval y) { return x / y; }, exact_div, true);
}
TEST(IntervalMembers, CompoundAssignmentsMatchTheOperators) {
  Sampler sampler(205);
  for (int i = 0; i < 2000; ++i) {
    const Interval x = sampler.interval(), y = sampler.interval();
    Interval a = x, s = x, m = x, d = x;
    a += y;
    s -= y;
    m *= y;
    d /= y;
    EXPECT_EQ(a, x + y);
    EXPECT_EQ(s, x - y);
    EXPECT_EQ(m, x * y);
    EXPECT_EQ(d, x / y);
  }
}
TEST(IntervalMembers, NegationEnclosesEveryNegatedMember) {
  Sampler sampler(206);
  for (int i = 0; i < 20000; ++i) {
    const Interval x = sampler.interval();
    const Interval r = -x;
    const double a = sampler.member(x);
    ASSERT_TRUE(r.contains(-a)) << hex(x) << " " << hex(a);
    ASSERT_EQ(r.lo(), -x.hi());
    ASSERT_EQ(r.hi(), -x.lo());
  }
}
TEST(IntervalMembers, SquareEnclosesEveryMemberSquare) {
  check_members(
      "sqr", 207, [](Interval x, Interval) { return sqr(x); },
      [](double a, double) { return exact_mul(a, a); });
}
TEST(IntervalMembers, PowersEncloseEveryMemberPower) {
  for (int n = -3; n <= 7; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    Sampler sampler(300 + n);
    Failures failures;
    for (int i = 0; i < kIntervalSamples / 8; ++i) {
      const Interval x = sampler.interval();
      const Interval r = pow(x, n);
      for (int j = 0; j < kMembersPerSample; ++j) {
        const double a = sampler.member(x);
        if (n < 0 && a == 0) continue;
        const Rounded e = exact_pow(a, n);
        failures.check(encloses(r, e), [&] {
          return "pow(" + hex(x) + ") = " + hex(r) + " misses pow(" + hex(a) + ") in " + hex(e);
        });
      }
    }
    EXPECT_EQ(failures.count(), 0) << failures.report();
  }
}

// ---------------------------------------------------------------------------------------------
// Interval operands, tightness: the bounds are the correctly rounded extreme corner values.

TEST(IntervalBounds, SumsAndDifferencesAreTheRoundedEndpointSums) {
  Sampler sampler(401);
  Failures failures;
  for (int i = 0; i < kIntervalSamples; ++i) {
    const Interval x = sampler.interval(), y = sampler.interval();
    const Interval s = x + y, d = x - y;
    const double s_lo = x.lo() == -kInf || y.lo() == -kInf ? -kInf : exact_add(x.lo(), y.lo()).down;
    const double s_hi = x.hi() == kInf || y.hi() == kInf ? kInf : exact_add(x.hi(), y.hi()).up;
    const double d_lo = x.lo() == -kInf || y.hi() == kInf ? -kInf : exact_sub(x.lo(), y.hi()).down;
    const double d_hi = x.hi() == kInf || y.lo() == -kInf ? kInf : exact_sub(x.hi(), y.lo()).up;
    failures.check(s.lo() == s_lo && s.hi() == s_hi, [&] {
      return hex(x) + " + " + hex(y) + " = " + hex(s) + ", expected " + hex(Interval(s_lo, s_hi));
    });
    failures.check(d.lo() == d_lo && d.hi() == d_hi, [&] {
      return hex(x) + " - " + hex(y) + " = " + hex(d) + ", expected " + hex(Interval(d_lo, d_hi));
    });
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
}

TEST(IntervalBounds, ProductsAreTheRoundedExtremeCornerProducts) {
  // For bounded operands the product is [min of the corners rounded down, max rounded up];
  // this pins the choice among the nine sign cases.
  Sampler sampler(402);
  Failures failures;
  int checked = 0;
  for (int i = 0; i < kIntervalSamples; ++i) {
    const Interval x = sampler.bounded(), y = sampler.bounded();
    const Interval r = x * y;
    double lo = kInf, hi = -kInf;
    bool tight = true;
    for (double a : {x.lo(), x.hi()}) {
      for (double b : {y.lo(), y.hi()}) {
        const Rounded e = exact_mul(a, b);
        lo = std::min(lo, e.down);
        hi = std::max(hi, e.up);
        tight = tight && above_floor(e.down) && above_floor(e.up);
      }
    }
    failures.check(r.lo() <= lo && hi <= r.hi(), [&] {
      return hex(x) + " * " + hex(y) + " = " + hex(r) + " misses a corner " + hex(Rounded{lo, hi});
    });
    if (!tight) continue;
    ++checked;
    failures.check(r.lo() == lo && r.hi() == hi, [&] {
      return hex(x) + " * " + hex(y) + " = " + hex(r) + ", expected " + hex(Rounded{lo, hi});
    });
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_GT(checked, kIntervalSamples / 2);
}

TEST(IntervalBounds, QuotientsByZeroFreeDivisorsAreTheRoundedExtremeCornerQuotients) {
  Sampler sampler(403);
  Failures failures;
  int checked = 0;
  for (int i = 0; i < kIntervalSamples; ++i) {
    const Interval x = sampler.bounded(), y = sampler.bounded();
    if (y.contains(0.0)) continue;
    const Interval r = x / y;
    double lo = kInf, hi = -kInf;
    bool tight = true;
    for (double a : {x.lo(), x.hi()}) {
      for (double b : {y.lo(), y.hi()}) {
        const Rounded e = exact_div(a, b);
        lo = std::min(lo, e.down);
        hi = std::max(hi, e.up);
        tight = tight && above_floor(a) && above_floor(e.down) && above_floor(e.up);
      }
    }
    failures.check(r.lo() <= lo && hi <= r.hi(), [&] {
      return hex(x) + " / " + hex(y) + " = " + hex(r) + " misses a corner " + hex(Rounded{lo, hi});
    });
    if (!tight) continue;
    ++checked;
    failures.check(r.lo() == lo && r.hi() == hi, [&] {
      return hex(x) + " / " + hex(y) + " = " + hex(r) + ", expected " + hex(Rounded{lo, hi});
    });
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_GT(checked, kIntervalSamples / 8);
}

TEST(IntervalBounds, QuotientsByDivisorsWithAZeroBoundAreHalfLines) {
  // x / [0, d] for x > 0 is [x.lo / d, +oo]; the finite bound stays correctly rounded.
  Sampler sampler(404);
  for (int i = 0; i < 5000; ++i) {
    const double a = std::fabs(sampler.uniform(1e-3, 1e3)), b = a * sampler.uniform(1.0, 4.0);
    const double d = sampler.uniform(1e-3, 1e3);
    const Interval pos = Interval(a, b) / Interval(0.0, d);
    ASSERT_EQ(pos.lo(), exact_div(a, d).down) << a << " " << b << " " << d;
    ASSERT_EQ(pos.hi(), kInf);
    const Interval neg = Interval(a, b) / Interval(-d, 0.0);
    ASSERT_EQ(neg.lo(), -kInf);
    ASSERT_EQ(neg.hi(), exact_div(a, -d).up);
    const Interval neg_x = Interval(-b, -a) / Interval(0.0, d);
    ASSERT_EQ(neg_x.lo(), -kInf);
    ASSERT_EQ(neg_x.hi(), exact_div(-a, d).up);
  }
}

// ---------------------------------------------------------------------------------------------
// Empty and unbounded intervals.

const std::array<Interval, 10> kShapes = {
    Interval::entire(),  Interval(0.0),        Interval(1.0, 2.0),  Interval(-2.0, -1.0),
    Interval(-1.0, 1.0), Interval(-kInf, 0.0), Interval(0.0, kInf), Interval(-kInf, -3.0),
    Interval(5.0, kInf), Interval(-kMax, kMax)};

TEST(IntervalSemantics, InvalidBoundsGiveTheEmptySet) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(Interval(2.0, 1.0).is_empty());
  EXPECT_TRUE(Interval(nan, 1.0).is_empty());
  EXPECT_TRUE(Interval(1.0, nan).is_empty());
  EXPECT_TRUE(Interval(kInf, kInf).is_empty());
  EXPECT_TRUE(Interval(-kInf, -kInf).is_empty());
  EXPECT_TRUE(Interval(kInf).is_empty());
  EXPECT_TRUE(Interval(nan).is_empty());
  EXPECT_TRUE(Interval::empty().is_empty());
  EXPECT_FALSE(Interval::empty().is_unbounded());
  EXPECT_FALSE(Interval(1.0, 1.0).is_empty());
  EXPECT_TRUE(Interval(1.0, 1.0).is_point());
  EXPECT_EQ(Interval(-kInf, kInf), Interval::entire());
  EXPECT_TRUE(Interval::entire().is_unbounded());
  EXPECT_FALSE(Interval(-kMax, kMax).is_unbounded());
  EXPECT_EQ(Interval::empty(), Interval(3.0, -3.0));
  EXPECT_NE(Interval::empty(), Interval(0.0));
  EXPECT_EQ(Interval().lo(), 0.0);
  EXPECT_EQ(Interval().hi(), 0.0);
}

TEST(IntervalSemantics, EmptyPropagatesThroughEveryOperation) {
  const Interval e = Interval::empty();
  for (const Interval& x : kShapes) {
    SCOPED_TRACE(hex(x));
    EXPECT_TRUE((e + x).is_empty());
    EXPECT_TRUE((x + e).is_empty());
    EXPECT_TRUE((e - x).is_empty());
    EXPECT_TRUE((x - e).is_empty());
    EXPECT_TRUE((e * x).is_empty());
    EXPECT_TRUE((x * e).is_empty());
    EXPECT_TRUE((e / x).is_empty());
    EXPECT_TRUE((x / e).is_empty());
    EXPECT_TRUE(intersect(e, x).is_empty());
    EXPECT_TRUE(intersect(x, e).is_empty());
    EXPECT_EQ(hull(e, x), x);
    EXPECT_EQ(hull(x, e), x);
    EXPECT_TRUE(sqr_inverse(e, x).is_empty());
    EXPECT_TRUE(sqr_inverse(x, e).is_empty());
    for (int n = 1; n <= 7; ++n) {
      EXPECT_TRUE(pow_inverse(e, x, n).is_empty()) << n;
      EXPECT_TRUE(pow_inverse(x, e, n).is_empty()) << n;
    }
    for (const Interval& z : kShapes) {
      EXPECT_TRUE(mul_inverse(e, z, x).is_empty());
      EXPECT_TRUE(mul_inverse(x, e, z).is_empty());
      EXPECT_TRUE(mul_inverse(x, z, e).is_empty());
    }
    EXPECT_FALSE(e.intersects(x));
    EXPECT_FALSE(x.intersects(e));
    EXPECT_TRUE(x.contains(e));
    EXPECT_FALSE(e.contains(x));
  }
  EXPECT_TRUE((-e).is_empty());
  EXPECT_TRUE(sqr(e).is_empty());
  for (int n = -3; n <= 7; ++n) EXPECT_TRUE(pow(e, n).is_empty()) << n;
  EXPECT_TRUE(sqrt(e).is_empty());
  EXPECT_TRUE(abs(e).is_empty());
  EXPECT_TRUE(cos(e).is_empty());
  EXPECT_TRUE(sin(e).is_empty());
  EXPECT_EQ(e.width(), 0.0);
  EXPECT_TRUE(std::isnan(e.mid()));
  Interval x(1.0, 2.0);
  EXPECT_FALSE(x.intersect_with(e));
  EXPECT_TRUE(x.is_empty());
}

TEST(IntervalSemantics, ZeroTimesUnboundedIsZero) {
  EXPECT_EQ(Interval::entire() * Interval(0.0), Interval(0.0));
  EXPECT_EQ(Interval(0.0) * Interval::entire(), Interval(0.0));
  EXPECT_EQ(Interval(0.0) * Interval(1.0, kInf), Interval(0.0));
  EXPECT_EQ(Interval(-kInf, -1.0) * Interval(0.0), Interval(0.0));
  EXPECT_EQ(Interval(0.0, kInf) * Interval(0.0, kInf), Interval(0.0, kInf));
  EXPECT_EQ(Interval(-kInf, -1.0) * Interval(-kInf, -1.0), Interval(1.0, kInf));
  EXPECT_EQ(Interval(1.0, kInf) * Interval(-1.0, 1.0), Interval::entire());
  EXPECT_EQ(Interval(0.0, 1.0) * Interval(1.0, kInf), Interval(0.0, kInf));
  EXPECT_EQ(Interval(-kMax) * Interval(kMax), Interval(-kInf, -kMax));
}

TEST(IntervalSemantics, SumsWithUnboundedIntervals) {
  EXPECT_EQ(Interval::entire() + Interval(1.0), Interval::entire());
  EXPECT_EQ(Interval(1.0, kInf) - Interval(1.0, kInf), Interval::entire());
  EXPECT_EQ(Interval(1.0, 2.0) - Interval(-kInf, 0.0), Interval(1.0, kInf));
  EXPECT_EQ(Interval(-kInf, 2.0) + Interval(-kInf, 3.0), Interval(-kInf, 5.0));
  EXPECT_EQ(Interval(kMax) + Interval(kMax), Interval(kMax, kInf));
}

TEST(IntervalSemantics, DivisionByIntervalsContainingZero) {
  EXPECT_TRUE((Interval(1.0, 2.0) / Interval(0.0)).is_empty());
  EXPECT_TRUE((Interval(0.0) / Interval(0.0)).is_empty());
  EXPECT_TRUE((Interval::entire() / Interval(-0.0, 0.0)).is_empty());
  // {x / y : y in [-1, 1] without 0} = ]-oo, -1] u [1, +oo[, whose hull is the entire line.
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-1.0, 1.0), Interval::entire());
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(0.0, 1.0), Interval(1.0, kInf));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-0.0, 1.0), Interval(1.0, kInf));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-1.0, 0.0), Interval(-kInf, -1.0));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-1.0, -0.0), Interval(-kInf, -1.0));
  EXPECT_EQ(Interval(-2.0, -1.0) / Interval(0.0, 1.0), Interval(-kInf, -1.0));
  EXPECT_EQ(Interval(-2.0, -1.0) / Interval(-1.0, 0.0), Interval(1.0, kInf));
  EXPECT_EQ(Interval(0.0, 1.0) / Interval(0.0, 1.0), Interval(0.0, kInf));
  EXPECT_EQ(Interval(-1.0, 0.0) / Interval(0.0, 1.0), Interval(-kInf, 0.0));
  EXPECT_EQ(Interval(-1.0, 1.0) / Interval(0.0, 1.0), Interval::entire());
  EXPECT_EQ(Interval(-1.0, 1.0) / Interval(-1.0, 1.0), Interval::entire());
  EXPECT_EQ(Interval(0.0) / Interval(1.0, 2.0), Interval(0.0));
  EXPECT_EQ(Interval(0.0) / Interval(0.0, 2.0), Interval(0.0));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval::entire(), Interval::entire());
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(2.0, kInf), Interval(0.0, 1.0));
  EXPECT_EQ(Interval(1.0, kInf) / Interval(1.0, kInf), Interval(0.0, kInf));
  EXPECT_EQ(Interval(-kInf, -1.0) / Interval(-kInf, -2.0), Interval(0.0, kInf));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(kDenormMin, 1.0), Interval(1.0, kInf));
}

TEST(IntervalSemantics, PowersOfIntervalsContainingZero) {
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 2), Interval(0.0, 9.0));
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 4), Interval(0.0, 81.0));
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 3), Interval(-8.0, 27.0));
  EXPECT_EQ(pow(Interval(-3.0, -2.0), 3), Interval(-27.0, -8.0));
  EXPECT_EQ(pow(Interval(-3.0, -2.0), 2), Interval(4.0, 9.0));
  EXPECT_EQ(pow(Interval(-kInf, 2.0), 2), Interval(0.0, kInf));
  EXPECT_EQ(pow(Interval(-kInf, 2.0), 3), Interval(-kInf, 8.0));
  EXPECT_TRUE(pow(Interval(0.0), -1).is_empty());
  EXPECT_EQ(pow(Interval(0.0, 2.0), -1), Interval(0.5, kInf));
  EXPECT_EQ(pow(Interval(-2.0, -1.0), -1), Interval(-1.0, -0.5));
  EXPECT_EQ(pow(Interval(-2.0, -1.0), -2), Interval(0.25, 1.0));
  EXPECT_EQ(pow(Interval(-1.0, 2.0), -2), Interval(0.25, kInf));
  EXPECT_EQ(pow(Interval(-1.0, 2.0), -3), Interval::entire());
  EXPECT_EQ(sqr(Interval(-2.0, 3.0)), Interval(0.0, 9.0));
  EXPECT_EQ(sqr(Interval::entire()), Interval(0.0, kInf));
}

TEST(IntervalSemantics, WidthMidAndRadiusOfUnboundedIntervals) {
  for (const Interval& x : kShapes) {
    SCOPED_TRACE(hex(x));
    const double m = x.mid();
    EXPECT_TRUE(std::isfinite(m));
    EXPECT_TRUE(x.contains(m));
    if (x.is_unbounded()) {
      EXPECT_EQ(x.width(), kInf);
      EXPECT_EQ(x.radius(), kInf);
      // A member strictly inside, so that bisection makes progress.
      EXPECT_TRUE(m > x.lo() && m < x.hi());
    }
  }
  for (double h : {-kMax, -1e308, -1.0, -kDenormMin, 0.0, 1e-300, 7.0, kMax}) {
    const Interval left(-kInf, h), right(-h, kInf);
    EXPECT_TRUE(std::isfinite(left.mid()) && left.contains(left.mid())) << h;
    EXPECT_TRUE(std::isfinite(right.mid()) && right.contains(right.mid())) << h;
    if (h > -kMax) {
      EXPECT_LT(left.mid(), h);
      EXPECT_GT(right.mid(), -h);
    }
  }
  EXPECT_EQ(Interval::entire().mid(), 0.0);
  EXPECT_EQ(Interval(-kMax, kMax).width(), kInf);  // 2 DBL_MAX rounded up
  EXPECT_EQ(Interval(-kMax, kMax).mid(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// What round-to-nearest bounds get wrong.

struct Naive {
  double lo, hi;
};
Naive naive_add(Naive x, Naive y) { return {x.lo + y.lo, x.hi + y.hi}; }
Naive naive_mul(Naive x, Naive y) {
  const double p[] = {x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Naive naive_div(Naive x, Naive y) {  // y must not contain 0
  const double q[] = {x.lo / y.lo, x.lo / y.hi, x.hi / y.lo, x.hi / y.hi};
  return {*std::min_element(q, q + 4), *std::max_element(q, q + 4)};
}
bool naive_encloses(Naive r, const Rounded& e) { return r.lo <= e.down && e.up <= r.hi; }

TEST(NaiveRounding, RoundToNearestBoundsMissTheExactResult) {
  // 0.1 + 0.2 (the doubles): the exact sum 0.3000000000000000166... rounds to nearest upward,
  // so the naive interval lies entirely above it.
  const Rounded sum = exact_add(0.1, 0.2);
  ASSERT_LT(sum.down, sum.up);  // inexact
  const Naive naive_sum = naive_add({0.1, 0.1}, {0.2, 0.2});
  EXPECT_GT(naive_sum.lo, sum.down);
  EXPECT_FALSE(naive_encloses(naive_sum, sum));
  EXPECT_TRUE(encloses(Interval(0.1) + Interval(0.2), sum));

  // 0.1 * 3 rounds up as well.
  const Rounded product = exact_mul(0.1, 3.0);
  const Naive naive_product = naive_mul({0.1, 0.1}, {3.0, 3.0});
  EXPECT_FALSE(naive_encloses(naive_product, product));
  EXPECT_TRUE(encloses(Interval(0.1) * Interval(3.0), product));

  // 1 / 3 rounds down: the naive interval lies entirely below 1/3.
  const Rounded third = exact_div(1.0, 3.0);
  const Naive naive_third = naive_div({1.0, 1.0}, {3.0, 3.0});
  EXPECT_LT(naive_third.hi, third.up);
  EXPECT_FALSE(naive_encloses(naive_third, third));
  EXPECT_TRUE(encloses(Interval(1.0) / Interval(3.0), third));

  // Wide intervals too: the naive upper bound of [1, 2] / 3 is RN(2/3), below 2/3.
  const Naive wide = naive_div({1.0, 2.0}, {3.0, 3.0});
  const Rounded two_thirds = exact_div(2.0, 3.0);
  EXPECT_LT(wide.hi, two_thirds.up);
  EXPECT_FALSE(naive_encloses(wide, two_thirds));
  const Interval sound = Interval(1.0, 2.0) / Interval(3.0);
  EXPECT_TRUE(encloses(sound, third) && encloses(sound, two_thirds));
}

TEST(NaiveRounding, RoundToNearestBoundsFailOftenOnRandomOperands) {
  Sampler sampler(501);
  int naive_misses = 0, misses = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a = sampler.uniform(-1.0, 1.0), b = sampler.uniform(-1.0, 1.0);
    const Rounded sum = exact_add(a, b), product = exact_mul(a, b);
    naive_misses += !naive_encloses(naive_add({a, a}, {b, b}), sum);
    naive_misses += !naive_encloses(naive_mul({a, a}, {b, b}), product);
    misses += !encloses(Interval(a) + Interval(b), sum);
    misses += !encloses(Interval(a) * Interval(b), product);
  }
  EXPECT_GT(naive_misses, 10000);  // about half of the inexact results round inward
  EXPECT_EQ(misses, 0);
}

}  // namespace
}  // namespace allgrasp::test
