#include "allgrasp/hand/FingerInverseKinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

using Vector = std::array<Interval, 3>;

Interval dot(const Vector& a, const Eigen::Vector3d& b) {
  return a[0] * Interval(b.x()) + a[1] * Interval(b.y()) + a[2] * Interval(b.z());
}

Vector scaled_vector(const Eigen::Vector3d& v, const Interval& scale) {
  return {Interval(v.x()) * scale, Interval(v.y()) * scale, Interval(v.z()) * scale};
}

// Pieces of a general finger's first joint contracted apart (ChainInverseKinematics).
constexpr int kChainSlices = 8;

// atan2(s, c) over the box, on the branch of its centre; the whole line when the box holds
// the origin.
Interval direction(const Interval& c, const Interval& s) {
  return angle_enclosure(c, s, Interval::entire());
}

}  // namespace

FingerInverseKinematics::FingerInverseKinematics(const HandModel& hand, const Grasp& grasp,
                                                 const GraspFormulation& f)
    : o1_(f.o1), o2_(f.o2), o3_(f.o3), origin_(f.origin) {
  const Interval inverse_scale = Interval(1.0) / Interval(f.length_scale);
  for (std::size_t j = 0; j < f.fingers.size(); ++j) {
    const FingerVariables& v = f.fingers[j];
    Finger finger;
    finger.variables = v;
    finger.contact_point = scaled_vector(grasp.contacts[j].point, inverse_scale);
    finger.object_normal = f.object_normals[j];
    // A general finger: the chain sweep (ChainInverseKinematics).
    finger.paper = hand.fingers[v.finger].paper.has_value();
    if (!finger.paper) {
      finger.chain = static_cast<int>(chains_.size());
      chains_.emplace_back(hand.fingers[v.finger], v, f.length_scale, f.object_normals[j]);
      fingers_.push_back(finger);
      continue;
    }
    const PaperFinger& m = *hand.fingers[v.finger].paper;
    const std::string& name = hand.fingers[v.finger].name;
    finger.r0 = m.zero_flexion_axis;
    finger.r1 = m.abduction_axis;
    finger.e = m.zero_flexion_axis.cross(m.abduction_axis);  // as the formulation computes it
    finger.base = scaled_vector(m.base, inverse_scale);
    finger.proximal = Interval(m.proximal) * inverse_scale;
    finger.middle = Interval(m.middle) * inverse_scale;
    finger.tip = scaled_vector(m.tip, inverse_scale);
    finger.tip_normal = m.tip_normal;
    // Coupled joints share variables: each joint's range is what all its partners allow.
    for (int i = 0; i < 4; ++i) {
      finger.limits[i] = m.limits[i];
      for (int k = 0; k < 4; ++k)
        if (k != i && v.cosine[k] == v.cosine[i])
          finger.limits[i] = intersect(finger.limits[i], angle_in_domain(m.limits[k], m.limits[i]));
    }
    finger.flexion_range = finger.limits[1] + finger.limits[2] + finger.limits[3];
    // The axes are constants of the formulation, orthonormal only to within rounding: with
    // M = (r0, e, r1) and E = M^T M - I, coordinates M^-1 y lie within eta |M^T y| of M^T y,
    // eta = |E| / (1 - |E|) (infinity norms), and M's singular values within sqrt(1 -+ |E|).
    const std::array<Eigen::Vector3d, 3> axes = {finger.r0, finger.e, finger.r1};
    double norm = 0;
    for (int a = 0; a < 3; ++a) {
      double row = 0;
      for (int b = 0; b < 3; ++b) {
        Interval g = Interval(axes[a].x()) * Interval(axes[b].x()) +
                     Interval(axes[a].y()) * Interval(axes[b].y()) +
                     Interval(axes[a].z()) * Interval(axes[b].z());
        if (a == b) g -= Interval(1.0);
        row = (Interval(row) + Interval(g.magnitude())).hi();
      }
      norm = std::max(norm, row);
    }
    if (!(norm < 0.25))
      throw std::invalid_argument("finger '" + name + "': axes far from orthonormal");
    finger.coordinate_error = (Interval(norm) / (Interval(1.0) - Interval(norm))).hi();
    // N = lambda v (the formulation's normal equation): |v| = |n^| since O is a rotation,
    // |N| = |M alpha| with |alpha| = |m^|, so lambda = |N| / |v| lies in this interval.
    Interval tip_norm2(0.0), object_norm2(0.0);
    for (int k = 0; k < 3; ++k) {
      tip_norm2 += sqr(Interval(m.tip_normal[k]));
      object_norm2 += sqr(Interval(finger.object_normal[k]));
    }
    finger.tip_normal_norm2 = tip_norm2;
    // (m_y, m_z) = |m_yz| (cos, sin) of normal_offset; the same for the tip's (t_y, t_z).
    finger.normal_yz = sqrt(sqr(Interval(m.tip_normal.y())) + sqr(Interval(m.tip_normal.z())));
    finger.normal_offset = direction(Interval(m.tip_normal.y()), Interval(m.tip_normal.z()));
    finger.tip_yz = sqrt(sqr(finger.tip[1]) + sqr(finger.tip[2]));
    finger.tip_offset = direction(finger.tip[1], finger.tip[2]);
    finger.normal_scale =
        sqrt(tip_norm2 / object_norm2) *
        sqrt(hull(Interval(1.0) - Interval(norm), Interval(1.0) + Interval(norm)));
    fingers_.push_back(finger);
  }
  // Every well-conditioned triple of columns gives a valid enclosure of O; the best few are
  // intersected.
  std::vector<Column> columns;
  for (std::size_t j = 1; j < f.fingers.size(); ++j) {
    Column c{(grasp.contacts[j].point - grasp.contacts[0].point) / f.length_scale,
             {},
             static_cast<int>(j),
             false};
    for (int k = 0; k < 3; ++k)
      c.exact[k] = fingers_[j].contact_point[k] - fingers_[0].contact_point[k];
    columns.push_back(c);
  }
  for (std::size_t j = 0; j < f.fingers.size(); ++j) {
    const Eigen::Vector3d& n = f.object_normals[j];
    columns.push_back(
        {n, {Interval(n.x()), Interval(n.y()), Interval(n.z())}, static_cast<int>(j), true});
  }
  std::vector<std::pair<double, PoseSolve>> candidates;
  for (std::size_t a = 0; a < columns.size(); ++a)
    for (std::size_t b = a + 1; b < columns.size(); ++b)
      for (std::size_t c = b + 1; c < columns.size(); ++c) {
        Eigen::Matrix3d A;
        A << columns[a].object, columns[b].object, columns[c].object;
        const Eigen::JacobiSVD<Eigen::Matrix3d> svd(A);
        const double condition = svd.singularValues()(0) / svd.singularValues()(2);
        if (!(condition < 1e3)) continue;
        PoseSolve p{{columns[a], columns[b], columns[c]}, A.inverse(), {}};
        for (int r = 0; r < 3; ++r)
          for (int q = 0; q < 3; ++q) {
            Interval x(r == q ? 1.0 : 0.0);
            for (int k = 0; k < 3; ++k) x -= p.columns[k].exact[r] * Interval(p.inverse(k, q));
            p.residual[r][q] = x;
          }
        candidates.emplace_back(condition, p);
      }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t i = 0; i < candidates.size() && i < 6; ++i)
    pose_solves_.push_back(candidates[i].second);
}

