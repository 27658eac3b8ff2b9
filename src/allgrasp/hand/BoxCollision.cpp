#include "allgrasp/hand/BoxCollision.hpp"

#include <array>
#include <cmath>

namespace allgrasp {

namespace {

using Vector = std::array<Interval, 3>;

Vector constant(const Eigen::Vector3d& v) {
  return {Interval(v.x()), Interval(v.y()), Interval(v.z())};
}
Vector operator+(const Vector& a, const Vector& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vector operator-(const Vector& a, const Vector& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vector operator*(const Interval& k, const Vector& a) { return {k * a[0], k * a[1], k * a[2]}; }
Interval dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vector cross(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// A solid over the box: a segment (capsule; a sphere has both ends at its centre) with its
// radius, or a box of half sizes about a centre in a frame (origin, axes) given in the palm frame.
struct Enclosure {
  bool segment = true;
  Vector from, to;
  Interval radius;
  Vector origin;
  std::array<Vector, 3> axes;
  Eigen::Vector3d center, half_size;
};

// The point at parameter t (an interval within [0, 1]) of the segment.
Vector at(const Enclosure& e, const Interval& t) { return e.from + t * (e.to - e.from); }

// The point's coordinates in the box solid's frame, less its centre.
Vector local(const Enclosure& box, const Vector& x) {
  const Vector d = x - box.origin;
  Vector y;
  for (int k = 0; k < 3; ++k) y[k] = dot(box.axes[k], d) - Interval(box.center[k]);
  return y;
}

// Lower bound on the distance between two axis-aligned interval boxes (each a set of points).
double gap_below(const Vector& a, const Vector& b) {
  Interval sum(0.0);
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, (Interval(b[k].lo()) - Interval(a[k].hi())).lo(),
                               (Interval(a[k].lo()) - Interval(b[k].hi())).lo()});
    sum += sqr(Interval(g));
  }
  return sqrt(sum).lo();
}

// Lower bound on the distance from a set of points (their local coordinates y) to the box.
double box_gap_below(const Enclosure& box, const Vector& y) {
  Vector b;
  for (int k = 0; k < 3; ++k) b[k] = Interval(-box.half_size[k], box.half_size[k]);
  return gap_below(y, b);
}

// Upper bound on the largest distance from a point of y to the box.
double box_gap_above(const Enclosure& box, const Vector& y) {
  Interval sum(0.0);
  for (int k = 0; k < 3; ++k) {
    const Interval h(box.half_size[k]);
    const double g =
        std::max({0.0, (Interval(y[k].hi()) - h).hi(), (-h - Interval(y[k].lo())).hi()});
    sum += sqr(Interval(g));
  }
  return sqrt(sum).hi();
}

// The eight corners of a box solid, enclosed.
std::array<Vector, 8> corners(const Enclosure& box) {
  std::array<Vector, 8> out;
  for (int c = 0; c < 8; ++c) {
    Vector x = box.origin;
    for (int k = 0; k < 3; ++k) {
      const double side = (c >> k) & 1 ? box.half_size[k] : -box.half_size[k];
      x = x + Interval(box.center[k]) * box.axes[k] + Interval(side) * box.axes[k];
    }
    out[c] = x;
  }
  return out;
}

Vector hull(const Vector& a, const Vector& b) {
  return {allgrasp::hull(a[0], b[0]), allgrasp::hull(a[1], b[1]), allgrasp::hull(a[2], b[2])};
}

// Pieces a segment is cut into for the lower bound: each piece's enclosure is a box, so finer
// pieces follow a slanted segment more closely.
constexpr int kPieces = 8;
// Points per segment for the upper bound: the distance is at most that between any two of them.
constexpr int kProbes = 5;

Interval piece(int i, int count) {
  return hull(Interval(i) / Interval(count), Interval(i + 1) / Interval(count));
}

// True when the two solids are apart (or touching) for every configuration.
bool proven_apart(const Enclosure& a, const Enclosure& b) {
  if (!a.segment && b.segment) return proven_apart(b, a);
  const double radii = (a.radius + b.radius).hi();
  if (a.segment && b.segment) {
    for (int count : {1, kPieces}) {
      bool apart = true;
      for (int i = 0; i < count && apart; ++i)
        for (int k = 0; k < count && apart; ++k)
          apart = gap_below(at(a, piece(i, count)), at(b, piece(k, count))) >= radii;
      if (apart) return true;
    }
    return false;
  }
  if (a.segment) {
    for (int count : {1, kPieces}) {
      bool apart = true;
      for (int i = 0; i < count && apart; ++i)
        apart = box_gap_below(b, local(b, at(a, piece(i, count)))) >= radii;
      if (apart) return true;
    }
    return false;
  }
  // Two boxes: the first's corners, in the second's frame, enclose it there.
  const std::array<Vector, 8> c = corners(a);
  Vector y = local(b, c[0]);
  for (int i = 1; i < 8; ++i) y = hull(y, local(b, c[static_cast<std::size_t>(i)]));
  return box_gap_below(b, y) > 0;
}

// True when the two solids overlap for every configuration.
bool proven_overlapping(const Enclosure& a, const Enclosure& b) {
  if (!a.segment && b.segment) return proven_overlapping(b, a);
  const double radii = (a.radius + b.radius).lo();
  auto probe = [](const Enclosure& e, int i) { return at(e, Interval(i) / Interval(kProbes - 1)); };
  if (a.segment && b.segment) {
    for (int i = 0; i < kProbes; ++i)
      for (int k = 0; k < kProbes; ++k) {
        const Vector d = probe(a, i) - probe(b, k);
        if (sqrt(dot(d, d)).hi() < radii) return true;
      }
    return false;
  }
  if (a.segment) {
    for (int i = 0; i < kProbes; ++i)
      if (box_gap_above(b, local(b, probe(a, i))) < radii) return true;
    return false;
  }
  // Two boxes: the first's centre strictly inside the second.
  const Vector y =
      local(b, a.origin + Interval(a.center.x()) * a.axes[0] + Interval(a.center.y()) * a.axes[1] +
                   Interval(a.center.z()) * a.axes[2]);
  for (int k = 0; k < 3; ++k)
    if (!(y[k].hi() < b.half_size[k] && y[k].lo() > -b.half_size[k])) return false;
  return true;
}

}  // namespace

CollisionClass classify_box(const CollisionScene& scene, const GraspFormulation& f,
                            const Box& box) {
  if (box.is_empty()) return CollisionClass::kFree;
  // The object frame over the box (metres).
  const Interval scale(f.length_scale);
  Vector o1, o2, o0;
  for (int k = 0; k < 3; ++k) {
    o1[k] = box[static_cast<std::size_t>(f.o1[k])];
    o2[k] = box[static_cast<std::size_t>(f.o2[k])];
    o0[k] = box[static_cast<std::size_t>(f.origin[k])] * scale;
  }
  const Vector o3 = cross(o1, o2);
  // Rows of the object's rotation are its axes' components: x_palm = o0 + O x_object.
  auto object_point = [&](const Eigen::Vector3d& x) {
    return o0 + Interval(x.x()) * o1 + Interval(x.y()) * o2 + Interval(x.z()) * o3;
  };
  // A finger's point at the zero configuration moved by its first `moved_by` joints, turned
  // from the last of them outwards: x -> o + c (x - o) + s u x (x - o) + (1 - c)(u . (x - o)) u.
  auto link_point = [&](const SceneSolid& s, const Eigen::Vector3d& zero) {
    const FingerModel& finger = scene.fingers()[static_cast<std::size_t>(s.finger)];
    const FingerVariables& v = f.fingers[static_cast<std::size_t>(s.finger)];
    Vector x = constant(zero);
    for (int i = s.moved_by - 1; i >= 0; --i) {
      const FingerJoint& joint = finger.joints[static_cast<std::size_t>(i)];
      const Interval c = box[static_cast<std::size_t>(v.cosine[static_cast<std::size_t>(i)])];
      const Interval sn = box[static_cast<std::size_t>(v.sine[static_cast<std::size_t>(i)])];
      const Vector o = constant(joint.point), u = constant(joint.axis);
      const Vector d = x - o;
      x = o + c * d + sn * cross(u, d) + ((Interval(1.0) - c) * dot(u, d)) * u;
    }
    return x;
  };
  std::vector<Enclosure> solids;
  for (const SceneSolid& s : scene.solids()) {
    Enclosure e;
    e.segment = s.solid.shape != Solid::Shape::kBox;
    e.radius = e.segment ? Interval(s.solid.radius) : Interval(0.0);
    const bool sphere = s.solid.shape == Solid::Shape::kSphere;
    const Eigen::Vector3d& from = sphere ? s.solid.center : s.solid.from;
    const Eigen::Vector3d& to = sphere ? s.solid.center : s.solid.to;
    switch (s.body) {
      case SceneSolid::Body::kLink:
        e.from = link_point(s, from);
        e.to = link_point(s, to);
        break;
      case SceneSolid::Body::kPalm:
        e.from = constant(from);
        e.to = constant(to);
        e.origin = constant(Eigen::Vector3d::Zero());
        e.axes = {constant(Eigen::Vector3d::UnitX()), constant(Eigen::Vector3d::UnitY()),
                  constant(Eigen::Vector3d::UnitZ())};
        break;
      case SceneSolid::Body::kObject:
        e.from = object_point(from);
        e.to = object_point(to);
        e.origin = o0;
        e.axes = {o1, o2, o3};
        break;
    }
    e.center = s.solid.center;
    e.half_size = s.solid.half_size;
    solids.push_back(e);
  }
  bool free = true;
  for (const SolidPair& p : scene.pairs()) {
    const Enclosure& a = solids[static_cast<std::size_t>(p.first)];
    const Enclosure& b = solids[static_cast<std::size_t>(p.second)];
    if (proven_overlapping(a, b)) return CollisionClass::kColliding;
    if (free && !proven_apart(a, b)) free = false;
  }
  return free ? CollisionClass::kFree : CollisionClass::kUnknown;
}

}  // namespace allgrasp
