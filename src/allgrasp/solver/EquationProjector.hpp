// Points onto a system's solution set: minimum-norm Gauss-Newton steps on its equations, and
// whether its Jacobian has full rank there (used to order and resample curves, to classify
// small components, and by the search to see a solution in a box).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// Minimum-norm Newton (Gauss-Newton) steps onto the equations of a system, ignoring its
// inequalities: from a point near the solution set, the nearby point on it, to first order
// the closest one (an under-determined system has a whole set of solutions near the start).
class EquationProjector {
 public:
  explicit EquationProjector(const PolynomialSystem& system);

  struct Result {
    std::vector<double> point;
    double residual = 0;  // largest |equation| at the point
    bool converged = false;
  };
  Result project(std::vector<double> start, int most_steps = 30) const;
  // The same within the hyperplane through `start` orthogonal to `direction` (pseudo-arc-length
  // correction): on a curve, the point across from the start, not one slid along the curve;
  // robust where the Jacobian is nearly rank-deficient in a second direction.
  Result project_across(std::vector<double> start, const std::vector<double>& direction,
                        int most_steps = 30) const;
  // Largest |equation| at the point (midpoints of the interval coefficients).
  double residual(const std::vector<double>& point) const;
  // The equations' Jacobian at the point has full row rank (its smallest singular value above
  // 1e-8 of its largest): by the implicit function theorem the solutions near a solution there
  // form a manifold of dimension variables() - equations(), so it is not an isolated point.
  bool regular(const std::vector<double>& point) const;
  std::size_t equations() const { return equations_.size(); }
  // The point satisfies the system's inequalities (joint limits, say) and lies in its domain,
  // each to within `tolerance`.
  bool admissible(const std::vector<double>& point, double tolerance = 1e-12) const;
  std::size_t variables() const { return variables_; }

 private:
  Result newton(std::vector<double> x, const std::vector<double>* direction, int most_steps) const;

  std::vector<Polynomial> equations_;
  std::vector<Constraint> inequalities_;
  Box domain_;
  std::vector<std::vector<std::pair<int, Polynomial>>> derivatives_;  // per equation
  std::size_t variables_ = 0;
};

}  // namespace allgrasp
