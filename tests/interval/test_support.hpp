// Shared helpers of the interval tests: an MPFR oracle for exact results, a seeded generator
// of awkward doubles and intervals, and a log that reports the first counterexamples of a
// property checked on many samples.
#pragma once

#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "allgrasp/interval/Interval.hpp"

#include "allgrasp/interval/Rounding.hpp"

namespace allgrasp::test {

using rounding::kMax;
inline constexpr double kInf = rounding::kInfinity;
inline constexpr double kMinNormal = std::numeric_limits<double>::min();
inline constexpr double kDenormMin = std::numeric_limits<double>::denorm_min();
// From this magnitude on the error-free transformations are exact, so results must be the
// correctly rounded bounds; below it they may be one ulp wider.
inline constexpr double kTightFloor = 0x1p-960;

using rounding::next_down;
using rounding::next_up;
// x moved k ulps (k may be negative).
inline double step(double x, int k) {
  for (; k > 0; --k) x = next_up(x);
  for (; k < 0; ++k) x = next_down(x);
  return x;
}

inline std::string hex(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}
inline std::string hex(const Interval& x) {
  return x.is_empty() ? "[empty]" : "[" + hex(x.lo()) + ", " + hex(x.hi()) + "]";
}

// The doubles on either side of a real number: down = round toward -oo, up = toward +oo
// (equal when the real is a double; up is +oo beyond the largest double, and so on).
struct Rounded {
  double down;
  double up;
};
inline std::string hex(const Rounded& r) { return "{" + hex(r.down) + ", " + hex(r.up) + "}"; }

// Does r contain the real number that `exact` brackets? For a double bound b and a real v,
// b <= v is equivalent to b <= round_down(v).
inline bool encloses(const Interval& r, const Rounded& exact) {
  return r.lo() <= exact.down && exact.up <= r.hi();
}
// Are r's bounds the correctly rounded ones?
inline bool equals(const Interval& r, const Rounded& exact) {
  return r.lo() == exact.down && r.hi() == exact.up;
}

// A number of bits of MPFR precision.
struct Precision {
  mpfr_prec_t bits;
};

// An MPFR number that frees itself.
class Real {
 public:
  // 2200 bits hold any sum or product of two doubles exactly.
  static constexpr Precision kExact{2200};
  // For results that are not exact (quotients, roots, cos): rounding at 128 bits in a direction
  // and then to a double in the same direction is the directed rounding to a double.
  static constexpr Precision kWorking{128};

  explicit Real(Precision precision = kExact) { mpfr_init2(value_, precision.bits); }
  // The double x (exactly: precision >= 53). Operands keep 53 bits: MPFR's functions can be
  // much slower on needlessly precise inputs.
  explicit Real(double x, Precision precision = Precision{53}) : Real(precision) {
    mpfr_set_d(value_, x, MPFR_RNDN);
  }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  ~Real() { mpfr_clear(value_); }

  mpfr_ptr get() { return value_; }
  mpfr_srcptr get() const { return value_; }
  double down() const { return mpfr_get_d(value_, MPFR_RNDD); }
  double up() const { return mpfr_get_d(value_, MPFR_RNDU); }
  Rounded rounded() const { return {down(), up()}; }

