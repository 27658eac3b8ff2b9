// The complete solver (paper section V, design.md section 3): shrink a box by propagation and
// linear relaxation while a pass gains enough, certify isolated solutions with Krawczyk,
// split the widest original variable, and never discard a box that may hold a solution.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"

namespace allgrasp {

struct SolverOptions {
  double sigma = 1e-6;         // solution boxes: original variables narrower than this
  double min_reduction = 0.1;  // another shrink pass while a pass narrows a variable this much
  long max_boxes = 0;          // stop after this many boxes (0: no limit)
  int threads = 1;             // workers over one shared box queue, each with its own LP
  double time_limit = 0;       // seconds (0: no limit)
  bool use_linear_relaxation = true;
  bool rigorous_bounds = true;  // tests only: false trusts the LP solver's floating point
  bool certify = true;          // Krawczyk certification of isolated solutions
  // Relative width of a box below which Krawczyk contraction, Newton and certification are
  // tried (square systems). Small by default: on large boxes they seldom pay for themselves.
  // Problems whose solutions Newton reaches from far (grasps) set it to infinity.
  double krawczyk_width = 0.05;
  // Merge touching uncertified solution boxes of a square system into one (a singular root).
  bool merge_uncertified = true;
  // Called now and then with the running statistics (progress display).
  std::function<void(const struct SolverStatistics&)> progress;
};

struct SolverStatistics {
  long boxes_processed = 0;
  long boxes_split = 0;
  long open_boxes = 0;
  long solutions = 0;
  long lp_solved = 0;
  long infeasible_uncertified = 0;
  long bounds_dropped = 0;
  double seconds = 0;
};

struct SolutionBox {
  Box box;  // over the normal form's variables (original first)
  bool certified = false;
};

enum class SolveStatus { kComplete, kStopped };

struct SolveResult {
  SolveStatus status = SolveStatus::kComplete;
  std::vector<SolutionBox> solutions;
  std::vector<Box> open_boxes;  // when stopped: the part of the search not done
  SolverStatistics statistics;
  bool square = false;  // as many equations as variables (isolated solutions expected)
};

SolveResult solve(const LiftedSystem& system, const SolverOptions& options = {});

}  // namespace allgrasp
