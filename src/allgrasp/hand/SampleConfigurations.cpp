#include "allgrasp/hand/SampleConfigurations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "allgrasp/solver/EquationProjector.hpp"

namespace allgrasp {

namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b, std::size_t count) {
  double d = 0;
  for (std::size_t i = 0; i < count; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

// Two configurations closer than this (original variables, the system's scaled units) are one.
constexpr double kDistinct = 1e-6;

}  // namespace

std::vector<SampledConfiguration> sample_configurations(const PolynomialSystem& system,
                                                        std::size_t original_count,
                                                        const std::vector<Box>& boxes,
                                                        std::size_t count) {
  std::vector<SampledConfiguration> samples;
  if (boxes.empty() || count == 0) return samples;
  const EquationProjector projector(system);
  std::vector<std::vector<double>> centres;
  for (const Box& b : boxes) centres.push_back(b.midpoint());
  const std::size_t n = std::min(original_count, centres.front().size());
  // The first box: the one farthest from the centres' mean, so the choice does not depend on
  // the order the search found the boxes in beyond ties.
  std::vector<double> mean(n, 0.0);
  for (const auto& c : centres)
    for (std::size_t i = 0; i < n; ++i) mean[i] += c[i] / static_cast<double>(centres.size());
  std::vector<double> gap(boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b) gap[b] = distance(centres[b], mean, n);
  // gap[b]: the distance from box b's centre to the nearest box taken (-1: tried).
  bool first = true;
  while (samples.size() < count) {
    const auto next = std::max_element(gap.begin(), gap.end()) - gap.begin();
    if (gap[next] < 0) break;
    const std::size_t b = static_cast<std::size_t>(next);
    gap[b] = -1;
    auto p = projector.project(centres[b], 30);
    if (!p.converged || !projector.admissible(p.point, 1e-9)) continue;
    bool distinct = true;
    for (const auto& s : samples) distinct = distinct && distance(s.point, p.point, n) > kDistinct;
    if (!distinct) continue;
    // The first taken box resets the distances (they were from the mean).
    for (std::size_t k = 0; k < boxes.size(); ++k)
      if (gap[k] >= 0) {
        const double d = distance(centres[k], centres[b], n);
        gap[k] = first ? d : std::min(gap[k], d);
      }
    first = false;
    samples.push_back({std::move(p.point), p.residual, static_cast<int>(b)});
  }
  return samples;
}

}  // namespace allgrasp
