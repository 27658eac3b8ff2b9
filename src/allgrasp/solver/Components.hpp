// Connected components of solution boxes (design.md section 3, "Positive-dimensional sets"):
// boxes that touch (closed intersection) are neighbours; a component's local structure tells
// whether it covers a point, a curve or a surface.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

inline constexpr std::size_t kAllVariables = static_cast<std::size_t>(-1);

// Do the closed boxes share a point over their first `count` variables?
bool boxes_touch(const Box& a, const Box& b, std::size_t count = kAllVariables);

// Every pair (i, j), i < j, of touching boxes, each pair once, sorted. A uniform grid hash over
// the (up to three) coordinates along which the boxes spread most keeps this near-linear for
// boxes of similar widths; much wider boxes are checked against every box.
std::vector<std::pair<int, int>> touching_pairs(const std::vector<Box>& boxes,
                                                std::size_t count = kAllVariables);

// Adjacency lists (each sorted) of the touch graph.
using TouchGraph = std::vector<std::vector<int>>;
TouchGraph touch_graph(const std::vector<Box>& boxes, std::size_t count = kAllVariables);

// The connected components of a graph: box indices, each list sorted, lists ordered by their
// smallest index.
std::vector<std::vector<int>> connected_components(const TouchGraph& graph);

enum class ComponentKind { kPoint, kCurve, kSurface };
const char* to_string(ComponentKind kind);

struct Component {
  std::vector<int> boxes;  // indices into the solution boxes, sorted
  ComponentKind kind = ComponentKind::kPoint;
  int local_dimension = 0;  // 0, 1, or 2 for two and more
};

// The components of the boxes (first `count` variables) and their kinds. A component whose
// extent is within a few box widths is a point (an isolated or singular root covered by a
// cluster of boxes); otherwise the kind is the median local dimension, estimated by principal
// components of the box centres in graph neighbourhoods a few box widths across.
std::vector<Component> find_components(const std::vector<Box>& boxes,
                                       std::size_t count = kAllVariables);

// The same, reusing a touch graph already built over the boxes.
std::vector<Component> classify_components(const std::vector<Box>& boxes, const TouchGraph& graph,
                                           std::size_t count = kAllVariables);

}  // namespace allgrasp