bool FingerInverseKinematics::contract_pose(Box& box) const {
  const std::array<const std::array<int, 3>*, 3> frame = {&o1_, &o2_, &o3_};
  for (const PoseSolve& p : pose_solves_) {
    // B: the palm-frame images of the three columns.
    std::array<Vector, 3> B;
    for (int q = 0; q < 3; ++q) {
      const Column& c = p.columns[q];
      const FingerVariables& v = fingers_[c.contact].variables;
      for (int k = 0; k < 3; ++k)
        B[q][k] = c.normal ? -box[v.opposed_normal[k]]
                           : box[v.fingertip[k]] - box[fingers_[0].variables.fingertip[k]];
    }
    // O A = B gives O = O A R + O (I - A R) = B R + O (I - A R) for any R (R ~ A^-1, so the
    // last term is tiny): enclosed with the box's own O there and A's exact columns.
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) {
        Interval x(0.0);
        for (int k = 0; k < 3; ++k) {
          x += B[k][r] * Interval(p.inverse(k, q));
          x += box[(*frame[k])[r]] * p.residual[k][q];
        }
        if (!box[(*frame[q])[r]].intersect_with(x)) return false;
      }
  }
  // The origin from each contact: o0 = P_j - O x^_j.
  for (const Finger& finger : fingers_)
    for (int k = 0; k < 3; ++k) {
      Interval x = box[finger.variables.fingertip[k]];
      for (int q = 0; q < 3; ++q) x -= box[(*frame[q])[k]] * finger.contact_point[q];
      if (!box[origin_[k]].intersect_with(x)) return false;
    }
  return true;
}

