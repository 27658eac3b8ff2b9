#include "allgrasp/hand/ChainInverseKinematics.hpp"

#include <algorithm>
#include <cmath>

#include "allgrasp/solver/Contractor.hpp"
#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

using Vector = ChainInverseKinematics::Vector;

Vector constant(const Eigen::Vector3d& v, const Interval& scale = Interval(1.0)) {
  return {Interval(v.x()) * scale, Interval(v.y()) * scale, Interval(v.z()) * scale};
}
Interval dot(const Eigen::Vector3d& a, const Vector& b) {
  return Interval(a.x()) * b[0] + Interval(a.y()) * b[1] + Interval(a.z()) * b[2];
}
Interval dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vector operator+(const Vector& a, const Vector& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vector operator-(const Vector& a, const Vector& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vector times(const Interval& k, const Eigen::Vector3d& v) {
  return {k * Interval(v.x()), k * Interval(v.y()), k * Interval(v.z())};
}
bool empty(const Vector& x) { return x[0].is_empty() || x[1].is_empty() || x[2].is_empty(); }

// { A p + B q : p, q in the intervals, (A, B) = (cos t, sin t), t in theta }: the product form
// and the polar one |(p, q)| cos(t - atan2(q, p)), which is exact for point p, q however wide
// theta is.
Interval turned(const Interval& p, const Interval& q, const Interval& A, const Interval& B,
                const Interval& theta) {
  Interval direct = A * p + B * q;
  if (theta.is_bounded() && !(p.contains(0.0) && q.contains(0.0))) {
    const Interval psi = angle_enclosure(p, q, Interval::entire());
    if (psi.is_bounded()) direct = intersect(direct, sqrt(sqr(p) + sqr(q)) * cos(theta - psi));
  }
  return direct;
}

// The angles t in `prior` with A a + B b in c, (A, B) = (cos t, sin t): a rho cos(t - psi) = c
// has the branches psi +- acos(c / rho).
Interval solve_turn(const Interval& a, const Interval& b, const Interval& c,
                    const Interval& prior) {
  if (a.contains(0.0) && b.contains(0.0)) return prior;
  const Interval psi = angle_enclosure(a, b, Interval::entire());
  if (!psi.is_bounded()) return prior;
  const Interval ratio = intersect(c / sqrt(sqr(a) + sqr(b)), Interval(-1.0, 1.0));
  if (ratio.is_empty()) return Interval::empty();
  const Interval half = acos(ratio);
  return hull(angle_in_domain(psi + half, prior), angle_in_domain(psi - half, prior));
}

// The angles t in `prior` with V = A p + B q (three equations): through the normal equations
// (exact consequences of the three), solved by Cramer's rule.
Interval solve_turn(const Vector& p, const Vector& q, const Vector& V, const Interval& prior) {
  const Interval pp = dot(p, p), pq = dot(p, q), qq = dot(q, q), pv = dot(p, V), qv = dot(q, V);
  const Interval det = pp * qq - sqr(pq);
  if (det.contains(0.0)) return prior;
  const Interval A = (qq * pv - pq * qv) / det, B = (pp * qv - pq * pv) / det;
  if (A.contains(0.0) && B.contains(0.0)) return prior;
  const Interval angle = angle_enclosure(A, B, Interval::entire());
  if (!angle.is_bounded()) return prior;
  return angle_in_domain(angle, prior);
}

// t in prior with (f, g) = R(t) (beta, gamma): the difference of the two angles.
Interval angle_between(const Interval& beta, const Interval& gamma, const Interval& f,
                       const Interval& g, const Interval& prior) {
  if ((beta.contains(0.0) && gamma.contains(0.0)) || (f.contains(0.0) && g.contains(0.0)))
    return prior;
  const Interval from = angle_enclosure(beta, gamma, Interval::entire());
  const Interval to = angle_enclosure(f, g, Interval::entire());
  if (!from.is_bounded() || !to.is_bounded()) return prior;
  return angle_in_domain(to - from, prior);
}

// A turn of a constant vector w about u, as the formulation writes it (turn_constant):
// (u.w) u + A (w - (u.w) u) + B u x w.
struct ConstantTurn {
  Interval along;
  Vector in_plane, across;  // w - (u.w) u and u x w
  ConstantTurn(const Eigen::Vector3d& u, const Vector& w) {
    along = dot(u, w);
    for (int k = 0; k < 3; ++k) in_plane[k] = w[k] - along * Interval(u[k]);
    across = {Interval(u.y()) * w[2] - Interval(u.z()) * w[1],
              Interval(u.z()) * w[0] - Interval(u.x()) * w[2],
              Interval(u.x()) * w[1] - Interval(u.y()) * w[0]};
  }
  Vector at(const Eigen::Vector3d& u, const Interval& A, const Interval& B,
            const Interval& theta) const {
    Vector r;
    for (int k = 0; k < 3; ++k)
      r[k] = along * Interval(u[k]) + turned(in_plane[k], across[k], A, B, theta);
    return r;
  }
  // The turned vector less its part along u: what determines the angle.
  Vector moving(const Eigen::Vector3d& u, const Vector& turned_vector) const {
    Vector r;
    for (int k = 0; k < 3; ++k) r[k] = turned_vector[k] - along * Interval(u[k]);
    return r;
  }
};

}  // namespace

Vector ChainInverseKinematics::LinearInverse::solve(const Vector& y, const Vector& prior) const {
  Vector x;
  for (int r = 0; r < 3; ++r) {
    Interval v(0.0);
    for (int k = 0; k < 3; ++k) v += Interval(approximate(r, k)) * y[k] + residual[r][k] * prior[k];
    x[r] = intersect(v, prior[r]);
  }
  return x;
}

namespace {

// R ~ M^-1 and I - R M enclosed, for y = M x.
template <class Inverse>
Inverse linear_inverse(const Eigen::Matrix3d& M) {
  Inverse inverse;
  inverse.approximate = M.inverse();
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) {
      Interval x(r == q ? 1.0 : 0.0);
      for (int k = 0; k < 3; ++k) x -= Interval(inverse.approximate(r, k)) * Interval(M(k, q));
      inverse.residual[r][q] = x;
    }
  return inverse;
}

}  // namespace

