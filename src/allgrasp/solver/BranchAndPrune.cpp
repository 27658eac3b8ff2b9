#include "allgrasp/solver/BranchAndPrune.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>

#include "allgrasp/solver/BoxQueue.hpp"
#include "allgrasp/solver/Components.hpp"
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

// What the workers share: the open boxes and the solutions, under one lock. Workers hold it
// only to take or give boxes and to read or record solutions, never while contracting.
class SharedSearch {
 public:
  SharedSearch(const LiftedSystem& system, const SolverOptions& options)
      : system_(system), options_(options), start_(std::chrono::steady_clock::now()) {}

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void push(Box box) {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push(std::move(box));
    wake_.notify_one();
  }
  void push_halves(Box first, Box second) {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push(std::move(second));
    queue_.push(std::move(first));
    ++split_;
    wake_.notify_all();
  }

  // The next box, or nothing when the search is over (no box left and no worker busy that
  // could add one, or a limit reached). A worker that gets a box is busy until done().
  std::optional<Box> take() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      if (stopped_) return std::nullopt;
      if (!queue_.empty()) {
        if ((options_.max_boxes > 0 && processed_ >= options_.max_boxes) ||
            (options_.time_limit > 0 && elapsed() > options_.time_limit)) {
          stopped_ = true;
          wake_.notify_all();
          return std::nullopt;
        }
        ++busy_;
        ++processed_;
        return queue_.pop();
      }
      if (busy_ == 0) {
        wake_.notify_all();
        return std::nullopt;
      }
      wake_.wait(lock);
    }
  }
  void done() {
    std::lock_guard<std::mutex> lock(mutex_);
    --busy_;
    if (busy_ == 0 && queue_.empty()) wake_.notify_all();
  }

  bool inside_certified(const Box& form) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::any_of(regions_.begin(), regions_.end(),
                       [&](const Box& region) { return region.contains(form); });
  }

  // Records a certificate whose enclosure lies in the domain and satisfies the inequalities.
  void record(const KrawczykOperator::Certificate& certificate, const KrawczykOperator& krawczyk) {
    std::lock_guard<std::mutex> lock(mutex_);
    // Every region proven to hold one solution lets boxes inside it go, also when the
    // solution was known from another region.
    regions_.push_back(certificate.region);
    const Box& e = certificate.enclosure;
    for (const auto& other : certificates_) {
      if (other.region.contains(e) || certificate.region.contains(other.enclosure))
        return;  // known
      // Two tight enclosures of one root can each stick out of the other's region: a
      // region around both, proven to hold one solution, shows they are the same.
      if (e.intersects(other.enclosure) &&
          krawczyk.apply(inflated(hull(e, other.enclosure))).unique)
        return;
    }
    certificates_.push_back(certificate);
  }
  void record_uncertified(Box box) {
    std::lock_guard<std::mutex> lock(mutex_);
    uncertified_.push_back(std::move(box));
  }

  void add_statistics(const LinearRelaxationStatistics& lp) {
    std::lock_guard<std::mutex> lock(mutex_);
    statistics_.lp_solved += lp.lp_solved;
    statistics_.infeasible_uncertified += lp.infeasible_uncertified;
    statistics_.bounds_dropped += lp.bounds_dropped;
  }

  // Progress for a display, at most four times a second (any worker may call it).
  void report_progress(const LinearRelaxationStatistics& own_lp) {
    if (!options_.progress) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = elapsed();
    if (now - last_report_ < 0.25) return;
    last_report_ = now;
    SolverStatistics s = statistics_;
    s.boxes_processed = processed_;
    s.boxes_split = split_;
    s.open_boxes = static_cast<long>(queue_.size());
    s.solutions = static_cast<long>(certificates_.size() + uncertified_.size());
    s.lp_solved += own_lp.lp_solved;
    s.seconds = now;
    options_.progress(s);
  }

  SolveResult result(bool square) {
    SolveResult r;
    r.square = square;
    r.status = stopped_ ? SolveStatus::kStopped : SolveStatus::kComplete;
    for (const auto& b : queue_.contents()) r.open_boxes.push_back(head(b, system_.form_count));
    for (const auto& c : certificates_) r.solutions.push_back({c.enclosure, true});
    std::vector<Box> loose = uncertified_;
    if (options_.merge_uncertified && square) loose = merge_touching(std::move(loose));
    for (auto& b : loose) r.solutions.push_back({std::move(b), false});
    r.statistics = statistics_;
    r.statistics.boxes_processed = processed_;
    r.statistics.boxes_split = split_;
    r.statistics.open_boxes = static_cast<long>(queue_.size());
    r.statistics.solutions = static_cast<long>(r.solutions.size());
    r.statistics.seconds = elapsed();
    return r;
  }

 private:
  const LiftedSystem& system_;
  const SolverOptions& options_;
  const std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  BoxQueue queue_;
  long busy_ = 0, processed_ = 0, split_ = 0;
  bool stopped_ = false;
  double last_report_ = 0;
  std::vector<KrawczykOperator::Certificate> certificates_;  // one per solution
  std::vector<Box> regions_;  // each holds exactly one solution, a recorded one
  std::vector<Box> uncertified_;
  SolverStatistics statistics_;
};

