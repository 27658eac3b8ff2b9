#include "allgrasp/hand/GraspFormulation.hpp"

#include <cmath>
#include <string>

#include "allgrasp/hand/CouplingGroups.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/InputError.hpp"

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

// Consecutive joints whose axes are parallel to within this (radians) form a planar run.
constexpr double kParallelTolerance = 1e-9;

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b).norm() < kParallelTolerance;
}

struct ChainKinematics {
  Vector point, normal;  // the fingertip's contact point (scaled) and outward normal
};

// The fingertip of a general finger (design.md section 2, "General fingers") in the cosines
// and sines of its joints, built backwards from the tip as in the product of exponentials:
// joint i turns what follows it about the line (o_i, u_i), x -> o_i + R(u_i, theta_i)(x - o_i).
// A run of parallel axes turns by the absolute angles Theta_l = theta_first + ... (+-) theta_l,
// whose cosines and sines A_l, B_l are auxiliary (angle sums, bilinear), so a constant vector
// after the run is linear in them (the paper's planar shortcut). A vector that is not constant
// (the rest of the chain) enters through its coordinates beta, gamma across the axis, auxiliary
// variables, so that R(u, Theta) x = alpha u + (A beta - B gamma) e1 + (B beta + A gamma) e2
// stays bilinear. Every equation is linear, square or bilinear, and there are as many as
// auxiliary variables (the system stays square).
template <class Define>
ChainKinematics chain_kinematics(const FingerModel& finger, FingerVariables& v,
                                 PolynomialSystem& system, const Interval& inverse_scale,
                                 Define& define) {
  const std::string& n = finger.name;
  auto var = [](int i) { return Polynomial::variable(i); };
  auto constant = [](const Interval& c) { return Polynomial(c); };
  auto scaled_point = [&](const Eigen::Vector3d& p) {
    return std::array<Interval, 3>{Interval(p.x()) * inverse_scale, Interval(p.y()) * inverse_scale,
                                   Interval(p.z()) * inverse_scale};
  };
  ChainKinematics out;
  // While the chain beyond is rigid, its point and normal are constants (enclosed).
  std::array<Interval, 3> point_constant = scaled_point(finger.tip_frame * finger.tip);
  const Eigen::Vector3d tip_normal = finger.tip_frame.linear() * finger.tip_normal;
  std::array<Interval, 3> normal_constant = {Interval(tip_normal.x()), Interval(tip_normal.y()),
                                             Interval(tip_normal.z())};
  bool rigid = true;
  // R(u, Theta) w for a constant w (given as its enclosure): (u.w) u + A (w - (u.w) u) + B u x w.
  auto turn_constant = [&](const Eigen::Vector3d& u, const std::array<Interval, 3>& w,
                           const Polynomial& A, const Polynomial& B) {
    const Interval along = Interval(u.x()) * w[0] + Interval(u.y()) * w[1] + Interval(u.z()) * w[2];
    const std::array<Interval, 3> across = {Interval(u.y()) * w[2] - Interval(u.z()) * w[1],
                                            Interval(u.z()) * w[0] - Interval(u.x()) * w[2],
                                            Interval(u.x()) * w[1] - Interval(u.y()) * w[0]};
    Vector r;
    for (int k = 0; k < 3; ++k)
      r[k] = constant(along * Interval(u[k])) + constant(w[k] - along * Interval(u[k])) * A +
             constant(across[k]) * B;
    return r;
  };
  // R(u, Theta) x for a vector x of polynomials, through its auxiliary coordinates.
  auto turn_variable = [&](const Eigen::Vector3d& u, const Vector& x, const Polynomial& A,
                           const Polynomial& B, const std::string& name, int& beta_index,
                           int& gamma_index) {
    const Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
    auto along = [&](const Eigen::Vector3d& axis) {
      return constant(Interval(axis.x())) * x[0] + constant(Interval(axis.y())) * x[1] +
             constant(Interval(axis.z())) * x[2];
    };
    const Polynomial alpha = along(u);
    beta_index = define(name + "_beta", along(e1));
    gamma_index = define(name + "_gamma", along(e2));
    const Polynomial beta = var(beta_index), gamma = var(gamma_index);
    const Polynomial first = A * beta - B * gamma, second = B * beta + A * gamma;
    Vector r;
    for (int k = 0; k < 3; ++k)
      r[k] = constant(Interval(u[k])) * alpha + constant(Interval(e1[k])) * first +
             constant(Interval(e2[k])) * second;
    return r;
  };
  auto limits = [&](int i) { return finger.joints[static_cast<std::size_t>(i)].limits; };
  for (int last = finger.joint_count() - 1; last >= 0;) {
    int first = last;
    while (first > 0 && parallel(finger.joints[static_cast<std::size_t>(first - 1)].axis,
                                 finger.joints[static_cast<std::size_t>(last)].axis))
      --first;
    const Eigen::Vector3d& u = finger.joints[static_cast<std::size_t>(first)].axis;
    std::vector<Polynomial> A(finger.joints.size()), B(finger.joints.size());
    A[first] = var(v.cosine[first]);
    B[first] = var(v.sine[first]);
    ChainRunVariables run;
    run.first = first;
    run.last = last;
    run.absolute_cosine.push_back(v.cosine[first]);
    run.absolute_sine.push_back(v.sine[first]);
    Interval range = limits(first);
    for (int l = first + 1; l <= last; ++l) {
      const double sign = u.dot(finger.joints[static_cast<std::size_t>(l)].axis) > 0 ? 1.0 : -1.0;
      const Polynomial c = var(v.cosine[l]), s = var(v.sine[l]);
      const std::string k = std::to_string(l + 1);
      const int a = define(n + "_A" + k, A[l - 1] * c - constant(Interval(sign)) * B[l - 1] * s,
                           Interval(-1.0, 1.0));
      const int b = define(n + "_B" + k, B[l - 1] * c + constant(Interval(sign)) * A[l - 1] * s,
                           Interval(-1.0, 1.0));
      range = range + Interval(sign) * limits(l);
      add_arc_limits(system, a, b, range);
      A[l] = var(a);
      B[l] = var(b);
      run.absolute_cosine.push_back(a);
      run.absolute_sine.push_back(b);
    }
    const std::string name = n + "_" + std::to_string(last + 1);
    // The point: o_first + sum_l R(Theta_l)(o_{l+1} - o_l) + R(Theta_last)(x - o_last).
    const auto point_at = [&](int l) {
      return scaled_point(finger.joints[static_cast<std::size_t>(l)].point);
    };
    Vector point =
        constant_vector(finger.joints[static_cast<std::size_t>(first)].point, inverse_scale);
    for (int l = first; l < last; ++l) {
      const auto a = point_at(l), b = point_at(l + 1);
      point = point + turn_constant(u, {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, A[l], B[l]);
    }
    const auto o = point_at(last);
    if (rigid) {
      point = point +
              turn_constant(
                  u, {point_constant[0] - o[0], point_constant[1] - o[1], point_constant[2] - o[2]},
                  A[last], B[last]);
      out.normal = turn_constant(u, normal_constant, A[last], B[last]);
    } else {
      Vector relative;
      for (int k = 0; k < 3; ++k) relative[k] = out.point[k] - constant(o[k]);
      point = point + turn_variable(u, relative, A[last], B[last], name, run.beta, run.gamma);
      out.normal = turn_variable(u, out.normal, A[last], B[last], name + "_normal", run.normal_beta,
                                 run.normal_gamma);
    }
    v.runs.insert(v.runs.begin(), run);
    out.point = point;
    rigid = false;
    last = first - 1;
  }
  return out;
}

}  // namespace

