#include "allgrasp/solver/Krawczyk.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace allgrasp {

namespace {

Box point_box(const std::vector<double>& y) {
  std::vector<Interval> v;
  v.reserve(y.size());
  for (double x : y) v.emplace_back(x);
  return Box(std::move(v));
}

}  // namespace

KrawczykOperator::KrawczykOperator(const PolynomialSystem& system)
    : variables_(system.size()), original_count_(system.original_count()) {
  for (const auto& c : system.constraints())
    if (c.relation == Relation::kEqual) equations_.push_back(c.polynomial);
  applies_ = equations_.size() >= variables_ && variables_ > 0;
  contracts_ = !equations_.empty() && variables_ > 0;
  derivative_.resize(equations_.size());
  for (std::size_t i = 0; i < equations_.size(); ++i)
    for (int j : equations_[i].variables())
      derivative_[i].emplace_back(j, derivative(equations_[i], j));
}

std::vector<Interval> KrawczykOperator::evaluate(const Box& box,
                                                 const std::vector<int>& rows) const {
  std::vector<Interval> f;
  if (rows.empty())
    for (const auto& e : equations_) f.push_back(e.evaluate(box));
  else
    for (int i : rows) f.push_back(equations_[static_cast<std::size_t>(i)].evaluate(box));
  return f;
}

bool KrawczykOperator::may_vanish(const Box& box) const {
  return std::all_of(equations_.begin(), equations_.end(),
                     [&](const Polynomial& e) { return e.evaluate(box).contains(0.0); });
}

KrawczykOperator::SparseJacobian KrawczykOperator::jacobian(const Box& box) const {
  SparseJacobian J(equations_.size());
  for (std::size_t i = 0; i < equations_.size(); ++i) {
    J[i].reserve(derivative_[i].size());
    for (const auto& [j, d] : derivative_[i]) J[i].emplace_back(j, d.evaluate(box));
  }
  return J;
}

std::optional<Box> KrawczykOperator::system_variables(const Box& box) const {
  if (!contracts_ || box.is_empty() || box.size() < variables_) return std::nullopt;
  Box X(std::vector<Interval>(box.begin(), box.begin() + static_cast<long>(variables_)));
  for (std::size_t j = 0; j < variables_; ++j)
    if (!X[j].is_bounded()) return std::nullopt;
  return X;
}

KrawczykOperator::Result KrawczykOperator::apply(const Box& box) const {
  const auto head = system_variables(box);
  if (!head) return {box, false, {}, {}};
  const Box& X = *head;
  const SparseJacobian J = jacobian(X);
  Result result = overdetermined() ? apply_with(X, J, {}, choose_equations(X, J))
                                   : apply_with(X, J, choose_parameters(X, J));
  if (result.image.is_empty()) return result;
  Box image = box;
  for (std::size_t j = 0; j < variables_; ++j) image[j] = result.image[j];
  result.image = std::move(image);
  return result;
}

std::vector<int> KrawczykOperator::choose_parameters(const Box& X, const SparseJacobian& J) const {
  const std::size_t m = equations_.size(), n = variables_;
  if (m == n) return {};
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<long>(m), static_cast<long>(n));
  // Variables a normal form added (products of the originals) are never parameters: their
  // columns, scaled far beyond the others, are the QR's first picks, and the parameters come
  // from what remains of the original columns once those are projected out (Householder QR
  // does not mind the scale).
  for (std::size_t i = 0; i < m; ++i)
    for (const auto& [j, d] : J[i])
      A(static_cast<long>(i), j) =
          d.mid() * X[j].width() * (static_cast<std::size_t>(j) < original_count_ ? 1 : 1e30);
  if (!A.allFinite()) return {};
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const auto& order = qr.colsPermutation().indices();
  std::vector<int> parameters(order.data() + m, order.data() + n);
  std::sort(parameters.begin(), parameters.end());
  return parameters;
}

std::vector<int> KrawczykOperator::choose_equations(const Box& X, const SparseJacobian& J) const {
  const std::size_t m = equations_.size(), n = variables_;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<long>(n), static_cast<long>(m));
  for (std::size_t i = 0; i < m; ++i) {
    for (const auto& [j, d] : J[i]) {
      const double w = X[j].width();
      A(j, static_cast<long>(i)) = d.mid() * (w > 0 ? w : 1.0);
    }
    const double norm = A.col(static_cast<long>(i)).norm();
    if (norm > 0 && std::isfinite(norm)) A.col(static_cast<long>(i)) /= norm;
  }
  if (!A.allFinite()) return {};
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const auto& order = qr.colsPermutation().indices();
  std::vector<int> rows(order.data(), order.data() + n);
  std::sort(rows.begin(), rows.end());
  return rows;
}