 private:
  mpfr_t value_;
};

// An exactly computed real (exact for + - * and integer powers at kExact bits).
template <typename Op>
Rounded exact(Op op) {
  Real r;
  op(r.get(), MPFR_RNDN);
  return r.rounded();
}
// A real computed with directed rounding on each side.
template <typename Op>
Rounded directed(Op op) {
  Real lo(Real::kWorking), hi(Real::kWorking);
  op(lo.get(), MPFR_RNDD);
  op(hi.get(), MPFR_RNDU);
  return {lo.down(), hi.up()};
}

inline Rounded exact_add(double a, double b) {
  const Real x(a), y(b);
  return exact([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_add(r, x.get(), y.get(), m); });
}
inline Rounded exact_sub(double a, double b) {
  const Real x(a), y(b);
  return exact([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_sub(r, x.get(), y.get(), m); });
}
inline Rounded exact_mul(double a, double b) {
  const Real x(a), y(b);
  return exact([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_mul(r, x.get(), y.get(), m); });
}
inline Rounded exact_div(double a, double b) {  // b != 0
  const Real x(a), y(b);
  return directed([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_div(r, x.get(), y.get(), m); });
}
inline Rounded exact_sqrt(double a) {  // a >= 0
  const Real x(a);
  return directed([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_sqrt(r, x.get(), m); });
}
inline Rounded exact_pow(double a, int n) {  // a != 0 when n < 0
  const Real x(a);
  if (n >= 0) return exact([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_pow_si(r, x.get(), n, m); });
  return directed([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_pow_si(r, x.get(), n, m); });
}
// The real n-th root (negative for negative a and odd n).
inline Rounded exact_root(double a, int n) {
  const Real x(a);
  return directed([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_rootn_ui(r, x.get(), n, m); });
}
inline Rounded exact_cos(double a) {
  const Real x(a);
  return directed([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_cos(r, x.get(), m); });
}
inline Rounded exact_acos(double a) {
  const Real x(a);
  return directed([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_acos(r, x.get(), m); });
}
inline Rounded exact_sin(double a) {
  const Real x(a);
  return directed([&](mpfr_ptr r, mpfr_rnd_t m) { mpfr_sin(r, x.get(), m); });
}

// A fixed-seed generator of doubles from a mix of distributions that stress outward rounding:
// uniform values, arbitrary bit patterns, the overflow and underflow edges, signed zeros,
// small integers, short mantissas (exact results) and correlated pairs (cancellation,
// products that overflow or underflow).
class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}

  int below(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }
  bool chance(double p) { return unit() < p; }
  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }

  // Uniform over the bit patterns of finite doubles (so mostly huge or tiny magnitudes).
  double bits() {
    for (;;) {
      const double x = std::bit_cast<double>(rng_());
      if (std::isfinite(x)) return x;
    }
  }
  double subnormal() {
    const std::uint64_t mantissa =
        chance(0.3) ? rng_() % 64 + 1 : rng_() % ((std::uint64_t{1} << 52) - 1) + 1;
    return sign() * std::bit_cast<double>(mantissa);
  }

  double any() {
    switch (below(13)) {
      case 0:
        return uniform(-1.0, 1.0);
      case 1:
      case 2:
        return bits();
      case 3:  // near overflow
        switch (below(3)) {
          case 0:
            return sign() * step(kMax, -below(1000));
          case 1:
            return sign() * kMax * uniform(0.5, 1.0);
          default:
            return sign() * 1e308 * uniform(1.0, 1.7976);
        }
      case 4:
        return subnormal();
      case 5:  // near the smallest normal
        return sign() * (chance(0.5) ? step(kMinNormal, below(2001) - 1000)
                                     : kMinNormal * uniform(0.25, 8.0));
      case 6:
        return chance(0.5) ? 0.0 : -0.0;
      case 7:
        return below(41) - 20;
      case 8:  // magnitudes whose products overflow or underflow
        return sign() *
               std::ldexp(1.0 + unit(), chance(0.5) ? 400 + below(624) : -1074 + below(600));
      case 9:  // short mantissas: many exact sums and products
        return sign() * std::ldexp(static_cast<double>(below(1 << 20)), below(121) - 80);
      case 10:  // powers of two, give or take an ulp
        return sign() * step(std::ldexp(1.0, below(2098) - 1074), below(5) - 2);
      case 11:
        return uniform(-1e6, 1e6);
      default:
        return sign() * std::ldexp(1.0 + unit(), below(120) - 60);
    }
  }

  // Two operands, often related so that their sum cancels, their exponents are close, or
  // their product overflows or underflows.
  std::pair<double, double> pair() {
    const double a = any();
    double b;
    switch (below(8)) {
      case 0:  // near cancellation
        b = step(-a, below(9) - 4);
        break;
      case 1:
        b = -a * uniform(0.5, 2.0);
        break;
      case 2:  // close exponents, random low bits
        b = a * uniform(-4.0, 4.0);
        break;
      case 3:  // product near the overflow threshold
        b = a == 0 ? kMax : sign() * kMax / std::fabs(a) * uniform(0.5, 2.0);
        break;
      case 4:  // product near the underflow threshold
        b = a == 0 ? kMinNormal : sign() * kMinNormal / std::fabs(a) * uniform(1e-3, 1e3);
        break;
      default:
        b = any();
    }
    if (!std::isfinite(b)) b = std::copysign(kMax, b);
    if (chance(0.5)) return {b, a};
    return {a, b};
  }

  // A non-empty interval: bounded (points, ulp-narrow, zero-ended, random) or unbounded.
  Interval interval() {
    switch (below(12)) {
      case 0:
        return Interval::entire();
      case 1:
        return Interval(-kInf, any());
      case 2:
        return Interval(any(), kInf);
      case 3:
        return Interval(any());
      default:
        return bounded();
    }
  }
  Interval bounded() {
    switch (below(8)) {
      case 0: {
        const double x = any();
        return Interval(x, step(x, 1 + below(4)));
      }
      case 1:
        return chance(0.5) ? Interval(chance(0.5) ? 0.0 : -0.0, std::fabs(any()))
                           : Interval(-std::fabs(any()), chance(0.5) ? 0.0 : -0.0);
      case 2:
      case 3: {
        const auto [a, b] = pair();
        return Interval(std::min(a, b), std::max(a, b));
      }
      default: {
        const double a = any(), b = any();
        return Interval(std::min(a, b), std::max(a, b));
      }
    }
  }

  // A real (finite) member of x, often an extreme one.
  double member(const Interval& x) {
    const double lo = std::max(x.lo(), -kMax), hi = std::min(x.hi(), kMax);
    switch (below(9)) {
      case 0:
        return lo;
      case 1:
        return hi;
      case 2:
        return std::min(next_up(lo), hi);
      case 3:
        return std::max(next_down(hi), lo);
      case 4:
        if (x.contains(0.0)) return chance(0.5) ? 0.0 : -0.0;
        [[fallthrough]];
      case 5: {
        const double u = unit();
        return std::clamp(lo * (1 - u) + hi * u, lo, hi);
      }
      default:
        return std::clamp(any(), lo, hi);
    }
  }

 private:
  std::mt19937_64 rng_;
};

// Collects the violations of a property over many samples and shows the first few.
class Failures {
 public:
  template <typename Describe>
  void check(bool ok, Describe describe) {
    if (ok) return;
    if (count_++ < kShown) report_ += "  " + describe() + "\n";
  }
  int count() const { return count_; }
  std::string report() const { return std::to_string(count_) + " failures, first:\n" + report_; }

 private:
  static constexpr int kShown = 8;
  int count_ = 0;
  std::string report_;
};

}  // namespace allgrasp::test