// One worker: its own contractors (and so its own LP), over the shared search.
class Worker {
 public:
  Worker(const LiftedSystem& system, const SolverOptions& options, const KrawczykOperator& krawczyk,
         SharedSearch& shared)
      : system_(system),
        options_(options),
        propagation_(system),
        relaxation_(system, {options.rigorous_bounds}),
        krawczyk_(krawczyk),
        domain_(system.form.system.domain()),
        shared_(shared) {}

  void run() {
    while (auto box = shared_.take()) {
      process(*box);
      shared_.done();
      shared_.report_progress(relaxation_.statistics());
    }
    shared_.add_statistics(relaxation_.statistics());
  }

 private:
  bool inside_certified(const Box& box) const {
    return shared_.inside_certified(head(box, system_.form_count));
  }

  void shrink(Box& box) {
    for (int pass = 0; pass < 50 && !box.is_empty(); ++pass) {
      const Box before = box;
      propagation_.contract(box);
      if (box.is_empty()) return;
      if (options_.use_linear_relaxation) {
        relaxation_.contract(box);
        if (box.is_empty()) return;
      }
      if (krawczyk_small_enough(box)) {
        const auto k = krawczyk_.apply(head(box, system_.form_count));
        if (k.image.is_empty()) {
          box.set_empty();
          return;
        }
        for (std::size_t i = 0; i < system_.form_count; ++i) box[i] = k.image[i];
        system_.complete(box);
        if (box.is_empty()) return;
      }
      if (certifiable(box)) {
        try_certify(box);
        if (inside_certified(box)) return;
      }
      if (relative_reduction(before, box, system_.original_count) < options_.min_reduction) return;
    }
  }

  // Small enough for Newton and Krawczyk to be worth a try (cheap next to an LP pass).
  bool krawczyk_small_enough(const Box& box) const {
    return krawczyk_.applies() && relative_width(box, system_.form_count) < options_.krawczyk_width;
  }
  bool certifiable(const Box& box) const { return options_.certify && krawczyk_small_enough(box); }

  // A solution of the equations proven unique in its region; recorded if it also satisfies
  // the inequalities and lies in the domain.
  void try_certify(const Box& box) {
    const auto point = krawczyk_.newton(head(box, system_.form_count).midpoint());
    if (!point) return;
    const auto certificate = krawczyk_.certify_around(head(box, system_.form_count), *point);
    if (!certificate) return;
    const Box& e = certificate->enclosure;
    if (!domain_.contains(e)) return;
    for (const auto& c : system_.form.system.constraints())
      if (c.relation != Relation::kEqual && !c.allowed_values().contains(c.polynomial.evaluate(e)))
        return;
    shared_.record(*certificate, krawczyk_);
  }

  void process(Box& box) {
    if (inside_certified(box)) return;
    // A small box may be certifiable as it is, which saves its LPs.
    if (certifiable(box)) {
      try_certify(box);
      if (inside_certified(box)) return;
    }
    shrink(box);
    if (box.is_empty() || inside_certified(box)) return;
    if (box.max_width(system_.original_count) < options_.sigma) {
      shared_.record_uncertified(head(box, system_.form_count));
      return;
    }
    auto [left, right] = box.bisect(box.widest(system_.original_count));
    system_.complete(left);
    system_.complete(right);
    shared_.push_halves(std::move(left), std::move(right));
  }

  const LiftedSystem& system_;
  const SolverOptions& options_;
  PropagationContractor propagation_;
  LinearRelaxationContractor relaxation_;
  const KrawczykOperator& krawczyk_;
  Box domain_;
  SharedSearch& shared_;
};

}  // namespace

SolveResult solve(const LiftedSystem& system, const SolverOptions& options) {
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
  const KrawczykOperator krawczyk(system.form.system);  // read-only: shared by the workers
  SharedSearch shared(system, options);
  if (!initial.is_empty()) shared.push(std::move(initial));
  const int threads = std::max(1, options.threads);
  std::vector<std::unique_ptr<Worker>> workers;
  for (int t = 0; t < threads; ++t)
    workers.push_back(std::make_unique<Worker>(system, options, krawczyk, shared));
  std::vector<std::thread> running;
  for (int t = 1; t < threads; ++t) running.emplace_back([&, t] { workers[t]->run(); });
  workers[0]->run();
  for (auto& r : running) r.join();
  return shared.result(krawczyk.applies());
}

}  // namespace allgrasp