KrawczykOperator::Result KrawczykOperator::apply_with(const Box& X, const SparseJacobian& J,
                                                      std::vector<int> parameters,
                                                      std::vector<int> rows) const {
  if (rows.empty()) {
    rows.resize(equations_.size());
    std::iota(rows.begin(), rows.end(), 0);
  }
  const std::size_t m = rows.size(), n = variables_;
  Result result{X, false, std::move(parameters), {}};
  if (m > n || result.parameters.size() != n - m) return result;
  if (m < equations_.size()) result.equations = rows;
  // position[j]: x_j's place among the dependent variables, -1 for a parameter.
  std::vector<int> position(n, 0), dependent;
  for (int j : result.parameters) position[static_cast<std::size_t>(j)] = -1;
  for (std::size_t j = 0; j < n; ++j)
    if (position[j] >= 0) {
      position[j] = static_cast<int>(dependent.size());
      dependent.push_back(static_cast<int>(j));
    }
  // The mean value form in every variable, parameters included (their columns of C J alone,
  // with no identity): evaluating f over the parameters' intervals instead would lose the
  // cancellation in C f, which makes K several times the box on curves of a grasp.
  const std::vector<double> y = X.midpoint();
  const auto fy = evaluate(point_box(y), rows);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(static_cast<long>(m), static_cast<long>(m));
  for (std::size_t i = 0; i < m; ++i)
    for (const auto& [j, d] : J[static_cast<std::size_t>(rows[i])])
      if (position[static_cast<std::size_t>(j)] >= 0)
        M(static_cast<long>(i), position[static_cast<std::size_t>(j)]) = d.mid();
  // Any preconditioner C keeps K valid; partial pivoting finds a good one at a fraction of
  // full pivoting's cost.
  const Eigen::MatrixXd C = Eigen::PartialPivLU<Eigen::MatrixXd>(M).inverse();
  if (!C.allFinite()) return result;

  // K in midpoint-radius arithmetic (Rump, "Fast and parallel interval arithmetic", BIT 39,
  // 1999): every interval is a centre and a radius, products of a point matrix with them are
  // floating-point matrix products, and each rounding error is bounded by gamma_N times the
  // product of the magnitudes (Higham, "Accuracy and stability of numerical algorithms",
  // section 3.1) and added to the radius. It encloses the same exact ranges as entrywise
  // outward-rounded products (point-by-interval products as tightly, up to rounding; the
  // interval-by-interval product E d at most 1.5 times as wide, Rump's bound), at the cost of
  // a few sparse products in place of m times J's nonzeros interval multiplications.
  const auto ml = static_cast<long>(m), nl = static_cast<long>(n);
  const double u = 0x1p-53;
  // gamma_N with N above any length of a sum here, doubled for the few roundings of each
  // bound's own assembly; and an absolute term for underflow.
  const double gamma = 4.0 * static_cast<double>(std::max(m, n) + 4) * u;
  const double tiny = static_cast<double>(std::max(m, n) + 4) * 0x1p-1073;
  auto up = [&](double x) { return std::nextafter(x * (1 + gamma) + tiny, HUGE_VAL); };
  // Centre and radius of an interval, the radius rounded up unless it is exactly 0 (c - lo
  // rounds to 0 only when c = lo: a point stays a point).
  auto centre_radius = [](const Interval& x, double& c, double& r) {
    c = x.mid();
    r = std::max(c - x.lo(), x.hi() - c);
    if (r != 0) r = std::nextafter(r, HUGE_VAL);
  };
  // C J = C mid J +- (|C| rad J + gamma |C| |mid J|), J sparse: column by column.
  const Eigen::MatrixXd Cabs = C.cwiseAbs();
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(ml, nl), R = Eigen::MatrixXd::Zero(ml, nl);
  for (std::size_t l = 0; l < m; ++l)
    for (const auto& [j, jl] : J[static_cast<std::size_t>(rows[l])]) {
      if (jl.is_point() && jl.lo() == 0) continue;
      double c, r;
      centre_radius(jl, c, r);
      if (!std::isfinite(c) || !std::isfinite(r)) return result;
      const auto col = static_cast<long>(l);
      P.col(j) += c * C.col(col);
      R.col(j) += (r + gamma * std::fabs(c)) * Cabs.col(col);
    }
  // E = [I - C J_Y, -C J_P] (the identity in each dependent variable's own column).
  Eigen::MatrixXd E = -P;
  for (std::size_t a = 0; a < m; ++a) E(static_cast<long>(a), dependent[a]) += 1.0;
  const Eigen::MatrixXd Eabs = E.cwiseAbs();
  Eigen::MatrixXd Erad = R.unaryExpr(up) + u * Eabs;
  Erad = Erad.unaryExpr(up);
  // d = X - y and f(y), as centres and radii.
  Eigen::VectorXd dc(nl), dr(nl), fc(ml), fr(ml);
  for (std::size_t j = 0; j < n; ++j)
    centre_radius(X[j] - Interval(y[j]), dc(static_cast<long>(j)), dr(static_cast<long>(j)));
  for (std::size_t l = 0; l < m; ++l)
    centre_radius(fy[l], fc(static_cast<long>(l)), fr(static_cast<long>(l)));
  if (!dc.allFinite() || !dr.allFinite() || !fc.allFinite() || !fr.allFinite()) return result;
  // K = y - C f(y) + E d: centres by floating point, radii (mid-rad product of E and d:
  // |Ec| dr + Er (|dc| + dr)) plus gamma times each product's magnitude.
  const Eigen::VectorXd cf = C * fc, ed = E * dc;
  const Eigen::VectorXd radius = Cabs * (fr + gamma * fc.cwiseAbs()) +
                                 Eabs * (dr + gamma * dc.cwiseAbs()) + Erad * (dc.cwiseAbs() + dr);
  bool inside = true;
  for (std::size_t a = 0; a < m; ++a) {
    const auto i = static_cast<std::size_t>(dependent[a]);
    const auto al = static_cast<long>(a);
    const double centre = y[i] - cf(al) + ed(al);
    const double r = up(up(radius(al)) + gamma * (std::fabs(y[i]) + std::fabs(cf(al)) +
                                                  std::fabs(ed(al)) + std::fabs(centre)));
    if (!std::isfinite(centre) || !std::isfinite(r)) return result;
    const Interval k(std::nextafter(centre - r, -HUGE_VAL), std::nextafter(centre + r, HUGE_VAL));
    if (!X[i].interior_contains(k)) inside = false;
    result.image[i] = intersect(X[i], k);
    if (result.image[i].is_empty()) {
      result.image.set_empty();
      return result;
    }
  }
  result.unique = inside;
  return result;
}

