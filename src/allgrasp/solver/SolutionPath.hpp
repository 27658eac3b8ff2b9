// A curve component ordered into a path (design.md section 3, paper section VI-B): the boxes
// are walked from one end to the other (or around a loop), the walk's points are projected
// onto the curve by Newton steps on the system's equations and resampled at a chosen arc
// length spacing.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "allgrasp/solver/Components.hpp"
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

// The order of a curve component's boxes: groups of boxes (the tube's cross-sections) along
// the curve, whether it closes into a loop, and where branches meet.
struct CurveOrder {
  std::vector<std::vector<int>> sections;  // box indices, in path order
  bool closed = false;
  std::vector<int> branch_sections;  // sections where three or more branches meet
};

// Cross-sections are the connected pieces of the level sets of the graph distance from one
// end; pieces of consecutive levels that touch are linked, and short dead-end spurs (ragged
// tube walls, not branches) are removed. The path follows the longest route through the
// remaining graph; a graph with no end is a loop.
CurveOrder order_curve(const std::vector<Box>& boxes, const TouchGraph& graph,
                       const std::vector<int>& component, std::size_t count = kAllVariables);

struct SolutionPath {
  std::vector<std::vector<double>> points;  // on the curve (system variables), in order
  bool closed = false;
  std::vector<int> branch_points;          // indices into points
  std::vector<std::vector<int>> sections;  // the boxes walked, cross-section by cross-section
  double length = 0;                       // arc length in the system's variables
  double largest_residual = 0;             // over the points, after projection
};

// The curve through a component, projected onto `system`'s equations (whose variables are the
// first ones of the boxes) and resampled every `spacing` of arc length.
SolutionPath trace_curve(const EquationProjector& projector, const std::vector<Box>& boxes,
                         const TouchGraph& graph, const Component& component, double spacing);

}  // namespace allgrasp

namespace allgrasp {

// The components of a search's solution boxes and, for the curves among them when paths are
// wanted, their paths (empty for other components).
struct SolutionAnalysis {
  std::vector<Component> components;
  std::vector<SolutionPath> paths;  // one per component; points empty unless a traced curve
  std::vector<int> component_of;    // per box: index of its component
};

// `count`: the leading variables boxes are judged on; `trace_curves`: order and resample every
// curve component every `spacing` of arc length on `system`'s equations.
SolutionAnalysis analyse_solutions(const PolynomialSystem& system, const std::vector<Box>& boxes,
                                   std::size_t count, bool trace_curves, double spacing);

}  // namespace allgrasp