GraspFormulation formulate_grasp(const HandModel& hand, const Grasp& grasp) {
  GraspFormulation f;
  PolynomialSystem& system = f.system;
  f.length_scale = hand.reach();
  const Interval inverse_scale = Interval(1.0) / Interval(f.length_scale);
  auto add = [&](const std::string& name, const Interval& domain, VariableRole role) {
    return system.add_variable({name, domain, role});
  };
  auto add_vector = [&](const std::string& name, const Interval& domain, VariableRole role) {
    std::array<int, 3> index{};
    for (int k = 0; k < 3; ++k) index[k] = add(name + "_" + "xyz"[k], domain, role);
    return index;
  };
  auto equal = [&](const Polynomial& a, const Polynomial& b) {
    system.add_constraint({a - b, Relation::kEqual, 0});
  };
  auto equal_vectors = [&](const Vector& a, const Vector& b) {
    for (int k = 0; k < 3; ++k) equal(a[k], b[k]);
  };
  auto var = [](int i) { return Polynomial::variable(i); };
  // An auxiliary variable equal to `definition`, its domain the definition's range (within
  // `bound` when given: the range of a wide sum overestimates what the geometry allows).
  // Widened by 1e-6 on each side: a definition whose range is a point (a coordinate the
  // geometry keeps at 0, as LEAP's normals have across the abduction axis) would otherwise
  // put its solutions on the domain's boundary, where certification cannot place them.
  auto define = [&](const std::string& name, const Polynomial& definition,
                    const Interval& bound = Interval::entire()) {
    const Interval range = definition.evaluate(system.domain()) + Interval(-1e-6, 1e-6);
    const int index = add(name, intersect(range, bound), VariableRole::kAuxiliary);
    equal(var(index), definition);
    f.definitions.emplace_back(index, definition);
    return index;
  };
  // An auxiliary vector equal to `definition`, its domain the definition's range.
  auto define_vector = [&](const std::string& name, const Vector& definition) {
    std::array<int, 3> index{};
    for (int k = 0; k < 3; ++k) {
      index[k] = add(name + "_" + "xyz"[k], definition[k].evaluate(system.domain()),
                     VariableRole::kAuxiliary);
      equal(var(index[k]), definition[k]);
    }
    return index;
  };
  auto constant = [](const Interval& c) { return Polynomial(c); };

  // Components of unit vectors: [-1, 1] is implied by the unit equations, and a component of
  // exactly +-1 (an object frame parallel to the palm's) must not sit on the domain's
  // boundary, where certification cannot place its root inside the domain; nor may |v| = |n^|
  // a rounding above 1 cut a root off.
  const Interval unit(-1.0 - 1e-9, 1.0 + 1e-9);
  // Original variables first (the solver judges solution boxes and splits on them): the object
  // frame o1, o2, its origin o0 (within the reach), and each finger's joint cosines and sines.
  f.o1 = add_vector("o1", unit, VariableRole::kOriginal);
  f.o2 = add_vector("o2", unit, VariableRole::kOriginal);
  double nearest = INFINITY;
  for (const auto& c : grasp.contacts) nearest = std::min(nearest, c.point.norm());
  // Each contact x_j = o0 + O x^_j lies within reach, so |o0| <= reach + |x^_j| for every j.
  const double origin_bound = ((Interval(f.length_scale) + Interval(nearest)) * inverse_scale).hi();
  f.origin = add_vector("o0", Interval(-origin_bound, origin_bound), VariableRole::kOriginal);

  int coupled = 0;
  const CouplingGroups groups = grasp_coupling_groups(hand, grasp, coupled);
  int freedoms = 0;
  for (std::size_t j = 0; j < grasp.contacts.size(); ++j) {
    FingerVariables v;
    v.finger = hand.find(grasp.contacts[j].finger);
    const FingerModel& m = hand.fingers[v.finger];
    freedoms += m.joint_count();
    v.cosine.assign(m.joints.size(), -1);
    v.sine.assign(m.joints.size(), -1);
    for (int i = 0; i < m.joint_count(); ++i) {
      const JointTie tie = groups.find(static_cast<int>(j), i);
      const Interval& limits = m.paper ? m.paper->limits[i] : m.joints[i].limits;
      if (tie.root_finger == static_cast<int>(j) && tie.root_joint == i) {
        const std::string k = std::to_string(i + 1);
        v.cosine[i] = add(m.name + "_c" + k, Interval(-1.0, 1.0), VariableRole::kOriginal);
        v.sine[i] = add(m.name + "_s" + k, Interval(-1.0, 1.0), VariableRole::kOriginal);
        equal(var(v.cosine[i]) * var(v.cosine[i]) + var(v.sine[i]) * var(v.sine[i]),
              constant(Interval(1.0)));
      } else if (tie.identity()) {
        const FingerVariables& root = tie.root_finger == static_cast<int>(j)
                                          ? v
                                          : f.fingers[static_cast<std::size_t>(tie.root_finger)];
        v.cosine[i] = root.cosine[tie.root_joint];
        v.sine[i] = root.sine[tie.root_joint];
      } else {
        continue;  // its own variables, auxiliary, after every original one (below)
      }
      add_arc_limits(system, v.cosine[i], v.sine[i], limits);
    }
    f.fingers.push_back(v);
    f.object_normals.push_back(grasp.contacts[j].normal);
  }
  // Joints coupled with a ratio of -1 or an offset: (c, s) = (cos o c_r - m sin o s_r,
  // sin o c_r + m cos o s_r), exact for theta = m theta_r + o, m = +-1.
  for (std::size_t j = 0; j < f.fingers.size(); ++j) {
    FingerVariables& v = f.fingers[j];
    const FingerModel& m = hand.fingers[v.finger];
    for (int i = 0; i < m.joint_count(); ++i) {
      if (v.cosine[i] >= 0) continue;
      const JointTie tie = groups.find(static_cast<int>(j), i);
      const FingerVariables& root = f.fingers[static_cast<std::size_t>(tie.root_finger)];
      const Polynomial c = var(root.cosine[tie.root_joint]), s = var(root.sine[tie.root_joint]);
      const Interval co = cos(Interval(tie.offset)), so = sin(Interval(tie.offset));
      const Interval ratio(tie.ratio);
      const std::string k = std::to_string(i + 1);
      v.cosine[i] = define(m.name + "_c" + k, constant(co) * c - constant(ratio * so) * s,
                           Interval(-1.0, 1.0));
      v.sine[i] = define(m.name + "_s" + k, constant(so) * c + constant(ratio * co) * s,
                         Interval(-1.0, 1.0));
      add_arc_limits(system, v.cosine[i], v.sine[i],
                     m.paper ? m.paper->limits[i] : m.joints[i].limits);
    }
  }
  f.expected_dimension = freedoms - coupled + 6 - 5 * static_cast<int>(grasp.contacts.size());

  // Auxiliary variables, each defined by equations (the solver contracts them but neither
  // splits on them nor minimises them by LP).
  f.o3 = add_vector("o3", unit, VariableRole::kAuxiliary);
  const Vector o1 = variable_vector(f.o1), o2 = variable_vector(f.o2), o3 = variable_vector(f.o3);
  const Vector o0 = variable_vector(f.origin);
  equal(dot(o1, o1), constant(Interval(1.0)));
  equal(dot(o2, o2), constant(Interval(1.0)));
  equal(dot(o1, o2), Polynomial());
  equal_vectors(o3, cross(o1, o2));

  for (std::size_t j = 0; j < grasp.contacts.size(); ++j) {
    const Contact& contact = grasp.contacts[j];
    FingerVariables& v = f.fingers[j];
    const FingerModel& finger = hand.fingers[v.finger];
    const std::string& n = finger.name;
    auto c = [&](int i) { return var(v.cosine[i]); };
    auto s = [&](int i) { return var(v.sine[i]); };
    Vector normal;
    // The fingertip point as its own (auxiliary) vector, so that the rigidity constraints
    // between fingertips below can use it: P = o0 + (o1, o2, o3) x^.
    auto contact_position = [&](const Vector& fingertip) {
      v.fingertip = define_vector(n + "_P", fingertip);
      equal_vectors(variable_vector(v.fingertip),
                    o0 + frame_times(o1, o2, o3, contact.point, inverse_scale));
    };
    if (finger.paper) {
      const PaperFinger& m = *finger.paper;
      // Absolute flexion angles theta_3 = phi_2 + phi_3, theta_4 = theta_3 + phi_4 (angle sums).
      for (int k = 0; k < 2; ++k) {
        const std::string name = std::to_string(k + 3);
        v.absolute_cosine[k] = add(n + "_a" + name, Interval(-1.0, 1.0), VariableRole::kAuxiliary);
        v.absolute_sine[k] = add(n + "_b" + name, Interval(-1.0, 1.0), VariableRole::kAuxiliary);
        const Polynomial pc = k == 0 ? c(1) : var(v.absolute_cosine[0]);
        const Polynomial ps = k == 0 ? s(1) : var(v.absolute_sine[0]);
        equal(var(v.absolute_cosine[k]), pc * c(k + 2) - ps * s(k + 2));
        equal(var(v.absolute_sine[k]), ps * c(k + 2) + pc * s(k + 2));
        Interval range = m.limits[1];
        for (int i = 2; i <= k + 2; ++i) range = range + m.limits[i];
        add_arc_limits(system, v.absolute_cosine[k], v.absolute_sine[k], range);
      }
      const Polynomial c2 = c(1), s2 = s(1), a3 = var(v.absolute_cosine[0]),
                       b3 = var(v.absolute_sine[0]), a4 = var(v.absolute_cosine[1]),
                       b4 = var(v.absolute_sine[1]);
      // In the finger's constant frame: r2 = c1 r0 - s1 e and w = r2 x r1 = c1 e + s1 r0 with
      // e = r0 x r1; phalanx i points along a_i r1 + b_i w, and t4 = r2 x p4 = a4 w - b4 r1.
      const Eigen::Vector3d& r1 = m.abduction_axis;
      const Eigen::Vector3d& r0 = m.zero_flexion_axis;
      const Eigen::Vector3d e = r0.cross(r1);
      const Vector r2 = scaled(c(0), constant_vector(r0)) + scaled(-s(0), constant_vector(e));
      // along_r1 + W w with W an auxiliary variable (defined by `along_w`): then w brings the
      // two products W c1 and W s1 instead of one per term of W.
      auto lever = [&](const Vector& along_r1, const Polynomial& along_w, const std::string& name) {
        const int index = add(name, along_w.evaluate(system.domain()), VariableRole::kAuxiliary);
        equal(var(index), along_w);
        const Polynomial W = var(index);
        return std::pair<int, Vector>(index, along_r1 + scaled(W * c(0), constant_vector(e)) +
                                                 scaled(W * s(0), constant_vector(r0)));
      };
      // Contact position: q1 + l2 p2 + l3 p3 + (r2, p4, t4) q^ = o0 + (o1, o2, o3) x^.
      const Interval l2 = Interval(m.proximal) * inverse_scale,
                     l3 = Interval(m.middle) * inverse_scale;
      const Interval tx = Interval(m.tip.x()) * inverse_scale,
                     ty = Interval(m.tip.y()) * inverse_scale,
                     tz = Interval(m.tip.z()) * inverse_scale;
      const Polynomial along_r1 =
          constant(l2) * c2 + constant(l3) * a3 + constant(ty) * a4 - constant(tz) * b4;
      const Polynomial along_w =
          constant(l2) * s2 + constant(l3) * b3 + constant(ty) * b4 + constant(tz) * a4;
      auto [position_lever, fingertip_offset] =
          lever(scaled(along_r1, constant_vector(r1)), along_w, n + "_W");
      v.position_lever = position_lever;
      contact_position(constant_vector(m.base, inverse_scale) + fingertip_offset +
                       scaled(constant(tx), r2));
      // Opposed outward normals: N = (r2, p4, t4) m^ = lambda v, v = -(o1, o2, o3) n^.
      const Eigen::Vector3d& mh = m.tip_normal;
      const Polynomial normal_r1 =
          constant(Interval(mh.y())) * a4 - constant(Interval(mh.z())) * b4;
      const Polynomial normal_w = constant(Interval(mh.y())) * b4 + constant(Interval(mh.z())) * a4;
      auto [normal_lever, normal_offset] =
          lever(scaled(normal_r1, constant_vector(r1)), normal_w, n + "_K");
      v.normal_lever = normal_lever;
      normal = normal_offset + scaled(constant(Interval(mh.x())), r2);
    } else {
      const ChainKinematics chain = chain_kinematics(finger, v, system, inverse_scale, define);
      contact_position(chain.point);
      normal = chain.normal;
    }
    // Opposed outward normals: N = lambda v, v = -(o1, o2, o3) n^.
    v.normal_scale = add(n + "_lambda", Interval(0.0, 2.0), VariableRole::kAuxiliary);
    v.opposed_normal = add_vector(n + "_v", unit, VariableRole::kAuxiliary);
    const Vector opposed = variable_vector(v.opposed_normal);
    equal_vectors(opposed,
                  scaled(constant(Interval(-1.0)), frame_times(o1, o2, o3, contact.normal)));
    equal_vectors(normal, scaled(var(v.normal_scale), opposed));
  }
  // Rigidity, written on the fingers alone: the fingertips of contacts i and j are as far apart
  // as the contact points on the object, |P_i - P_j|^2 = |x^_i - x^_j|^2. Implied by the
  // equations above, but there only through o1, o2, o3, whose orthonormality the relaxation
  // of a wide box barely retains; on the fingers it prunes from the first box. Written as two
  // inequalities so that the equations stay square (Krawczyk).
  for (std::size_t i = 0; i < f.fingers.size(); ++i)
    for (std::size_t j = i + 1; j < f.fingers.size(); ++j) {
      const Eigen::Vector3d d = grasp.contacts[i].point - grasp.contacts[j].point;
      Interval distance_squared(0.0);
      for (int k = 0; k < 3; ++k) distance_squared += sqr(Interval(d[k]) * inverse_scale);
      const Vector difference =
          variable_vector(f.fingers[i].fingertip) +
          scaled(constant(Interval(-1.0)), variable_vector(f.fingers[j].fingertip));
      f.fingertip_differences.push_back(
          define_vector("D_" + hand.fingers[f.fingers[i].finger].name + "_" +
                            hand.fingers[f.fingers[j].finger].name,
                        difference));
      const Vector D = variable_vector(f.fingertip_differences.back());
      // Loosened by 1e-9 (the squared reach as unit): still valid, and a certified enclosure
      // of a solution, which meets them only to within its width, then passes them too.
      const Polynomial length_squared = dot(D, D);
      system.add_constraint({length_squared - constant(Interval(distance_squared.lo() - 1e-9)),
                             Relation::kGreaterEqual, 0});
      system.add_constraint({length_squared - constant(Interval(distance_squared.hi() + 1e-9)),
                             Relation::kLessEqual, 0});
    }
  return f;
}

