// Box shrinking by linear programming (paper section V): the linear rows, the parabola cuts of
// each q = x^2 (secant above, tangents below) and McCormick's facets of each b = x y, rebuilt
// for the box; each original variable is minimised and maximised with COIN-OR CLP.
//
// Soundness: an LP optimum is used only through SafeBound (Neumaier-Shcherbina) from the LP's
// duals, and an infeasible LP empties the box only when its ray checks out as a Farkas
// certificate in interval arithmetic. A bound that cannot be made safe is dropped.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "allgrasp/solver/Contractor.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"

class ClpSimplex;

namespace allgrasp {

struct LinearRelaxationStatistics {
  long lp_solved = 0;
  long pivots = 0;  // simplex iterations over all LPs
  long infeasible_certified = 0;
  long infeasible_uncertified = 0;  // CLP said infeasible but no certificate: box kept
  long bounds_dropped = 0;          // an LP cut short, or an optimum whose safe bound was unusable
};

// The counts of `later` since `earlier` (a worker's LPs on its last box).
inline LinearRelaxationStatistics operator-(LinearRelaxationStatistics later,
                                            const LinearRelaxationStatistics& earlier) {
  later.lp_solved -= earlier.lp_solved;
  later.pivots -= earlier.pivots;
  later.infeasible_certified -= earlier.infeasible_certified;
  later.infeasible_uncertified -= earlier.infeasible_uncertified;
  later.bounds_dropped -= earlier.bounds_dropped;
  return later;
}

// Per objective (slot 2 k, 2 k + 1: minimise, maximise original variable k), the CLP basis
// (status per column, then per row) its last LP ended optimal in; empty where there is none.
using ObjectiveBases = std::vector<std::vector<unsigned char>>;

class LinearRelaxationContractor : public Contractor {
 public:
  struct Options {
    // Tests only: take CLP's optimum as the bound, as a naive solver would. Unsound.
    bool rigorous = true;
    // Start each relaxation's first LP from the basis the previous one ended in (same columns,
    // nearly always the same rows). It helps grasps and hurts some Minibex systems, so only
    // grasps set it (docs/benchmarks.md, "LP bases").
    bool warm_start = false;
    // After a box's first relaxation, solve only the LPs (variable and direction) that
    // narrowed their bound by at least this fraction of its width the last time (0: all).
    double productive_fraction = 0;
    // Start each LP (variable and direction) from the basis the same objective's last LP ended
    // in, on any earlier box of this contractor (see objective_basis_).
    bool objective_bases = true;
    // The dual simplex's choice of leaving row: Dantzig's rule (largest infeasibility) instead
    // of CLP's steepest edge. Each LP starts from a restored basis and takes a few dozen pivots,
    // so steepest edge's weights are seldom worth their upkeep; where the LPs are large and
    // degenerate (grasp surfaces) Dantzig's rule is markedly faster (see default_solver_options),
    // and on the Minibex benchmarks it is as fast or faster (SolverOptions).
    bool dantzig_pricing = true;
    // Per original variable: are its minimum and maximum LPs solved? (Empty: all are.) A
    // variable that propagation bounds exactly from another one's bounds (a joint's cosine from
    // its sine over a range where the sine is monotone) can be left out; leaving LPs out only
    // weakens the contraction, it never loses a solution.
    std::vector<char> objectives;
    // Angles whose cosine and sine are original variables, with their ranges: on each box, the
    // LPs of the one that propagation bounds from the other over the box's arc are left out
    // (redundant_trigonometry, over the angles of the box's cosine and sine within the range),
    // unless `objectives` leaves out one of the two already. Box by box rather than once over
    // the range: a full turn [0, 2 pi] allows neither at the start, but each of its quarters one.
    std::vector<AngleVariable> angles;
    // Tangent lines cut under each q = x^2: at x's bounds and, beyond two, at points spaced
    // evenly between them (3: the midpoint). More tangents tighten the relaxation where the
    // squares are wide, at the price of larger LPs (SolverOptions::Relaxation::square_tangents).
    int square_tangents = 3;
    // No LP on an original variable narrower than this (judged as the LPs go): where a
    // search needs boxes narrower than sigma, not points, a variable far below sigma gains
    // nothing from its own LPs (grasp curves: see default_solver_options). Leaving LPs out only
    // weakens the contraction.
    double narrow_enough = 0;
  };
  explicit LinearRelaxationContractor(const LiftedSystem& system)
      : LinearRelaxationContractor(system, Options{}) {}
  LinearRelaxationContractor(const LiftedSystem& system, Options options);
  ~LinearRelaxationContractor() override;
  LinearRelaxationContractor(const LinearRelaxationContractor&) = delete;
  LinearRelaxationContractor& operator=(const LinearRelaxationContractor&) = delete;

  void contract(Box& box) override;
  // The next contract() is on a new box (not a further pass on the last one): every LP again.
  // `warm`, when given, replaces the objectives' bases wherever it has one: those its LPs ended
  // in on the box this one was split from (see SharedSearch).
  void start_box(const ObjectiveBases* warm = nullptr);
  // The bases of this box's objectives since start_box(): those its LPs ended in and those it
  // was given; empty for the others (left from earlier boxes, wherever those were).
  ObjectiveBases box_bases() const;
  const LinearRelaxationStatistics& statistics() const { return statistics_; }

  // The rows of the relaxation over a box: the system's rows and the cuts (exposed for tests).
  std::vector<LinearRow> relaxation(const Box& box) const;
  // A rigorous lower bound of objective . x over the relaxation of the box (SafeBound from the
  // LP's duals): at most the least value over every solution of the system in the box. +oo
  // when a checked Farkas ray proves the box holds none, -oo when the LP gives nothing.
  double minimum(const Box& box, const std::vector<double>& objective);

 private:
  // The relaxation's LP over the box, with a zero objective.
  void load_relaxation(const Box& box, const std::vector<LinearRow>& rows);
  // A new ClpSimplex with the contractor's settings.
  std::unique_ptr<ClpSimplex> new_lp() const;
  // CLP aborted inside the LP (GuardedSimplex.hpp): the LP gave nothing, and the ClpSimplex,
  // in whatever state CLP left it, is left (leaked, never destroyed) for a new one.
  void replace_lost_lp();
  // Does the LP's infeasibility ray check out as a Farkas certificate over the box?
  bool certify_infeasible(const std::vector<LinearRow>& rows, const Box& box) const;

  const LiftedSystem& system_;
  Options options_;
  std::unique_ptr<ClpSimplex> lp_;  // one LP per contractor (per worker), warm-started
  LinearRelaxationStatistics statistics_;
  // The basis the last LP ended in, to start the next relaxation from.
  std::vector<unsigned char> basis_;
  int basis_rows_ = -1;
  // Per original variable and direction (2 k, 2 k + 1 for min, max): did its last LP on this
  // box narrow the bound enough (Options::productive_fraction)? Empty: a new box.
  std::vector<char> productive_;
  // Per objective (slot 2 k, 2 k + 1 as productive_), the optimal basis of its last LP: the
  // optimum of min x_k moves little from one pass or box to the next, while the optima of
  // consecutive objectives lie far apart (docs/benchmarks.md, "LP bases"). Empty: none yet, or
  // of another row count.
  ObjectiveBases objective_basis_;
  std::vector<char> box_basis_;  // per slot: objective_basis_ is this box's (box_bases)
};

}  // namespace allgrasp