ChainInverseKinematics::ChainInverseKinematics(const FingerModel& finger,
                                               const FingerVariables& variables,
                                               double length_scale,
                                               const Eigen::Vector3d& object_normal)
    : variables_(variables) {
  const Interval inverse_scale = Interval(1.0) / Interval(length_scale);
  for (const auto& joint : finger.joints) limits_.push_back(joint.limits);
  double gram_error = 0;
  for (const ChainRunVariables& rv : variables.runs) {
    Run run;
    run.variables = rv;
    run.axis = finger.joints[static_cast<std::size_t>(rv.first)].axis;
    run.e1 = run.axis.unitOrthogonal();  // as chain_kinematics chooses them
    run.e2 = run.axis.cross(run.e1);
    Interval range = finger.joints[static_cast<std::size_t>(rv.first)].limits;
    run.ranges.push_back(range);
    run.signs.push_back(1.0);
    for (int l = rv.first + 1; l <= rv.last; ++l) {
      const double sign =
          run.axis.dot(finger.joints[static_cast<std::size_t>(l)].axis) > 0 ? 1.0 : -1.0;
      range = range + Interval(sign) * finger.joints[static_cast<std::size_t>(l)].limits;
      run.ranges.push_back(range);
      run.signs.push_back(sign);
    }
    auto point = [&](int l) {
      return constant(finger.joints[static_cast<std::size_t>(l)].point, inverse_scale);
    };
    for (int l = rv.first; l < rv.last; ++l) run.offsets.push_back(point(l + 1) - point(l));
    run.first_point = point(rv.first);
    run.last_point = point(rv.last);
    Eigen::Matrix3d frame;
    frame << run.axis, run.e1, run.e2;
    run.from_frame = linear_inverse<LinearInverse>(frame);
    run.to_frame = linear_inverse<LinearInverse>(frame.transpose());
    // How far (u, e1, e2) is from orthonormal: each turn scales lengths by 1 within it.
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        Interval g = Interval(frame(0, a)) * Interval(frame(0, b)) +
                     Interval(frame(1, a)) * Interval(frame(1, b)) +
                     Interval(frame(2, a)) * Interval(frame(2, b));
        if (a == b) g -= Interval(1.0);
        gram_error = (Interval(gram_error) + Interval(g.magnitude())).hi();
      }
    runs_.push_back(run);
  }
  tip_point_ = constant(finger.tip_frame * finger.tip, inverse_scale);
  tip_normal_ = constant(finger.tip_frame.linear() * finger.tip_normal);
  // N = lambda v with |v| = |n^| (O is a rotation at every solution) and |N| = |m^| up to the
  // near-rotations' scaling, each within 1 +- 4 x their Gram error (a generous bound).
  const Interval slack = Interval(4.0) * Interval(gram_error) + Interval(1e-14);
  normal_scale_ =
      sqrt(dot(tip_normal_, tip_normal_) / dot(constant(object_normal), constant(object_normal))) *
      Interval((Interval(1.0) - slack).lo(), (Interval(1.0) + slack).hi());
}

