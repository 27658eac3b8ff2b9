// The solver settings for a grasp: what `allgrasp grasp`, the tests and the benchmarks run.
#pragma once

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/DefaultSolverOptions.hpp"

namespace allgrasp {

// Isolated configurations, curves or surfaces, by the formulation's expected dimension.
ProblemKind grasp_problem_kind(const GraspFormulation& formulation);

// The grasp's search: the settings of its kind (default_solver_options at the given sigma)
// with the caller's search and output groups, and the grasp's own data: each finger's inverse
// kinematics as a contractor (FingerInverseKinematics), the object pose split first (the
// joints follow from it) and, for curves and surfaces, the joints whose cosine's or sine's LPs
// may go. The contractor keeps its own copy of the constants it needs.
SolverOptions grasp_search_options(const HandModel& hand, const Grasp& grasp,
                                   const GraspFormulation& formulation, const SolverOptions& given);

}  // namespace allgrasp
