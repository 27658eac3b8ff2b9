// A curve component ordered into a path (design.md section 3, paper section VI-B): the boxes
// are walked from one end to the other (or around a loop), the walk's points are projected
// onto the curve by Newton steps on the system's equations and resampled at a chosen arc
// length spacing. Where the path crosses an inequality or a domain bound (a joint limit), the
// crossing is added, on the bound, and the stretches within every bound are its pieces.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "allgrasp/solver/Components.hpp"
#include "allgrasp/solver/EquationProjector.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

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
  // Per point: does it satisfy the inequalities and lie in the domain (joint limits, say)? A
  // cover's boxes reach past such a limit wherever the curve crosses it, so a curve that leaves
  // the limits and comes back within a box or two is covered as one component, walked through
  // the stretch the hand cannot follow.
  std::vector<char> admissible;
  // The maximal runs of admissible points, (first, last) indices in path order: the stretches a
  // hand can follow, each beginning and ending on the bound that cuts it off (the crossings
  // are inserted among the resampled points, so the spacing is uneven there). A closed path
  // that leaves the limits is rotated to start where it comes back (`sections` keep the walk's
  // order); one that never leaves them is one piece, (0, last), which wraps around.
  std::vector<std::pair<int, int>> pieces;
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
