#include "allgrasp/hand/GraspObjective.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The smaller of two intervals: every min(x, y) with x in a, y in b.
Interval min_of(const Interval& a, const Interval& b) {
  return Interval(std::min(a.lo(), b.lo()), std::min(a.hi(), b.hi()));
}

// theta = atan2(s, c) moved into the limits by whole turns; within 1e-6 outside them, onto the
// nearer limit; none beyond.
std::optional<double> angle_at(double c, double s, const Interval& limits) {
  double theta = std::atan2(s, c);
  for (double turn : {0.0, 2 * M_PI, -2 * M_PI, 4 * M_PI, -4 * M_PI})
    if (limits.contains(theta + turn)) return theta + turn;
  for (double turn : {0.0, 2 * M_PI, -2 * M_PI}) {
    if (std::abs(theta + turn - limits.lo()) <= 1e-6) return limits.lo();
    if (std::abs(theta + turn - limits.hi()) <= 1e-6) return limits.hi();
  }
  return std::nullopt;
}

}  // namespace

GraspObjective GraspObjective::nearest(const HandModel& hand, const GraspFormulation& f,
                                       const std::map<std::string, Target>& targets) {
  GraspObjective o;
  o.kind_ = Kind::kNearest;
  std::map<std::string, bool> used;
  for (const auto& [name, target] : targets) used[name] = false;
  for (const FingerVariables& v : f.fingers) {
    const FingerModel& m = hand.fingers[v.finger];
    for (int q = 0; q < m.joint_count(); ++q) {
      const auto t = targets.find(m.joints[q].name);
      if (t == targets.end()) continue;
      used[t->first] = true;
      if (!(t->second.weight >= 0) || !std::isfinite(t->second.weight) ||
          !std::isfinite(t->second.angle))
        throw std::invalid_argument("joint '" + t->first + "': the value and weight must be " +
                                    "finite and the weight not negative");
      o.joints_.push_back({v.cosine[q], v.sine[q], m.joints[q].limits, t->second});
    }
  }
  for (const auto& [name, found] : used)
    if (!found) throw std::invalid_argument("'" + name + "' is no joint of the grasp's fingers");
  if (o.joints_.empty()) throw std::invalid_argument("no joint named");
  return o;
}

GraspObjective GraspObjective::limits(const HandModel& hand, const GraspFormulation& f) {
  GraspObjective o;
  o.kind_ = Kind::kLimits;
  for (const FingerVariables& v : f.fingers) {
    const FingerModel& m = hand.fingers[v.finger];
    for (int q = 0; q < m.joint_count(); ++q)
      if (m.joints[q].limits.width() > 0)
        o.joints_.push_back({v.cosine[q], v.sine[q], m.joints[q].limits, {}});
  }
  return o;
}

GraspObjective GraspObjective::object(const GraspFormulation& f, const Eigen::Vector3d& point,
                                      double length_unit) {
  GraspObjective o;
  o.kind_ = Kind::kObject;
  o.origin_ = f.origin;
  o.origin_scale_ = f.length_scale / length_unit;
  o.point_ = point / length_unit;
  return o;
}

GraspObjective GraspObjective::object_pose(const GraspFormulation& f,
                                           const Eigen::Matrix3d& rotation,
                                           const Eigen::Vector3d& point, double radius,
                                           double length_unit) {
  GraspObjective o = object(f, point, length_unit);
  o.frame_ = {f.o1, f.o2, f.o3};
  o.oriented_ = true;
  o.rotation_ = rotation;
  o.radius_ = radius / length_unit;
  return o;
}

Interval GraspObjective::object_squared(const std::function<Interval(int)>& variable) const {
  Interval sum(0);
  for (int k = 0; k < 3; ++k)
    sum += sqr(variable(origin_[k]) * Interval(origin_scale_) - Interval(point_[k]));
  if (!oriented_) return sum;
  // 3 - trace(R0^T R), R's columns the frame o1, o2, o3.
  Interval trace(0);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) trace += Interval(rotation_(k, i)) * variable(frame_[i][k]);
  return sum + sqr(Interval(radius_)) * (Interval(3) - trace);
}