std::optional<KrawczykOperator::Result> KrawczykOperator::certify_graph(const Box& box) const {
  const auto head = system_variables(box);
  if (applies_ || !head) return std::nullopt;
  const Box& X = *head;
  std::vector<int> parameters = choose_parameters(X, jacobian(X));
  if (parameters.size() != variables_ - equations_.size()) return std::nullopt;
  Box grown = X;
  for (std::size_t j = 0, p = 0; j < variables_; ++j) {
    if (p < parameters.size() && parameters[p] == static_cast<int>(j)) {
      ++p;
      continue;
    }
    const double g = 0.5 * X[j].width() + 1e-12 * (1 + X[j].magnitude());
    grown[j] = Interval(X[j].lo() - g, X[j].hi() + g);
  }
  Result r = apply_with(grown, jacobian(grown), std::move(parameters));
  if (!r.unique) return std::nullopt;
  // Every solution in the box lies in the grown box, so in K of it, and is the graph's.
  Box image = box;
  for (std::size_t j = 0; j < variables_; ++j) image[j] = intersect(X[j], r.image[j]);
  if (image.is_empty()) image.set_empty();
  r.image = std::move(image);
  return r;
}

std::optional<std::vector<double>> KrawczykOperator::newton(std::vector<double> x,
                                                            int iterations) const {
  if (!applies_) return std::nullopt;
  const std::size_t n = variables_, m = equations_.size();
  x.resize(n);
  double last_step = std::numeric_limits<double>::infinity();
  for (int it = 0; it < iterations; ++it) {
    const Box p = point_box(x);
    const auto f = evaluate(p, {});
    const SparseJacobian J = jacobian(p);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(static_cast<long>(m), static_cast<long>(n));
    Eigen::VectorXd r(m);
    for (std::size_t i = 0; i < m; ++i) {
      r(static_cast<long>(i)) = f[i].mid();
      for (const auto& [j, d] : J[i]) M(static_cast<long>(i), j) = d.mid();
    }
    if (!r.allFinite() || !M.allFinite()) return std::nullopt;
    // Over-determined: the least-squares step (Gauss-Newton), which at a consistent regular root
    // converges as fast as Newton's.
    const Eigen::VectorXd step = m == n ? Eigen::VectorXd(M.partialPivLu().solve(r))
                                        : Eigen::VectorXd(M.colPivHouseholderQr().solve(r));
    if (!step.allFinite()) return std::nullopt;
    for (std::size_t j = 0; j < n; ++j) x[j] -= step(j);
    const double size = step.lpNorm<Eigen::Infinity>();
    const double scale = 1 + Eigen::Map<Eigen::VectorXd>(x.data(), n).lpNorm<Eigen::Infinity>();
    // Near the root the steps reach rounding noise and stop shrinking: that is convergence
    // (certification decides rigorously); growth far from that floor is divergence.
    // The floor grows with the Jacobian's condition (seen at 1e-11 on Dietmaier's platform).
    if (size <= 1e-15 * scale) return x;
    if (it > 3 && size > last_step) {
      if (size <= 1e-8 * scale) return x;
      return std::nullopt;
    }
    last_step = size;
  }
  return x;
}

