#include "allgrasp/system/AngleArc.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "allgrasp/interval/Rounding.hpp"

namespace allgrasp {

namespace {

// Below this gap to a full turn the chord cut removes nothing worth having, and its
// derivation (the arc's lowest point lies at an end) needs the gap to dominate rounding.
constexpr double kFullTurnMargin = 1e-6;

// A bound of +-1 on a cosine or sine is implied by c^2 + s^2 = 1; as a domain bound it would
// put a root there (an angle of 0 or pi/2 inside the limits) on the domain's boundary, where
// no enclosure of it lies inside the domain and certification must fail. Moved out a little.
constexpr double kImpliedMargin = 1e-9;
Interval loosen_unit_bounds(const Interval& x) {
  if (x.is_empty()) return x;
  return Interval(x.lo() <= -1.0 ? -1.0 - kImpliedMargin : x.lo(),
                  x.hi() >= 1.0 ? 1.0 + kImpliedMargin : x.hi());
}

}  // namespace

void add_arc_limits(PolynomialSystem& system, int cosine, int sine, const Interval& domain,
                    int line) {
  auto& vars = system.variables();
  vars[cosine].domain =
      intersect(loosen_unit_bounds(vars[cosine].domain), loosen_unit_bounds(cos(domain)));
  vars[sine].domain =
      intersect(loosen_unit_bounds(vars[sine].domain), loosen_unit_bounds(sin(domain)));
  const double turn_gap = (Interval::two_pi() - Interval(domain.width())).lo();
  if (!domain.is_bounded() || turn_gap < kFullTurnMargin) return;
  // Normal n along the bisector; on the arc n.(c, s) = |n| cos(t - mid) is smallest at an end.
  const double middle = domain.mid();
  const double nc = std::cos(middle), ns = std::sin(middle);
  auto projection = [&](double end) {
    const Interval t(end);
    return Interval(nc) * cos(t) + Interval(ns) * sin(t);
  };
  const double offset = std::min(projection(domain.lo()).lo(), projection(domain.hi()).lo());
  Polynomial half_plane = Polynomial::term(Interval(nc), Monomial::variable(cosine)) +
                          Polynomial::term(Interval(ns), Monomial::variable(sine)) -
                          Polynomial(Interval(offset));
  system.add_constraint({std::move(half_plane), Relation::kGreaterEqual, line});
}

AngleVariable add_angle(PolynomialSystem& system, const std::string& name, const Interval& domain,
                        const std::string& cosine_name, const std::string& sine_name, int line) {
  AngleVariable angle;
  angle.name = name;
  angle.domain = domain;
  angle.cosine = system.add_variable({cosine_name, Interval(-1.0, 1.0), VariableRole::kOriginal});
  angle.sine = system.add_variable({sine_name, Interval(-1.0, 1.0), VariableRole::kOriginal});
  Polynomial circle = Polynomial::term(Interval(1.0), Monomial::variable(angle.cosine, 2)) +
                      Polynomial::term(Interval(1.0), Monomial::variable(angle.sine, 2)) -
                      Polynomial(Interval(1.0));
  system.add_constraint({std::move(circle), Relation::kEqual, line});
  add_arc_limits(system, angle.cosine, angle.sine, domain, line);
  system.add_angle(angle);
  return angle;
}

Interval angle_in_domain(const Interval& angle, const Interval& domain) {
  if (angle.is_empty() || domain.is_empty()) return Interval::empty();
  if (!angle.is_bounded() || !domain.is_bounded() || angle.width() >= Interval::two_pi().lo())
    return domain;
  if (domain.width() > 1e6) return domain;  // many turns: k below stays exact and small
  // Every branch between the first and the last that meet the domain meets it too.
  const double turn = 2 * M_PI;
  auto branch = [&](double k) {
    return intersect(angle + Interval(k) * Interval::two_pi(), domain);
  };
  double first = std::floor((domain.lo() - angle.hi()) / turn) - 1;
  double last = std::ceil((domain.hi() - angle.lo()) / turn) + 1;
  while (first <= last && branch(first).is_empty()) ++first;
  while (last >= first && branch(last).is_empty()) --last;
  if (first > last) return Interval::empty();
  return hull(branch(first), branch(last));
}

Interval angle_enclosure(const Interval& cosine, const Interval& sine, const Interval& domain) {
  if (cosine.is_empty() || sine.is_empty()) return Interval::empty();
  if (cosine.contains(0.0) && sine.contains(0.0)) return domain;
  // The box misses the origin, so its corners subtend less than half a turn around the
  // angle of its centre; unwrap them around it.
  const double centre = std::atan2(sine.mid(), cosine.mid());
  const std::array<double, 4> corners = {
      std::atan2(sine.lo(), cosine.lo()), std::atan2(sine.lo(), cosine.hi()),
      std::atan2(sine.hi(), cosine.lo()), std::atan2(sine.hi(), cosine.hi())};
  const double pi = M_PI;
  double lo = centre, hi = centre;
  for (double a : corners) {
    while (a - centre > pi) a -= 2 * pi;
    while (centre - a > pi) a += 2 * pi;
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  // Edges of the box reach further than corners only where they cross an axis, and the
  // extreme angle over a box missing the origin is always at a corner; widen for rounding.
  Interval angle(lo - 4e-16 * (1 + std::fabs(lo)), hi + 4e-16 * (1 + std::fabs(hi)));
  if (!domain.is_bounded()) return angle;
  const Interval branches = angle_in_domain(angle, domain);
  if (!branches.is_empty()) return branches;
  // No branch meets the domain: the nearest one.
  const double turn = 2 * M_PI;
  const double k = std::round((domain.mid() - angle.mid()) / turn);
  return angle + Interval(k) * Interval::two_pi();
}

namespace {

// Does the range lie within one [-pi/2 + k pi, pi/2 + k pi], shifted by -phase? (Slack of 1e-9
// either way: a limit written to nine decimals, such as 1.570796327, still counts.)
bool monotone_over(const Interval& range, double phase) {
  if (!range.is_bounded()) return false;
  const double k = std::floor((range.lo() + phase + M_PI / 2) / M_PI + 1e-9);
  return range.hi() + phase <= -M_PI / 2 + (k + 1) * M_PI + 1e-9;
}

}  // namespace

bool sine_monotone_over(const Interval& range) { return monotone_over(range, 0); }
bool cosine_monotone_over(const Interval& range) { return monotone_over(range, M_PI / 2); }

RedundantTrigonometry redundant_trigonometry(const Interval& range) {
  const bool sine = sine_monotone_over(range), cosine = cosine_monotone_over(range);
  if (sine && cosine) {
    // (A tie, a range centred on an odd multiple of pi/4, goes to the cosine, whatever the
    // last bits of the two values.)
    const double middle = range.mid();
    return std::fabs(std::sin(middle)) > std::fabs(std::cos(middle)) + 1e-9
               ? RedundantTrigonometry::kSine
               : RedundantTrigonometry::kCosine;
  }
  if (sine) return RedundantTrigonometry::kCosine;
  if (cosine) return RedundantTrigonometry::kSine;
  return RedundantTrigonometry::kNeither;
}

bool leave_out_redundant_trigonometry(std::vector<char>& objectives, std::size_t cosine,
                                      std::size_t sine, const Interval& range) {
  if (cosine >= objectives.size() || sine >= objectives.size()) return false;
  if (!objectives[cosine] || !objectives[sine]) return false;
  switch (redundant_trigonometry(range)) {
    case RedundantTrigonometry::kCosine:
      objectives[cosine] = 0;
      return true;
    case RedundantTrigonometry::kSine:
      objectives[sine] = 0;
      return true;
    case RedundantTrigonometry::kNeither:
      break;
  }
  return false;
}

namespace {

// (x, y) when the constraint is a (x^2 + y^2 - 1) = 0 with a a nonzero number.
std::optional<std::pair<int, int>> unit_circle(const Constraint& c) {
  if (c.relation != Relation::kEqual || c.polynomial.size() != 3) return std::nullopt;
  std::vector<int> squared;
  Interval coefficient, constant;
  bool has_constant = false;
  for (const auto& [monomial, a] : c.polynomial.terms()) {
    if (!(a.lo() == a.hi()) || a.lo() == 0) return std::nullopt;  // point coefficients only
    if (monomial.is_constant()) {
      constant = a;
      has_constant = true;
      continue;
    }
    const auto& factors = monomial.factors();
    if (factors.size() != 1 || factors[0].second != 2) return std::nullopt;
    if (!squared.empty() && !(a.lo() == coefficient.lo())) return std::nullopt;
    coefficient = a;
    squared.push_back(factors[0].first);
  }
  if (squared.size() != 2 || !has_constant || !(constant.lo() == -coefficient.lo()))
    return std::nullopt;
  return std::pair{squared[0], squared[1]};
}

}  // namespace

std::vector<AngleVariable> trigonometric_pairs(const PolynomialSystem& system) {
  std::vector<AngleVariable> pairs = system.angles();
  const int originals = static_cast<int>(system.original_count());
  std::vector<char> used(system.size(), 0);
  for (const auto& a : pairs) {
    if (a.cosine >= 0 && a.cosine < static_cast<int>(used.size())) used[a.cosine] = 1;
    if (a.sine >= 0 && a.sine < static_cast<int>(used.size())) used[a.sine] = 1;
  }
  for (const auto& c : system.constraints()) {
    const auto circle = unit_circle(c);
    if (!circle) continue;
    const auto [x, y] = *circle;
    if (x >= originals || y >= originals || used[x] || used[y]) continue;
    used[x] = used[y] = 1;
    pairs.push_back({"atan2(" + system.variable(y).name + ", " + system.variable(x).name + ")",
                     Interval::entire(), x, y});
  }
  return pairs;
}

}  // namespace allgrasp