bool ChainInverseKinematics::read_angles(const Box& box, Angles& a) const {
  a.joint.resize(limits_.size());
  for (std::size_t i = 0; i < limits_.size(); ++i) {
    a.joint[i] = angle_in_domain(
        angle_enclosure(box[variables_.cosine[i]], box[variables_.sine[i]], limits_[i]),
        limits_[i]);
    if (a.joint[i].is_empty()) return false;
  }
  a.absolute.assign(runs_.size(), {});
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const Run& run = runs_[r];
    for (std::size_t k = 0; k < run.ranges.size(); ++k) {
      const int l = run.variables.first + static_cast<int>(k);
      Interval theta =
          k == 0 ? a.joint[l]
                 : angle_in_domain(a.absolute[r][k - 1] + Interval(run.signs[k]) * a.joint[l],
                                   run.ranges[k]);
      if (k > 0)
        theta = intersect(
            theta,
            angle_in_domain(angle_enclosure(box[run.variables.absolute_cosine[k]],
                                            box[run.variables.absolute_sine[k]], run.ranges[k]),
                            run.ranges[k]));
      if (theta.is_empty()) return false;
      a.absolute[r].push_back(theta);
    }
  }
  return consistent(a);
}

// Theta_l = Theta_{l-1} + sign theta_l holds for the angles themselves (each in its range):
// two sweeps bring joints and absolute angles into line.
bool ChainInverseKinematics::consistent(Angles& a) const {
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const Run& run = runs_[r];
    std::vector<Interval>& theta = a.absolute[r];
    const int first = run.variables.first;
    for (int sweep = 0; sweep < 2; ++sweep) {
      if (!a.joint[first].intersect_with(theta[0]) || !theta[0].intersect_with(a.joint[first]))
        return false;
      for (std::size_t k = 1; k < theta.size(); ++k) {
        const Interval sign(run.signs[k]);
        Interval& joint = a.joint[first + static_cast<int>(k)];
        if (!joint.intersect_with(sign * (theta[k] - theta[k - 1])) ||
            !theta[k].intersect_with(theta[k - 1] + sign * joint) ||
            !theta[k - 1].intersect_with(theta[k] - sign * joint))
          return false;
      }
    }
  }
  return true;
}

namespace {

struct Trig {
  Interval A, B;
};

}  // namespace

