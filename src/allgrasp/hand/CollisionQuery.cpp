#include "allgrasp/hand/CollisionQuery.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace allgrasp {

std::string to_string(CollisionClass c) {
  switch (c) {
    case CollisionClass::kFree:
      return "free";
    case CollisionClass::kColliding:
      return "colliding";
    case CollisionClass::kUnknown:
      return "unknown";
  }
  return "unknown";
}

namespace {

// The solid as an FCL object placed by `placement` (its body's frame in the palm frame).
fcl::CollisionObjectd fcl_object(const Solid& s, const Eigen::Isometry3d& placement) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  switch (s.shape) {
    case Solid::Shape::kSphere:
      geometry = std::make_shared<fcl::Sphered>(s.radius);
      t.translation() = placement * s.center;
      break;
    case Solid::Shape::kCapsule: {
      const Eigen::Vector3d a = placement * s.from, b = placement * s.to;
      const double length = (b - a).norm();
      t.translation() = 0.5 * (a + b);
      if (length > 0) {
        // FCL's capsule lies along its frame's z axis, centred at its origin.
        geometry = std::make_shared<fcl::Capsuled>(s.radius, length);
        t.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a) / length)
                         .toRotationMatrix();
      } else {
        geometry = std::make_shared<fcl::Sphered>(s.radius);
      }
      break;
    }
    case Solid::Shape::kBox:
      geometry = std::make_shared<fcl::Boxd>(2 * s.half_size);
      t.linear() = placement.linear();
      t.translation() = placement * s.center;
      break;
  }
  return fcl::CollisionObjectd(geometry, t);
}

bool rounded(const Solid& s) { return s.shape != Solid::Shape::kBox; }

// The solid's axis (a sphere: its centre twice) placed in the palm frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> axis_of(const Solid& s,
                                                    const Eigen::Isometry3d& placement) {
  if (s.shape == Solid::Shape::kCapsule) return {placement * s.from, placement * s.to};
  return {placement * s.center, placement * s.center};
}

// The distance between segments p0-p1 and q0-q1 (Ericson, "Real-Time Collision Detection",
// 2005, section 5.1.9: the closest parameters, clamped in turn).
double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return r.norm();
  if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denominator = a * e - b * b;
      s = denominator > 0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

// The signed distance from a point to a box (negative inside: minus the depth to its nearest
// face), the point in the box's frame less its centre.
double point_box_distance(const Eigen::Vector3d& y, const Eigen::Vector3d& half_size) {
  const Eigen::Vector3d q = y.cwiseAbs() - half_size;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// A capsule's signed distance to a box: the signed distance to a convex set is convex along a
// segment, so golden-section search finds its minimum.
double capsule_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                            const Eigen::Isometry3d& box_frame, const Solid& box) {
  auto f = [&](double t) {
    return point_box_distance(box_frame.inverse() * (a + t * (b - a)) - box.center, box.half_size);
  };
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double lo = 0, hi = 1;
  for (int k = 0; k < 80; ++k) {
    const double x = hi - ratio * (hi - lo), y = lo + ratio * (hi - lo);
    if (f(x) < f(y))
      hi = y;
    else
      lo = x;
  }
  return std::min({f(0), f(1), f(0.5 * (lo + hi))}) - radius;
}

// Signed distance of two placed solids: FCL's distance query where they are apart (and its
// closed form for two capsules, which is signed); where FCL reports an overlap, its depth from
// FCL's dedicated sphere-box and box-box tests, or for spheres and capsules from their axes.
// (FCL's general penetration depth, EPA, is not used: it aborts on some capsule-box overlaps.)
double signed_distance(const Solid& a, const Eigen::Isometry3d& pa, const Solid& b,
                       const Eigen::Isometry3d& pb) {
  const fcl::CollisionObjectd oa = fcl_object(a, pa), ob = fcl_object(b, pb);
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-12;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  if (result.min_distance != -1) return result.min_distance;
  if (rounded(a) && rounded(b)) {
    const auto [a0, a1] = axis_of(a, pa);
    const auto [b0, b1] = axis_of(b, pb);
    return segment_distance(a0, a1, b0, b1) - a.radius - b.radius;
  }
  if (a.shape == Solid::Shape::kCapsule) {
    const auto [a0, a1] = axis_of(a, pa);
    return capsule_box_distance(a0, a1, a.radius, pb, b);
  }
  if (b.shape == Solid::Shape::kCapsule) {
    const auto [b0, b1] = axis_of(b, pb);
    return capsule_box_distance(b0, b1, b.radius, pa, a);
  }
  fcl::CollisionRequestd contact(1, true);
  fcl::CollisionResultd overlap;
  fcl::collide(&oa, &ob, contact, overlap);
  return overlap.numContacts() > 0 ? -overlap.getContact(0).penetration_depth : 0.0;
}

}  // namespace

std::vector<double> pair_distances(const CollisionScene& scene,
                                   const HandConfiguration& configuration) {
  std::vector<Eigen::Isometry3d> placement;
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.matrix() = configuration.object_pose;
  for (const SceneSolid& s : scene.solids()) {
    switch (s.body) {
      case SceneSolid::Body::kLink:
        placement.push_back(finger_motion(scene.fingers()[static_cast<std::size_t>(s.finger)],
                                          configuration.joints[static_cast<std::size_t>(s.finger)],
                                          s.moved_by));
        break;
      case SceneSolid::Body::kPalm:
        placement.push_back(Eigen::Isometry3d::Identity());
        break;
      case SceneSolid::Body::kObject:
        placement.push_back(object);
        break;
    }
  }
  std::vector<double> distances;
  for (const SolidPair& p : scene.pairs()) {
    const auto a = static_cast<std::size_t>(p.first), b = static_cast<std::size_t>(p.second);
    distances.push_back(signed_distance(scene.solids()[a].solid, placement[a],
                                        scene.solids()[b].solid, placement[b]));
  }
  return distances;
}

CollisionVerdict classify_configuration(const CollisionScene& scene,
                                        const HandConfiguration& configuration) {
  const std::vector<double> distances = pair_distances(scene, configuration);
  CollisionVerdict v;
  for (std::size_t k = 0; k < distances.size(); ++k) {
    if (!(distances[k] < v.distance)) continue;
    v.distance = distances[k];
    v.first = scene.solids()[static_cast<std::size_t>(scene.pairs()[k].first)].name;
    v.second = scene.solids()[static_cast<std::size_t>(scene.pairs()[k].second)].name;
  }
  const double tolerance = kCollisionTolerance * std::max(1.0, scene.scale());
  v.kind = v.distance > tolerance    ? CollisionClass::kFree
           : v.distance < -tolerance ? CollisionClass::kColliding
                                     : CollisionClass::kUnknown;
  return v;
}

}  // namespace allgrasp
