#include "allgrasp/hand/BestConfiguration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "allgrasp/solver/EquationProjector.hpp"
#include "allgrasp/solver/LinearRelaxation.hpp"

namespace allgrasp {

namespace {

struct Piece {
  Box box;  // over the normal form's variables
  double bound;
  bool certified;
};

struct Candidate {
  std::vector<double> point;
  double value;
  double residual;
};

// The incumbent: the best configuration seen, each one projected onto the equations and within
// every inequality (joint limits, the domain) to 1e-9.
class Incumbent {
 public:
  Incumbent(const PolynomialSystem& system, const GraspObjective& objective)
      : projector_(system), objective_(objective) {}

  std::optional<Candidate> evaluate(std::vector<double> start) const {
    auto p = projector_.project(std::move(start), 30);
    if (!p.converged || !projector_.admissible(p.point, 1e-9)) return std::nullopt;
    const auto value = objective_.at(p.point);
    if (!value) return std::nullopt;
    return Candidate{std::move(p.point), *value, p.residual};
  }

  void offer(std::optional<Candidate> c) {
    if (c && (!best_ || c->value < best_->value)) best_ = std::move(c);
  }

  // Projected gradient descent from the incumbent: a step against the objective's gradient,
  // then back onto the equations (to first order the step's tangential part), with
  // backtracking. A better incumbent only tightens the pruning; it is never a bound.
  void descend(double step, int iterations = 40) {
    for (int it = 0; it < iterations && best_; ++it) {
      const std::vector<double> g = objective_.gradient(best_->point);
      double norm = 0;
      for (double x : g) norm += x * x;
      norm = std::sqrt(norm);
      if (!(norm > 0)) return;
      bool improved = false;
      for (double t = step; t > step * 1e-4; t *= 0.25) {
        std::vector<double> x = best_->point;
        for (std::size_t i = 0; i < x.size(); ++i) x[i] -= t * g[i] / norm;
        auto c = evaluate(std::move(x));
        if (c && c->value < best_->value) {
          best_ = std::move(c);
          improved = true;
          step = 2 * t;
          break;
        }
      }
      if (!improved) return;
    }
  }

  const std::optional<Candidate>& best() const { return best_; }