ChainInverseKinematics::Forward ChainInverseKinematics::forward(const Box& box,
                                                                const Angles& a) const {
  Forward out;
  out.beyond.resize(runs_.size());
  out.normal_beyond.resize(runs_.size());
  Vector point = tip_point_, normal = tip_normal_;
  for (std::size_t r = runs_.size(); r-- > 0;) {
    const Run& run = runs_[r];
    const Eigen::Vector3d& u = run.axis;
    const std::size_t count = run.ranges.size();
    auto trig = [&](std::size_t k) {
      const Interval& theta = a.absolute[r][k];
      return Trig{intersect(box[run.variables.absolute_cosine[k]], cos(theta)),
                  intersect(box[run.variables.absolute_sine[k]], sin(theta))};
    };
    const bool rigid = r + 1 == runs_.size();
    const Trig last = trig(count - 1);
    const Interval& theta_last = a.absolute[r].back();
    // The chain beyond, relative to the last joint, turned by Theta_last.
    auto turn = [&](const Vector& x, int beta, int gamma) {
      if (rigid) return ConstantTurn(u, x).at(u, last.A, last.B, theta_last);
      const Interval alpha = dot(u, x);
      const Interval b = intersect(dot(run.e1, x), box[beta]),
                     c = intersect(dot(run.e2, x), box[gamma]);
      const Interval f = turned(b, -c, last.A, last.B, theta_last),
                     g = turned(c, b, last.A, last.B, theta_last);
      return times(alpha, u) + times(f, run.e1) + times(g, run.e2);
    };
    out.beyond[r] = point - run.last_point;
    out.normal_beyond[r] = normal;
    Vector next = turn(out.beyond[r], run.variables.beta, run.variables.gamma);
    normal = turn(normal, run.variables.normal_beta, run.variables.normal_gamma);
    // o_first + sum_l T(u, d_l, Theta_l): the last joint's point, moved.
    Vector moved = run.first_point;
    for (std::size_t k = 0; k + 1 < count; ++k) {
      const Trig t = trig(k);
      moved = moved + ConstantTurn(u, run.offsets[k]).at(u, t.A, t.B, a.absolute[r][k]);
    }
    point = moved + next;
  }
  out.point = point;
  out.normal = normal;
  return out;
}

