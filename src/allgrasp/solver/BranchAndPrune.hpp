// The complete solver (paper section V, design.md section 3): shrink a box by propagation and
// linear relaxation while a pass gains enough, certify isolated solutions with Krawczyk,
// split the widest original variable, and never discard a box that may hold a solution.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/solver/Contractor.hpp"
#include "allgrasp/solver/Krawczyk.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"

namespace allgrasp {

struct SolverOptions {
  double sigma = 1e-6;  // solution boxes: original variables narrower than this
  // Another shrink pass while a pass narrows a variable by this fraction: with tight cuts under
  // the squares further passes pay on the Minibex benchmarks; grasps keep kGraspMinReduction.
  // Measured in docs/benchmarks.md, "Another pass (min-reduction)".
  double min_reduction = 0.03;
  long max_boxes = 0;     // stop after this many boxes (0: no limit)
  int threads = 1;        // workers over one shared box queue, each with its own LP
  double time_limit = 0;  // seconds (0: no limit)
  // Below this many open boxes workers take the oldest (widest) box, which spreads independent
  // subtrees over workers and ranks; above it the newest (depth-first), so the queue stops
  // growing.
  long max_open_boxes = 100000;
  // Set (by a signal handler, say) to stop: workers abandon their boxes back to the queue.
  const std::atomic<bool>* stop_request = nullptr;
  // Called every checkpoint_interval seconds, and once at the end, with a state from which
  // the search can continue (every open box, also those in workers, and every solution).
  std::function<void(const struct SearchState&)> checkpoint;
  double checkpoint_interval = 5;
  bool use_linear_relaxation = true;
  // LinearRelaxationContractor::Options::warm_start (grasps set it).
  bool warm_start_relaxation = false;
  // LinearRelaxationContractor::Options::objective_bases.
  bool relaxation_objective_bases = true;
  // The two halves of a split box start each objective's LP from the basis it ended in on
  // that box (SharedSearch's queue carries them), instead of from wherever the worker's last
  // LP of that objective ended.
  bool inherit_objective_bases = true;
  // At most this many bytes of such bases alive at once (queued, or with a worker); beyond,
  // the halves start as if inherit_objective_bases were off (docs/benchmarks.md, "LP bases").
  std::size_t inherited_bases_budget = std::size_t{256} << 20;
  // LinearRelaxationContractor::Options::dantzig_pricing: as fast as steepest edge or faster on
  // every benchmark, since warm-started LPs take few pivots (docs/benchmarks.md, "Dantzig
  // pricing").
  bool relaxation_dantzig_pricing = true;
  // LinearRelaxationContractor::Options::objectives: per original variable, whether the LPs
  // minimise and maximise it (empty: all; grasps leave out joint cosines or sines).
  std::vector<char> relaxation_objectives;
  // LinearRelaxationContractor::Options::angles: angles whose cosine's or sine's LPs each box
  // may leave out (solve passes the system's angles; grasps with curves or surfaces their
  // joints).
  std::vector<AngleVariable> relaxation_angles;
  // LinearRelaxationContractor::Options::square_tangents: the Minibex benchmarks' squares are
  // wide, and seven cuts save more boxes than their larger LPs cost; grasps keep 3
  // (docs/benchmarks.md, "Tangents under squares").
  int relaxation_square_tangents = 7;
  // LinearRelaxationContractor::Options::narrow_enough.
  double relaxation_narrow_enough = 0;
  // LinearRelaxationContractor::Options::productive_fraction: after a box's first LP pass, only
  // the LPs that narrowed their bound by this fraction of its width run again. An LP that
  // barely moved its bound seldom moves it later; grasps gain most at kGraspProductiveFraction
  // (docs/benchmarks.md, "Productive LPs").
  double relaxation_productive_fraction = 1e-3;
  bool rigorous_bounds = true;  // tests only: false trusts the LP solver's floating point
  bool certify = true;          // Krawczyk certification of isolated solutions
  // Relative width of a box below which Krawczyk contraction, Newton and certification are
  // tried (square systems). Small by default: on large boxes they seldom pay for themselves
  // (docs/benchmarks.md, "Krawczyk before the LPs, iterated"). Problems whose solutions Newton
  // reaches from far (grasps) set it to infinity.
  double krawczyk_width = 0.05;
  // Split the original variable with the largest relative smear (KrawczykOperator::
  // largest_smear) instead of the widest one.
  bool split_by_smear = false;
  // Problem knowledge the equations do not convey well: one contractor per worker, made by
  // this factory, run after propagation in every shrink pass (e.g. a hand's inverse
  // kinematics over the object pose).
  std::function<std::unique_ptr<Contractor>()> problem_contractor;
  // Split among the first `split_first` original variables while one of them is at least
  // split_first_fraction times sigma wide (split_first 0: among all), e.g. the object pose
  // when the joints follow from it (and move several times as far).
  std::size_t split_first = 0;
  double split_first_fraction = 1;
  // Under-determined systems: boxes whose solutions K proves a graph over some of the original
  // variables are narrowed by K and split along those, without LPs.
  bool graph_boxes = true;
  // Merge touching uncertified solution boxes of a square system into one (a singular root).
  bool merge_uncertified = true;
  // Called now and then with the running statistics (progress display).
  std::function<void(const struct SolverStatistics&)> progress;
};

struct SolverStatistics {
  long boxes_processed = 0;
  long boxes_split = 0;
  long boxes_as_graphs = 0;  // narrowed by K alone, their solutions a proven graph (no LP)
  long open_boxes = 0;
  long solutions = 0;
  long lp_solved = 0;
  long lp_pivots = 0;  // simplex iterations over all LPs
  long infeasible_uncertified = 0;
  long bounds_dropped = 0;
  long peak_open_boxes = 0;   // queued plus in workers, at the fullest
  double peak_memory_mb = 0;  // peak resident set of the process (the largest rank's)
  double seconds = 0;
};

// A search at one moment: enough to continue it (checkpoint, resume) or merge it with another
// (ranks of a distributed search).
struct SearchState {
  std::vector<Box> open_boxes;  // over all lifted variables: queued and in workers
  std::vector<KrawczykOperator::Certificate> certificates;  // one per certified solution
  // Each holds one recorded solution (over-determined: at most one, then a recorded one).
  std::vector<Box> certified_regions;
  std::vector<Box> uncertified;  // solution boxes over the normal form, not yet merged
  SolverStatistics statistics;   // counts so far (seconds: the search's time so far)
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
  // At least as many equations as variables (isolated solutions expected; over-determined
  // systems are certified through square subsystems, KrawczykOperator).
  bool square = false;
};

// Checks that the system can be searched (constraints, bounded domains) and returns its
// initial box, contracted (empty when the system has no solution in the domain).
Box initial_search_box(const LiftedSystem& system);

// One process's search: worker threads over one shared queue. solve() runs it to the end; a
// distributed search keeps it waiting for boxes from other ranks and moves boxes in and out.
class Search {
 public:
  // wait_for_work: idle workers wait for add_open() or close() instead of ending the search.
  Search(const LiftedSystem& system, const SolverOptions& options, bool wait_for_work = false);
  ~Search();
  Search(const Search&) = delete;
  Search& operator=(const Search&) = delete;

