#include "allgrasp/interval/Interval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "allgrasp/interval/Rounding.hpp"

namespace allgrasp {

using namespace rounding;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// pi = 3.14159265358979311599796346854... lies between these neighbouring doubles.
constexpr double kPiLo = 0x1.921fb54442d18p+1;
constexpr double kPiHi = 0x1.921fb54442d19p+1;

// The C library's cos and sin are within one ulp on glibc; allow four to be safe and never
// step outside [-1, 1].
Interval widen_trig(double value) {
  double lo = value, hi = value;
  for (int i = 0; i < 4; ++i) {
    lo = next_down(lo);
    hi = next_up(hi);
  }
  return Interval(std::max(lo, -1.0), std::min(hi, 1.0));
}

// Does x contain a point k * period + offset for an integer k? Answers true when unsure
// (the caller then includes the extremum, which is sound).
bool may_contain_lattice_point(const Interval& x, const Interval& period, const Interval& offset) {
  // k ranges over [(x.lo - offset) / period, (x.hi - offset) / period].
  const Interval k = (x - offset) / period;
  return std::floor(k.hi()) >= std::ceil(k.lo()) || k.width() >= 1.0;
}

}  // namespace

Interval Interval::pi() { return Interval(kPiLo, kPiHi); }
Interval Interval::two_pi() { return Interval(2 * kPiLo, 2 * kPiHi); }
Interval Interval::half_pi() { return Interval(kPiLo / 2, kPiHi / 2); }

double Interval::width() const {
  if (is_empty()) return 0.0;
  return sub_up(hi_, lo_);
}

double Interval::mid() const {
  if (is_empty()) return std::numeric_limits<double>::quiet_NaN();
  if (lo_ == -kInf && hi_ == kInf) return 0.0;
  // Half-lines: a finite member strictly inside where possible, so bisection progresses.
  if (lo_ == -kInf) return hi_ > 0 ? 0.0 : std::max(sub_down(2 * hi_, 1.0), -kMax);
  if (hi_ == kInf) return lo_ < 0 ? 0.0 : std::min(add_up(2 * lo_, 1.0), kMax);
  // lo/2 + hi/2 never overflows; clamp guards the rounding of subnormal halves.
  const double m = 0.5 * lo_ + 0.5 * hi_;
  return std::clamp(m, lo_, hi_);
}

double Interval::radius() const {
  if (is_empty()) return 0.0;
  if (!is_bounded()) return kInf;
  const double m = mid();
  return std::max(sub_up(hi_, m), sub_up(m, lo_));
}

double Interval::magnitude() const {
  if (is_empty()) return 0.0;
  return std::max(std::fabs(lo_), std::fabs(hi_));
}

double Interval::mignitude() const {
  if (is_empty() || contains(0.0)) return 0.0;
  return std::min(std::fabs(lo_), std::fabs(hi_));
}

std::pair<Interval, Interval> Interval::bisect(double at) const {
  at = std::clamp(at, lo_, hi_);
  return {Interval(lo_, at), Interval(at, hi_)};
}

bool Interval::intersect_with(const Interval& x) {
  *this = intersect(*this, x);
  return !is_empty();
}

Interval operator-(const Interval& x) {
  if (x.is_empty()) return x;
  return Interval(Interval::Raw{}, -x.hi_, -x.lo_);
}

Interval operator+(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return Interval(Interval::Raw{}, add_down(x.lo_, y.lo_), add_up(x.hi_, y.hi_));
}

Interval operator-(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return Interval(Interval::Raw{}, sub_down(x.lo_, y.hi_), sub_up(x.hi_, y.lo_));
}

Interval operator*(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  const double a = x.lo_, b = x.hi_, c = y.lo_, d = y.hi_;
  // Sign cases keep the common ones to two products.
  if (a >= 0) {
    if (c >= 0) return Interval(Interval::Raw{}, mul_down(a, c), mul_up(b, d));
    if (d <= 0) return Interval(Interval::Raw{}, mul_down(b, c), mul_up(a, d));
    return Interval(Interval::Raw{}, mul_down(b, c), mul_up(b, d));
  }
  if (b <= 0) {
    if (c >= 0) return Interval(Interval::Raw{}, mul_down(a, d), mul_up(b, c));
    if (d <= 0) return Interval(Interval::Raw{}, mul_down(b, d), mul_up(a, c));
    return Interval(Interval::Raw{}, mul_down(a, d), mul_up(a, c));
  }
  // 0 in the interior of x.
  if (c >= 0) return Interval(Interval::Raw{}, mul_down(a, d), mul_up(b, d));
  if (d <= 0) return Interval(Interval::Raw{}, mul_down(b, c), mul_up(a, c));
  return Interval(Interval::Raw{}, std::min(mul_down(a, d), mul_down(b, c)),
                  std::max(mul_up(a, c), mul_up(b, d)));
}

