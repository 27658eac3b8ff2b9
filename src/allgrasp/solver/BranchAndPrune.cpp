#include "allgrasp/solver/BranchAndPrune.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>

#include <sys/resource.h>

#include "allgrasp/solver/BoxQueue.hpp"
#include "allgrasp/solver/Components.hpp"
#include "allgrasp/solver/EquationProjector.hpp"
#include "allgrasp/solver/Krawczyk.hpp"
#include "allgrasp/solver/LinearRelaxation.hpp"
#include "allgrasp/solver/Propagation.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

namespace {

// Width relative to the magnitude, so that domains of 1e8 and of 1 are judged alike when
// deciding to try Newton (never for the solution width sigma, which is absolute).
double relative_width(const Box& box, std::size_t count) {
  double w = 0;
  for (std::size_t i = 0; i < count; ++i)
    w = std::max(w, box[i].width() / (1 + box[i].magnitude()));
  return w;
}

// The box grown by its own width and a relative margin on each side.
Box inflated(Box box) {
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double grow = box[i].width() + 1e-13 * (1 + box[i].magnitude());
    box[i] = Interval(box[i].lo() - grow, box[i].hi() + grow);
  }
  return box;
}

Box head(const Box& box, std::size_t count) {
  return Box(std::vector<Interval>(box.begin(), box.begin() + static_cast<long>(count)));
}

std::vector<Box> merge_touching(std::vector<Box> boxes) {
  std::vector<Box> merged;
  for (const auto& component : connected_components(touch_graph(boxes))) {
    Box h = boxes[component.front()];
    for (int i : component) h = hull(h, boxes[i]);
    merged.push_back(std::move(h));
  }
  return merged;
}

}  // namespace

class SearchWorker;

// What the workers share: the open boxes and the solutions, under one lock. Workers hold it
// only to take or give boxes and to read or record solutions, never while contracting. A box
// a worker took stays in the shared state (in_flight_) until its outcome is recorded, so a
// snapshot taken at any moment holds every part of the search not yet done.
class SharedSearch {
 public:
  SharedSearch(const LiftedSystem& system, const SolverOptions& options, bool wait_for_work);
  ~SharedSearch();