 private:
  EquationProjector projector_;
  const GraspObjective& objective_;
  std::optional<Candidate> best_;
};

// Incumbent candidates per round: the midpoints of the boxes of lowest bound.
constexpr std::size_t kCandidatesPerRound = 16;

}  // namespace

Box lifted_box(const LiftedSystem& lifted, const Box& form_box) {
  Box box = lifted.initial_box();
  for (std::size_t i = 0; i < lifted.form_count && i < form_box.size(); ++i)
    box[i] = intersect(box[i], form_box[i]);
  lifted.complete(box);
  return box;
}

BestConfiguration best_configuration(const LiftedSystem& lifted, const SolverOptions& search,
                                     const SolveResult& result, const GraspObjective& objective,
                                     const BestOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BestConfiguration out;
  Incumbent incumbent(lifted.form.system, objective);
  LinearRelaxationContractor::Options relaxation_options;
  relaxation_options.square_tangents = search.relaxation.square_tangents;
  LinearRelaxationContractor relaxation(lifted, relaxation_options);
  // The larger of two lower bounds: the objective's interval enclosure over the box, and the
  // least value of a linear minorant of it over the box's linear relaxation (rigorous through
  // SafeBound). The enclosure ignores that the joints move together on the solution set, so
  // its slack is of the order of the box's width; the relaxation follows the solution set to
  // the order of the width squared, which is what closes the gap near the minimum.
  auto bound_of = [&](const Box& box) {
    const double plain = objective.lower_bound(box);
    if (!(plain < BestConfiguration::kInfinity)) return plain;
    const auto minorant = objective.linear_minorant(box);
    if (!minorant) return plain;
    std::vector<double> dense(lifted.size, 0.0);
    for (const auto& [j, a] : minorant->terms) dense[static_cast<std::size_t>(j)] += a;
    const double lp = relaxation.minimum(lifted_box(lifted, box), dense);
    // A checked Farkas ray: the box holds no configuration. (-infinity: the LP gave nothing.)
    if (lp == BestConfiguration::kInfinity) return lp;
    if (!std::isfinite(lp)) return plain;
    return std::max(plain,
                    objective.from_squared((Interval(lp) + Interval(minorant->constant)).lo()));
  };
  std::vector<Piece> pieces;
  auto add = [&](const Box& box, bool certified) {
    const double bound = bound_of(box);
    // +infinity: no point of the box has its joints within their limits, so no configuration.
    if (bound < BestConfiguration::kInfinity) pieces.push_back({box, bound, certified});
  };
  for (const auto& s : result.solutions) add(s.box, s.certified);
  // A stopped search's unsearched boxes are refined like the others: their bounds count too.
  for (const auto& b : result.open_boxes) add(b, false);

  double sigma = search.search.sigma;
  double set_aside = BestConfiguration::kInfinity;  // the lowest bound of the boxes set aside
  for (;;) {
    std::sort(pieces.begin(), pieces.end(),
              [](const Piece& a, const Piece& b) { return a.bound < b.bound; });
    for (std::size_t k = 0; k < pieces.size() && k < kCandidatesPerRound; ++k)
      incumbent.offer(incumbent.evaluate(pieces[k].box.midpoint()));
    incumbent.descend(sigma);
    const double upper = incumbent.best() ? incumbent.best()->value : BestConfiguration::kInfinity;
    std::vector<Piece> open;
    for (auto& p : pieces)
      if (p.bound > upper - options.tolerance)
        set_aside = std::min(set_aside, p.bound);
      else
        open.push_back(std::move(p));
    pieces = std::move(open);
    std::vector<Box> refine;
    for (const auto& p : pieces)
      if (!p.certified) refine.push_back(lifted_box(lifted, p.box));
    const long budget = options.max_boxes - out.boxes_processed;
    const double time_left =
        options.time_limit -
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool stop = (options.stop_request && options.stop_request->load()) ||
                      (options.time_limit > 0 && time_left <= 0);
    // A certified box holds one solution, which its midpoint's projection has found: its bound
    // and that value agree to its tiny width, so it is never left open for long.
    if (refine.empty() || budget <= 0 || stop || sigma / 2 < 1e-12) break;
    sigma /= 2;
    SolverOptions o = search;
    o.search.sigma = sigma;
    o.search.max_boxes = budget;
    o.search.time_limit = options.time_limit > 0 ? time_left : 0;
    o.search.stop_request = options.stop_request;
    o.output.checkpoint = nullptr;
    o.output.progress = nullptr;
    // Settings in proportion to sigma stay so (a curve's LPs left out on narrow variables).
    o.relaxation.narrow_enough *= sigma / search.search.sigma;
    SearchState state;
    state.open_boxes = std::move(refine);
    const SolveResult r = resume(lifted, state, o);
    out.boxes_processed += r.statistics.boxes_processed;
    ++out.rounds;
    std::vector<Piece> kept;
    for (auto& p : pieces)
      if (p.certified) kept.push_back(std::move(p));
    pieces = std::move(kept);
    for (const auto& s : r.solutions) add(s.box, s.certified);
    for (const auto& b : r.open_boxes) add(b, false);
  }
  out.bound = set_aside;
  for (const auto& p : pieces) out.bound = std::min(out.bound, p.bound);
  out.complete = pieces.empty();
  if (const auto& best = incumbent.best()) {
    out.found = true;
    out.point = best->point;
    out.value = best->value;
    out.residual = best->residual;
    out.certified = out.value - out.bound <= options.tolerance;
  }
  return out;
}

}  // namespace allgrasp