std::optional<double> GraspObjective::at(const std::vector<double>& x) const {
  if (kind_ == Kind::kObject) {
    const double q = object_squared([&](int i) { return Interval(x[i]); }).mid();
    return std::sqrt(std::max(0.0, q));
  }
  double sum = 0, margin = kInfinity;
  for (const Joint& j : joints_) {
    const auto theta = angle_at(x[j.cosine], x[j.sine], j.limits);
    if (!theta) return std::nullopt;
    if (kind_ == Kind::kNearest) {
      sum += j.target.weight * std::pow(*theta - j.target.angle, 2);
    } else {
      const double range = j.limits.hi() - j.limits.lo();
      margin = std::min(margin, std::min(*theta - j.limits.lo(), j.limits.hi() - *theta) / range);
    }
  }
  if (kind_ == Kind::kNearest) return sum;
  return joints_.empty() ? 0.0 : -margin;
}

double GraspObjective::lower_bound(const Box& box) const {
  if (box.is_empty()) return kInfinity;
  if (kind_ == Kind::kObject) {
    // Both terms are squares or sums of them at every configuration: a wholly negative
    // enclosure means the box holds none.
    const Interval q =
        intersect(object_squared([&](int i) { return box[i]; }), Interval(0, kInfinity));
    return q.is_empty() ? kInfinity : sqrt(q).lo();
  }
  Interval sum(0), margin = Interval::empty();
  bool first = true;
  for (const Joint& j : joints_) {
    // Every angle of the box's cosine-sine rectangle within the limits (none: no solution of
    // the box lies within them).
    const Interval theta =
        angle_in_domain(angle_enclosure(box[j.cosine], box[j.sine], j.limits), j.limits);
    if (theta.is_empty()) return kInfinity;
    if (kind_ == Kind::kNearest) {
      sum += Interval(j.target.weight) * sqr(theta - Interval(j.target.angle));
    } else {
      const Interval lo(j.limits.lo()), hi(j.limits.hi());
      const Interval m = min_of(theta - lo, hi - theta) / (hi - lo);
      margin = first ? m : min_of(margin, m);
      first = false;
    }
  }
  if (kind_ == Kind::kNearest) return sum.lo();
  if (first) return 0;
  return (-margin).lo();
}

std::vector<double> GraspObjective::gradient(const std::vector<double>& x) const {
  std::vector<double> g(x.size(), 0.0);
  if (kind_ == Kind::kObject) {
    // d sqrt(q) = dq / (2 sqrt(q)).
    const double value = *at(x);
    if (!(value > 0)) return g;
    for (int k = 0; k < 3; ++k)
      g[origin_[k]] += origin_scale_ * (x[origin_[k]] * origin_scale_ - point_[k]) / value;
    if (oriented_)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          g[frame_[i][k]] -= radius_ * radius_ * rotation_(k, i) / (2 * value);
    return g;
  }
  // d theta / dc = -s / r^2, d theta / ds = c / r^2.
  auto add = [&](const Joint& j, double d_theta) {
    const double c = x[j.cosine], s = x[j.sine], r2 = c * c + s * s;
    if (!(r2 > 0)) return;
    g[j.cosine] += d_theta * -s / r2;
    g[j.sine] += d_theta * c / r2;
  };
  if (kind_ == Kind::kNearest) {
    for (const Joint& j : joints_)
      if (const auto theta = angle_at(x[j.cosine], x[j.sine], j.limits))
        add(j, 2 * j.target.weight * (*theta - j.target.angle));
    return g;
  }
  // The limit margin: the gradient of the smallest one (a subgradient where several tie).
  const Joint* active = nullptr;
  double smallest = kInfinity, sign = 0;
  for (const Joint& j : joints_) {
    const auto theta = angle_at(x[j.cosine], x[j.sine], j.limits);
    if (!theta) continue;
    const double range = j.limits.hi() - j.limits.lo();
    const double low = (*theta - j.limits.lo()) / range, high = (j.limits.hi() - *theta) / range;
    if (std::min(low, high) < smallest) {
      smallest = std::min(low, high);
      active = &j;
      // The minimised objective is -margin: moving away from the nearer limit lowers it.
      sign = low <= high ? -1 / range : 1 / range;
    }
  }
  if (active) add(*active, sign);
  return g;
}

