#include "allgrasp/solver/EquationProjector.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace allgrasp {

namespace {

// The equations' Jacobian at x (midpoints of the interval coefficients) in the first rows of a
// rows x variables matrix, the rest zero.
Eigen::MatrixXd jacobian_rows(
    const std::vector<std::vector<std::pair<int, Polynomial>>>& derivatives,
    const std::vector<double>& x, long rows, long variables) {
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(rows, variables);
  for (std::size_t i = 0; i < derivatives.size(); ++i)
    for (const auto& [j, d] : derivatives[i])
      jacobian(static_cast<long>(i), j) = d.evaluate(x).mid();
  return jacobian;
}

}  // namespace

EquationProjector::EquationProjector(const PolynomialSystem& system)
    : domain_(system.domain()), variables_(system.size()) {
  for (const auto& c : system.constraints())
    if (c.relation == Relation::kEqual)
      equations_.push_back(c.polynomial);
    else
      inequalities_.push_back(c);
  derivatives_.resize(equations_.size());
  for (std::size_t i = 0; i < equations_.size(); ++i)
    for (int j : equations_[i].variables())
      derivatives_[i].emplace_back(j, derivative(equations_[i], j));
}

double EquationProjector::residual(const std::vector<double>& point) const {
  double r = 0;
  for (const auto& e : equations_) r = std::max(r, std::abs(e.evaluate(point).mid()));
  return r;
}

bool EquationProjector::regular(const std::vector<double>& point) const {
  const long m = static_cast<long>(equations_.size()), n = static_cast<long>(variables_);
  if (m == 0 || m > n || point.size() < variables_) return false;
  const Eigen::MatrixXd jacobian = jacobian_rows(derivatives_, point, m, n);
  if (!jacobian.allFinite()) return false;
  const Eigen::VectorXd sv = Eigen::BDCSVD<Eigen::MatrixXd>(jacobian).singularValues();
  return sv[0] > 0 && sv[m - 1] > 1e-8 * sv[0];
}

bool EquationProjector::admissible(const std::vector<double>& point, double tolerance) const {
  for (std::size_t i = 0; i < point.size() && i < domain_.size(); ++i)
    if (!(point[i] >= domain_[i].lo() - tolerance && point[i] <= domain_[i].hi() + tolerance))
      return false;
  const Interval slack(-tolerance, tolerance);
  for (const auto& c : inequalities_)
    if (!c.may_hold(c.polynomial.evaluate(point).mid() + slack)) return false;
  return true;
}

EquationProjector::Result EquationProjector::project(std::vector<double> start,
                                                     int most_steps) const {
  return newton(std::move(start), nullptr, most_steps);
}

EquationProjector::Result EquationProjector::project_across(std::vector<double> start,
                                                            const std::vector<double>& direction,
                                                            int most_steps) const {
  return newton(std::move(start), &direction, most_steps);
}

EquationProjector::Result EquationProjector::newton(std::vector<double> x,
                                                    const std::vector<double>* direction,
                                                    int most_steps) const {
  const long m = static_cast<long>(equations_.size()), n = static_cast<long>(variables_);
  x.resize(variables_, 0.0);
  const std::vector<double> start = x;
  // The hyperplane's row, scaled like the equations' gradients.
  Eigen::VectorXd across = Eigen::VectorXd::Zero(n);
  if (direction)
    for (long j = 0; j < n && j < static_cast<long>(direction->size()); ++j)
      across[j] = (*direction)[j];
  const bool plane = direction && across.norm() > 0;
  if (plane) across.normalize();
  const long rows = m + (plane ? 1 : 0);
  Result result;
  double r = residual(x);
  for (int step = 0; step < most_steps && r > 1e-14 && m > 0; ++step) {
    Eigen::VectorXd f(rows);
    Eigen::MatrixXd jacobian = jacobian_rows(derivatives_, x, rows, n);
    for (long i = 0; i < m; ++i) f[i] = equations_[i].evaluate(x).mid();
    if (plane) {
      double offset = 0;
      for (long j = 0; j < n; ++j) offset += across[j] * (x[j] - start[j]);
      f[m] = offset;
      jacobian.row(m) = across.transpose();
    }
    // The least-squares step of least norm: moves the point as little as possible.
    const Eigen::VectorXd dx = jacobian.completeOrthogonalDecomposition().solve(f);
    if (!dx.allFinite()) break;
    // Backtrack when a full step overshoots (far from the set the linearisation is poor).
    double t = 1;
    std::vector<double> trial(x.size());
    double trial_residual = r;
    for (int halving = 0; halving < 12; ++halving, t *= 0.5) {
      for (long j = 0; j < n; ++j) trial[j] = x[j] - t * dx[j];
      trial_residual = residual(trial);
      if (trial_residual < r) break;
    }
    if (!(trial_residual < r)) break;
    x = trial;
    r = trial_residual;
  }
  result.point = std::move(x);
  result.residual = r;
  result.converged = r <= 1e-9;
  return result;
}

}  // namespace allgrasp