  double elapsed() const {
    return base_seconds_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  const KrawczykOperator& krawczyk() const { return krawczyk_; }
  const EquationProjector& projector() const { return projector_; }
  // Workers give up their current box as soon as possible (stop() or the stop request).
  bool abandoning() const {
    return abandon_.load(std::memory_order_relaxed) ||
           (options_.search.stop_request &&
            options_.search.stop_request->load(std::memory_order_relaxed));
  }

  void add_open(std::vector<Box> boxes) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& b : boxes) queue_.push(std::move(b));
    note_peak();
    wake_.notify_all();
  }

  void add_state(const SearchState& state, bool resumed) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& b : state.open_boxes) queue_.push(b);
    regions_.insert(regions_.end(), state.certified_regions.begin(), state.certified_regions.end());
    for (const auto& c : state.certificates) add_certificate(c);
    uncertified_.insert(uncertified_.end(), state.uncertified.begin(), state.uncertified.end());
    const auto& s = state.statistics;
    processed_ += s.boxes_processed;
    split_ += s.boxes_split;
    statistics_.lp_solved += s.lp_solved;
    statistics_.lp_pivots += s.lp_pivots;
    statistics_.boxes_as_graphs += s.boxes_as_graphs;
    statistics_.infeasible_uncertified += s.infeasible_uncertified;
    statistics_.bounds_dropped += s.bounds_dropped;
    statistics_.peak_memory_mb = std::max(statistics_.peak_memory_mb, s.peak_memory_mb);
    if (resumed) {
      // The same search continued: its time and its peak go on.
      base_seconds_ += s.seconds;
      peak_ = std::max(peak_, s.peak_open_boxes);
    } else {
      peak_ += s.peak_open_boxes;  // another rank's queue, at the same time as this one
    }
    note_peak();
    wake_.notify_all();
  }

  // The next box, or nothing when the search is over (no box left and no worker busy that
  // could add one, or a limit reached). A worker that gets a box is busy until finish().
  std::optional<OpenBox> take(std::size_t worker) {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      if (!stopped_ && abandoning()) stopped_ = true;
      if (stopped_) {
        wake_.notify_all();
        return std::nullopt;
      }
      if (!queue_.empty()) {
        if ((options_.search.max_boxes > 0 && processed_ >= options_.search.max_boxes) ||
            (options_.search.time_limit > 0 && elapsed() > options_.search.time_limit)) {
          stopped_ = true;
          wake_.notify_all();
          return std::nullopt;
        }
        ++busy_;
        ++processed_;
        const bool deep = static_cast<long>(queue_.size()) > options_.search.max_open_boxes;
        OpenBox entry = pop(deep);
        in_flight_[worker] = entry.box;
        return entry;
      }
      if (busy_ == 0 && (!wait_for_work_ || closed_)) {
        wake_.notify_all();
        return std::nullopt;
      }
      // Bounded wait: a stop request (signal) sets a flag without notifying.
      wake_.wait_for(lock, std::chrono::milliseconds(100));
    }
  }

  // What became of a box: proven empty or inside a certified region, split, a solution box,
  // or abandoned (given back whole).
  struct Outcome {
    enum Kind { kDiscarded, kSplit, kSolution, kAbandoned } kind = kDiscarded;
    Box first, second;
    bool graph = false;      // the box was narrowed as a graph (SearchWorker::narrow_as_graph)
    ObjectiveBases bases{};  // of a split box's LPs, for its halves (empty: none)
  };
  void finish(std::size_t worker, Outcome outcome, const LinearRelaxationStatistics& lp_delta) {
    std::lock_guard<std::mutex> lock(mutex_);
    switch (outcome.kind) {
      case Outcome::kSplit: {
        // Over the budget, the halves start from their workers' last bases instead.
        std::shared_ptr<const ObjectiveBases> bases = share_within_budget(std::move(outcome.bases));
        queue_.push({std::move(outcome.second), bases});
        queue_.push({std::move(outcome.first), std::move(bases)});
      }
        ++split_;
        break;
      case Outcome::kSolution:
        uncertified_.push_back(std::move(outcome.first));
        break;
      case Outcome::kAbandoned:
        queue_.push(std::move(*in_flight_[worker]));
        --processed_;  // not processed after all
        break;
      case Outcome::kDiscarded:
        break;
    }
    in_flight_[worker].reset();
    --busy_;
    if (outcome.graph) ++statistics_.boxes_as_graphs;
    statistics_.lp_solved += lp_delta.lp_solved;
    statistics_.lp_pivots += lp_delta.pivots;
    statistics_.infeasible_uncertified += lp_delta.infeasible_uncertified;
    statistics_.bounds_dropped += lp_delta.bounds_dropped;
    note_peak();
    wake_.notify_all();
  }

  bool inside_certified(const Box& form) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::any_of(regions_.begin(), regions_.end(),
                       [&](const Box& region) { return region.contains(form); });
  }

  // Records a certificate whose enclosure lies in the domain and satisfies the inequalities.
  void record(const KrawczykOperator::Certificate& certificate) {
    std::lock_guard<std::mutex> lock(mutex_);
    // Every region proven to hold one solution lets boxes inside it go, also when the
    // solution was known from another region.
    regions_.push_back(certificate.region);
    add_certificate(certificate);
  }

  // Records a region proven to hold no solution (an over-determined system's, where the
  // equations K left out exclude the one candidate): boxes inside it go as well.
  void record_empty(const Box& region) {
    std::lock_guard<std::mutex> lock(mutex_);
    regions_.push_back(region);
  }

  // Progress for a display, at most four times a second (any worker may call it).
  void report_progress() {
    if (!options_.output.progress) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = elapsed();
    if (now - last_report_ < 0.25) return;
    last_report_ = now;
    options_.output.progress(statistics_locked());
  }

  void start();
  void worker_ended() {
    std::lock_guard<std::mutex> lock(mutex_);
    --running_;
    ended_.notify_all();
  }
  // Waits until every worker has ended or `seconds` have passed; true when they have ended.
  bool wait_for_end(double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    return ended_.wait_for(lock, std::chrono::duration<double>(seconds),
                           [&] { return running_ == 0; });
  }
  void join() {
    for (auto& t : threads_) t.join();
    threads_.clear();
  }
  bool finished() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return running_ == 0;
  }
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    abandon_ = true;
    stopped_ = true;
    wake_.notify_all();
  }
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    wake_.notify_all();
  }
  bool idle() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.empty() && busy_ == 0;
  }
  long queued() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<long>(queue_.size());
  }
  long processed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return processed_;
  }
  bool stopped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopped_;
  }
  std::vector<Box> donate(std::size_t max_count) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Box> out;
    while (out.size() < max_count && !queue_.empty()) out.push_back(pop(false).box);
    return out;
  }

  SearchState snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    SearchState state;
    for (const auto& entry : queue_.contents()) state.open_boxes.push_back(entry.box);
    for (const auto& b : in_flight_)
      if (b) state.open_boxes.push_back(*b);
    state.certificates = certificates_;
    state.certified_regions = regions_;
    state.uncertified = uncertified_;
    state.statistics = statistics_locked();
    return state;
  }

  SolveResult result() const {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool square = krawczyk_.applies();
    SolveResult r;
    r.square = square;
    r.status = stopped_ ? SolveStatus::kStopped : SolveStatus::kComplete;
    for (const auto& entry : queue_.contents())
      r.open_boxes.push_back(head(entry.box, system_.form_count));
    for (const auto& b : in_flight_)
      if (b) r.open_boxes.push_back(head(*b, system_.form_count));
    for (const auto& c : certificates_) r.solutions.push_back({c.enclosure, true});
    std::vector<Box> loose = uncertified_;
    if (options_.certification.merge_uncertified && square)
      loose = merge_touching(std::move(loose));
    for (auto& b : loose) r.solutions.push_back({std::move(b), false});
    r.statistics = statistics_locked();
    r.statistics.solutions = static_cast<long>(r.solutions.size());
    return r;
  }

 private:
  void note_peak() { peak_ = std::max(peak_, static_cast<long>(queue_.size()) + busy_); }

  // The bases, shared, if those alive (queued or in a worker's hands) leave room for them;
  // each set gives its bytes back when its last box lets go of it.
  std::shared_ptr<const ObjectiveBases> share_within_budget(ObjectiveBases bases) {
    std::size_t bytes = 0;
    for (const auto& b : bases) bytes += b.size();
    if (bytes == 0 ||
        live_bases_bytes_->load() + bytes > options_.relaxation.inherited_bases_budget)
      return nullptr;
    *live_bases_bytes_ += bytes;
    auto counter = live_bases_bytes_;
    return std::shared_ptr<const ObjectiveBases>(new ObjectiveBases(std::move(bases)),
                                                 [counter, bytes](const ObjectiveBases* p) {
                                                   *counter -= bytes;
                                                   delete p;
                                                 });
  }
  // The newest or the oldest box (caller holds the lock).
  OpenBox pop(bool newest) { return *(newest ? queue_.pop_newest() : queue_.pop_oldest()); }

  SolverStatistics statistics_locked() const {
    SolverStatistics s = statistics_;
    s.boxes_processed = processed_;
    s.boxes_split = split_;
    s.open_boxes = static_cast<long>(queue_.size()) + busy_;
    s.solutions = static_cast<long>(certificates_.size() + uncertified_.size());
    s.peak_open_boxes = peak_;
    s.peak_memory_mb = std::max(s.peak_memory_mb, peak_memory_mb());
    s.seconds = elapsed();
    return s;
  }

  // Keeps the certificate unless its solution is known already (caller holds the lock).
  // Over-determined, each certificate proves only that its region holds at most one solution
  // and where (two subsystems' roots need not coincide): a known certificate that absorbs a new
  // one grows its enclosure over the new one's, unless the new enclosure lies in its region.
  void add_certificate(const KrawczykOperator::Certificate& certificate) {
    const Box& e = certificate.enclosure;
    const bool grow = krawczyk_.overdetermined();
    for (auto& other : certificates_) {
      if (other.region.contains(e)) return;  // known
      if (certificate.region.contains(other.enclosure)) {
        if (grow) other.enclosure = hull(other.enclosure, e);
        return;
      }
      // Two tight enclosures of one root can each stick out of the other's region: a
      // region around both, proven to hold one solution, shows they are the same.
      if (e.intersects(other.enclosure) &&
          krawczyk_.apply(inflated(hull(e, other.enclosure))).unique) {
        if (grow) other.enclosure = hull(other.enclosure, e);
        return;
      }
    }
    certificates_.push_back(certificate);
  }

  const LiftedSystem& system_;
  const SolverOptions& options_;
  const KrawczykOperator krawczyk_;  // read-only: shared by the workers
  const EquationProjector projector_;
  const bool wait_for_work_;
  const std::chrono::steady_clock::time_point start_;
  double base_seconds_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable wake_, ended_;
  BoxQueue queue_;
  // The bytes of the LP bases split boxes handed to their halves that are still alive, at
  // most SolverOptions::Relaxation::inherited_bases_budget. Shared with the bases' deleters, which
  // may run after the search.
  std::shared_ptr<std::atomic<std::size_t>> live_bases_bytes_ =
      std::make_shared<std::atomic<std::size_t>>(0);
  std::vector<std::optional<Box>> in_flight_;  // per worker: the box it works on
  long busy_ = 0, processed_ = 0, split_ = 0, peak_ = 0;
  bool stopped_ = false, closed_ = false;
  std::atomic<bool> abandon_ = false;
  double last_report_ = 0;
  std::vector<KrawczykOperator::Certificate> certificates_;  // one per solution
  // Each holds exactly one solution, a recorded one (over-determined: at most one; if one, a
  // recorded one).
  std::vector<Box> regions_;
  std::vector<Box> uncertified_;
  SolverStatistics statistics_;
  std::vector<std::unique_ptr<SearchWorker>> workers_;
  std::vector<std::thread> threads_;
  int running_ = 0;
};

