#include "allgrasp/solver/LinearRelaxation.hpp"

#include <ClpDualRowDantzig.hpp>
#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "allgrasp/solver/GuardedSimplex.hpp"
#include "allgrasp/solver/SafeBound.hpp"
#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

constexpr double kLpInfinity = 1e30;  // CLP's notion of infinity (COIN_DBL_MAX also works)

double lp_bound(double x) {
  if (x <= -kLpInfinity) return -COIN_DBL_MAX;
  if (x >= kLpInfinity) return COIN_DBL_MAX;
  return x;
}

const Interval kAtMostZero(-std::numeric_limits<double>::infinity(), 0.0);
const Interval kAtLeastZero(0.0, std::numeric_limits<double>::infinity());

// Cuts are written exactly in interval arithmetic: coefficients that are not doubles (l + u,
// l u) become intervals, so every cut holds for every point of the surface over the box.
void add_square_cuts(const SquareDefinition& s, const Box& box, int tangents,
                     std::vector<LinearRow>& rows) {
  const Interval x = box[s.base];
  if (!x.is_bounded() || x.width() == 0) return;
  const double l = x.lo(), u = x.hi();
  // Secant: q - (l + u) x + l u <= 0 on [l, u].
  rows.push_back({{{s.square, Interval(1.0)}, {s.base, -(Interval(l) + Interval(u))}},
                  Interval(l) * Interval(u),
                  kAtMostZero,
                  -1});
  // Tangents: q - 2 t x + t^2 = (x - t)^2 >= 0 everywhere, for any double t: at l and u, then
  // the midpoint, then points spaced evenly between them (Options::square_tangents).
  auto tangent = [&](double t) {
    rows.push_back({{{s.square, Interval(1.0)}, {s.base, Interval(-2.0 * t)}},
                    sqr(Interval(t)),
                    kAtLeastZero,
                    -1});
  };
  tangent(l);
  tangent(u);
  if (tangents == 3) {
    tangent(x.mid());
  } else {
    for (int i = 1; i + 1 < tangents; ++i) tangent(l + (u - l) * i / (tangents - 1));
  }
}

void add_product_cuts(const ProductDefinition& p, const Box& box, std::vector<LinearRow>& rows) {
  const Interval x = box[p.left], y = box[p.right];
  if (!x.is_bounded() || !y.is_bounded()) return;
  const double xl = x.lo(), xu = x.hi(), yl = y.lo(), yu = y.hi();
  auto facet = [&](double xa, double ya, const Interval& side) {
    // b - xa y - ya x + xa ya  (>= 0 under, <= 0 over)
    rows.push_back({{{p.product, Interval(1.0)}, {p.right, Interval(-xa)}, {p.left, Interval(-ya)}},
                    Interval(xa) * Interval(ya),
                    side,
                    -1});
  };
  facet(xl, yl, kAtLeastZero);  // (x - xl)(y - yl) >= 0
  facet(xu, yu, kAtLeastZero);  // (x - xu)(y - yu) >= 0
  facet(xu, yl, kAtMostZero);   // (x - xu)(y - yl) <= 0
  facet(xl, yu, kAtMostZero);   // (x - xl)(y - yu) <= 0
}

}  // namespace

LinearRelaxationContractor::LinearRelaxationContractor(const LiftedSystem& system, Options options)
    : system_(system), options_(options) {
  if (!options_.objectives.empty() && options_.objectives.size() != system.original_count)
    throw std::invalid_argument(
        "LinearRelaxationContractor: objectives must have one entry per "
        "original variable");
  for (const AngleVariable& a : options_.angles)
    if (a.cosine < 0 || a.sine < 0 || a.cosine >= static_cast<int>(system.original_count) ||
        a.sine >= static_cast<int>(system.original_count))
      throw std::invalid_argument(
          "LinearRelaxationContractor: an angle's cosine and sine must be original variables");
  if (options_.square_tangents < 2)
    throw std::invalid_argument(
        "LinearRelaxationContractor: square_tangents must be 2 or more (the bounds' tangents)");
  lp_ = new_lp();
}