double GraspObjective::from_squared(double lower) const {
  if (kind_ != Kind::kObject) return lower;
  return lower > 0 ? sqrt(Interval(lower)).lo() : 0.0;
}

std::optional<GraspObjective::LinearMinorant> GraspObjective::linear_minorant(
    const Box& box) const {
  LinearMinorant m;
  Interval constant(0);
  if (kind_ == Kind::kObject) {
    const Interval scale(origin_scale_);
    for (int k = 0; k < 3; ++k) {
      // (s x - p)^2 >= alpha x + [lower bound over X of (s x - p)^2 - alpha x], alpha its slope
      // at X's middle; the bound by Taylor's theorem to second order (the second derivative
      // is the constant 2 s^2).
      const Interval& x = box[origin_[k]];
      if (!x.is_bounded()) return std::nullopt;
      const Interval middle(x.mid()), p(point_[k]);
      const double alpha = (Interval(2) * scale * (scale * middle - p)).mid();
      const Interval value = sqr(scale * middle - p) - Interval(alpha) * middle;
      const Interval slope = Interval(2) * scale * (scale * middle - p) - Interval(alpha);
      const Interval d = x - middle;
      constant += value + slope * d + sqr(scale) * sqr(d);
      m.terms.emplace_back(origin_[k], alpha);
    }
    if (oriented_) {
      // radius^2 (3 - sum R0_ki o_i[k]): linear already; the coefficients' rounding is taken
      // into the constant over the box.
      const Interval r2 = sqr(Interval(radius_));
      constant += Interval(3) * r2;
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          const Interval exact = -(r2 * Interval(rotation_(k, i)));
          const double c = exact.mid();
          constant += (exact - Interval(c)) * box[frame_[i][k]];
          m.terms.emplace_back(frame_[i][k], c);
        }
    }
    m.constant = constant.lo();
    return m;
  }
  if (kind_ != Kind::kNearest) return std::nullopt;
  for (const Joint& j : joints_) {
    // Over the angles A of the box within the limits, w (theta - theta0)^2 >= a cos theta +
    // b sin theta + d: a, b make the right side osculate the left at A's middle (the same
    // slope and curvature), d bounds the difference h below over A by Taylor's theorem to
    // second order. At a configuration (c, s) = (cos theta, sin theta), so a c + b s + d is
    // below the joint's term there.
    const Interval a_range =
        angle_in_domain(angle_enclosure(box[j.cosine], box[j.sine], j.limits), j.limits);
    if (a_range.is_empty() || !a_range.is_bounded()) return std::nullopt;
    const double w = j.target.weight, middle = a_range.mid();
    const double slope = 2 * w * (middle - j.target.angle), radial = -2 * w;
    const double a = radial * std::cos(middle) - slope * std::sin(middle);
    const double b = radial * std::sin(middle) + slope * std::cos(middle);
    const Interval t(middle), target(j.target.angle), weight(w), ia(a), ib(b);
    const Interval h0 = weight * sqr(t - target) - ia * cos(t) - ib * sin(t);
    const Interval h1 = Interval(2) * weight * (t - target) + ia * sin(t) - ib * cos(t);
    const Interval h2 = Interval(2) * weight + ia * cos(a_range) + ib * sin(a_range);
    const Interval d = a_range - t;
    constant += h0 + h1 * d + Interval(0.5) * h2 * sqr(d);
    m.terms.emplace_back(j.cosine, a);
    m.terms.emplace_back(j.sine, b);
  }
  m.constant = constant.lo();
  return m;
}

}  // namespace allgrasp