namespace {

// The LP contractor's settings among the solver's, by name (several are flags alike).
LinearRelaxationContractor::Options relaxation_options(const SolverOptions& options) {
  LinearRelaxationContractor::Options o;
  o.rigorous = options.relaxation.rigorous_bounds;
  o.warm_start = options.relaxation.warm_start;
  o.productive_fraction = options.relaxation.productive_fraction;
  o.objective_bases = options.relaxation.objective_bases;
  o.dantzig_pricing = options.relaxation.dantzig_pricing;
  o.objectives = options.relaxation.objectives;
  o.angles = options.relaxation.angles;
  o.square_tangents = options.relaxation.square_tangents;
  o.narrow_enough = options.relaxation.narrow_enough;
  return o;
}

}  // namespace

// One worker: its own contractors (and so its own LP), over the shared search.
class SearchWorker {
 public:
  SearchWorker(const LiftedSystem& system, const SolverOptions& options, SharedSearch& shared,
               std::size_t index)
      : system_(system),
        options_(options),
        propagation_(system),
        relaxation_(system, relaxation_options(options)),
        krawczyk_(shared.krawczyk()),
        projector_(shared.projector()),
        problem_(options.contraction.problem_contractor ? options.contraction.problem_contractor()
                                                        : nullptr),
        domain_(system.form.system.domain()),
        shared_(shared),
        index_(index) {}

