// The Krawczyk operator on a square system of polynomial equations (Krawczyk 1969; Moore's
// uniqueness test, see Neumaier, "Interval methods for systems of equations", 1990):
//   K(X) = y - C f(y) + (I - C J(X)) (X - y),  y = mid X,  C ~ (mid J(X))^-1.
// Every solution in X lies in K(X); if K(X) lies in the interior of X, X holds exactly one.
#pragma once

#include <optional>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

class KrawczykOperator {
 public:
  // Uses the equations of `system` (inequalities are checked by the caller). The operator
  // applies when there are as many equations as variables.
  explicit KrawczykOperator(const PolynomialSystem& system);

  bool applies() const { return applies_; }
  std::size_t size() const { return variables_; }

  struct Result {
    Box image;            // X intersected with K(X); empty when X holds no solution
    bool unique = false;  // K(X) in the interior of X: exactly one solution in X
  };
  // `box` over the system's variables.
  Result apply(const Box& box) const;

  // Newton's method in floating point from `start`; the approximate solution, if it
  // converged (residual small and steps shrinking).
  std::optional<std::vector<double>> newton(std::vector<double> start, int iterations = 20) const;

  struct Certificate {
    Box region;     // holds exactly one solution of the equations
    Box enclosure;  // a tight box around that solution, inside region
  };
  // Certification by epsilon-inflation around an approximate solution (Rump 1983).
  std::optional<Certificate> certify_near(const std::vector<double>& point) const;
  // The same with the region grown to hold `box` too (then every solution in `box` is the
  // certified one); falls back to certify_near when the larger region cannot be proven.
  std::optional<Certificate> certify_around(const Box& box, const std::vector<double>& point) const;
  // Only the grown region of certify_around, without the fallback (for a point whose solution
  // is certified already, where only a region holding `box` is news).
  std::optional<Certificate> certify_region(const Box& box, const std::vector<double>& point) const;

  // The variable among the first `count` with the largest relative smear over `box`:
  // sum over equations i of |d f_i / d x_j| w(x_j) / sum_k |d f_i / d x_k| w(x_k), the share of
  // each equation's spread that x_j's width causes (the "smearsumrel" rule of Kearfott and
  // Novoa 1990, as in IBEX). -1 when no equation depends on a variable of nonzero width.
  int largest_smear(const Box& box, std::size_t count) const;

 private:
  // Applies K to an enclosure of the root until it stops shrinking.
  Box tighten(Box enclosure) const;
  std::vector<Interval> evaluate(const Box& box) const;
  // Row i: (variable, enclosure of d f_i / d x_variable over the box) for its variables.
  using SparseJacobian = std::vector<std::vector<std::pair<int, Interval>>>;
  SparseJacobian jacobian(const Box& box) const;

  std::size_t variables_ = 0;
  bool applies_ = false;
  std::vector<Polynomial> equations_;
  // derivative_[i] lists (j, d f_i / d x_j) for the variables f_i depends on.
  std::vector<std::vector<std::pair<int, Polynomial>>> derivative_;
};

}  // namespace allgrasp
