#include "allgrasp/solver/BranchAndPrune.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "allgrasp/solver/BoxQueue.hpp"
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

class Search {
 public:
  Search(const LiftedSystem& system, const SolverOptions& options)
      : system_(system),
        options_(options),
        propagation_(system),
        relaxation_(system, {options.rigorous_bounds, 0.0}),
        krawczyk_(system.form.system),
        domain_(system.form.system.domain()) {}

  SolveResult run() {
    const auto start = std::chrono::steady_clock::now();
    SolveResult result;
    result.square = krawczyk_.applies();
    Box initial = system_.initial_box();
    propagation_.contract(initial);
    for (std::size_t i = 0; i < system_.original_count && !initial.is_empty(); ++i)
      if (!initial[i].is_bounded())
        throw InputError("variable '" + system_.names[i] + "'",
                         "unbounded domain " + initial[i].to_string() +
                             " that the constraints do not bound; give it a finite domain");
    BoxQueue queue;
    if (!initial.is_empty()) queue.push(std::move(initial));
    double last_report = 0;
    auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    while (!queue.empty()) {
      if ((options_.max_boxes > 0 && statistics_.boxes_processed >= options_.max_boxes) ||
          (options_.time_limit > 0 && elapsed() > options_.time_limit)) {
        result.status = SolveStatus::kStopped;
        break;
      }
      Box box = *queue.pop();
      ++statistics_.boxes_processed;
      process(box, queue);
      if (options_.progress && elapsed() - last_report > 0.25) {
        last_report = elapsed();
        statistics_.open_boxes = static_cast<long>(queue.size());
        statistics_.seconds = elapsed();
        fill_lp_statistics();
        statistics_.solutions = static_cast<long>(certificates_.size() + uncertified_.size());
        options_.progress(statistics_);
      }
    }
    for (const auto& b : queue.contents()) result.open_boxes.push_back(head(b, system_.form_count));
    for (const auto& c : certificates_) result.solutions.push_back({c.enclosure, true});
    std::vector<Box> loose = uncertified_;
    if (options_.merge_uncertified && result.square) loose = merge_touching(std::move(loose));
    for (auto& b : loose) result.solutions.push_back({std::move(b), false});
    statistics_.open_boxes = static_cast<long>(queue.size());
    statistics_.seconds = elapsed();
    statistics_.solutions = static_cast<long>(result.solutions.size());
    fill_lp_statistics();
    result.statistics = statistics_;
    return result;
  }

 private:
  void fill_lp_statistics() {
    statistics_.lp_solved = relaxation_.statistics().lp_solved;
    statistics_.infeasible_uncertified = relaxation_.statistics().infeasible_uncertified;
    statistics_.bounds_dropped = relaxation_.statistics().bounds_dropped;
  }

  bool inside_certified(const Box& box) const {
    const Box form = head(box, system_.form_count);
    return std::any_of(regions_.begin(), regions_.end(),
                       [&](const Box& region) { return region.contains(form); });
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
      if (krawczyk_.applies() && relative_width(box, system_.form_count) < 0.05) {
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
  bool certifiable(const Box& box) const {
    return options_.certify && krawczyk_.applies() &&
           relative_width(box, system_.form_count) < certify_width_;
  }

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
    // Every region proven to hold one solution lets boxes inside it go, also when the
    // solution was known from another region.
    regions_.push_back(certificate->region);
    for (const auto& other : certificates_) {
      if (other.region.contains(e) || certificate->region.contains(other.enclosure))
        return;  // known
      // Two tight enclosures of one root can each stick out of the other's region: a
      // region around both, proven to hold one solution, shows they are the same.
      if (e.intersects(other.enclosure) &&
          krawczyk_.apply(inflated(hull(e, other.enclosure))).unique)
        return;
    }
    certificates_.push_back(*certificate);
  }

  void process(Box& box, BoxQueue& queue) {
    if (inside_certified(box)) return;
    // A small box may be certifiable as it is, which saves its LPs.
    if (certifiable(box)) {
      try_certify(box);
      if (inside_certified(box)) return;
    }
    shrink(box);
    if (box.is_empty() || inside_certified(box)) return;
    if (box.max_width(system_.original_count) < options_.sigma) {
      uncertified_.push_back(head(box, system_.form_count));
      return;
    }
    auto [left, right] = box.bisect(box.widest(system_.original_count));
    ++statistics_.boxes_split;
    system_.complete(left);
    system_.complete(right);
    queue.push(std::move(right));
    queue.push(std::move(left));
  }

  static std::vector<Box> merge_touching(std::vector<Box> boxes) {
    std::vector<int> parent(boxes.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j)
        if (boxes[i].intersects(boxes[j]))
          parent[find(static_cast<int>(i))] = find(static_cast<int>(j));
    std::vector<Box> merged;
    std::vector<int> slot(boxes.size(), -1);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const int r = find(static_cast<int>(i));
      if (slot[r] < 0) {
        slot[r] = static_cast<int>(merged.size());
        merged.push_back(boxes[i]);
      } else {
        merged[slot[r]] = hull(merged[slot[r]], boxes[i]);
      }
    }
    return merged;
  }

  const LiftedSystem& system_;
  const SolverOptions& options_;
  PropagationContractor propagation_;
  LinearRelaxationContractor relaxation_;
  KrawczykOperator krawczyk_;
  Box domain_;
  // Relative width below which Newton and Krawczyk are tried.
  static constexpr double certify_width_ = 0.05;
  std::vector<KrawczykOperator::Certificate> certificates_;  // one per solution
  std::vector<Box> regions_;  // each holds exactly one solution, a recorded one
  std::vector<Box> uncertified_;
  SolverStatistics statistics_;
};

}  // namespace

SolveResult solve(const LiftedSystem& system, const SolverOptions& options) {
  return Search(system, options).run();
}

}  // namespace allgrasp
