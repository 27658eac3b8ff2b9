#include "allgrasp/solver/Contractor.hpp"

#include <algorithm>
#include <cmath>

namespace allgrasp {

double relative_reduction(const Box& before, const Box& after, std::size_t count) {
  if (after.is_empty()) return 1.0;
  double reduction = 0.0;
  count = std::min(count, before.size());
  for (std::size_t i = 0; i < count; ++i) {
    const double w0 = before[i].width(), w1 = after[i].width();
    if (w0 > 0 && std::isfinite(w0))
      reduction = std::max(reduction, 1.0 - w1 / w0);
    else if (!std::isfinite(w0) && std::isfinite(w1))
      reduction = 1.0;
  }
  return reduction;
}

}  // namespace allgrasp