  void run() {
    while (auto entry = shared_.take(index_)) {
      warm_ = std::move(entry->bases);
      auto outcome = process(entry->box);
      warm_.reset();
      // LP counts since the last box, so that a snapshot's statistics are current.
      const LinearRelaxationStatistics now = relaxation_.statistics();
      // The halves of a box split after its LPs start theirs from the bases these ended in,
      // whichever worker takes them and whenever.
      if (outcome.kind == Outcome::kSplit && now.lp_solved > reported_.lp_solved &&
          options_.relaxation.objective_bases && options_.relaxation.inherit_objective_bases)
        outcome.bases = relaxation_.box_bases();
      const LinearRelaxationStatistics delta = now - reported_;
      reported_ = now;
      shared_.finish(index_, std::move(outcome), delta);
      shared_.report_progress();
    }
  }

 private:
  using Outcome = SharedSearch::Outcome;

  bool inside_certified(const Box& box) const {
    return shared_.inside_certified(head(box, system_.form_count));
  }

  // False when the search is stopping and the box was given up half-way.
  bool shrink(Box& box) {
    relaxation_.start_box(warm_.get());
    for (int pass = 0; pass < 50 && !box.is_empty(); ++pass) {
      if (shared_.abandoning()) return false;
      const Box before = box;
      propagation_.contract(box);
      if (box.is_empty()) return true;
      if (problem_) {
        problem_->contract(box);
        if (box.is_empty()) return true;
        system_.complete(box);
        if (box.is_empty()) return true;
      }
      // Krawczyk before the LPs: a box that propagation has narrowed around one solution is
      // often contracted and certified here, which spares the pass's LPs (docs/benchmarks.md,
      // "Krawczyk before the LPs, iterated").
      if (krawczyk_small_enough(box)) {
        iterate_krawczyk(box);
        if (box.is_empty()) return true;
      }
      if (certifiable(box)) {
        try_certify(box);
        if (inside_certified(box)) return true;
      }
      if (options_.relaxation.enabled) {
        relaxation_.contract(box);
        if (box.is_empty()) return true;
      }
      if (narrow_as_graph(box)) return true;
      if (solution_box_already(box)) return true;
      if (relative_reduction(before, box, system_.original_count) <
          options_.contraction.min_reduction)
        return true;
    }
    return true;
  }

