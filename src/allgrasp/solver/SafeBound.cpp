#include "allgrasp/solver/SafeBound.hpp"

#include <cmath>

namespace allgrasp {

double safe_lower_bound(const std::vector<LinearRow>& rows, const std::vector<double>& objective,
                        const std::vector<double>& multipliers, const Box& box) {
  std::vector<Interval> reduced(box.size());
  for (std::size_t j = 0; j < box.size(); ++j) reduced[j] = Interval(objective[j]);
  Interval bound(0.0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = multipliers[i];
    if (y == 0 || !std::isfinite(y)) continue;
    const LinearRow& row = rows[i];
    // (A x)_i lies in allowed - constant; y (A x)_i is smallest at one end of it.
    const Interval activity = row.allowed - row.constant;
    const double end = y > 0 ? activity.lo() : activity.hi();
    if (!std::isfinite(end)) continue;  // y_i = 0 is always allowed: drop the row
    bound += Interval(y) * Interval(end);
    for (const auto& [j, a] : row.terms) reduced[j] -= Interval(y) * a;
  }
  for (std::size_t j = 0; j < box.size(); ++j) bound += reduced[j] * box[j];
  return bound.lo();
}

bool proves_infeasible(const std::vector<LinearRow>& rows, const std::vector<double>& multipliers,
                       const Box& box) {
  const std::vector<double> zero(box.size(), 0.0);
  return safe_lower_bound(rows, zero, multipliers, box) > 0.0;
}

}  // namespace allgrasp
