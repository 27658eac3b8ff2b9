#include "allgrasp/solver/Components.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace allgrasp {

namespace {

std::size_t effective_count(const std::vector<Box>& boxes, std::size_t count) {
  if (boxes.empty()) return 0;
  return std::min(count, boxes.front().size());
}

constexpr int kGridAxes = 3;
// A box spanning more cells than this along a grid axis is checked against every box instead:
// one huge box must not be copied into thousands of cells.
constexpr std::int64_t kMostCellsPerAxis = 4;

using CellKey = std::array<std::int64_t, kGridAxes>;

struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : k) {
      h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

// The grid: axes with the largest spread of bounded box centres, a cell width a little above
// most box widths (so that a box spans at most two cells per axis), and the origin.
struct Grid {
  std::vector<int> axes;
  std::vector<double> origin;
  double cell = 1;

  // floor((x - origin) / cell) is monotone in x, so two touching intervals (a.hi >= b.lo) get
  // overlapping cell ranges: the grid can never hide a touching pair.
  std::int64_t index(int axis, double x) const {
    const double t = std::floor((x - origin[axis]) / cell);
    return static_cast<std::int64_t>(std::clamp(t, -4e18, 4e18));
  }
};

bool is_bounded(const Box& box, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i)
    if (!box[i].is_bounded()) return false;
  return true;
}

Grid make_grid(const std::vector<Box>& boxes, std::size_t count) {
  Grid g;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> low(count, infinity), high(count, -infinity);
  for (const Box& b : boxes) {
    if (!is_bounded(b, count) || b.is_empty()) continue;
    for (std::size_t i = 0; i < count; ++i) {
      low[i] = std::min(low[i], b[i].mid());
      high[i] = std::max(high[i], b[i].mid());
    }
  }
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  auto spread = [&](int i) { return high[i] >= low[i] ? high[i] - low[i] : 0.0; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return spread(a) > spread(b); });
  for (std::size_t k = 0; k < order.size() && g.axes.size() < kGridAxes; ++k)
    g.axes.push_back(order[k]);
  g.origin.assign(count, 0.0);
  for (std::size_t i = 0; i < count; ++i) g.origin[i] = high[i] >= low[i] ? low[i] : 0.0;
  // The 90th percentile of widths along the grid axes: robust to a few wide boxes.
  std::vector<double> widths;
  for (const Box& b : boxes) {
    if (!is_bounded(b, count) || b.is_empty()) continue;
    for (int a : g.axes) widths.push_back(b[a].width());
  }
  double cell = 0;
  if (!widths.empty()) {
    const std::size_t k = widths.size() * 9 / 10;
    std::nth_element(widths.begin(), widths.begin() + static_cast<long>(k), widths.end());
    cell = widths[k];
  }
  double largest_spread = 0;
  for (int a : g.axes) largest_spread = std::max(largest_spread, spread(a));
  // Point boxes: any positive width works; make cells hold a few boxes each on average.
  if (!(cell > 0))
    cell = largest_spread > 0 ? largest_spread / std::max<double>(1, boxes.size()) : 1;
  g.cell = cell * (1 + 1e-9);
  return g;
}

}  // namespace

bool boxes_touch(const Box& a, const Box& b, std::size_t count) {
  const std::size_t n = std::min({count, a.size(), b.size()});
  for (std::size_t i = 0; i < n; ++i)
    if (!a[i].intersects(b[i])) return false;
  return true;
}

std::vector<std::pair<int, int>> touching_pairs(const std::vector<Box>& boxes, std::size_t count) {
  std::vector<std::pair<int, int>> pairs;
  const std::size_t n = effective_count(boxes, count);
  if (boxes.size() < 2) return pairs;
  const Grid grid = make_grid(boxes, n);
  const int axes = static_cast<int>(grid.axes.size());
  std::unordered_map<CellKey, std::vector<int>, CellHash> cells;
  std::vector<CellKey> first_cell(boxes.size());  // lowest cell of each gridded box
  std::vector<int> wide;                          // checked against every box
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    if (b.is_empty()) continue;
    CellKey lo{}, hi{};
    bool gridded = is_bounded(b, n);
    for (int a = 0; a < axes && gridded; ++a) {
      lo[a] = grid.index(grid.axes[a], b[grid.axes[a]].lo());
      hi[a] = grid.index(grid.axes[a], b[grid.axes[a]].hi());
      gridded = hi[a] - lo[a] < kMostCellsPerAxis;
    }
    if (!gridded) {
      wide.push_back(static_cast<int>(i));
      continue;
    }
    first_cell[i] = lo;
    CellKey k = lo;
    // Every cell of the box's range (odometer over the grid axes).
    while (true) {
      cells[k].push_back(static_cast<int>(i));
      int a = 0;
      for (; a < axes; ++a) {
        if (k[a] < hi[a]) {
          ++k[a];
          break;
        }
        k[a] = lo[a];
      }
      if (a == axes) break;
    }
  }
  std::vector<char> is_wide(boxes.size(), 0);
  for (int w : wide) is_wide[w] = 1;
  for (const auto& [key, members] : cells) {
    for (std::size_t x = 0; x < members.size(); ++x)
      for (std::size_t y = x + 1; y < members.size(); ++y) {
        const int i = members[x], j = members[y];
        // Report each pair only in the lowest cell the two ranges share.
        bool lowest = true;
        for (int a = 0; a < axes && lowest; ++a)
          lowest = key[a] == std::max(first_cell[i][a], first_cell[j][a]);
        if (lowest && boxes_touch(boxes[i], boxes[j], n))
          pairs.emplace_back(std::min(i, j), std::max(i, j));
      }
  }
  for (int w : wide)
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      const int o = static_cast<int>(j);
      if (o == w || boxes[j].is_empty() || (is_wide[j] && o < w)) continue;
      if (boxes_touch(boxes[w], boxes[j], n)) pairs.emplace_back(std::min(w, o), std::max(w, o));
    }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