  // Curves and surfaces: a box narrower than sigma is a solution box, and more passes only thin
  // it, once it is seen to hold a solution (Gauss-Newton from its midpoint lands inside it,
  // within the limits); a box that shows none goes on, and may be emptied. Stopping at sigma
  // without the check leaves stray one-box components beside the set (docs/benchmarks.md,
  // "Solution boxes seen by Gauss-Newton"). Square systems go on: a pass may certify.
  bool solution_box_already(const Box& box) const {
    if (krawczyk_.applies() || !(box.max_width(system_.original_count) < options_.search.sigma))
      return false;
    const auto p = projector_.project(head(box, system_.form_count).midpoint(), 20);
    if (!p.converged || !projector_.admissible(p.point, 1e-9)) return false;
    for (std::size_t i = 0; i < system_.original_count; ++i)
      if (!box[i].contains(p.point[i])) return false;
    return true;
  }

  // K applied while it narrows a variable by a tenth, at most 9 times: once K contracts a box
  // it contracts quadratically, and each iteration is cheap next to an LP pass
  // (docs/benchmarks.md, "Krawczyk before the LPs, iterated").
  void iterate_krawczyk(Box& box) const {
    for (int k = 0; k < 9 && !box.is_empty(); ++k) {
      const Box before = box;
      narrow_to(box, krawczyk_.apply(head(box, system_.form_count)).image);
      if (relative_reduction(before, box, system_.original_count) < 0.1) return;
    }
  }

  // The box's system variables replaced by K's image of them (empty: no solution), the
  // auxiliaries recomputed from them.
  void narrow_to(Box& box, const Box& image) const {
    if (image.is_empty()) return box.set_empty();
    for (std::size_t i = 0; i < system_.form_count; ++i) box[i] = image[i];
    system_.complete(box);
  }

  // Small enough for Newton and Krawczyk to be worth a try (cheap next to an LP pass).
  bool krawczyk_small_enough(const Box& box) const {
    return krawczyk_.contracts() &&
           relative_width(box, system_.form_count) < options_.certification.krawczyk_width;
  }
  bool certifiable(const Box& box) const {
    return options_.certification.enabled && krawczyk_.applies() && krawczyk_small_enough(box);
  }

  // Under-determined systems: once K proves the solutions in the box a graph over some of its
  // original variables (KrawczykOperator::certify_graph), LPs can add nothing K does not: K
  // narrows the box, and splitting a parameter narrows K's image in turn. graph_parameters_
  // names them then.
  bool narrow_as_graph(Box& box) {
    graph_parameters_.clear();
    if (!options_.certification.graph_boxes || krawczyk_.applies() || !krawczyk_small_enough(box))
      return false;
    const auto graph = krawczyk_.certify_graph(head(box, system_.form_count));
    if (!graph) return false;
    for (int j : graph->parameters)
      if (static_cast<std::size_t>(j) >= system_.original_count) return false;
    narrow_to(box, graph->image);
    iterate_krawczyk(box);
    if (!box.is_empty()) propagation_.contract(box);  // the inequalities
    graph_parameters_ = graph->parameters;
    return true;
  }

