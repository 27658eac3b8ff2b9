#include "allgrasp/solver/Propagation.hpp"

#include <vector>

namespace allgrasp {

namespace {

bool narrow(Box& box, int i, const Interval& with) {
  box[i] = intersect(box[i], with);
  return !box[i].is_empty();
}

}  // namespace

bool PropagationContractor::revise_row(const LinearRow& row, Box& box) const {
  // sum a_k x_k in allowed - constant; each term is bounded by the rest (prefix and suffix
  // sums avoid the quadratic cost of recomputing the others).
  const std::size_t n = row.terms.size();
  const Interval target = row.allowed - row.constant;
  std::vector<Interval> term(n), prefix(n + 1), suffix(n + 1);
  for (std::size_t k = 0; k < n; ++k) term[k] = row.terms[k].second * box[row.terms[k].first];
  prefix[0] = Interval(0.0);
  for (std::size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + term[k];
  if (!prefix[n].intersects(target)) return false;
  suffix[n] = Interval(0.0);
  for (std::size_t k = n; k-- > 0;) suffix[k] = suffix[k + 1] + term[k];
  for (std::size_t k = 0; k < n; ++k) {
    const Interval rest = prefix[k] + suffix[k + 1];
    if (!rest.is_bounded()) continue;
    const Interval allowed_term = intersect(term[k], target - rest);
    if (allowed_term.is_empty()) return false;
    const int v = row.terms[k].first;
    if (!narrow(box, v, mul_inverse(allowed_term, row.terms[k].second, box[v]))) return false;
  }
  return true;
}

bool PropagationContractor::pass(Box& box) const {
  for (const auto& row : system_.rows)
    if (!revise_row(row, box)) return false;
  for (const auto& s : system_.squares) {
    if (!narrow(box, s.square, sqr(box[s.base]))) return false;
    if (!narrow(box, s.base, sqr_inverse(box[s.square], box[s.base]))) return false;
  }
  for (const auto& p : system_.products) {
    if (!narrow(box, p.product, box[p.left] * box[p.right])) return false;
    if (!narrow(box, p.left, mul_inverse(box[p.product], box[p.right], box[p.left]))) return false;
    if (!narrow(box, p.right, mul_inverse(box[p.product], box[p.left], box[p.right]))) return false;
  }
  return true;
}

void PropagationContractor::contract(Box& box) {
  for (int k = 0; k < options_.max_passes; ++k) {
    const Box before = box;
    if (!pass(box)) {
      box.set_empty();
      return;
    }
    if (relative_reduction(before, box, box.size()) < options_.min_reduction) return;
  }
}

}  // namespace allgrasp