Box KrawczykOperator::tighten(Box enclosure) const {
  // K maps a box around a regular root into a much smaller one (quadratically near the root):
  // iterate while that pays.
  for (int k = 0; k < 20; ++k) {
    const Result next = apply(enclosure);
    if (next.image.is_empty()) break;  // rounding at the floor: keep the last proven enclosure
    const double before = enclosure.max_width(), after = next.image.max_width();
    enclosure = next.image;
    if (!(after < 0.5 * before)) break;
  }
  return enclosure;
}

std::optional<KrawczykOperator::Certificate> KrawczykOperator::certify_near(
    const std::vector<double>& point) const {
  if (!applies_) return std::nullopt;
  const std::size_t n = variables_;
  double radius = 1e-12;
  for (int attempt = 0; attempt < 12; ++attempt, radius *= 8) {
    std::vector<Interval> v(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double r = radius * (1 + std::fabs(point[j]));
      v[j] = Interval(point[j] - r, point[j] + r);
    }
    const Result r = apply(Box(v));
    if (r.image.is_empty()) continue;  // no solution this close to the point: look wider
    if (r.unique) return Certificate{Box(v), tighten(r.image)};
  }
  return std::nullopt;
}

std::optional<KrawczykOperator::Certificate> KrawczykOperator::certify_around(
    const Box& box, const std::vector<double>& point) const {
  if (auto certificate = certify_region(box, point)) return certificate;
  return certify_near(point);
}

std::optional<KrawczykOperator::Certificate> KrawczykOperator::certify_region(
    const Box& box, const std::vector<double>& point) const {
  if (!applies_) return std::nullopt;
  const std::size_t n = variables_;
  std::vector<Interval> v(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Interval h = hull(box[j], Interval(point[j]));
    const double grow = 0.05 * h.width() + 1e-12 * (1 + std::fabs(point[j]));
    v[j] = Interval(h.lo() - grow, h.hi() + grow);
  }
  const Result r = apply(Box(v));
  if (r.unique) return Certificate{Box(v), tighten(r.image)};
  return std::nullopt;
}

int KrawczykOperator::largest_smear(const Box& box, std::size_t count) const {
  std::vector<double> smear(count, 0.0);
  std::vector<double> row;
  for (std::size_t i = 0; i < equations_.size(); ++i) {
    row.assign(derivative_[i].size(), 0.0);
    double total = 0;
    for (std::size_t k = 0; k < derivative_[i].size(); ++k) {
      const auto& [j, d] = derivative_[i][k];
      const double w = box[j].width();
      if (!(w > 0)) continue;
      row[k] = d.evaluate(box).magnitude() * w;
      if (std::isfinite(row[k])) total += row[k];
    }
    if (!(total > 0) || !std::isfinite(total)) continue;
    for (std::size_t k = 0; k < derivative_[i].size(); ++k) {
      const int j = derivative_[i][k].first;
      if (static_cast<std::size_t>(j) < count && std::isfinite(row[k])) smear[j] += row[k] / total;
    }
  }
  int best = -1;
  for (std::size_t j = 0; j < count; ++j)
    if (smear[j] > 0 && (best < 0 || smear[j] > smear[best])) best = static_cast<int>(j);
  return best;
}

}  // namespace allgrasp