std::unique_ptr<ClpSimplex> LinearRelaxationContractor::new_lp() const {
  auto lp = std::make_unique<ClpSimplex>();
  lp->setLogLevel(0);
  // No scaling: the relaxation's rows are already of comparable size (cuts over a box), and
  // CLP's scaled optimum gives duals whose safe bound (SafeBound) is markedly looser
  // (docs/benchmarks.md, "CLP without scaling").
  lp->scaling(0);
  if (options_.dantzig_pricing) {
    ClpDualRowDantzig dantzig;  // CLP keeps a copy
    lp->setDualRowPivotAlgorithm(dantzig);
  }
  return lp;
}

void LinearRelaxationContractor::replace_lost_lp() {
  ++statistics_.bounds_dropped;
  (void)lp_.release();  // its destructor would walk CLP's half-updated work areas
  lp_ = new_lp();
  basis_.clear();
  basis_rows_ = -1;
  objective_basis_.clear();
  box_basis_.clear();
}

LinearRelaxationContractor::~LinearRelaxationContractor() = default;

void LinearRelaxationContractor::start_box(const ObjectiveBases* warm) {
  productive_.clear();
  std::fill(box_basis_.begin(), box_basis_.end(), 0);
  if (warm == nullptr || !options_.objective_bases) return;
  if (objective_basis_.size() < warm->size()) objective_basis_.resize(warm->size());
  if (box_basis_.size() < warm->size()) box_basis_.resize(warm->size(), 0);
  for (std::size_t slot = 0; slot < warm->size(); ++slot)
    if (!(*warm)[slot].empty()) {
      objective_basis_[slot] = (*warm)[slot];
      box_basis_[slot] = 1;
    }
}

ObjectiveBases LinearRelaxationContractor::box_bases() const {
  ObjectiveBases bases(objective_basis_.size());
  for (std::size_t slot = 0; slot < bases.size(); ++slot)
    if (slot < box_basis_.size() && box_basis_[slot]) bases[slot] = objective_basis_[slot];
  return bases;
}

std::vector<LinearRow> LinearRelaxationContractor::relaxation(const Box& box) const {
  std::vector<LinearRow> rows = system_.rows;
  for (const auto& s : system_.squares) add_square_cuts(s, box, options_.square_tangents, rows);
  for (const auto& p : system_.products) add_product_cuts(p, box, rows);
  return rows;
}

bool LinearRelaxationContractor::certify_infeasible(const std::vector<LinearRow>& rows,
                                                    const Box& box) const {
  double* ray = lp_->infeasibilityRay();
  if (ray == nullptr) return false;
  const std::size_t m = rows.size();
  // CLP's sign convention for rays differs between versions: try both signs.
  std::vector<double> y(ray, ray + m), minus(m);
  delete[] ray;
  for (std::size_t i = 0; i < m; ++i) minus[i] = -y[i];
  return proves_infeasible(rows, y, box) || proves_infeasible(rows, minus, box);
}