FingerInverseKinematics::Vector FingerInverseKinematics::coordinates(const Finger& f,
                                                                     const Vector& y) const {
  Vector c = {dot(y, f.r0), dot(y, f.e), dot(y, f.r1)};
  const double size = std::max({c[0].magnitude(), c[1].magnitude(), c[2].magnitude()});
  const double error = (Interval(f.coordinate_error) * Interval(size)).hi();
  for (auto& x : c) x += Interval(-error, error);
  return c;
}

void FingerInverseKinematics::contract(Box& box) {
  if (box.is_empty()) return;
  // Pose to joints to fingertips to pose, while the pose still shrinks.
  for (int round = 0; round < 6; ++round) {
    const Box before = box;
    for (const auto& finger : fingers_) {
      const bool fits = finger.paper ? contract_finger(finger, box)
                                     : chains_[static_cast<std::size_t>(finger.chain)].contract(
                                           box, kChainSlices);
      if (!fits) {
        box.set_empty();
        return;
      }
    }
    if (!contract_pose(box)) {
      box.set_empty();
      return;
    }
    double gain = 0;
    for (const auto* index : {&o1_, &o2_, &origin_})
      for (int i : *index) {
        const double w = before[i].width();
        if (w > 0) gain = std::max(gain, 1 - box[i].width() / w);
      }
    if (gain < 0.1) return;
  }
}

bool FingerInverseKinematics::place_contact(const Finger& f, Box& box) const {
  const FingerVariables& v = f.variables;
  // The contact point x = o0 + O x^ and the opposed object normal v = -O n^ (palm frame).
  for (int k = 0; k < 3; ++k) {
    const Interval a = box[o1_[k]], b = box[o2_[k]], c = box[o3_[k]];
    const Eigen::Vector3d& n = f.object_normal;
    if (!box[v.opposed_normal[k]].intersect_with(
            -(Interval(n.x()) * a + Interval(n.y()) * b + Interval(n.z()) * c)) ||
        !box[v.fingertip[k]].intersect_with(box[origin_[k]] + f.contact_point[0] * a +
                                            f.contact_point[1] * b + f.contact_point[2] * c))
      return false;
  }
  return true;
}

