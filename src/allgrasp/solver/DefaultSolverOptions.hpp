// The solver's settings for each kind of problem, chosen in one place (docs/design.md, "Solver
// options"); the measurement behind each choice is in docs/benchmarks.md.
#pragma once

#include <optional>

#include "allgrasp/solver/BranchAndPrune.hpp"

namespace allgrasp {

enum class ProblemKind {
  kSystem,         // a Minibex system (`allgrasp solve`): square, over- or under-determined
  kIsolatedGrasp,  // a grasp whose configurations are isolated (expected dimension 0 or less)
  kGraspCurve,     // a grasp whose configurations form curves (expected dimension 1)
  kGraspSurface,   // a grasp whose configurations form surfaces (expected dimension 2 or more)
};

// The kind's settings of every group but the problem's own data (a contractor, the angles
// whose LPs may go, the variables to split first), which the caller adds. sigma: the solution
// box width the caller chose (none: the kind's); the settings that scale with it follow it.
SolverOptions default_solver_options(ProblemKind kind, std::optional<double> sigma = std::nullopt);

}  // namespace allgrasp