namespace {

// x / y for y not containing 0 in its interior, y != [0, 0]; zero bounds of y stand for
// approaching 0 from y's side.
Interval divide_one_signed(const Interval& x, const Interval& y) {
  const double a = x.lo(), b = x.hi(), c = y.lo(), d = y.hi();
  auto dn = [](double p, double q) {
    return q == 0 ? (p == 0 ? 0.0 : (p > 0) == std::signbit(q) ? -kInf : kInf) : div_down(p, q);
  };
  auto up = [](double p, double q) {
    return q == 0 ? (p == 0 ? 0.0 : (p > 0) == std::signbit(q) ? -kInf : kInf) : div_up(p, q);
  };
  if (c >= 0) {  // y positive; a zero lower bound is +0 approached from above
    const double c_pos = c == 0 ? 0.0 : c;
    if (a >= 0) return Interval(dn(a, d), up(b, c_pos));
    if (b <= 0) return Interval(dn(a, c_pos), up(b, d));
    return Interval(dn(a, c_pos), up(b, c_pos));
  }
  // y negative; a zero upper bound is -0 approached from below
  const double d_neg = d == 0 ? -0.0 : d;
  if (a >= 0) return Interval(dn(b, d_neg), up(a, c));
  if (b <= 0) return Interval(dn(b, c), up(a, d_neg));
  return Interval(dn(b, d_neg), up(a, d_neg));
}

}  // namespace

Interval operator/(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  if (y.lo_ == 0 && y.hi_ == 0) return Interval::empty();
  if (y.lo_ < 0 && y.hi_ > 0) {
    if (x.contains(0.0)) return Interval::entire();
    return hull(divide_one_signed(x, Interval(y.lo_, 0.0)),
                divide_one_signed(x, Interval(0.0, y.hi_)));
  }
  if (x.lo_ == 0 && x.hi_ == 0) return Interval(0.0);
  return divide_one_signed(x, y);
}

Interval hull(const Interval& x, const Interval& y) {
  if (x.is_empty()) return y;
  if (y.is_empty()) return x;
  return Interval(std::min(x.lo(), y.lo()), std::max(x.hi(), y.hi()));
}

Interval intersect(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return Interval(std::max(x.lo(), y.lo()), std::min(x.hi(), y.hi()));
}

Interval sqr(const Interval& x) {
  if (x.is_empty()) return x;
  const double l = x.mignitude(), u = x.magnitude();
  return Interval(mul_down(l, l), mul_up(u, u));
}

Interval pow(const Interval& x, int n) {
  if (x.is_empty()) return x;
  if (n == 0) return Interval(1.0);
  if (n < 0) return Interval(1.0) / pow(x, -n);
  if (n == 1) return x;
  if (n == 2) return sqr(x);
  // Monotone pieces: |x|^n for even n, x^n for odd n, bounds by repeated directed products.
  auto power_down = [n](double v) {  // v >= 0
    double r = 1.0;
    for (int i = 0; i < n; ++i) r = mul_down(r, v);
    return r;
  };
  auto power_up = [n](double v) {
    double r = 1.0;
    for (int i = 0; i < n; ++i) r = mul_up(r, v);
    return r;
  };
  if (n % 2 == 0) return Interval(power_down(x.mignitude()), power_up(x.magnitude()));
  const double lo = x.lo() >= 0 ? power_down(x.lo()) : -power_up(-x.lo());
  const double hi = x.hi() >= 0 ? power_up(x.hi()) : -power_down(-x.hi());
  return Interval(lo, hi);
}

Interval sqrt(const Interval& x) {
  if (x.is_empty() || x.hi() < 0) return Interval::empty();
  return Interval(sqrt_down(std::max(x.lo(), 0.0)), sqrt_up(x.hi()));
}

Interval abs(const Interval& x) {
  if (x.is_empty()) return x;
  return Interval(x.mignitude(), x.magnitude());
}

Interval cos(const Interval& x) {
  if (x.is_empty()) return x;
  if (!x.is_bounded() || x.width() >= 2 * kPiLo) return Interval(-1.0, 1.0);
  Interval result = hull(widen_trig(std::cos(x.lo())), widen_trig(std::cos(x.hi())));
  // Maxima at 2k pi, minima at (2k + 1) pi.
  if (may_contain_lattice_point(x, Interval::two_pi(), Interval(0.0)))
    result = hull(result, Interval(1.0));
  if (may_contain_lattice_point(x, Interval::two_pi(), Interval::pi()))
    result = hull(result, Interval(-1.0));
  return result;
}

