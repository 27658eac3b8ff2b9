// The best configuration of a grasp for an objective, globally (issue 26): branch-and-bound
// over the solution boxes of the complete search. Every box's lower bound is the larger of the
// objective's interval enclosure over it (GraspObjective::lower_bound) and the least value of a
// linear minorant of it over the box's linear relaxation (GraspObjective::linear_minorant,
// LinearRelaxationContractor::minimum; as IbexOpt bounds an objective: Trombettoni, Araya,
// Neveu, Chabert, "Inner regions and interval linearizations for global optimization", AAAI
// 2011), so the smallest of them bounds the objective below over every configuration; the
// incumbent is a configuration on the equations
// (minimum-norm Gauss-Newton, residual <= 1e-9) within every inequality, whose value bounds the
// minimum above. A box whose bound exceeds incumbent - tolerance cannot hold a configuration
// better by more than the tolerance and is set aside (its bound still counts); the others are
// searched again by the same search at half the width (split and contracted by its
// contractors, so boxes without solutions vanish), until none is left or a box budget ends.
// Boxes are never dropped for any other reason, so the bound holds whatever the budget.
#pragma once

#include <atomic>
#include <limits>
#include <vector>

#include "allgrasp/hand/GraspObjective.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"

namespace allgrasp {

struct BestOptions {
  double tolerance = 1e-3;  // on the objective: stop once value - bound <= tolerance
  long max_boxes = 200000;  // boxes the searches of the refinement may process, in all
  double time_limit = 0;    // seconds the refinement may take, in all (0: no limit)
  const std::atomic<bool>* stop_request = nullptr;
};

struct BestConfiguration {
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  bool found = false;         // a configuration on the equations within the inequalities
  std::vector<double> point;  // over the normal form's variables (found only)
  double value = kInfinity;   // the minimised objective at point
  // A proven lower bound of the minimised objective over every configuration (infinity: the
  // boxes held none).
  double bound = kInfinity;
  double residual = 0;  // largest |equation| at point (the system's scaled units)
  // found and value - bound <= tolerance: no configuration is better than point by more than
  // the tolerance (up to point's residual).
  bool certified = false;
  // No box is left that may hold a configuration better than the incumbent by more than the
  // tolerance, and the first search was complete: with found false, there is no configuration.
  bool complete = false;
  long boxes_processed = 0;  // by the refinement's searches
  int rounds = 0;            // refinements at half the width
};

// `result` is the search of `lifted` with `search` (its sigma, contractors and threads are
// those of the refinement).
BestConfiguration best_configuration(const LiftedSystem& lifted, const SolverOptions& search,
                                     const SolveResult& result, const GraspObjective& objective,
                                     const BestOptions& options = {});

// A form box (the normal form's variables) as a box of the lifted system: the squares and
// products recomputed over it.
Box lifted_box(const LiftedSystem& lifted, const Box& form_box);

}  // namespace allgrasp