bool FingerInverseKinematics::contract_finger(const Finger& f, Box& box) const {
  const FingerVariables& v = f.variables;
  if (!place_contact(f, box)) return false;
  Vector point, normal;
  for (int k = 0; k < 3; ++k) {
    point[k] = box[v.fingertip[k]];
    normal[k] = box[v.opposed_normal[k]];
  }
  const Interval lambda = intersect(box[v.normal_scale], f.normal_scale);
  if (lambda.is_empty()) return false;
  // In the finger's constant frame (r0, e, r1), with r2 = c1 r0 - s1 e, w = c1 e + s1 r0:
  //   N = lambda v  has coordinates  (m_x c1 + K s1, K c1 - m_x s1, A),
  //   P - q1        has coordinates  (t_x c1 + W s1, W c1 - t_x s1, U),
  // where (A, K) = R(theta) (m_y, m_z) and (U, W) = l2 (c2, s2) + l3 (a3, b3) + R(theta) (t_y,
  // t_z).
  Vector n = coordinates(f, normal);
  for (auto& x : n) x *= lambda;
  Vector offset;
  for (int k = 0; k < 3; ++k) offset[k] = point[k] - f.base[k];
  const Vector d = coordinates(f, offset);

  // What the box allows already: each joint's angle, and theta.
  std::array<Interval, 4> prior;
  for (int i = 0; i < 4; ++i) {
    prior[i] = angle_in_domain(angle_enclosure(box[v.cosine[i]], box[v.sine[i]], f.limits[i]),
                               f.limits[i]);
    if (prior[i].is_empty()) return false;
  }
  Interval theta_prior = intersect(
      angle_in_domain(
          angle_enclosure(box[v.absolute_cosine[1]], box[v.absolute_sine[1]], f.flexion_range),
          f.flexion_range),
      prior[1] + prior[2] + prior[3]);
  if (theta_prior.is_empty()) return false;

  const Eigen::Vector3d& m = f.tip_normal;
  // Abduction: rho cos(phi_1 + beta) = m_x with (n_0, n_e) = rho (cos beta, sin beta).
  std::vector<Interval> abductions;
  const Interval beta = direction(n[0], n[1]);
  if (!beta.is_bounded()) {
    abductions.push_back(prior[0]);
  } else {
    const Interval rho = sqrt(intersect(sqr(n[0]) + sqr(n[1]), f.tip_normal_norm2 - sqr(n[2])));
    const Interval half = acos(Interval(m.x()) / rho);
    if (half.is_empty()) return false;
    for (double sign : {1.0, -1.0}) {
      const Interval phi =
          intersect(angle_in_domain(Interval(sign) * half - beta, f.limits[0]), prior[0]);
      if (!phi.is_empty()) abductions.push_back(phi);
    }
  }
  const Interval& normal_offset = f.normal_offset;  // atan2(m_z, m_y)

  std::array<Interval, 4> joints;
  joints.fill(Interval::empty());
  Vector fk_normal, fk_point;
  fk_normal.fill(Interval::empty());
  fk_point.fill(Interval::empty());
  Interval theta_all = Interval::empty(), theta3_all = Interval::empty();
  Interval position_lever = Interval::empty(), normal_lever = Interval::empty();
  const Interval l2 = f.proximal, l3 = f.middle;
  for (const Interval& phi1 : abductions) {
    const Interval c1 = cos(phi1), s1 = sin(phi1);
    const Interval K = intersect(n[0] * s1 + n[1] * c1, box[v.normal_lever]);
    const Interval A = n[2];
    if (K.is_empty()) continue;
    // theta from (A, K) = R(theta) (m_y, m_z), unless the tip normal is along r2.
    Interval theta = theta_prior;
    if (normal_offset.is_bounded()) {
      const Interval turned = angle_enclosure(A, K, f.flexion_range + normal_offset);
      theta = intersect(angle_in_domain(turned - normal_offset, f.flexion_range), theta_prior);
    }
    if (theta.is_empty()) continue;
    const Interval a4 = cos(theta), b4 = sin(theta);
    // The fingertip point lies in the flexion plane through the base: the r2 coordinate of
    // P - q1 is the tip's offset t_x along r2.
    if (!(d[0] * c1 - d[1] * s1).intersects(f.tip[0])) continue;
    const Interval W = intersect(d[0] * s1 + d[1] * c1, box[v.position_lever]);
    if (W.is_empty()) continue;
    // The wrist-to-middle-joint vector (u, w) = l2 (c2, s2) + l3 (a3, b3).
    const Interval u = d[2] - f.tip[1] * a4 + f.tip[2] * b4;
    const Interval w = W - f.tip[1] * b4 - f.tip[2] * a4;
    const Interval elbow = acos((sqr(u) + sqr(w) - sqr(l2) - sqr(l3)) / (Interval(2.0) * l2 * l3));
    if (elbow.is_empty()) continue;
    const Interval heading = direction(u, w);
    for (double sign : {1.0, -1.0}) {
      std::array<Interval, 4> phi = prior;
      phi[0] = phi1;
      phi[2] = intersect(angle_in_domain(Interval(sign) * elbow, f.limits[2]), prior[2]);
      if (phi[2].is_empty()) continue;
      // phi_2 = atan2(w, u) - atan2(l3 s3, l2 + l3 c3).
      const Interval bend = direction(l2 + l3 * cos(phi[2]), l3 * sin(phi[2]));
      if (heading.is_bounded() && bend.is_bounded())
        phi[1] = intersect(angle_in_domain(heading - bend, f.limits[1]), prior[1]);
      Interval t = theta;
      // theta = phi_2 + phi_3 + phi_4 holds for the angles themselves (each in its range), and
      // coupled joints are equal up to turns: two sweeps bring each into line with the rest.
      bool empty = phi[1].is_empty();
      for (int sweep = 0; sweep < 2 && !empty; ++sweep) {
        phi[3] = intersect(phi[3], t - phi[1] - phi[2]);
        phi[2] = intersect(phi[2], t - phi[1] - phi[3]);
        phi[1] = intersect(phi[1], t - phi[2] - phi[3]);
        t = intersect(t, phi[1] + phi[2] + phi[3]);
        for (int i = 0; i < 4; ++i)
          for (int k = 0; k < 4; ++k)
            if (k != i && v.cosine[k] == v.cosine[i])
              phi[i] = intersect(phi[i], angle_in_domain(phi[k], f.limits[i]));
        for (const auto& x : phi) empty = empty || x.is_empty();
        empty = empty || t.is_empty();
      }
      if (empty) continue;
      // Forward kinematics of what is left: the fingertip's normal and point (palm frame),
      // which the equations P = o0 + O x^ and v = -O n^ carry back to the pose.
      const Interval c1b = cos(phi[0]), s1b = sin(phi[0]);
      const Interval A_n = f.normal_yz * cos(t + normal_offset),
                     K_n = f.normal_yz * sin(t + normal_offset);
      const Interval n0 = Interval(m.x()) * c1b + K_n * s1b, ne = K_n * c1b - Interval(m.x()) * s1b;
      const Interval theta3 = intersect(phi[1] + phi[2], t - phi[3]);
      const Interval U = l2 * cos(phi[1]) + l3 * cos(theta3) + f.tip_yz * cos(t + f.tip_offset);
      const Interval Wb =
          intersect(W, l2 * sin(phi[1]) + l3 * sin(theta3) + f.tip_yz * sin(t + f.tip_offset));
      if (theta3.is_empty() || Wb.is_empty()) continue;
      const Interval d0 = f.tip[0] * c1b + Wb * s1b, de = Wb * c1b - f.tip[0] * s1b;
      for (int k = 0; k < 3; ++k) {
        const Interval r0 = Interval(f.r0[k]), e = Interval(f.e[k]), r1 = Interval(f.r1[k]);
        fk_normal[k] = hull(fk_normal[k], (n0 * r0 + ne * e + A_n * r1) / lambda);
        fk_point[k] = hull(fk_point[k], f.base[k] + d0 * r0 + de * e + U * r1);
      }
      for (int i = 0; i < 4; ++i) joints[i] = hull(joints[i], phi[i]);
      theta_all = hull(theta_all, t);
      theta3_all = hull(theta3_all, phi[1] + phi[2]);
      position_lever = hull(position_lever, W);
      normal_lever = hull(normal_lever, K);
    }
  }
  if (theta_all.is_empty()) return false;
  auto narrow = [&](int index, const Interval& value) {
    return box[static_cast<std::size_t>(index)].intersect_with(value);
  };
  bool ok = true;
  for (int i = 0; i < 4; ++i)
    ok = ok && narrow(v.cosine[i], cos(joints[i])) && narrow(v.sine[i], sin(joints[i]));
  ok = ok && narrow(v.absolute_cosine[0], cos(theta3_all)) &&
       narrow(v.absolute_sine[0], sin(theta3_all)) &&
       narrow(v.absolute_cosine[1], cos(theta_all)) && narrow(v.absolute_sine[1], sin(theta_all)) &&
       narrow(v.position_lever, position_lever) && narrow(v.normal_lever, normal_lever) &&
       narrow(v.normal_scale, lambda);
  for (int k = 0; k < 3 && ok; ++k)
    ok = narrow(v.opposed_normal[k], fk_normal[k]) && narrow(v.fingertip[k], fk_point[k]);
  return ok;
}

}  // namespace allgrasp