  void add_open(std::vector<Box> boxes);
  // Adds a state's boxes and solutions, recording certificates as if found here. resumed: the
  // state is this search's own past (its time and peak go on); otherwise another rank's.
  void add_state(const SearchState& state, bool resumed = false);
  void start();  // launches the workers
  void stop();   // workers abandon their boxes back to the queue and end
  void close();  // no more boxes will come: workers end once idle
  void join();   // waits for the workers (after they ended on their own, stop() or close())
  bool finished() const;  // every worker has ended
  // Waits until every worker has ended or `seconds` have passed; true when they have ended
  // (a caller that must do something now and then while the search runs, e.g. poll for Ctrl-C).
  bool wait_for_end(double seconds);

  bool idle() const;  // no box queued and none in a worker
  long queued() const;
  long processed() const;
  bool stopped() const;
  // Up to max_count of the oldest queued boxes, taken out (work for another rank).
  std::vector<Box> donate(std::size_t max_count);

  SearchState snapshot() const;
  SolveResult result() const;

 private:
  std::unique_ptr<class SharedSearch> shared_;
};

SolveResult solve(const LiftedSystem& system, const SolverOptions& options = {});
// The same, continuing from a state (a checkpoint) instead of the initial box.
SolveResult resume(const LiftedSystem& system, const SearchState& state,
                   const SolverOptions& options = {});

// Peak resident memory of this process so far, in megabytes.
double peak_memory_mb();

}  // namespace allgrasp
