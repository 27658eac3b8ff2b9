#include "allgrasp/hand/GraspFormulation.hpp"

#include <cmath>
#include <string>

#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

using Vector = std::array<Polynomial, 3>;

Vector variable_vector(const std::array<int, 3>& index) {
  return {Polynomial::variable(index[0]), Polynomial::variable(index[1]),
          Polynomial::variable(index[2])};
}
Vector constant_vector(const Eigen::Vector3d& v, const Interval& scale = Interval(1.0)) {
  return {Polynomial(Interval(v.x()) * scale), Polynomial(Interval(v.y()) * scale),
          Polynomial(Interval(v.z()) * scale)};
}
Polynomial dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vector cross(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vector operator+(const Vector& a, const Vector& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vector scaled(const Polynomial& k, const Vector& v) { return {k * v[0], k * v[1], k * v[2]}; }
// (a, b, c) w = w_x a + w_y b + w_z c, with w constant
Vector frame_times(const Vector& a, const Vector& b, const Vector& c, const Eigen::Vector3d& w,
                   const Interval& scale = Interval(1.0)) {
  return scaled(Polynomial(Interval(w.x()) * scale), a) +
         scaled(Polynomial(Interval(w.y()) * scale), b) +
         scaled(Polynomial(Interval(w.z()) * scale), c);
}

class Builder {
 public:
  explicit Builder(GraspFormulation& f) : f_(f) {}
  std::array<int, 3> unit_vector(const std::string& name) {
    std::array<int, 3> index{};
    for (int k = 0; k < 3; ++k)
      index[k] = f_.system.add_variable(
          {name + "_" + "xyz"[k], Interval(-1.0, 1.0), VariableRole::kOriginal});
    equal(dot(variable_vector(index), variable_vector(index)), Polynomial(Interval(1.0)));
    return index;
  }
  void equal(const Polynomial& a, const Polynomial& b) {
    f_.system.add_constraint({a - b, Relation::kEqual, 0});
  }
  void equal(const Vector& a, const Vector& b) {
    for (int k = 0; k < 3; ++k) equal(a[k], b[k]);
  }

 private:
  GraspFormulation& f_;
};

Eigen::Vector3d rotate(const Eigen::Vector3d& v, const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()) * v;
}

}  // namespace

GraspFormulation formulate_grasp(const HandModel& hand, const Grasp& grasp) {
  GraspFormulation f;
  Builder b(f);
  f.length_scale = hand.reach();
  const Interval inverse_scale = Interval(1.0) / Interval(f.length_scale);

  // Object frame: o1, o2 unit and orthogonal, o3 = o1 x o2; origin bounded by the reach.
  f.o1 = b.unit_vector("o1");
  f.o2 = b.unit_vector("o2");
  const Vector o1 = variable_vector(f.o1), o2 = variable_vector(f.o2), o3 = cross(o1, o2);
  b.equal(dot(o1, o2), Polynomial());
  double nearest = INFINITY;
  for (const auto& c : grasp.contacts) nearest = std::min(nearest, c.point.norm());
  // Each contact x_j = o0 + O x^_j lies within reach, so |o0| <= reach + |x^_j| for every j.
  const double origin_bound = ((Interval(f.length_scale) + Interval(nearest)) * inverse_scale).hi();
  for (int k = 0; k < 3; ++k)
    f.origin[k] =
        f.system.add_variable({std::string("o0_") + "xyz"[k], Interval(-origin_bound, origin_bound),
                               VariableRole::kOriginal});
  const Vector o0 = variable_vector(f.origin);

  std::vector<Coupling> couplings = hand.couplings;
  couplings.insert(couplings.end(), grasp.couplings.begin(), grasp.couplings.end());

  for (const auto& contact : grasp.contacts) {
    FingerVariables v;
    v.finger = hand.find(contact.finger);
    const FingerModel& m = hand.fingers[v.finger];
    const std::string& n = m.name;
    v.r2 = b.unit_vector(n + "_r2");
    v.p2 = b.unit_vector(n + "_p2");
    v.p3 = b.unit_vector(n + "_p3");
    v.p4 = b.unit_vector(n + "_p4");
    for (int i = 0; i < 4; ++i) {
      const std::string k = std::to_string(i + 1);
      v.cosine[i] =
          f.system.add_variable({n + "_c" + k, Interval(-1.0, 1.0), VariableRole::kOriginal});
      v.sine[i] =
          f.system.add_variable({n + "_s" + k, Interval(-1.0, 1.0), VariableRole::kOriginal});
      const Polynomial c = Polynomial::variable(v.cosine[i]), s = Polynomial::variable(v.sine[i]);
      b.equal(c * c + s * s, Polynomial(Interval(1.0)));
      add_arc_limits(f.system, v.cosine[i], v.sine[i], m.limits[i]);
    }
    const Vector r1 = constant_vector(m.abduction_axis), r0 = constant_vector(m.zero_flexion_axis);
    const Vector r2 = variable_vector(v.r2), p2 = variable_vector(v.p2), p3 = variable_vector(v.p3),
                 p4 = variable_vector(v.p4), t4 = cross(r2, p4);
    auto c = [&](int i) { return Polynomial::variable(v.cosine[i]); };
    auto s = [&](int i) { return Polynomial::variable(v.sine[i]); };
    // Frames: r2 orthogonal to r1 (4) and to each p (7).
    b.equal(dot(r1, r2), Polynomial());
    for (const Vector* p : {&p2, &p3, &p4}) b.equal(dot(r2, *p), Polynomial());
    // Joint angles, eqs. (9)-(16).
    b.equal(c(0), dot(r0, r2));
    b.equal(scaled(s(0), r1), cross(r0, r2));
    b.equal(c(1), dot(r1, p2));
    b.equal(scaled(s(1), r2), cross(r1, p2));
    b.equal(c(2), dot(p2, p3));
    b.equal(scaled(s(2), r2), cross(p2, p3));
    b.equal(c(3), dot(p3, p4));
    b.equal(scaled(s(3), r2), cross(p3, p4));
    // Contact position: q1 + l2 p2 + l3 p3 + (r2, p4, t4) q^ = o0 + (o1, o2, o3) x^.
    const Vector fingertip = constant_vector(m.base, inverse_scale) +
                             scaled(Polynomial(Interval(m.proximal) * inverse_scale), p2) +
                             scaled(Polynomial(Interval(m.middle) * inverse_scale), p3) +
                             frame_times(r2, p4, t4, m.tip, inverse_scale);
    b.equal(fingertip, o0 + frame_times(o1, o2, o3, contact.point, inverse_scale));
    // Opposed outward normals: (r2, p4, t4) m^ = -(o1, o2, o3) n^.
    b.equal(frame_times(r2, p4, t4, m.tip_normal) + frame_times(o1, o2, o3, contact.normal),
            Vector{});
    f.fingers.push_back(v);
  }

  int coupled = 0;
  for (const auto& k : couplings) {
    for (const auto& v : f.fingers) {
      if (hand.fingers[v.finger].name != k.finger) continue;
      b.equal(Polynomial::variable(v.cosine[k.first - 1]),
              Polynomial::variable(v.cosine[k.second - 1]));
      b.equal(Polynomial::variable(v.sine[k.first - 1]),
              Polynomial::variable(v.sine[k.second - 1]));
      ++coupled;
    }
  }
  f.expected_dimension = 6 - static_cast<int>(grasp.contacts.size()) - coupled;
  return f;
}

