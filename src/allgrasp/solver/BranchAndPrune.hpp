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

struct SolverStatistics;
struct SearchState;

// The solver's settings, by concern. The member initializers are the settings of Minibex
// systems (`allgrasp solve`); default_solver_options (DefaultSolverOptions.hpp) gives every
// kind of problem its own, in one place, and says why.
struct SolverOptions {
  // What is searched for, and when to stop: the caller's choices (the command line's).
  struct Search {
    double sigma = 1e-6;    // solution boxes: original variables narrower than this
    long max_boxes = 0;     // stop after this many boxes (0: no limit)
    double time_limit = 0;  // seconds (0: no limit)
    // Set (by a signal handler, say) to stop: workers abandon their boxes back to the queue.
    const std::atomic<bool>* stop_request = nullptr;
    int threads = 1;  // workers over one shared box queue, each with its own LP
    // Below this many open boxes workers take the oldest (widest) box, which spreads independent
    // subtrees over workers and ranks; above it the newest (depth-first), so the queue stops
    // growing.
    long max_open_boxes = 100000;
  } search;

  // Which original variable a box is split along.
  struct Splitting {
    // The one with the largest relative smear (KrawczykOperator::largest_smear) instead of the
    // widest one.
    bool by_smear = false;
    // Among the first `first_variables` original variables while one of them is at least
    // first_fraction times sigma wide (0: among all), e.g. the object pose when the joints
    // follow from it (and move several times as far).
    std::size_t first_variables = 0;
    double first_fraction = 1;
  } splitting;

  // Shrinking a box between splits: propagation, the problem's own contractor, then the LPs.
  struct Contraction {
    // Another shrink pass while a pass narrows a variable by this fraction.
    double min_reduction = 0.03;
    // Problem knowledge the equations do not convey well: one contractor per worker, made by
    // this factory, run after propagation in every shrink pass (e.g. a hand's inverse
    // kinematics over the object pose).
    std::function<std::unique_ptr<Contractor>()> problem_contractor;
  } contraction;

  // The linear relaxation (LinearRelaxationContractor; its Options say what each one does).
  struct Relaxation {
    bool enabled = true;          // false: no LPs, propagation and Krawczyk only
    bool rigorous_bounds = true;  // tests only: false trusts the LP solver's floating point
    bool warm_start = false;      // Options::warm_start
    bool objective_bases = true;  // Options::objective_bases
    // The two halves of a split box start each objective's LP from the basis it ended in on
    // that box (SharedSearch's queue carries them), instead of from wherever the worker's last
    // LP of that objective ended.
    bool inherit_objective_bases = true;
    // At most this many bytes of such bases alive at once (queued, or with a worker); beyond,
    // the halves start as if inherit_objective_bases were off (docs/benchmarks.md, "LP bases").
    std::size_t inherited_bases_budget = std::size_t{256} << 20;
    bool dantzig_pricing = true;  // Options::dantzig_pricing
    // Options::objectives: per original variable, whether the LPs minimise and maximise it
    // (empty: all).
    std::vector<char> objectives;
    // Options::angles: angles whose cosine's or sine's LPs each box may leave out.
    std::vector<AngleVariable> angles;
    int square_tangents = 7;   // Options::square_tangents
    double narrow_enough = 0;  // Options::narrow_enough
    // Options::productive_fraction: after a box's first LP pass, only the LPs that narrowed
    // their bound by this fraction of its width run again.
    double productive_fraction = 1e-3;
  } relaxation;

  // Krawczyk's operator: contraction, Newton and the proof that a box holds one solution.
  struct Certification {
    bool enabled = true;  // Krawczyk certification of isolated solutions
    // Relative width of a box below which Krawczyk contraction, Newton and certification are
    // tried (square systems); infinite: on every box.
    double krawczyk_width = 0.05;
    // Under-determined systems: boxes whose solutions K proves a graph over some of the
    // original variables are narrowed by K and split along those, without LPs.
    bool graph_boxes = true;
    // Merge touching uncertified solution boxes of a square system into one (a singular root).
    bool merge_uncertified = true;
  } certification;

  // What the search reports while it runs.
  struct Output {
    // Called now and then with the running statistics (progress display).
    std::function<void(const SolverStatistics&)> progress;
    // Called every checkpoint_interval seconds, and once at the end, with a state from which
    // the search can continue (every open box, also those in workers, and every solution).
    std::function<void(const SearchState&)> checkpoint;
    double checkpoint_interval = 5;
  } output;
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