namespace {

// The paper's forward kinematics (paper eqs. 1-2, design.md section 2): r2 is r0 turned about r1
// by phi_1, p2 is r1 turned about r2 by phi_2, p3 and p4 turn on about r2 by phi_3 and phi_4;
// the contact point is q1 + l2 p2 + l3 p3 + (r2, p4, r2 x p4) q^.
Eigen::Vector3d paper_contact(const PaperFinger& m, const std::vector<double>& phi) {
  auto turn = [](const Eigen::Vector3d& v, const Eigen::Vector3d& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis.normalized()) * v;
  };
  const Eigen::Vector3d r2 = turn(m.zero_flexion_axis, m.abduction_axis, phi[0]);
  const Eigen::Vector3d p2 = turn(m.abduction_axis, r2, phi[1]);
  const Eigen::Vector3d p3 = turn(p2, r2, phi[2]), p4 = turn(p3, r2, phi[3]);
  Eigen::Matrix3d distal;
  distal << r2, p4, r2.cross(p4);
  return m.base + m.proximal * p2 + m.middle * p3 + distal * m.tip;
}

}  // namespace

std::vector<double> configuration_point(const GraspFormulation& f, const HandModel& hand,
                                        const HandConfiguration& configuration) {
  std::vector<double> x(f.system.size(), 0.0);
  const Eigen::Matrix4d& T = configuration.object_pose;
  const Eigen::Matrix3d O = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d o3 = O.col(0).cross(O.col(1));
  for (int k = 0; k < 3; ++k) {
    x[f.o1[k]] = T(k, 0);
    x[f.o2[k]] = T(k, 1);
    x[f.o3[k]] = o3[k];
    x[f.origin[k]] = T(k, 3) / f.length_scale;
  }
  for (std::size_t j = 0; j < f.fingers.size(); ++j) {
    const FingerVariables& v = f.fingers[j];
    const FingerModel& finger = hand.fingers[v.finger];
    const auto& phi = configuration.joints[j];
    // A coupled joint takes its partner's variables; write each pair once, from the partner
    // (the lower joint), so that a configuration breaking a coupling violates the equations.
    for (int i = finger.joint_count() - 1; i >= 0; --i) {
      x[v.cosine[i]] = std::cos(phi[i]);
      x[v.sine[i]] = std::sin(phi[i]);
    }
    if (finger.paper) {
      const PaperFinger& m = *finger.paper;
      const double theta3 = phi[1] + phi[2], theta4 = theta3 + phi[3];
      const double a3 = std::cos(theta3), b3 = std::sin(theta3), a4 = std::cos(theta4),
                   b4 = std::sin(theta4);
      x[v.absolute_cosine[0]] = a3;
      x[v.absolute_sine[0]] = b3;
      x[v.absolute_cosine[1]] = a4;
      x[v.absolute_sine[1]] = b4;
      const double s = 1.0 / f.length_scale;
      x[v.position_lever] =
          s * (m.proximal * std::sin(phi[1]) + m.middle * b3 + m.tip.y() * b4 + m.tip.z() * a4);
      x[v.normal_lever] = m.tip_normal.y() * b4 + m.tip_normal.z() * a4;
    }
    // N = lambda v with |N| = |m^| and |v| = |n^|: 1 up to the rounding of the unit vectors.
    x[v.normal_scale] = finger.paper ? 1.0 : finger.tip_normal.norm() / f.object_normals[j].norm();
    const Eigen::Vector3d opposed = -(O * f.object_normals[j]);
    // The paper's finger by the paper's kinematics, the terms its equations have.
    const Eigen::Vector3d tip =
        (finger.paper ? paper_contact(*finger.paper, phi) : finger_contact(finger, phi).point) /
        f.length_scale;
    for (int k = 0; k < 3; ++k) {
      x[v.opposed_normal[k]] = opposed[k];
      x[v.fingertip[k]] = tip[k];
    }
  }
  // The general fingers' auxiliary variables, each from those defined before it.
  for (const auto& [index, definition] : f.definitions)
    x[static_cast<std::size_t>(index)] = definition.evaluate(x).mid();
  // The fingertip differences, in the order formulate_grasp adds them.
  for (std::size_t i = 0, pair = 0; i < f.fingers.size(); ++i)
    for (std::size_t j = i + 1; j < f.fingers.size(); ++j, ++pair)
      for (int k = 0; k < 3; ++k)
        x[f.fingertip_differences[pair][k]] =
            x[f.fingers[i].fingertip[k]] - x[f.fingers[j].fingertip[k]];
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
    const FingertipContact tip = finger_contact(m, configuration.joints[j]);
    r.distance = std::max(r.distance, (tip.point - (o0 + O * c.point)).norm());
    const Eigen::Vector3d& a = tip.normal;
    const Eigen::Vector3d b = -(O * c.normal);
    r.normal_angle = std::max(r.normal_angle, std::atan2(a.cross(b).norm(), a.dot(b)));
  }
  return r;
}

}  // namespace allgrasp

namespace allgrasp {

HandConfiguration decode_configuration(const GraspFormulation& f, const Box& box) {
  HandConfiguration c;
  for (const auto& v : f.fingers) {
    std::vector<double> theta(v.cosine.size());
    for (std::size_t i = 0; i < theta.size(); ++i)
      theta[i] = std::atan2(box[v.sine[i]].mid(), box[v.cosine[i]].mid());
    c.joints.push_back(theta);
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