bool ChainInverseKinematics::backward(Box& box, const Forward& ahead, Angles& a, Vector point,
                                      Vector normal) const {
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const Run& run = runs_[r];
    const Eigen::Vector3d& u = run.axis;
    const std::size_t count = run.ranges.size();
    const bool rigid = r + 1 == runs_.size();
    std::vector<Interval>& theta = a.absolute[r];
    auto trig = [&](std::size_t k) {
      return Trig{intersect(box[run.variables.absolute_cosine[k]], cos(theta[k])),
                  intersect(box[run.variables.absolute_sine[k]], sin(theta[k]))};
    };
    const Vector& origin = run.first_point;
    // Y - o_first - sum_{l < last} T(u, d_l, Theta_l), less the term of `skip` added back.
    auto rest = [&](std::size_t skip) {
      Vector s = point - origin;
      for (std::size_t k = 0; k + 1 < count; ++k) {
        if (k == skip) continue;
        const Trig t = trig(k);
        s = s - ConstantTurn(u, run.offsets[k]).at(u, t.A, t.B, theta[k]);
      }
      return s;
    };
    // What the last turn maps: the chain beyond (x, through (beta, gamma) unless rigid) onto y.
    // Narrows Theta_last and (beta, gamma), and returns x narrowed (empty: none fits) and its
    // component along u (which the turn keeps).
    const Vector none = {Interval::empty(), Interval::empty(), Interval::empty()};
    struct Beyond {
      Vector x;
      Interval along;
    };
    // Before the tip's run, its axis v fixes a component of what this run turns: v . x is the
    // same for every angle of the tip's run (`invariant`, with w = (u, e1, e2)^-1 v), so
    // w . (alpha, R(-Theta) (f, g)) = v . x gives Theta through A a + B b = c.
    const bool before_tip = r + 2 == runs_.size();
    Vector w{};
    if (before_tip) {
      const Eigen::Vector3d& v = runs_.back().axis;
      w = run.from_frame.solve(constant(v),
                               {Interval(-2.0, 2.0), Interval(-2.0, 2.0), Interval(-2.0, 2.0)});
    }
    auto invert = [&](const Vector& y, const Vector& x, int beta, int gamma,
                      const Interval& invariant) -> Beyond {
      Interval& last = theta.back();
      if (rigid) {
        const ConstantTurn c(u, x);
        last = solve_turn(c.in_plane, c.across, c.moving(u, y), last);
        if (last.is_empty()) return {none, Interval::empty()};
        return {x, c.along};
      }
      const Trig t = trig(count - 1);
      Interval b = intersect(dot(run.e1, x), box[beta]), c = intersect(dot(run.e2, x), box[gamma]);
      const Interval f_prior = turned(b, -c, t.A, t.B, last),
                     g_prior = turned(c, b, t.A, t.B, last);
      const Vector coordinates = run.from_frame.solve(y, {dot(u, x), f_prior, g_prior});
      if (empty(coordinates)) return {none, Interval::empty()};
      if (before_tip) {
        const Interval &f = coordinates[1], &g = coordinates[2];
        last = solve_turn(w[1] * f + w[2] * g, w[1] * g - w[2] * f,
                          invariant - w[0] * coordinates[0], last);
        if (last.is_empty()) return {none, Interval::empty()};
      }
      last = angle_between(b, c, coordinates[1], coordinates[2], last);
      if (last.is_empty()) return {none, Interval::empty()};
      const Interval A = intersect(t.A, cos(last)), B = intersect(t.B, sin(last));
      // (beta, gamma) = R(-Theta) (f, g).
      b = intersect(b, turned(coordinates[1], coordinates[2], A, B, last));
      c = intersect(c, turned(coordinates[2], -coordinates[1], A, B, last));
      if (b.is_empty() || c.is_empty() || !box[beta].intersect_with(b) ||
          !box[gamma].intersect_with(c))
        return {none, Interval::empty()};
      return {run.to_frame.solve({coordinates[0], b, c}, x), coordinates[0]};
    };
    // v . x for the normal and the point beyond this run, when the tip's run follows it.
    Interval normal_invariant = Interval::entire(), point_invariant = Interval::entire();
    if (before_tip) {
      const Run& tip = runs_.back();
      const Eigen::Vector3d& v = tip.axis;
      std::vector<Interval>& tip_theta = a.absolute.back();
      auto along_v = [&](const Vector& vector, std::size_t k) {
        const ConstantTurn c(v, vector);
        const Interval A = intersect(box[tip.variables.absolute_cosine[k]], cos(tip_theta[k])),
                       B = intersect(box[tip.variables.absolute_sine[k]], sin(tip_theta[k]));
        return c.along * dot(v, constant(v)) +
               turned(dot(v, c.in_plane), dot(v, c.across), A, B, tip_theta[k]);
      };
      const std::size_t tip_count = tip.ranges.size();
      normal_invariant = along_v(tip_normal_, tip_count - 1);
      point_invariant = dot(v, tip.first_point - run.last_point) +
                        along_v(tip_point_ - tip.last_point, tip_count - 1);
      for (std::size_t k = 0; k + 1 < tip_count; ++k) point_invariant += along_v(tip.offsets[k], k);
    }
    const Beyond normal_turn = invert(normal, ahead.normal_beyond[r], run.variables.normal_beta,
                                      run.variables.normal_gamma, normal_invariant);
    if (empty(normal_turn.x)) return false;
    const Beyond point_turn = invert(rest(count), ahead.beyond[r], run.variables.beta,
                                     run.variables.gamma, point_invariant);
    if (empty(point_turn.x)) return false;
    const Vector& beyond = point_turn.x;
    // The joints before the last: each turns its offset d_l onto what the others leave.
    if (count > 1) {
      const Trig t = trig(count - 1);
      Vector tail;
      if (rigid) {
        tail = ConstantTurn(u, beyond).at(u, t.A, t.B, theta.back());
      } else {
        const Interval b = box[run.variables.beta], c = box[run.variables.gamma];
        tail = times(dot(u, beyond), u) + times(turned(b, -c, t.A, t.B, theta.back()), run.e1) +
               times(turned(c, b, t.A, t.B, theta.back()), run.e2);
      }
      for (std::size_t k = 0; k + 1 < count; ++k) {
        const ConstantTurn c(u, run.offsets[k]);
        theta[k] = solve_turn(c.in_plane, c.across, c.moving(u, rest(k) - tail), theta[k]);
        if (theta[k].is_empty()) return false;
      }
    }
    if (!consistent(a)) return false;
    if (rigid) break;
    // The next run sees the chain beyond this one: point and normal in the palm frame.
    normal = normal_turn.x;
    point = beyond + run.last_point;
    const Run& next = runs_[r + 1];
    // What this run's axis fixes of the next run when that one is the tip's (rigid): the
    // components along u of the point and normal beyond are invariant under this run's turn.
    if (r + 2 == runs_.size()) {
      std::vector<Interval>& next_theta = a.absolute[r + 1];
      const std::size_t next_count = next.ranges.size();
      const Eigen::Vector3d& v = next.axis;
      auto next_trig = [&](std::size_t k) {
        return Trig{intersect(box[next.variables.absolute_cosine[k]], cos(next_theta[k])),
                    intersect(box[next.variables.absolute_sine[k]], sin(next_theta[k]))};
      };
      // u . T(v, w, Theta) = (v.w)(u.v) + A (u . in_plane) + B (u . across).
      auto along = [&](const ConstantTurn& c) {
        return std::array<Interval, 3>{c.along * dot(u, constant(v)), dot(u, c.in_plane),
                                       dot(u, c.across)};
      };
      const ConstantTurn tip_normal(v, tip_normal_);
      const auto n = along(tip_normal);
      next_theta.back() = solve_turn(n[1], n[2], normal_turn.along - n[0], next_theta.back());
      if (next_theta.back().is_empty()) return false;
      // The point: u . (o'_first - o_last) + sum_k u . T(v, d'_k, Theta'_k) + u . T(v, tip -
      // o'_last, Theta'_last) = u . (beyond), the component along u that the turn keeps.
      std::vector<std::array<Interval, 3>> terms;
      for (std::size_t k = 0; k + 1 < next_count; ++k)
        terms.push_back(along(ConstantTurn(v, next.offsets[k])));
      terms.push_back(along(ConstantTurn(v, tip_point_ - next.last_point)));
      const Interval target = point_turn.along - dot(u, next.first_point - run.last_point);
      for (std::size_t k = 0; k < next_count; ++k) {
        Interval others(0.0);
        for (std::size_t j = 0; j < next_count; ++j) {
          if (j == k) continue;
          const Trig t = next_trig(j);
          others += terms[j][0] + turned(terms[j][1], terms[j][2], t.A, t.B, next_theta[j]);
        }
        next_theta[k] =
            solve_turn(terms[k][1], terms[k][2], target - others - terms[k][0], next_theta[k]);
        if (next_theta[k].is_empty()) return false;
      }
      if (!consistent(a)) return false;
    }
  }
  return true;
}