void LinearRelaxationContractor::load_relaxation(const Box& box,
                                                 const std::vector<LinearRow>& rows) {
  const int n = static_cast<int>(box.size());
  const int m = static_cast<int>(rows.size());

  // The rows as one row-ordered array (one allocation, not one per row: on Kin1.bch appending
  // row by row spent some 8% of the time in CoinPackedMatrix's resizing and malloc).
  std::vector<CoinBigIndex> start(static_cast<std::size_t>(m) + 1, 0);
  std::vector<int> length(static_cast<std::size_t>(m)), indices;
  std::vector<double> values;
  for (int i = 0; i < m; ++i)
    start[i + 1] = start[i] + static_cast<CoinBigIndex>(rows[i].terms.size());
  indices.reserve(static_cast<std::size_t>(start[m]));
  values.reserve(static_cast<std::size_t>(start[m]));
  std::vector<double> row_lo(m), row_hi(m);
  for (int i = 0; i < m; ++i) {
    const LinearRow& row = rows[i];
    length[i] = static_cast<int>(row.terms.size());
    for (const auto& [j, a] : row.terms) {
      indices.push_back(j);
      values.push_back(a.mid());
    }
    const int* index = indices.data() + start[i];
    const double* value = values.data() + start[i];
    const Interval activity = row.allowed - row.constant;
    row_lo[i] = lp_bound(activity.lo());
    row_hi[i] = lp_bound(activity.hi());
    // Both sides finite: a side the row does not have becomes the activity's range over the
    // box, widened so that it never binds. Every slack is then boxed, so the dual simplex
    // can start dual feasible from any basis by moving nonbasic columns to their other bound,
    // where a one-sided slack made CLP add its fake bounds and finish with primal simplex
    // (docs/benchmarks.md, "Finite row sides in the LP"). The LP is not the rigorous object:
    // bounds and infeasibility come from `rows` (SafeBound), where a multiplier on a missing
    // side is dropped.
    double lo = 0, hi = 0, scale = 0;
    for (int t = 0; t < length[i]; ++t) {
      const double a = value[t], l = box[index[t]].lo(), h = box[index[t]].hi();
      lo += std::min(a * l, a * h);
      hi += std::max(a * l, a * h);
      scale += std::fabs(a) * std::max(std::fabs(l), std::fabs(h));
    }
    const double margin = 1e-6 * (1 + scale);
    // (A row that cannot hold over the box keeps its own sides: its LP is infeasible then,
    // with a Farkas ray to check, rather than malformed.)
    const double boxed_lo = std::max(row_lo[i], lo - margin);
    const double boxed_hi = std::min(row_hi[i], hi + margin);
    if (boxed_lo <= boxed_hi) {
      row_lo[i] = boxed_lo;
      row_hi[i] = boxed_hi;
    }
  }
  std::vector<double> col_lo(n), col_hi(n), objective(n, 0.0);
  for (int j = 0; j < n; ++j) {
    col_lo[j] = lp_bound(box[j].lo());
    col_hi[j] = lp_bound(box[j].hi());
  }
  const CoinPackedMatrix matrix(false, n, m, start[m], values.data(), indices.data(), start.data(),
                                length.data());
  lp_->loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), row_lo.data(),
                   row_hi.data());
  // An LP from a warm basis takes a few dozen pivots, but a degenerate one was seen to run for
  // minutes under CLP's default limit (2^31 pivots), which also kept the search from stopping at
  // its time limit (docs/benchmarks.md, "Finite row sides in the LP"). An LP cut short gives no
  // bound, which is always safe.
  lp_->setMaximumIterations(10 * (n + m) + 1000);
}

double LinearRelaxationContractor::minimum(const Box& box, const std::vector<double>& objective) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (box.is_empty()) return kInfinity;
  for (const auto& x : box)
    if (!x.is_bounded()) return -kInfinity;
  const std::vector<LinearRow> rows = relaxation(box);
  load_relaxation(box, rows);
  const int n = static_cast<int>(box.size()), m = static_cast<int>(rows.size());
  for (int j = 0; j < n && j < static_cast<int>(objective.size()); ++j)
    lp_->setObjectiveCoefficient(j, objective[static_cast<std::size_t>(j)]);
  ++statistics_.lp_solved;
  if (!guarded_dual(*lp_, 0, 1)) {
    replace_lost_lp();
    return -kInfinity;
  }
  statistics_.pivots += lp_->numberIterations();
  // Its basis belongs to another objective: the next contract() starts afresh.
  basis_rows_ = -1;
  if (lp_->isProvenPrimalInfeasible())
    return certify_infeasible(rows, box) ? kInfinity : -kInfinity;
  if (!lp_->isProvenOptimal()) return -kInfinity;
  std::vector<double> dense(objective.begin(), objective.end());
  dense.resize(static_cast<std::size_t>(n), 0.0);
  const double* duals = lp_->dualRowSolution();
  return safe_lower_bound(rows, dense, std::vector<double>(duals, duals + m), box);
}

