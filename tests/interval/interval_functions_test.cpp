// sqrt, abs, hull, intersect, cos, sin, the backward operators and the interval accessors,
// against MPFR and exact set formulas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "allgrasp/interval/Interval.hpp"
#include "test_support.hpp"

namespace allgrasp::test {
namespace {

constexpr int kSamples = 40000;

// ---------------------------------------------------------------------------------------------
// sqrt and abs

TEST(Sqrt, PointsAreCorrectlyRoundedAboveTheUnderflowRange) {
  Sampler sampler(601);
  Failures failures;
  int tight = 0;
  for (int i = 0; i < 200000; ++i) {
    const double a = std::fabs(sampler.any());
    const Interval r = sqrt(Interval(a));
    const Rounded e = exact_sqrt(a);
    failures.check(encloses(r, e), [&] { return "sqrt(" + hex(a) + ") = " + hex(r); });
    // The FMA remainder x - s^2 is exact from 2^-969 on.
    if (a == 0 || a >= kTightFloor) {
      ++tight;
      failures.check(equals(r, e),
                     [&] { return "sqrt(" + hex(a) + ") = " + hex(r) + ", should be " + hex(e); });
    } else {
      failures.check(r.lo() >= next_down(e.down) && r.hi() <= next_up(e.up), [&] {
        return "sqrt(" + hex(a) + ") = " + hex(r) + ", more than an ulp off " + hex(e);
      });
    }
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_GT(tight, 100000);
}

TEST(Sqrt, EnclosesTheRootOfEveryNonNegativeMember) {
  Sampler sampler(602);
  Failures failures;
  for (int i = 0; i < kSamples; ++i) {
    const Interval x = sampler.interval();
    const Interval r = sqrt(x);
    failures.check(r.is_empty() == (x.hi() < 0), [&] { return hex(x) + " -> " + hex(r); });
    if (!r.is_empty()) failures.check(r.lo() >= 0, [&] { return hex(x) + " -> " + hex(r); });
    for (int j = 0; j < 5; ++j) {
      const double a = sampler.member(x);
      if (a < 0) continue;
      failures.check(encloses(r, exact_sqrt(a)), [&] {
        return "sqrt(" + hex(x) + ") = " + hex(r) + " misses sqrt(" + hex(a) + ")";
      });
    }
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
}

TEST(Sqrt, RestrictsToTheNonNegativePart) {
  EXPECT_TRUE(sqrt(Interval(-2.0, -1.0)).is_empty());
  EXPECT_TRUE(sqrt(Interval(-kInf, -kDenormMin)).is_empty());
  EXPECT_EQ(sqrt(Interval(-1.0, 4.0)), Interval(0.0, 2.0));
  EXPECT_EQ(sqrt(Interval(-1.0, 0.0)), Interval(0.0));
  EXPECT_EQ(sqrt(Interval::entire()), Interval(0.0, kInf));
  EXPECT_EQ(sqrt(Interval(4.0, kInf)), Interval(2.0, kInf));
  EXPECT_EQ(sqrt(Interval(0.25, 9.0)), Interval(0.5, 3.0));
}

TEST(Abs, IsTheExactRangeOfTheAbsoluteValue) {
  Sampler sampler(603);
  for (int i = 0; i < kSamples; ++i) {
    const Interval x = sampler.interval();
    const Interval r = abs(x);
    const Interval expected = x.lo() >= 0   ? x
                              : x.hi() <= 0 ? -x
                                            : Interval(0.0, std::max(-x.lo(), x.hi()));
    ASSERT_EQ(r, expected) << hex(x) << " -> " << hex(r);
    const double a = sampler.member(x);
    ASSERT_TRUE(r.contains(std::fabs(a))) << hex(x) << " " << hex(a);
    ASSERT_EQ(x.magnitude(), r.hi());
    ASSERT_EQ(x.mignitude(), r.lo());
  }
  EXPECT_EQ(abs(Interval(-3.0, -2.0)), Interval(2.0, 3.0));
  EXPECT_EQ(abs(Interval(-3.0, 2.0)), Interval(0.0, 3.0));
  EXPECT_EQ(abs(Interval(-kInf, -1.0)), Interval(1.0, kInf));
}

// ---------------------------------------------------------------------------------------------
// hull and intersect

TEST(HullAndIntersect, AreTheExactSetOperations) {
  Sampler sampler(604);
  for (int i = 0; i < kSamples; ++i) {
    const Interval x = sampler.interval();
    const Interval y = sampler.chance(0.05) ? Interval::empty() : sampler.interval();
    const Interval h = hull(x, y), m = intersect(x, y);
    if (y.is_empty()) {
      ASSERT_EQ(h, x);
      ASSERT_TRUE(m.is_empty());
      continue;
    }
    ASSERT_EQ(h, Interval(std::min(x.lo(), y.lo()), std::max(x.hi(), y.hi())));
    ASSERT_EQ(h, hull(y, x));
    ASSERT_EQ(m, intersect(y, x));
    ASSERT_TRUE(h.contains(x) && h.contains(y));
    ASSERT_TRUE(x.contains(m) && y.contains(m));
    ASSERT_EQ(m.is_empty(), !x.intersects(y)) << hex(x) << " " << hex(y);
    if (!m.is_empty()) {
      ASSERT_EQ(m, Interval(std::max(x.lo(), y.lo()), std::min(x.hi(), y.hi())));
    }
    // Members: of x or y in the hull; of both in the intersection.
    for (int j = 0; j < 4; ++j) {
      const double a = sampler.member(sampler.chance(0.5) ? x : y);
      ASSERT_TRUE(h.contains(a));
      ASSERT_EQ(m.contains(a), x.contains(a) && y.contains(a)) << hex(x) << hex(y) << hex(a);
    }
    Interval z = x;
    ASSERT_EQ(z.intersect_with(y), !m.is_empty());
    ASSERT_EQ(z, m);
  }
  EXPECT_TRUE(intersect(Interval(0.0, 1.0), Interval(2.0, 3.0)).is_empty());
  EXPECT_EQ(intersect(Interval(0.0, 1.0), Interval(1.0, 3.0)), Interval(1.0));
  EXPECT_EQ(hull(Interval(0.0, 1.0), Interval(2.0, 3.0)), Interval(0.0, 3.0));
  EXPECT_EQ(hull(Interval(-kInf, 1.0), Interval(2.0, kInf)), Interval::entire());
}

// ---------------------------------------------------------------------------------------------
// cos and sin: the exact range over a bounded interval, computed with MPFR (extrema located
// with a 2400-bit pi), must be enclosed, and for moderate arguments not by much.

enum class Trig { kCos, kSin };

// Is there an integer k with lo <= (4k + j) pi/2 <= hi?
bool contains_quarter_turn(const Interval& x, int j) {
  const Precision bits{2400};
  Real pi(bits), t(bits), k_lo(bits), k_hi(bits);
  mpfr_const_pi(pi.get(), MPFR_RNDN);
  auto k_of = [&](double v, mpfr_ptr k) {  // (2 v / pi - j) / 4
    mpfr_set_d(t.get(), v, MPFR_RNDN);
    mpfr_mul_2ui(t.get(), t.get(), 1, MPFR_RNDN);
    mpfr_div(t.get(), t.get(), pi.get(), MPFR_RNDN);
    mpfr_sub_si(t.get(), t.get(), j, MPFR_RNDN);
    mpfr_div_2ui(k, t.get(), 2, MPFR_RNDN);
  };
  k_of(x.lo(), k_lo.get());
  k_of(x.hi(), k_hi.get());
  mpfr_ceil(k_lo.get(), k_lo.get());
  mpfr_floor(k_hi.get(), k_hi.get());
  return mpfr_cmp(k_lo.get(), k_hi.get()) <= 0;
}

Rounded exact_trig_range(Trig f, const Interval& x) {
  const Rounded a = f == Trig::kCos ? exact_cos(x.lo()) : exact_sin(x.lo());
  const Rounded b = f == Trig::kCos ? exact_cos(x.hi()) : exact_sin(x.hi());
  Rounded range{std::min(a.down, b.down), std::max(a.up, b.up)};
  // cos: maxima at 0 (mod 2 pi), minima at pi; sin: maxima at pi/2, minima at -pi/2.
  const int max_at = f == Trig::kCos ? 0 : 1, min_at = f == Trig::kCos ? 2 : -1;
  if (contains_quarter_turn(x, max_at)) range.up = 1.0;
  if (contains_quarter_turn(x, min_at)) range.down = -1.0;
  return range;
}

class TrigSampler : public Sampler {
 public:
  using Sampler::Sampler;
  Interval next() {
    switch (below(6)) {
      case 0: {  // around a multiple of pi/2, often touching it from one side
        const double c = std::nearbyint(uniform(-40.0, 40.0)) * (std::numbers::pi / 2);
        const double lo = chance(0.3) ? step(c, below(5) - 2) : c - std::ldexp(unit(), -below(50));
        const double hi = chance(0.3) ? step(c, below(5) - 2) : c + std::ldexp(unit(), -below(50));
        return Interval(std::min(lo, hi), std::max(lo, hi));
      }
      case 1: {  // narrow, anywhere moderate
        const double c = uniform(-100.0, 100.0);
        return Interval(c, c + std::ldexp(unit(), -below(60)));
      }
      case 2: {  // up to a full turn and beyond
        const double c = uniform(-20.0, 20.0);
        return Interval(c, c + uniform(0.0, 8.0));
      }
      case 3: {  // large arguments
        const double c = sign() * std::ldexp(1.0 + unit(), below(1020));
        return Interval(c, step(c, below(4)));
      }
      case 4:
        return Interval(any());
      default:
        return bounded();
    }
  }
};

void check_trig(Trig f, std::uint64_t seed) {
  TrigSampler sampler(seed);
  Failures unsound, loose;
  int near_critical = 0;
  for (int i = 0; i < kSamples / 2; ++i) {
    const Interval x = sampler.next();
    const Interval r = f == Trig::kCos ? cos(x) : sin(x);
    const Rounded range = exact_trig_range(f, x);
    unsound.check(encloses(r, range), [&] {
      return (f == Trig::kCos ? "cos(" : "sin(") + hex(x) + ") = " + hex(r) + ", exact range in " +
             hex(range);
    });
    unsound.check(r.lo() >= -1 && r.hi() <= 1, [&] { return hex(x) + " -> " + hex(r); });
    for (int j = 0; j < 3; ++j) {
      const double a = sampler.member(x);
      const Rounded e = f == Trig::kCos ? exact_cos(a) : exact_sin(a);
      unsound.check(encloses(r, e), [&] { return hex(x) + " -> " + hex(r) + " at " + hex(a); });
    }
    if (std::fabs(range.down) > 0.999999 || std::fabs(range.up) > 0.999999) ++near_critical;
    // Not much wider than the exact range: glibc's error plus the few ulps of widening.
    if (x.magnitude() <= 1e5 && x.width() < 6) {
      loose.check(r.lo() >= step(range.down, -6) && r.hi() <= step(range.up, 6), [&] {
        return (f == Trig::kCos ? "cos(" : "sin(") + hex(x) + ") = " + hex(r) +
               " too wide, exact range in " + hex(range);
      });
    }
  }
  EXPECT_EQ(unsound.count(), 0) << "unsound " << unsound.report();
  EXPECT_EQ(loose.count(), 0) << loose.report();
  EXPECT_GT(near_critical, kSamples / 20);
}

TEST(Trig, CosEnclosesTheExactRange) { check_trig(Trig::kCos, 605); }
TEST(Trig, SinEnclosesTheExactRange) { check_trig(Trig::kSin, 606); }

TEST(Trig, KnownRanges) {
  const Interval pi = Interval::pi();
  EXPECT_EQ(cos(Interval::entire()), Interval(-1.0, 1.0));
  EXPECT_EQ(sin(Interval(0.0, kInf)), Interval(-1.0, 1.0));
  EXPECT_EQ(cos(Interval(0.0, 7.0)), Interval(-1.0, 1.0));
  EXPECT_EQ(cos(Interval(0.0)).hi(), 1.0);
  EXPECT_LT(cos(Interval(0.0)).lo(), 1.0);
  EXPECT_EQ(cos(pi).lo(), -1.0);
  EXPECT_EQ(sin(Interval::half_pi()).hi(), 1.0);
  // [0.1, 3] contains pi/2 (sin max) but no minimum of sin; its cos is monotone there.
  const Interval s = sin(Interval(0.1, 3.0));
  EXPECT_EQ(s.hi(), 1.0);
  EXPECT_GT(s.lo(), 0.09);
  const Interval c = cos(Interval(0.1, 3.0));
  EXPECT_LT(c.hi(), 0.9951);
  EXPECT_GT(c.lo(), -0.99);
  // Tiny arguments stay tight: sin(x) ~ x.
  const Interval tiny = sin(Interval(1e-300, 2e-300));
  EXPECT_LE(tiny.lo(), 1e-300);
  EXPECT_GT(tiny.lo(), 0.99e-300);
  EXPECT_LT(tiny.hi(), 2.01e-300);
}

// acos: decreasing on [-1, 1], so the exact range is [acos(hi), acos(lo)] of the part of the
// argument in [-1, 1]; enclosed, within a few ulps, and empty when the argument misses it.
TEST(Trig, AcosEnclosesTheExactRange) {
  std::mt19937_64 rng(607);
  std::uniform_real_distribution<double> uniform(-1.2, 1.2);
  Failures unsound, loose;
  for (int i = 0; i < kSamples / 2; ++i) {
    double a = uniform(rng), b = uniform(rng);
    if (i % 7 == 0) a = b;  // points
    if (i % 11 == 0) b = 1.0;
    if (i % 13 == 0) a = -1.0;
    const Interval x(std::min(a, b), std::max(a, b));
    const Interval r = acos(x);
    const Interval t = intersect(x, Interval(-1.0, 1.0));
    if (t.is_empty()) {
      unsound.check(r.is_empty(), [&] { return hex(x) + " -> " + hex(r); });
      continue;
    }
    const Rounded lo = exact_acos(t.hi()), hi = exact_acos(t.lo());
    const Rounded range{lo.down, hi.up};
    unsound.check(encloses(r, range), [&] { return hex(x) + " -> " + hex(r); });
    unsound.check(r.lo() >= 0 && r.hi() <= Interval::pi().hi(), [&] { return hex(r); });
    loose.check(r.lo() >= step(range.down, -6) && r.hi() <= step(range.up, 6),
                [&] { return hex(x) + " -> " + hex(r) + " too wide"; });
  }
  EXPECT_EQ(unsound.count(), 0) << "unsound " << unsound.report();
  EXPECT_EQ(loose.count(), 0) << loose.report();
  EXPECT_TRUE(acos(Interval(1.5, 2.0)).is_empty());
  EXPECT_TRUE(acos(Interval(1.0)).contains(0.0));
  EXPECT_TRUE(acos(Interval(-1.0)).contains(Interval::pi()));
}

TEST(Trig, PiEnclosures) {
  Real pi(Precision{200});
  mpfr_const_pi(pi.get(), MPFR_RNDN);
  const Rounded p = pi.rounded();
  ASSERT_LT(p.down, p.up);
  EXPECT_TRUE(equals(Interval::pi(), p));
  EXPECT_EQ(Interval::two_pi(), Interval(2 * p.down, 2 * p.up));
  EXPECT_EQ(Interval::half_pi(), Interval(p.down / 2, p.up / 2));
}

// ---------------------------------------------------------------------------------------------
// Backward operators. Two checks each:
//  - generative: pick members x (and z) of the domains, build a y that satisfies the relation
//    (often the tightest one, or a point), and require x in the result;
//  - exact: the real solution set is x intersected with intervals whose ends are real roots or
//    quotients (computed with MPFR); the result must contain its hull, must lie in x, and must
//    lie in the hull computed with the ends moved a few ulps outward.

// A real interval [lo, hi] given by directed roundings of its ends (infinite ends allowed).
struct Piece {
  Rounded lo, hi;
};
constexpr Rounded kMinusInf{-kInf, -kInf};
constexpr Rounded kPlusInf{kInf, kInf};

// The outward-rounded hull of x intersected with the union of the pieces; empty if none meets x.
Interval solution_hull(const Interval& x, const std::vector<Piece>& pieces) {
  double lo = kInf, hi = -kInf;
  for (const Piece& p : pieces) {
    // x meets [p, q] iff x.lo <= q and p <= x.hi, which for doubles reads on the roundings.
    if (x.lo() <= p.hi.down && p.lo.up <= x.hi()) {
      lo = std::min(lo, std::max(x.lo(), p.lo.down));
      hi = std::max(hi, std::min(x.hi(), p.hi.up));
    }
  }
  return lo <= hi ? Interval(lo, hi) : Interval::empty();
}

// The pieces moved `slack` ulps outward.
std::vector<Piece> widened(const std::vector<Piece>& pieces, int slack) {
  std::vector<Piece> out;
  for (const Piece& p : pieces) {
    out.push_back({{step(p.lo.down, -slack), step(p.lo.up, -slack)},
                   {step(p.hi.down, slack), step(p.hi.up, slack)}});
  }
  return out;
}

void check_solution(Failures& unsound, Failures& loose, const Interval& r, const Interval& x,
                    const std::vector<Piece>& pieces, const std::string& what, int slack) {
  const Interval need = solution_hull(x, pieces);
  unsound.check(r.contains(need), [&] {
    return what + " = " + hex(r) + " misses part of the solution set " + hex(need);
  });
  unsound.check(x.contains(r), [&] { return what + " = " + hex(r) + " is not inside x"; });
  const Interval allowed = solution_hull(x, widened(pieces, slack));
  loose.check(allowed.contains(r),
              [&] { return what + " = " + hex(r) + " wider than " + hex(allowed); });
}

// A y containing the real number enclosed by e: often the tightest one.
Interval y_around(Sampler& sampler, const Rounded& e) {
  switch (sampler.below(6)) {
    case 0:
    case 1:
      return Interval(e.down, e.up);  // a point whenever the value is a double
    case 2:
      return Interval(-kInf, e.up);
    case 3:
      return Interval(e.down, kInf);
    default: {
      const double a = sampler.any(), b = sampler.any();
      return Interval(std::min({a, b, e.down}), std::max({a, b, e.up}));
    }
  }
}

std::string call(const char* f, const Interval& y, const Interval& x, int n) {
  return std::string(f) + "(" + hex(y) + ", " + hex(x) + ", " + std::to_string(n) + ")";
}

TEST(BackwardOperators, SqrInverseKeepsEveryRoot) {
  Sampler sampler(701);
  Failures unsound, loose;
  for (int i = 0; i < kSamples; ++i) {
    const Interval x = sampler.interval();
    // Generative.
    const double a = sampler.member(x);
    const Interval y = y_around(sampler, exact_mul(a, a));
    const Interval r = sqr_inverse(y, x);
    unsound.check(r.contains(a),
                  [&] { return call("sqr_inverse", y, x, 2) + " misses " + hex(a); });
    // Exact: x meets [-sqrt(y.hi), -sqrt(y.lo+)] u [sqrt(y.lo+), sqrt(y.hi)].
    const Interval y2 = sampler.interval();
    const Interval r2 = sqr_inverse(y2, x);
    std::vector<Piece> pieces;
    if (y2.hi() >= 0) {
      const Rounded lo = exact_sqrt(std::max(y2.lo(), 0.0));
      const Rounded hi = y2.hi() == kInf ? kPlusInf : exact_sqrt(y2.hi());
      pieces = {{lo, hi}, {{-hi.up, -hi.down}, {-lo.up, -lo.down}}};
    }
    check_solution(unsound, loose, r2, x, pieces, call("sqr_inverse", y2, x, 2), 2);
  }
  EXPECT_EQ(unsound.count(), 0) << "unsound " << unsound.report();
  EXPECT_EQ(loose.count(), 0) << loose.report();
  EXPECT_EQ(sqr_inverse(Interval(4.0), Interval::entire()), Interval(-2.0, 2.0));
  EXPECT_EQ(sqr_inverse(Interval(4.0), Interval(0.0, 10.0)), Interval(2.0));
  EXPECT_EQ(sqr_inverse(Interval(1.0, 4.0), Interval(-10.0, 1.5)), Interval(-2.0, 1.5));
  EXPECT_TRUE(sqr_inverse(Interval(1.0, 4.0), Interval(-0.5, 0.5)).is_empty());
  EXPECT_TRUE(sqr_inverse(Interval(-4.0, -1.0), Interval::entire()).is_empty());
}

TEST(BackwardOperators, PowInverseKeepsEveryRoot) {
  for (int n = 1; n <= 7; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    Sampler sampler(710 + n);
    Failures unsound, loose;
    for (int i = 0; i < kSamples / 8; ++i) {
      const Interval x = sampler.interval();
      const double a = sampler.member(x);
      const Interval y = y_around(sampler, exact_pow(a, n));
      const Interval r = pow_inverse(y, x, n);
      unsound.check(r.contains(a),
                    [&] { return call("pow_inverse", y, x, n) + " misses " + hex(a); });

      const Interval y2 = sampler.chance(0.3) ? Interval(sampler.any()) : sampler.interval();
      const Interval r2 = pow_inverse(y2, x, n);
      auto root = [n](double v) {
        if (std::isinf(v)) return v > 0 ? kPlusInf : kMinusInf;
        return exact_root(v, n);
      };
      std::vector<Piece> pieces;
      if (n % 2 == 1) {
        pieces = {{root(y2.lo()), root(y2.hi())}};
      } else if (y2.hi() >= 0) {
        const Rounded lo = root(std::max(y2.lo(), 0.0)), hi = root(y2.hi());
        pieces = {{lo, hi}, {{-hi.up, -hi.down}, {-lo.up, -lo.down}}};
      }
      check_solution(unsound, loose, r2, x, pieces, call("pow_inverse", y2, x, n), 2 * n);
    }
    EXPECT_EQ(unsound.count(), 0) << "unsound " << unsound.report();
    EXPECT_EQ(loose.count(), 0) << loose.report();
  }
  EXPECT_EQ(pow_inverse(Interval(27.0), Interval::entire(), 3), Interval(3.0));
  EXPECT_EQ(pow_inverse(Interval(-32.0), Interval::entire(), 5), Interval(-2.0));
  EXPECT_EQ(pow_inverse(Interval(16.0), Interval::entire(), 4), Interval(-2.0, 2.0));
  EXPECT_EQ(pow_inverse(Interval(1.0, 16.0), Interval(0.0, 10.0), 4), Interval(1.0, 2.0));
  EXPECT_TRUE(pow_inverse(Interval(-16.0, -1.0), Interval::entire(), 4).is_empty());
  EXPECT_EQ(pow_inverse(Interval(-kInf, 8.0), Interval::entire(), 3), Interval(-kInf, 2.0));
  // The cube root of 2 is not a double: the result must bracket it, not round it.
  const Interval r = pow_inverse(Interval(2.0), Interval::entire(), 3);
  const Rounded cbrt2 = exact_root(2.0, 3);
  EXPECT_TRUE(encloses(r, cbrt2)) << hex(r);
  // Subnormal y: the bounds stay within a few ulps of the root (2^-358 for 2^-1074).
  const Interval tiny = pow_inverse(Interval(kDenormMin), Interval(0.0, 1.0), 3);
  EXPECT_TRUE(encloses(tiny, exact_root(kDenormMin, 3))) << hex(tiny);
  EXPECT_LE(tiny.hi(), step(0x1p-358, 8)) << hex(tiny);
  EXPECT_GE(tiny.lo(), step(0x1p-358, -8)) << hex(tiny);
}

TEST(BackwardOperators, MulInverseKeepsEveryFactor) {
  Sampler sampler(720);
  Failures unsound, loose;
  for (int i = 0; i < kSamples; ++i) {
    const Interval x = sampler.interval(), z = sampler.interval();
    // Generative: x * z in y.
    const double a = sampler.member(x), c = sampler.member(z);
    const Interval y = y_around(sampler, exact_mul(a, c));
    const Interval r = mul_inverse(y, z, x);
    unsound.check(r.contains(a), [&] {
      return "mul_inverse(" + hex(y) + ", " + hex(z) + ", " + hex(x) + ") misses " + hex(a) +
             " (z = " + hex(c) + ")";
    });
    unsound.check(x.contains(r), [&] { return "mul_inverse result outside x: " + hex(r); });
    // Exact, for bounded y and a bounded z without 0: x meets [min y/z, max y/z].
    const Interval y2 = sampler.bounded(), z2 = sampler.bounded();
    if (z2.contains(0.0)) continue;
    Rounded lo{kInf, kInf}, hi{-kInf, -kInf};
    for (double p : {y2.lo(), y2.hi()}) {
      for (double q : {z2.lo(), z2.hi()}) {
        const Rounded e = exact_div(p, q);
        lo = {std::min(lo.down, e.down), std::min(lo.up, e.up)};
        hi = {std::max(hi.down, e.down), std::max(hi.up, e.up)};
      }
    }
    const Interval r2 = mul_inverse(y2, z2, x);
    check_solution(unsound, loose, r2, x, {{lo, hi}},
                   "mul_inverse(" + hex(y2) + ", " + hex(z2) + ", " + hex(x) + ")", 2);
  }
  EXPECT_EQ(unsound.count(), 0) << "unsound " << unsound.report();
  EXPECT_EQ(loose.count(), 0) << loose.report();
  EXPECT_EQ(mul_inverse(Interval(6.0), Interval(2.0, 3.0), Interval(0.0, 10.0)),
            Interval(2.0, 3.0));
  EXPECT_TRUE(mul_inverse(Interval(1.0), Interval(0.0), Interval::entire()).is_empty());
  EXPECT_EQ(mul_inverse(Interval(-1.0, 1.0), Interval(0.0), Interval(3.0, 4.0)),
            Interval(3.0, 4.0));
  // y / [-1, 1] = ]-oo, -1] u [1, +oo[ for y = [1, 2]: the gap is cut out of x where possible.
  EXPECT_EQ(mul_inverse(Interval(1.0, 2.0), Interval(-1.0, 1.0), Interval(-10.0, 10.0)),
            Interval(-10.0, 10.0));
  EXPECT_EQ(mul_inverse(Interval(1.0, 2.0), Interval(-1.0, 1.0), Interval(0.0, 10.0)),
            Interval(1.0, 10.0));
  EXPECT_TRUE(mul_inverse(Interval(1.0, 2.0), Interval(-1.0, 1.0), Interval(-0.5, 0.5)).is_empty());
  EXPECT_EQ(mul_inverse(Interval(1.0, 2.0), Interval(0.0, 1.0), Interval::entire()),
            Interval(1.0, kInf));
  EXPECT_EQ(mul_inverse(Interval(0.0, 2.0), Interval(0.0, 1.0), Interval(-5.0, 5.0)),
            Interval(-5.0, 5.0));
}

// ---------------------------------------------------------------------------------------------
// Accessors

TEST(Accessors, WidthMidRadiusAndBisection) {
  Sampler sampler(801);
  Failures failures;
  for (int i = 0; i < kSamples; ++i) {
    const Interval x = sampler.interval();
    const double w = x.width(), m = x.mid(), rad = x.radius();
    failures.check(std::isfinite(m) && x.contains(m), [&] { return hex(x) + " mid " + hex(m); });
    if (x.is_bounded()) {
      failures.check(w == exact_sub(x.hi(), x.lo()).up,
                     [&] { return hex(x) + " width " + hex(w); });
      // [mid - radius, mid + radius] contains x.
      failures.check(exact_sub(m, rad).down <= x.lo() && exact_add(m, rad).up >= x.hi(),
                     [&] { return hex(x) + " mid " + hex(m) + " radius " + hex(rad); });
      // Without subnormal halves, mid is the midpoint rounded to nearest; the radius is at most
      // the width.
      if (std::fabs(x.lo()) >= 0x1p-1000 && std::fabs(x.hi()) >= 0x1p-1000) {
        Real sum(x.lo(), Real::kExact);
        mpfr_add_d(sum.get(), sum.get(), x.hi(), MPFR_RNDN);
        mpfr_div_2ui(sum.get(), sum.get(), 1, MPFR_RNDN);
        failures.check(m == mpfr_get_d(sum.get(), MPFR_RNDN),
                       [&] { return hex(x) + " mid " + hex(m); });
        failures.check(rad <= w,
                       [&] { return hex(x) + " radius " + hex(rad) + " width " + hex(w); });
      }
    } else {
      failures.check(w == kInf && rad == kInf, [&] { return hex(x) + " width " + hex(w); });
    }
    const auto [left, right] = x.bisect();
    failures.check(left.hi() == m && right.lo() == m && left.lo() == x.lo() && right.hi() == x.hi(),
                   [&] { return hex(x) + " bisects into " + hex(left) + " " + hex(right); });
    const double at = sampler.any();
    const auto [l2, r2] = x.bisect(at);
    failures.check(!l2.is_empty() && !r2.is_empty() && hull(l2, r2) == x && l2.hi() == r2.lo() &&
                       x.contains(l2.hi()),
                   [&] { return hex(x) + " bisect at " + hex(at); });
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_EQ(Interval(1.0, 3.0).mid(), 2.0);
  EXPECT_EQ(Interval(1.0, 3.0).radius(), 1.0);
  EXPECT_EQ(Interval(1.0, 3.0).width(), 2.0);
  EXPECT_EQ(Interval(-kMax, kMax).mid(), 0.0);
  EXPECT_EQ(Interval(kMax).mid(), kMax);
  EXPECT_EQ(Interval(kDenormMin, 3 * kDenormMin).mid(), 2 * kDenormMin);
  EXPECT_EQ(Interval(-1.0, 2.0).bisect(5.0).first, Interval(-1.0, 2.0));
}

TEST(Accessors, MagnitudeMignitudeAndPredicates) {
  EXPECT_EQ(Interval(-3.0, 2.0).magnitude(), 3.0);
  EXPECT_EQ(Interval(-3.0, 2.0).mignitude(), 0.0);
  EXPECT_EQ(Interval(-3.0, -2.0).mignitude(), 2.0);
  EXPECT_EQ(Interval(2.0, kInf).magnitude(), kInf);
  EXPECT_EQ(Interval::empty().magnitude(), 0.0);
  const Interval x(1.0, 2.0);
  EXPECT_TRUE(x.contains(1.0) && x.contains(2.0) && !x.contains(next_down(1.0)));
  EXPECT_FALSE(x.contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(x.contains(Interval(1.0, 1.5)));
  EXPECT_FALSE(x.contains(Interval(0.5, 1.5)));
  EXPECT_TRUE(x.interior_contains(Interval(1.25, 1.5)));
  EXPECT_FALSE(x.interior_contains(Interval(1.0, 1.5)));
  EXPECT_TRUE(x.intersects(Interval(2.0, 3.0)));
  EXPECT_FALSE(x.intersects(Interval(next_up(2.0), 3.0)));
  EXPECT_TRUE(Interval::entire().contains(kMax));
}

TEST(Accessors, TextForm) {
  EXPECT_EQ(Interval::empty().to_string(), "[empty]");
  EXPECT_EQ(Interval(1.0, 2.0).to_string(), "[1, 2]");
  EXPECT_EQ(Interval(-kInf, 0.1).to_string(), "[-inf, 0.10000000000000001]");
  std::ostringstream out;
  out << Interval(0.5, kInf);
  EXPECT_EQ(out.str(), "[0.5, inf]");
}

}  // namespace
}  // namespace allgrasp::test
