// The Krawczyk operator on a square system of polynomial equations (Krawczyk 1969; Moore's
// uniqueness test, see Neumaier, "Interval methods for systems of equations", 1990):
//   K(X) = y - C f(y) + (I - C J(X)) (X - y),  y = mid X,  C ~ (mid J(X))^-1.
// Every solution in X lies in K(X); if K(X) lies in the interior of X, X holds exactly one.
// With fewer equations than variables (a solution curve or surface) K acts on as many
// "dependent" variables as there are equations, the others (the parameters) entering as
// intervals: for X = P x Y with midpoint (p, y), every solution (q, x) in X has x in
//   K(X) = y - C f(p, y) - C J_P(X) (P - p) + (I - C J_Y(X)) (Y - y),
// by the mean value theorem; if K(X) lies in the interior of Y, then for every q in P exactly
// one x in Y solves the equations (Y's mean value form for each fixed q): the solutions in X
// form the graph of a function of the parameters (the parametric Krawczyk test; Neumaier,
// "Interval methods for systems of equations", 1990, section 5.1).
// With more equations than variables K acts on a square subsystem S, chosen at the box's
// midpoint by a column-pivoted QR of the transposed Jacobian (its most independent rows): every
// solution of the whole system is one of S, so K_S(X) still holds every solution in X, and
// K_S(X) in the interior of X proves that X holds exactly one solution of S, the only point of X
// that can solve the whole system (docs/certification.md says what that does and does not
// prove).
#pragma once

#include <optional>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

class KrawczykOperator {
 public:
  // Uses the equations of `system` (inequalities are checked by the caller). The operator
  // applies (proves isolated solutions unique) when there are at least as many equations as
  // variables.
  explicit KrawczykOperator(const PolynomialSystem& system);

  bool applies() const { return applies_; }
  // More equations than variables: K acts on a square subsystem chosen box by box.
  bool overdetermined() const { return equations_.size() > variables_; }
  // At least one equation: apply() contracts.
  bool contracts() const { return contracts_; }
  std::size_t size() const { return variables_; }

  struct Result {
    Box image;  // X with its dependent variables intersected with K(X); empty: no solution
    // K(X) in the interior of X (of Y): exactly one solution in X (one for each parameter
    // value in P). Over-determined: exactly one solution of the subsystem `equations` in X, and
    // no other point of X can solve the whole system.
    bool unique = false;
    std::vector<int> parameters;  // none for a square system
    std::vector<int> equations;   // over-determined: the square subsystem's (sorted); else none
  };
  // `box` over the system's variables. An under-determined system's parameters are those whose
  // columns of the midpoint Jacobian, scaled by the variables' widths, a column-pivoted QR
  // takes last: the dependent columns then span the most volume, which keeps C J_Y near I and
  // each dependent variable's change with the parameters small against its width.
  Result apply(const Box& box) const;

  // Under-determined systems: K over the box with its dependent variables grown by half their
  // width on each side, so that the test can succeed on a box narrowed tightly around the solution
  // set. When it succeeds, the solutions in the box are the graph of a function of the
  // parameters, and the result's image is the box with the dependent variables narrowed to
  // K; otherwise nothing.
  std::optional<Result> certify_graph(const Box& box) const;

  // Newton's method in floating point from `start` (Gauss-Newton, least-squares steps, with
  // more equations than variables); the approximate solution, if it converged (steps
  // shrinking).
  std::optional<std::vector<double>> newton(std::vector<double> start, int iterations = 20) const;

  // Square: region holds exactly one solution of the equations, and enclosure (inside region)
  // holds it. Over-determined: region holds exactly one solution of a square subsystem, every
  // solution of the whole system in region lies in enclosure, and there is at most one.
  struct Certificate {
    Box region;
    Box enclosure;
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

  // Every equation's enclosure over `box` holds 0: evaluation does not rule out a solution in
  // it. Over-determined systems: false over a certificate's enclosure proves that its region
  // holds no solution of the whole system.
  bool may_vanish(const Box& box) const;

 private:
  // The box's first size() variables, when K can act on them (contracts(), none empty or
  // unbounded).
  std::optional<Box> system_variables(const Box& box) const;
  // Applies K to an enclosure of the root until it stops shrinking.
  Box tighten(Box enclosure) const;
  // K over X (the system's variables only) with the given parameters (sorted; none: square).
  using SparseJacobian = std::vector<std::vector<std::pair<int, Interval>>>;
  // K over X with the given parameters (sorted; none: square) on the given equations (sorted;
  // none: all).
  Result apply_with(const Box& X, const SparseJacobian& J, std::vector<int> parameters,
                    std::vector<int> rows = {}) const;
  std::vector<int> choose_parameters(const Box& X, const SparseJacobian& J) const;
  // Over-determined: as many equations as variables whose midpoint Jacobian rows, each scaled to
  // unit length over the box's widths, a column-pivoted QR of the transpose takes first (the
  // best-conditioned square subsystem it finds greedily).
  std::vector<int> choose_equations(const Box& X, const SparseJacobian& J) const;
  std::vector<Interval> evaluate(const Box& box, const std::vector<int>& rows) const;
  // Row i: (variable, enclosure of d f_i / d x_variable over the box) for its variables.
  SparseJacobian jacobian(const Box& box) const;

  std::size_t variables_ = 0;
  std::size_t original_count_ = 0;  // the parameters are chosen among these
  bool applies_ = false;
  bool contracts_ = false;
  std::vector<Polynomial> equations_;
  // derivative_[i] lists (j, d f_i / d x_j) for the variables f_i depends on.
  std::vector<std::vector<std::pair<int, Polynomial>>> derivative_;
};

}  // namespace allgrasp