Interval sin(const Interval& x) {
  if (x.is_empty()) return x;
  if (!x.is_bounded() || x.width() >= 2 * kPiLo) return Interval(-1.0, 1.0);
  Interval result = hull(widen_trig(std::sin(x.lo())), widen_trig(std::sin(x.hi())));
  // Maxima at pi/2 + 2k pi, minima at -pi/2 + 2k pi.
  if (may_contain_lattice_point(x, Interval::two_pi(), Interval::half_pi()))
    result = hull(result, Interval(1.0));
  if (may_contain_lattice_point(x, Interval::two_pi(), -Interval::half_pi()))
    result = hull(result, Interval(-1.0));
  return result;
}

Interval acos(const Interval& x) {
  const Interval t = intersect(x, Interval(-1.0, 1.0));
  if (t.is_empty()) return t;
  // Decreasing; glibc's acos is within one ulp, widen by four as for cos and sin.
  double lo = std::acos(t.hi()), hi = std::acos(t.lo());
  for (int i = 0; i < 4; ++i) {
    lo = next_down(lo);
    hi = next_up(hi);
  }
  return Interval(std::max(lo, 0.0), std::min(hi, kPiHi));
}

Interval sqr_inverse(const Interval& y, const Interval& x) {
  const Interval root = sqrt(y);
  if (root.is_empty()) return Interval::empty();
  return hull(intersect(x, root), intersect(x, -root));
}

namespace {

// A bound on the real n-th root of v >= 0 (n >= 3): a double r with r^n >= v (upward) or
// r^n <= v, which the enclosure pow(Interval(r), n) proves, as close to the root as that proof
// allows. (Comparing the power's lower bound with v when lowering r, or its upper bound when
// raising r, would stop at candidates whose exact power is still on the wrong side of v.)
double root_bound(double v, int n, bool upward) {
  if (v == 0 || std::isinf(v)) return v;
  if (v < 0x1p-960) {
    // Point powers are only accurate to 2^-1074 down there, too coarse to pin the root: scale v
    // by 2^(n k) into the normal range and the root back by 2^-k, both exactly.
    if (n > 1000) return upward ? 1.0 : 0.0;  // v < 1, so its root lies in [0, 1]
    const int k = (200 + n - 1) / n;
    return std::ldexp(root_bound(std::ldexp(v, n * k), n, upward), -k);
  }
  auto holds = [&](double r) {
    const Interval p = pow(Interval(r), n);
    return upward ? p.lo() >= v : p.hi() <= v;
  };
  auto outward = [&](double r) { return upward ? next_up(r) : next_down(r); };
  auto inward = [&](double r) { return upward ? next_down(r) : next_up(r); };
  double r = std::pow(v, 1.0 / n);
  while (!holds(r)) r = outward(r);
  while (holds(inward(r))) r = inward(r);
  return r;
}

}  // namespace

Interval pow_inverse(const Interval& y, const Interval& x, int n) {
  if (n == 1) return intersect(x, y);
  if (n == 2) return sqr_inverse(y, x);
  // Roots of y's bounds, each rounded outward so that the enclosure never loses a member.
  auto root_down = [n](double v) { return root_bound(v, n, false); };
  auto root_up = [n](double v) { return root_bound(v, n, true); };
  if (y.is_empty()) return y;
  if (n % 2 == 0) {
    if (y.hi() < 0) return Interval::empty();
    const Interval r(root_down(std::max(y.lo(), 0.0)), root_up(y.hi()));
    return hull(intersect(x, r), intersect(x, -r));
  }
  auto signed_down = [&](double v) { return v >= 0 ? root_down(v) : -root_up(-v); };
  auto signed_up = [&](double v) { return v >= 0 ? root_up(v) : -root_down(-v); };
  return intersect(x, Interval(signed_down(y.lo()), signed_up(y.hi())));
}

Interval mul_inverse(const Interval& y, const Interval& z, const Interval& x) {
  if (x.is_empty() || y.is_empty() || z.is_empty()) return Interval::empty();
  if (z.lo() < 0 && z.hi() > 0 && !y.contains(0.0)) {
    // y / z is two half-lines; intersect each with x before taking the hull.
    return hull(intersect(x, y / Interval(z.lo(), 0.0)), intersect(x, y / Interval(0.0, z.hi())));
  }
  if (z.lo() == 0 && z.hi() == 0) return y.contains(0.0) ? x : Interval::empty();
  if (z.contains(0.0) && y.contains(0.0)) return x;
  return intersect(x, y / z);
}

std::string Interval::to_string() const {
  if (is_empty()) return "[empty]";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "[%.17g, %.17g]", lo_, hi_);
  return buffer;
}

std::ostream& operator<<(std::ostream& out, const Interval& x) { return out << x.to_string(); }

}  // namespace allgrasp
