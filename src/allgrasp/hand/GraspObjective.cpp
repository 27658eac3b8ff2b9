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

std::optional<double> GraspObjective::at(const std::vector<double>& x) const {
  if (kind_ == Kind::kObject) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) sum += std::pow(x[origin_[k]] * origin_scale_ - point_[k], 2);
    return std::sqrt(sum);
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
    Interval sum(0);
    for (int k = 0; k < 3; ++k)
      sum += sqr(box[origin_[k]] * Interval(origin_scale_) - Interval(point_[k]));
    return sqrt(sum).lo();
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
    Eigen::Vector3d d;
    for (int k = 0; k < 3; ++k) d[k] = x[origin_[k]] * origin_scale_ - point_[k];
    const double n = d.norm();
    if (n > 0)
      for (int k = 0; k < 3; ++k) g[origin_[k]] += origin_scale_ * d[k] / n;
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

}  // namespace allgrasp