FingerFrames finger_frames(const FingerModel& m, const std::array<double, 4>& phi) {
  FingerFrames fr;
  fr.r2 = rotate(m.zero_flexion_axis, m.abduction_axis, phi[0]);
  fr.p2 = rotate(m.abduction_axis, fr.r2, phi[1]);
  fr.p3 = rotate(fr.p2, fr.r2, phi[2]);
  fr.p4 = rotate(fr.p3, fr.r2, phi[3]);
  return fr;
}

std::vector<double> configuration_point(const GraspFormulation& f, const HandModel& hand,
                                        const HandConfiguration& configuration) {
  std::vector<double> x(f.system.size(), 0.0);
  const Eigen::Matrix4d& T = configuration.object_pose;
  for (int k = 0; k < 3; ++k) {
    x[f.o1[k]] = T(k, 0);
    x[f.o2[k]] = T(k, 1);
    x[f.origin[k]] = T(k, 3) / f.length_scale;
  }
  for (std::size_t j = 0; j < f.fingers.size(); ++j) {
    const FingerVariables& v = f.fingers[j];
    const auto& phi = configuration.joints[j];
    const FingerFrames fr = finger_frames(hand.fingers[v.finger], phi);
    for (int k = 0; k < 3; ++k) {
      x[v.r2[k]] = fr.r2[k];
      x[v.p2[k]] = fr.p2[k];
      x[v.p3[k]] = fr.p3[k];
      x[v.p4[k]] = fr.p4[k];
    }
    for (int i = 0; i < 4; ++i) {
      x[v.cosine[i]] = std::cos(phi[i]);
      x[v.sine[i]] = std::sin(phi[i]);
    }
  }
  return x;
}

GraspResidual grasp_residual(const HandModel& hand, const Grasp& grasp,
                             const HandConfiguration& configuration) {
  GraspResidual r;
  const Eigen::Matrix3d O = configuration.object_pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d o0 = configuration.object_pose.topRightCorner<3, 1>();
  for (std::size_t j = 0; j < grasp.contacts.size(); ++j) {
    const Contact& c = grasp.contacts[j];
    const FingerModel& m = hand.fingers[hand.find(c.finger)];
    const FingerFrames fr = finger_frames(m, configuration.joints[j]);
    Eigen::Matrix3d distal;
    distal << fr.r2, fr.p4, fr.r2.cross(fr.p4);
    const Eigen::Vector3d tip = m.base + m.proximal * fr.p2 + m.middle * fr.p3 + distal * m.tip;
    r.distance = std::max(r.distance, (tip - (o0 + O * c.point)).norm());
    const Eigen::Vector3d a = distal * m.tip_normal, b = -(O * c.normal);
    r.normal_angle = std::max(r.normal_angle, std::atan2(a.cross(b).norm(), a.dot(b)));
  }
  return r;
}

}  // namespace allgrasp

namespace allgrasp {

HandConfiguration decode_configuration(const GraspFormulation& f, const Box& box) {
  HandConfiguration c;
  for (const auto& v : f.fingers) {
    std::array<double, 4> phi{};
    for (int i = 0; i < 4; ++i) phi[i] = std::atan2(box[v.sine[i]].mid(), box[v.cosine[i]].mid());
    c.joints.push_back(phi);
  }
  Eigen::Vector3d o1, o2, o0;
  for (int k = 0; k < 3; ++k) {
    o1[k] = box[f.o1[k]].mid();
    o2[k] = box[f.o2[k]].mid();
    o0[k] = box[f.origin[k]].mid() * f.length_scale;
  }
  o1.normalize();
  o2 = (o2 - o2.dot(o1) * o1).normalized();
  c.object_pose.topLeftCorner<3, 3>() << o1, o2, o1.cross(o2);
  c.object_pose.topRightCorner<3, 1>() = o0;
  return c;
}

}  // namespace allgrasp