void LinearRelaxationContractor::contract(Box& box) {
  if (box.is_empty()) return;
  // An unbounded column can make an LP unbounded, and its safe bound is -oo anyway: leave
  // such boxes to propagation and bisection until every variable is bounded.
  for (const auto& x : box)
    if (!x.is_bounded()) return;
  const std::vector<LinearRow> rows = relaxation(box);
  load_relaxation(box, rows);
  const int n = static_cast<int>(box.size());
  const int m = static_cast<int>(rows.size());
  // The relaxation of the next box (or pass) has the same columns and nearly always the same
  // rows: start from the last basis instead of the slack one. Only the LP's speed depends on
  // it; bounds come from SafeBound and infeasibility from a checked Farkas ray as always.
  if (options_.warm_start && basis_rows_ == m && basis_.size() == static_cast<std::size_t>(n + m))
    lp_->copyinStatus(basis_.data());
  struct SaveBasis {
    LinearRelaxationContractor& self;
    int n, m;
    ~SaveBasis() {
      if (!self.lp_->statusExists()) return;
      const unsigned char* status = self.lp_->statusArray();
      self.basis_.assign(status, status + n + m);
      self.basis_rows_ = m;
    }
  } save_basis{*this, n, m};

  std::vector<double> dense(n, 0.0);
  const int count = static_cast<int>(system_.original_count);
  int previous = -1;
  bool same_matrix = false;  // an LP of this relaxation was solved: its factorization applies
  // A variable that an LP solution already puts at its lower (upper) bound cannot be raised
  // (lowered) by minimising (maximising) it: skip that LP.
  std::vector<char> at_lower(count, 0), at_upper(count, 0);
  auto mark_bounds = [&] {
    const double* x = lp_->primalColumnSolution();
    for (int j = 0; j < count; ++j) {
      const double tolerance = 1e-9 * (1 + std::fabs(box[j].lo()) + std::fabs(box[j].hi()));
      if (x[j] <= box[j].lo() + tolerance) at_lower[j] = 1;
      if (x[j] >= box[j].hi() - tolerance) at_upper[j] = 1;
    }
  };
  std::vector<char> objectives = options_.objectives;
  if (!options_.angles.empty()) {
    if (objectives.empty()) objectives.assign(static_cast<std::size_t>(count), 1);
    for (const AngleVariable& a : options_.angles) {
      Interval range = angle_enclosure(box[a.cosine], box[a.sine], a.domain);
      if (a.domain.is_bounded()) range = intersect(range, a.domain);
      if (range.is_empty()) continue;  // no angle of the range in the box: its LP says so
      leave_out_redundant_trigonometry(objectives, static_cast<std::size_t>(a.cosine),
                                       static_cast<std::size_t>(a.sine), range);
    }
  }
  const bool choosy = options_.productive_fraction > 0;
  if (choosy && productive_.size() != static_cast<std::size_t>(2 * count))
    productive_.assign(static_cast<std::size_t>(2 * count), 1);
  // Every minimum first, then every maximum: consecutive LPs end at nearby vertices, so an LP
  // that has no basis of its own yet (objective_basis_) starts closer to its optimum than when
  // alternating min x_k, max x_k (docs/benchmarks.md, "LP bases").
  for (int step = 0; step < 2 * count; ++step) {
    const int k = step % count;
    const int direction = step < count ? 1 : -1;
    if (box[k].width() == 0) continue;  // a point cannot shrink
    if (box[k].width() < options_.narrow_enough) continue;
    if (!objectives.empty() && !objectives[k]) continue;
    const std::size_t slot = static_cast<std::size_t>(2 * k + (direction > 0 ? 0 : 1));
    if (choosy && !productive_[slot]) continue;
    if (direction > 0 ? at_lower[k] : at_upper[k]) {
      if (choosy) productive_[slot] = 0;
      continue;
    }
    if (previous >= 0) lp_->setObjectiveCoefficient(previous, 0.0);
    lp_->setObjectiveCoefficient(k, direction);
    previous = k;
    // Dual simplex also after an objective change: its duals give tighter safe bounds than the
    // warm primal's, and it leaves Farkas rays for infeasible LPs. Keeping CLP's work areas
    // between the objectives of one relaxation (startFinishOptions 1) halves the cost of an LP;
    // its factorization too (2) while the basis is the one the previous LP ended in. An
    // objective's own last optimal basis is a far better start still, even though CLP must
    // factorize it afresh (1, not 3). Measured in docs/benchmarks.md, "LP bases". (Whatever
    // CLP returns, bounds come from SafeBound and emptiness from a checked Farkas ray.)
    bool restored = false;
    if (options_.objective_bases) {
      if (objective_basis_.size() != static_cast<std::size_t>(2 * count)) {
        objective_basis_.assign(static_cast<std::size_t>(2 * count), {});
        box_basis_.assign(objective_basis_.size(), 0);
      }
      const auto& saved = objective_basis_[slot];
      if (saved.size() == static_cast<std::size_t>(n + m)) {
        lp_->copyinStatus(saved.data());
        restored = true;
      }
    }
    ++statistics_.lp_solved;
    if (!guarded_dual(*lp_, 0, same_matrix && !restored ? 3 : 1)) {
      replace_lost_lp();
      return;  // what the earlier LPs proved stays, the rest is left to the next pass
    }
    same_matrix = true;
    statistics_.pivots += lp_->numberIterations();
    if (options_.objective_bases && lp_->isProvenOptimal() && lp_->statusExists()) {
      const unsigned char* status = lp_->statusArray();
      objective_basis_[slot].assign(status, status + n + m);
      box_basis_[slot] = 1;
    }
    if (lp_->isProvenPrimalInfeasible()) {
      bool certified = certify_infeasible(rows, box);
      if (!certified && options_.rigorous) {
        // After an objective change CLP may have found the infeasibility in its primal
        // phase, whose ray is often missing or inexact. With a zero objective every basis is
        // dual feasible, so the dual simplex proves infeasibility itself and leaves a proper
        // Farkas ray: one more LP, only on the boxes that may be empty.
        lp_->setObjectiveCoefficient(previous, 0.0);
        ++statistics_.lp_solved;
        if (!guarded_dual(*lp_, 0, 3)) {
          replace_lost_lp();
          return;
        }
        statistics_.pivots += lp_->numberIterations();
        certified = lp_->isProvenPrimalInfeasible() && certify_infeasible(rows, box);
      }
      if (!options_.rigorous || certified) {
        ++statistics_.infeasible_certified;
        box.set_empty();
        return;
      }
      ++statistics_.infeasible_uncertified;
      return;  // no safe information from this LP
    }
    if (!lp_->isProvenOptimal()) {  // cut short (iteration limit) or numerically lost
      ++statistics_.bounds_dropped;
      continue;
    }
    mark_bounds();
    double bound;
    if (options_.rigorous) {
      std::fill(dense.begin(), dense.end(), 0.0);
      dense[k] = direction;
      const double* duals = lp_->dualRowSolution();
      bound = safe_lower_bound(rows, dense, std::vector<double>(duals, duals + m), box);
    } else {
      bound = lp_->objectiveValue();
    }
    if (!std::isfinite(bound)) {
      ++statistics_.bounds_dropped;
      continue;
    }
    // direction * x_k >= bound
    const Interval narrowed =
        direction > 0 ? Interval(bound, box[k].hi()) : Interval(box[k].lo(), -bound);
    const double before = box[k].width();
    box[k] = intersect(box[k], narrowed);
    if (choosy) productive_[slot] = !(box[k].width() > (1 - options_.productive_fraction) * before);
    if (box[k].is_empty()) return;
  }
}

}  // namespace allgrasp