TouchGraph touch_graph(const std::vector<Box>& boxes, std::size_t count) {
  TouchGraph graph(boxes.size());
  for (const auto& [i, j] : touching_pairs(boxes, count)) {
    graph[i].push_back(j);
    graph[j].push_back(i);
  }
  for (auto& list : graph) std::sort(list.begin(), list.end());
  return graph;
}

std::vector<std::vector<int>> connected_components(const TouchGraph& graph) {
  std::vector<std::vector<int>> components;
  std::vector<char> seen(graph.size(), 0);
  for (std::size_t s = 0; s < graph.size(); ++s) {
    if (seen[s]) continue;
    std::vector<int> members{static_cast<int>(s)};
    seen[s] = 1;
    for (std::size_t k = 0; k < members.size(); ++k)
      for (int j : graph[members[k]])
        if (!seen[j]) {
          seen[j] = 1;
          members.push_back(j);
        }
    std::sort(members.begin(), members.end());
    components.push_back(std::move(members));
  }
  return components;
}

const char* to_string(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::kPoint:
      return "point";
    case ComponentKind::kCurve:
      return "curve";
    case ComponentKind::kSurface:
      return "surface";
  }
  return "?";
}

namespace {

// A neighbourhood reaching this many box widths from its seed sees the local shape but not
// the curvature of the component.
constexpr double kNeighbourhoodWidths = 4;
constexpr std::size_t kMostNeighbourhoodBoxes = 3000;
constexpr std::size_t kSamplesPerComponent = 48;
// A principal direction counts when its spread is at least this fraction of the largest: a
// tube of boxes around a curve is about one box thick against eight boxes long.
constexpr double kDirectionRatio = 0.4;

Eigen::VectorXd centre(const Box& b, std::size_t count) {
  Eigen::VectorXd c(static_cast<long>(count));
  for (std::size_t i = 0; i < count; ++i) c[static_cast<long>(i)] = b[i].mid();
  return c;
}

int local_dimension(const std::vector<Box>& boxes, const TouchGraph& graph, int seed,
                    std::size_t count, double scale) {
  const Eigen::VectorXd s = centre(boxes[seed], count);
  const double radius = kNeighbourhoodWidths * scale;
  std::vector<int> members{seed};
  std::unordered_map<int, char> seen{{seed, 1}};
  for (std::size_t k = 0; k < members.size() && members.size() < kMostNeighbourhoodBoxes; ++k)
    for (int j : graph[members[k]]) {
      if (seen.count(j)) continue;
      seen[j] = 1;
      if ((centre(boxes[j], count) - s).lpNorm<Eigen::Infinity>() <= radius) members.push_back(j);
    }
  if (members.size() < 3) return 0;
  Eigen::MatrixXd data(static_cast<long>(members.size()), static_cast<long>(count));
  for (std::size_t k = 0; k < members.size(); ++k)
    data.row(static_cast<long>(k)) = centre(boxes[members[k]], count).transpose();
  data.rowwise() -= data.colwise().mean();
  const Eigen::VectorXd sv = Eigen::BDCSVD<Eigen::MatrixXd>(data).singularValues();
  if (sv.size() == 0 || !(sv[0] > 0)) return 0;
  int dimension = 0;
  for (long k = 0; k < sv.size(); ++k)
    if (sv[k] >= kDirectionRatio * sv[0]) ++dimension;
  return std::min(dimension, 2);
}

}  // namespace

std::vector<Component> classify_components(const std::vector<Box>& boxes, const TouchGraph& graph,
                                           std::size_t count) {
  const std::size_t n = effective_count(boxes, count);
  std::vector<Component> out;
  for (auto& members : connected_components(graph)) {
    Component c;
    c.boxes = std::move(members);
    double scale = 0, extent = 0;
    bool bounded = true;
    Box h = boxes[c.boxes.front()];
    for (int i : c.boxes) {
      bounded = bounded && is_bounded(boxes[i], n);
      scale = std::max(scale, boxes[i].max_width(n));
      h = hull(h, boxes[i]);
    }
    extent = h.max_width(n);
    // Within three box widths: one cluster around a root, however many boxes cover it.
    if (!bounded || extent <= 3 * scale || c.boxes.size() < 4) {
      c.kind = ComponentKind::kPoint;
      c.local_dimension = 0;
      out.push_back(std::move(c));
      continue;
    }
    std::vector<int> dimensions;
    const std::size_t step = std::max<std::size_t>(1, c.boxes.size() / kSamplesPerComponent);
    for (std::size_t k = 0; k < c.boxes.size(); k += step)
      dimensions.push_back(local_dimension(boxes, graph, c.boxes[k], n, scale));
    std::nth_element(dimensions.begin(),
                     dimensions.begin() + static_cast<long>(dimensions.size() / 2),
                     dimensions.end());
    // An extended component is at least a curve, whatever a thin sample says.
    c.local_dimension = std::max(1, dimensions[dimensions.size() / 2]);
    c.kind = c.local_dimension == 1 ? ComponentKind::kCurve : ComponentKind::kSurface;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Component> find_components(const std::vector<Box>& boxes, std::size_t count) {
  return classify_components(boxes, touch_graph(boxes, count), count);
}

}  // namespace allgrasp
