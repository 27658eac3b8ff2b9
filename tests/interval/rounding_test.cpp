// The directed-rounding primitives at the edges where error-free transformations are fragile:
// overflow, gradual underflow, cancellation, infinite and zero operands. Random operands are
// covered through point intervals in interval_arithmetic_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/interval/Rounding.hpp"
#include "test_support.hpp"

namespace allgrasp::test {
namespace {

namespace r = allgrasp::rounding;

// Checks down/up against MPFR: always sound, and equal to the correctly rounded bounds when
// `tight` holds.
void check_pair(Failures& failures, const char* name, double a, double b, double down, double up,
                const Rounded& e, bool tight) {
  failures.check(down <= e.down && e.up <= up, [&] {
    return std::string(name) + "(" + hex(a) + ", " + hex(b) + ") unsound: [" + hex(down) + ", " +
           hex(up) + "], exact in " + hex(e);
  });
  if (tight) {
    failures.check(down == e.down && up == e.up, [&] {
      return std::string(name) + "(" + hex(a) + ", " + hex(b) + ") not tight: [" + hex(down) +
             ", " + hex(up) + "], exact in " + hex(e);
    });
  }
}

TEST(Rounding, SumsAreExactlyDirectedAcrossTheOverflowThreshold) {
  // a + b around DBL_MAX + ulp/2 (ulp(DBL_MAX) = 2^971), the point where round-to-nearest
  // overflows: every sum is exact-to-the-side, including the overflowing ones.
  Failures failures;
  for (int k = 0; k < 64; ++k) {
    for (int j = -40; j <= 40; ++j) {
      for (double s : {1.0, -1.0}) {
        const double a = s * step(kMax, -k), b = s * j * 0x1p969;
        const Rounded e = exact_add(a, b);
        check_pair(failures, "add", a, b, r::add_down(a, b), r::add_up(a, b), e, true);
        const Rounded d = exact_sub(a, -b);
        check_pair(failures, "sub", a, -b, r::sub_down(a, -b), r::sub_up(a, -b), d, true);
      }
    }
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_EQ(r::add_down(kMax, kMax), kMax);
  EXPECT_EQ(r::add_up(kMax, kMax), kInf);
  EXPECT_EQ(r::add_down(-kMax, -kMax), -kInf);
  EXPECT_EQ(r::add_up(-kMax, -kMax), -kMax);
  EXPECT_EQ(r::add_up(kMax, 0x1p970), kInf);  // rounds to nearest DBL_MAX, exact is above
  EXPECT_EQ(r::add_down(kMax, 0x1p970), kMax);
}

TEST(Rounding, ProductsAndQuotientsAreExactlyDirectedAcrossTheOverflowThreshold) {
  Failures failures;
  const double root = std::sqrt(kMax);
  for (int i = -60; i <= 60; ++i) {
    for (int j = -60; j <= 60; ++j) {
      const double a = step(root, i), b = -step(root, j);
      check_pair(failures, "mul", a, b, r::mul_down(a, b), r::mul_up(a, b), exact_mul(a, b), true);
      const double c = step(kMax, -std::abs(i)), d = step(1.0, j);
      check_pair(failures, "div", c, d, r::div_down(c, d), r::div_up(c, d), exact_div(c, d), true);
      check_pair(failures, "div", -c, d, r::div_down(-c, d), r::div_up(-c, d), exact_div(-c, d),
                 true);
    }
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_EQ(r::div_up(kMax, next_down(1.0)), kInf);
  EXPECT_EQ(r::div_down(kMax, next_down(1.0)), kMax);
  EXPECT_EQ(r::mul_down(-kMax, 2.0), -kInf);
  EXPECT_EQ(r::mul_up(-kMax, 2.0), -kMax);
}

TEST(Rounding, ProductsQuotientsAndRootsAroundGradualUnderflow) {
  // Results from subnormal to 2^-900: always sound; correctly rounded from kTightFloor on.
  Sampler sampler(11);
  Failures failures;
  for (int i = 0; i < 40000; ++i) {
    const int t = -1080 + sampler.below(200);  // exponent of the result
    const int e = t / 2 + sampler.below(600) - 300;
    const double a = sampler.sign() * std::ldexp(1.0 + sampler.unit(), e);
    const double b = sampler.sign() * std::ldexp(1.0 + sampler.unit(), t - e);
    const Rounded p = exact_mul(a, b);
    check_pair(failures, "mul", a, b, r::mul_down(a, b), r::mul_up(a, b), p,
               std::fabs(p.down) >= kTightFloor);
    // n / d has exponent about t; n itself is tiny, normal or subnormal.
    const double d = sampler.sign() * std::ldexp(1.0 + sampler.unit(), sampler.below(1100) - 100);
    const double n = sampler.sign() * std::ldexp(1.0 + sampler.unit(), t + std::ilogb(d));
    const Rounded q = exact_div(n, d);
    check_pair(failures, "div", n, d, r::div_down(n, d), r::div_up(n, d), q,
               std::fabs(n) >= kTightFloor && std::fabs(q.down) >= kTightFloor);
    const double x = std::ldexp(1.0 + sampler.unit(), t);
    const Rounded s = exact_sqrt(x);
    check_pair(failures, "sqrt", x, 0, r::sqrt_down(x), r::sqrt_up(x), s, x >= kTightFloor);
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  // A product that underflows to zero under round-to-nearest is still enclosed.
  EXPECT_LT(r::mul_down(0x1p-600, -0x1p-600), 0.0);
  EXPECT_GE(r::mul_down(0x1p-600, -0x1p-600), -kDenormMin);  // at most one ulp wider
  EXPECT_GT(r::mul_up(0x1p-600, 0x1p-600), 0.0);
  EXPECT_LE(r::mul_up(0x1p-600, 0x1p-600), kDenormMin);
  EXPECT_GT(r::div_up(kDenormMin, 3.0), 0.0);
  EXPECT_LE(r::div_down(kDenormMin, 3.0), 0.0);
  EXPECT_GE(r::div_down(kDenormMin, 3.0), -kDenormMin);
}

TEST(Rounding, SumsOfSubnormalsAreExact) {
  // Addition never loses bits in gradual underflow, so both bounds are the exact sum.
  Sampler sampler(12);
  for (int i = 0; i < 2000; ++i) {
    const double a = sampler.subnormal(), b = sampler.subnormal();
    const Rounded e = exact_add(a, b);
    ASSERT_EQ(e.down, e.up);
    EXPECT_EQ(r::add_down(a, b), e.down) << hex(a) << " + " << hex(b);
    EXPECT_EQ(r::add_up(a, b), e.up) << hex(a) << " + " << hex(b);
  }
}

TEST(Rounding, ExactResultsStayExactAndInexactOnesMoveOneUlp) {
  EXPECT_EQ(r::add_down(1.0, 2.0), 3.0);
  EXPECT_EQ(r::add_up(1.0, 2.0), 3.0);
  EXPECT_EQ(r::add_down(1.0, 0x1p-60), 1.0);
  EXPECT_EQ(r::add_up(1.0, 0x1p-60), next_up(1.0));
  EXPECT_EQ(r::add_down(1.0, -0x1p-60), next_down(1.0));
  EXPECT_EQ(r::add_up(1.0, -0x1p-60), 1.0);
  EXPECT_EQ(r::sub_down(0.1, 0.1), 0.0);
  EXPECT_EQ(r::mul_down(3.0, 7.0), 21.0);
  EXPECT_EQ(r::mul_up(-3.0, 7.0), -21.0);
  EXPECT_EQ(r::div_down(6.0, 3.0), 2.0);
  EXPECT_EQ(r::div_up(6.0, -3.0), -2.0);
  EXPECT_EQ(r::div_up(1.0, 3.0), next_up(r::div_down(1.0, 3.0)));
  EXPECT_EQ(r::div_down(-1.0, 3.0), next_down(r::div_up(-1.0, 3.0)));
  EXPECT_EQ(r::sqrt_down(4.0), 2.0);
  EXPECT_EQ(r::sqrt_up(4.0), 2.0);
  EXPECT_EQ(r::sqrt_up(2.0), next_up(r::sqrt_down(2.0)));
  EXPECT_EQ(r::sqrt_up(2.0), std::sqrt(2.0));  // sqrt(2) rounds to nearest upward
}

TEST(Rounding, InfiniteAndZeroOperandsFollowIntervalConventions) {
  // 0 times an unbounded bound is 0; infinite bounds propagate; zero numerators give 0.
  EXPECT_EQ(r::mul_down(0.0, kInf), 0.0);
  EXPECT_EQ(r::mul_up(-kInf, -0.0), 0.0);
  EXPECT_EQ(r::mul_down(kInf, -2.0), -kInf);
  EXPECT_EQ(r::mul_up(kInf, 2.0), kInf);
  EXPECT_EQ(r::add_down(-kInf, kMax), -kInf);
  EXPECT_EQ(r::add_up(kInf, -kMax), kInf);
  EXPECT_EQ(r::div_down(0.0, -3.0), 0.0);
  EXPECT_EQ(r::div_down(1.0, kInf), 0.0);
  EXPECT_EQ(r::div_up(-kInf, 2.0), -kInf);
  EXPECT_EQ(r::sqrt_down(0.0), 0.0);
  EXPECT_EQ(r::sqrt_up(kInf), kInf);
}

}  // namespace
}  // namespace allgrasp::test