bool ChainInverseKinematics::contract_once(Box& box, Angles& a) const {
  const FingerVariables& v = variables_;
  if (!box[v.normal_scale].intersect_with(normal_scale_)) return false;
  const Interval lambda = box[v.normal_scale];
  Forward ahead = forward(box, a);
  Vector point, normal;
  for (int k = 0; k < 3; ++k) {
    point[k] = intersect(box[v.fingertip[k]], ahead.point[k]);
    normal[k] = intersect(lambda * box[v.opposed_normal[k]], ahead.normal[k]);
  }
  if (empty(point) || empty(normal)) return false;
  if (!backward(box, ahead, a, point, normal)) return false;
  // What the narrowed angles give: every variable of the chain.
  for (std::size_t i = 0; i < limits_.size(); ++i)
    if (!box[v.cosine[i]].intersect_with(cos(a.joint[i])) ||
        !box[v.sine[i]].intersect_with(sin(a.joint[i])))
      return false;
  for (std::size_t r = 0; r < runs_.size(); ++r)
    for (std::size_t k = 1; k < runs_[r].ranges.size(); ++k)
      if (!box[runs_[r].variables.absolute_cosine[k]].intersect_with(cos(a.absolute[r][k])) ||
          !box[runs_[r].variables.absolute_sine[k]].intersect_with(sin(a.absolute[r][k])))
        return false;
  ahead = forward(box, a);
  for (std::size_t r = 0; r + 1 < runs_.size(); ++r) {
    const Run& run = runs_[r];
    if (!box[run.variables.beta].intersect_with(dot(run.e1, ahead.beyond[r])) ||
        !box[run.variables.gamma].intersect_with(dot(run.e2, ahead.beyond[r])) ||
        !box[run.variables.normal_beta].intersect_with(dot(run.e1, ahead.normal_beyond[r])) ||
        !box[run.variables.normal_gamma].intersect_with(dot(run.e2, ahead.normal_beyond[r])))
      return false;
  }
  for (int k = 0; k < 3; ++k) {
    if (!box[v.fingertip[k]].intersect_with(ahead.point[k])) return false;
    if (!lambda.contains(0.0) && !box[v.opposed_normal[k]].intersect_with(ahead.normal[k] / lambda))
      return false;
  }
  return true;
}

