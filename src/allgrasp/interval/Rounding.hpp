// Directed rounding of the basic operations without changing the FPU rounding mode.
//
// Each function returns a double on the required side of the exact real result of one
// operation on doubles. The result under round-to-nearest is corrected with an error-free
// transformation (Knuth's TwoSum; the FMA remainder for products, quotients and square
// roots; see Ogita, Rump, Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput. 26(6),
// 2005, and Boldo, Muller, "Exact and approximated error of the FMA", IEEE TC 60(2), 2011),
// so a result that is exact stays exact and one that is not moves one ulp outward. Where the
// transformation is not exact (underflow, overflow, infinite operands) the functions fall back
// to stepping one ulp outward, which is always sound.
#pragma once

#include <cmath>
#include <limits>

namespace allgrasp::rounding {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kMax = std::numeric_limits<double>::max();
// Below this magnitude an FMA remainder may itself be rounded (gradual underflow).
inline constexpr double kExactRemainderFloor = 0x1p-969;

inline double next_up(double x) { return std::nextafter(x, kInfinity); }
inline double next_down(double x) { return std::nextafter(x, -kInfinity); }

// `value` is the round-to-nearest result; `error_sign` the sign of (exact - value):
// negative, zero or positive.
inline double settle_down(double value, double error_sign) {
  return error_sign < 0 ? next_down(value) : value;
}
inline double settle_up(double value, double error_sign) {
  return error_sign > 0 ? next_up(value) : value;
}

// Overflow of finite operands: the exact result lies beyond the largest double.
inline double overflow_down(double value) { return value > 0 ? kMax : value; }
inline double overflow_up(double value) { return value < 0 ? -kMax : value; }

inline double sum_error(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

inline double add_down(double a, double b) {
  const double s = a + b;
  if (std::isinf(s)) return std::isinf(a) || std::isinf(b) ? s : overflow_down(s);
  return settle_down(s, sum_error(a, b, s));
}
inline double add_up(double a, double b) {
  const double s = a + b;
  if (std::isinf(s)) return std::isinf(a) || std::isinf(b) ? s : overflow_up(s);
  return settle_up(s, sum_error(a, b, s));
}
inline double sub_down(double a, double b) { return add_down(a, -b); }
inline double sub_up(double a, double b) { return add_up(a, -b); }

// Products follow interval conventions: 0 times an infinite bound is 0, since bounds stand
// for real numbers (an infinite bound means "unbounded", never the value infinity).
inline double mul_down(double a, double b) {
  if (a == 0 || b == 0) return 0.0;
  const double p = a * b;
  if (std::isinf(a) || std::isinf(b)) return p;
  if (std::isinf(p)) return overflow_down(p);
  if (std::fabs(p) < kExactRemainderFloor) return next_down(p);
  return settle_down(p, std::fma(a, b, -p));
}
inline double mul_up(double a, double b) {
  if (a == 0 || b == 0) return 0.0;
  const double p = a * b;
  if (std::isinf(a) || std::isinf(b)) return p;
  if (std::isinf(p)) return overflow_up(p);
  if (std::fabs(p) < kExactRemainderFloor) return next_up(p);
  return settle_up(p, std::fma(a, b, -p));
}

// Sign of (a/b - q) for a round-to-nearest quotient q, when the remainder is exact.
inline double quotient_error_sign(double a, double b, double q) {
  const double r = std::fma(-q, b, a);  // a - q*b, exact
  return b > 0 ? r : -r;
}
inline bool quotient_is_regular(double a, double b, double q) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(q) && q != 0 &&
         std::fabs(q) >= kExactRemainderFloor && std::fabs(a) >= kExactRemainderFloor;
}
// b must be non-zero.
inline double div_down(double a, double b) {
  if (a == 0) return 0.0;
  const double q = a / b;
  if (std::isinf(a) || std::isinf(b)) return q;
  if (std::isinf(q)) return overflow_down(q);
  if (!quotient_is_regular(a, b, q)) return next_down(q);
  return settle_down(q, quotient_error_sign(a, b, q));
}
inline double div_up(double a, double b) {
  if (a == 0) return 0.0;
  const double q = a / b;
  if (std::isinf(a) || std::isinf(b)) return q;
  if (std::isinf(q)) return overflow_up(q);
  if (!quotient_is_regular(a, b, q)) return next_up(q);
  return settle_up(q, quotient_error_sign(a, b, q));
}

// x must be >= 0.
inline double sqrt_down(double x) {
  const double s = std::sqrt(x);
  if (x == 0 || std::isinf(x)) return s;
  if (x < kExactRemainderFloor) return next_down(s);
  return settle_down(s, std::fma(-s, s, x));
}
inline double sqrt_up(double x) {
  const double s = std::sqrt(x);
  if (x == 0 || std::isinf(x)) return s;
  if (x < kExactRemainderFloor) return next_up(s);
  return settle_up(s, std::fma(-s, s, x));
}

}  // namespace allgrasp::rounding
