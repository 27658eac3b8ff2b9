#include "allgrasp/solver/DefaultSolverOptions.hpp"

#include <cmath>

namespace allgrasp {

SolverOptions default_solver_options(ProblemKind kind, std::optional<double> sigma) {
  // Minibex systems: SolverOptions' member initializers. Their squares are wide, so seven
  // tangent cuts under each save more boxes than the larger LPs cost, and another shrink pass
  // at 3% narrowing pays; Krawczyk and Newton only on boxes under 5% of the domain, since on
  // large boxes they seldom pay for themselves; productive LPs at 0.1% (docs/benchmarks.md,
  // "Tangents under squares", "Another pass (min-reduction)", "Krawczyk before the LPs,
  // iterated", "Productive LPs").
  SolverOptions options;
  if (kind == ProblemKind::kSystem) {
    if (sigma) options.search.sigma = *sigma;
    return options;
  }
  // Grasps (docs/benchmarks.md, "Grasp settings"). Isolated configurations: tight boxes; curves
  // and surfaces: a cover at a coarse width.
  options.search.sigma = sigma ? *sigma : kind == ProblemKind::kIsolatedGrasp ? 1e-6 : 0.05;
  // Split the variables the caller names first (the object pose) down to a tenth of sigma:
  // the joints move several times as far as the pose, so a box whose pose is just under sigma
  // is far from a solution box, and splitting a joint instead leaves the LPs to narrow the
  // pose. Surfaces a fifth: halving the pose multiplies the boxes along two directions there.
  options.splitting.first_fraction = kind == ProblemKind::kGraspSurface ? 0.2 : 0.1;
  // Isolated grasps split by smear, which closes boxes faster than splitting the widest;
  // curves and surfaces the widest variable, which covers them in fewer boxes than smear.
  options.splitting.by_smear = kind == ProblemKind::kIsolatedGrasp;
  // Newton reaches grasp solutions from wide boxes: try Krawczyk on every box.
  options.certification.krawczyk_width = INFINITY;
  // Consecutive relaxations of a grasp share nearly all their rows: start from the last basis.
  options.relaxation.warm_start = true;
  // After a box's first LP pass, only the LPs that narrowed their bound by 1% of its width
  // last time.
  options.relaxation.productive_fraction = 0.01;
  // Three tangents under each square, not seven: the grasp's squares are of cosines, sines and
  // unit-vector components, narrow next to the Minibex benchmarks'.
  options.relaxation.square_tangents = 3;
  // Shrink again while a pass narrows a variable by a tenth, not 3%: more passes cost grasps
  // more than they save.
  options.contraction.min_reduction = 0.1;
  // Curves: no LP on a variable already narrower than a tenth of sigma, which a cover of boxes
  // sigma wide does not need. Not surfaces: there the narrow variables' LPs tighten the
  // products' facets for the wide ones.
  if (kind == ProblemKind::kGraspCurve)
    options.relaxation.narrow_enough = 0.1 * options.search.sigma;
  return options;
}

}  // namespace allgrasp