bool ChainInverseKinematics::contract(Box& box, int slices) const {
  if (runs_.empty()) return true;  // no joint (the readers refuse such fingers)
  Angles angles;
  if (!read_angles(box, angles)) return false;
  const int first = runs_.front().variables.first;
  const Interval range = angles.joint[first];
  // Slices only pay while the first joint is wide: with it narrow, one pass narrows the rest.
  if (slices <= 1 || !(range.width() > 0.05)) {
    for (int round = 0; round < 3; ++round) {
      const Box before = box;
      if (!contract_once(box, angles)) return false;
      if (relative_reduction(before, box, box.size()) < 0.1) break;
    }
    return true;
  }
  Box merged;
  bool any = false;
  for (int s = 0; s < slices; ++s) {
    const double lo = range.lo() + range.width() * s / slices;
    const double hi = s + 1 == slices ? range.hi() : range.lo() + range.width() * (s + 1) / slices;
    Box piece = box;
    Angles a = angles;
    a.joint[first] = Interval(lo, hi);
    if (!piece[variables_.cosine[first]].intersect_with(cos(a.joint[first])) ||
        !piece[variables_.sine[first]].intersect_with(sin(a.joint[first])) || !consistent(a))
      continue;
    bool fits = true;
    for (int round = 0; round < 3 && fits; ++round) {
      const Box before = piece;
      fits = contract_once(piece, a);
      if (fits && relative_reduction(before, piece, piece.size()) < 0.1) break;
    }
    if (!fits) continue;
    if (!any) {
      merged = piece;
      any = true;
    } else {
      for (std::size_t i = 0; i < box.size(); ++i) merged[i] = hull(merged[i], piece[i]);
    }
  }
  if (!any) return false;
  for (std::size_t i = 0; i < box.size(); ++i)
    if (!box[i].intersect_with(merged[i])) return false;
  return true;
}

}  // namespace allgrasp