  // A solution of the equations proven unique in its region; recorded if it also satisfies
  // the inequalities and lies in the domain.
  void try_certify(const Box& box) {
    const Box form = head(box, system_.form_count);
    const auto point = krawczyk_.newton(form.midpoint());
    if (!point) return;
    // Newton from a box's midpoint mostly lands on a solution certified already (many boxes
    // reach each root of a grasp): then only a region holding the whole box is news.
    const auto certificate =
        shared_.inside_certified(Box(std::vector<Interval>(point->begin(), point->end())))
            ? krawczyk_.certify_region(form, *point)
            : krawczyk_.certify_around(form, *point);
    if (!certificate) return;
    const Box& e = certificate->enclosure;
    // Over-determined: the region's only candidate is the subsystem's root, in e; an equation
    // K left out that cannot vanish over e proves the region free of solutions.
    if (krawczyk_.overdetermined() && !krawczyk_.may_vanish(e))
      return shared_.record_empty(certificate->region);
    if (!domain_.contains(e)) return;
    for (const auto& c : system_.form.system.constraints())
      if (c.relation != Relation::kEqual && !c.allowed_values().contains(c.polynomial.evaluate(e)))
        return;
    shared_.record(*certificate);
  }

  Outcome process(Box& box) {
    if (inside_certified(box)) return {};
    // A small box may be certifiable as it is, which saves its LPs.
    if (certifiable(box)) {
      try_certify(box);
      if (inside_certified(box)) return {};
    }
    if (!narrow_as_graph(box) && !shrink(box)) return {Outcome::kAbandoned, {}, {}};
    const bool graph = !graph_parameters_.empty();
    if (box.is_empty() || inside_certified(box)) return {Outcome::kDiscarded, {}, {}, graph};
    if (box.max_width(system_.original_count) < options_.search.sigma)
      return {Outcome::kSolution, head(box, system_.form_count), {}, graph};
    // A graph's widest parameter; otherwise the preferred variables first, all originals once
    // those are narrower than splitting.first_fraction times sigma.
    int split = -1;
    for (int j : graph_parameters_)
      if (box[j].width() >= 1e-3 * options_.search.sigma &&
          (split < 0 || box[j].width() > box[split].width()))
        split = j;
    const std::size_t first =
        options_.splitting.first_variables > 0
            ? std::min(options_.splitting.first_variables, system_.original_count)
            : system_.original_count;
    if (split < 0 && options_.splitting.by_smear) {
      split = krawczyk_.largest_smear(box, first);
      // A variable narrower than sigma cannot be the one to split (it would never end).
      if (split >= 0 && !(box[split].width() >= options_.search.sigma)) split = -1;
    }
    if (split < 0) {
      split = static_cast<int>(box.widest(first));
      if (!(box[split].width() >= options_.splitting.first_fraction * options_.search.sigma))
        split = static_cast<int>(box.widest(system_.original_count));
    }
    auto [left, right] = box.bisect(split);
    system_.complete(left);
    system_.complete(right);
    return {Outcome::kSplit, std::move(left), std::move(right), graph};
  }

  const LiftedSystem& system_;
  const SolverOptions& options_;
  PropagationContractor propagation_;
  LinearRelaxationContractor relaxation_;
  const KrawczykOperator& krawczyk_;
  const EquationProjector& projector_;
  std::unique_ptr<Contractor> problem_;
  Box domain_;
  SharedSearch& shared_;
  const std::size_t index_;
  LinearRelaxationStatistics reported_;
  std::vector<int> graph_parameters_;  // of the box in hand, when narrow_as_graph proved one
  std::shared_ptr<const ObjectiveBases> warm_;  // the LP bases the box in hand came with
};

