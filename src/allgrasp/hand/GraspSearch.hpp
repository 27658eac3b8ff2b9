// The solver settings for a grasp: what `allgrasp grasp`, the tests and the benchmarks run.
#pragma once

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"

namespace allgrasp {

// SolverOptions::relaxation_productive_fraction for grasps (docs/benchmarks.md, "Grasp settings").
inline constexpr double kGraspProductiveFraction = 0.01;
// SolverOptions::min_reduction for grasps (docs/benchmarks.md, "Grasp settings").
inline constexpr double kGraspMinReduction = 0.1;

// `options` with the grasp's search strategy: each finger's inverse kinematics as a contractor
// (FingerInverseKinematics), splits on the object pose first (the joints follow from it),
// Krawczyk on every box. The contractor keeps its own copy of the constants it needs.
SolverOptions grasp_search_options(const HandModel& hand, const Grasp& grasp,
                                   const GraspFormulation& formulation, SolverOptions options);

}  // namespace allgrasp