SharedSearch::SharedSearch(const LiftedSystem& system, const SolverOptions& options,
                           bool wait_for_work)
    : system_(system),
      options_(options),
      krawczyk_(system.form.system),
      projector_(system.form.system),
      wait_for_work_(wait_for_work),
      start_(std::chrono::steady_clock::now()) {
  const int threads = std::max(1, options.search.threads);
  in_flight_.resize(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t)
    workers_.push_back(
        std::make_unique<SearchWorker>(system, options, *this, static_cast<std::size_t>(t)));
}

SharedSearch::~SharedSearch() {
  if (!threads_.empty()) {
    stop();
    close();
    join();
  }
}

void SharedSearch::start() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = static_cast<int>(workers_.size());
  }
  for (auto& w : workers_)
    threads_.emplace_back([this, worker = w.get()] {
      worker->run();
      worker_ended();
    });
}

Box initial_search_box(const LiftedSystem& system) {
  // Without constraints every box is a solution set: the cover at sigma would never end.
  if (system.form.system.constraints().empty())
    throw InputError("", "the system has no constraints (every point of the domain solves it)");
  Box initial = system.initial_box();
  PropagationContractor(system).contract(initial);
  for (std::size_t i = 0; i < system.original_count && !initial.is_empty(); ++i)
    if (!initial[i].is_bounded())
      throw InputError("variable '" + system.names[i] + "'",
                       "unbounded domain " + initial[i].to_string() +
                           " that the constraints do not bound; give it a finite domain");
  return initial;
}

Search::Search(const LiftedSystem& system, const SolverOptions& options, bool wait_for_work)
    : shared_(std::make_unique<SharedSearch>(system, options, wait_for_work)) {}
Search::~Search() = default;
void Search::add_open(std::vector<Box> boxes) { shared_->add_open(std::move(boxes)); }
void Search::add_state(const SearchState& state, bool resumed) {
  shared_->add_state(state, resumed);
}
void Search::start() { shared_->start(); }
void Search::stop() { shared_->stop(); }
void Search::close() { shared_->close(); }
void Search::join() { shared_->join(); }
bool Search::finished() const { return shared_->finished(); }
bool Search::wait_for_end(double seconds) { return shared_->wait_for_end(seconds); }
bool Search::idle() const { return shared_->idle(); }
long Search::queued() const { return shared_->queued(); }
long Search::processed() const { return shared_->processed(); }
bool Search::stopped() const { return shared_->stopped(); }
std::vector<Box> Search::donate(std::size_t max_count) { return shared_->donate(max_count); }
SearchState Search::snapshot() const { return shared_->snapshot(); }
SolveResult Search::result() const { return shared_->result(); }

namespace {

// Runs a prepared search to its end, writing checkpoints on the way and at the end.
SolveResult run_to_end(SharedSearch& shared, const SolverOptions& options) {
  // A first checkpoint before any work: a folder it cannot be written to is an error at once,
  // not after the search (whose result would then be lost with it).
  if (options.output.checkpoint) options.output.checkpoint(shared.snapshot());
  shared.start();
  try {
    const double interval =
        options.output.checkpoint ? std::max(0.01, options.output.checkpoint_interval) : 1;
    while (!shared.wait_for_end(interval))
      if (options.output.checkpoint) options.output.checkpoint(shared.snapshot());
  } catch (...) {
    shared.stop();
    shared.join();
    throw;
  }
  shared.join();
  if (options.output.checkpoint) options.output.checkpoint(shared.snapshot());
  return shared.result();
}

}  // namespace

SolveResult solve(const LiftedSystem& system, const SolverOptions& options) {
  Box initial = initial_search_box(system);
  SharedSearch shared(system, options, false);
  if (!initial.is_empty()) shared.add_open({std::move(initial)});
  return run_to_end(shared, options);
}

SolveResult resume(const LiftedSystem& system, const SearchState& state,
                   const SolverOptions& options) {
  initial_search_box(system);  // the same checks as a fresh search
  for (const auto& b : state.open_boxes)
    if (b.size() != system.size) throw InputError("", "an open box does not fit the system");
  SharedSearch shared(system, options, false);
  shared.add_state(state, true);
  return run_to_end(shared, options);
}

double peak_memory_mb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

}  // namespace allgrasp
