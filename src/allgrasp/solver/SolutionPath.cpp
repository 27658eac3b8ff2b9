#include "allgrasp/solver/SolutionPath.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <set>

namespace allgrasp {

namespace {

// Graph distances from a source over the component's local graph.
std::vector<int> distances(const std::vector<std::vector<int>>& adjacency, int source) {
  std::vector<int> d(adjacency.size(), -1);
  std::deque<int> queue{source};
  d[source] = 0;
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    for (int v : adjacency[u])
      if (d[v] < 0) {
        d[v] = d[u] + 1;
        queue.push_back(v);
      }
  }
  return d;
}

int farthest(const std::vector<int>& d, const std::vector<char>& alive) {
  int best = -1;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (alive[i] && d[i] >= 0 && (best < 0 || d[i] > d[best])) best = static_cast<int>(i);
  return best;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Dead ends shorter than this many sections are ragged tube walls, not branches of the curve.
constexpr std::size_t kShortestBranch = 3;

}  // namespace

CurveOrder order_curve(const std::vector<Box>& boxes, const TouchGraph& graph,
                       const std::vector<int>& component, std::size_t /*count*/) {
  CurveOrder order;
  if (component.empty()) return order;
  const int size = static_cast<int>(component.size());
  std::vector<int> local(boxes.size(), -1);
  for (int k = 0; k < size; ++k) local[component[k]] = k;
  std::vector<std::vector<int>> adjacency(size);
  for (int k = 0; k < size; ++k)
    for (int j : graph[component[k]])
      if (local[j] >= 0) adjacency[k].push_back(local[j]);

  // Levels of the distance from one end (the box farthest from an arbitrary one).
  const std::vector<char> all(size, 1);
  const int end = farthest(distances(adjacency, 0), all);
  const std::vector<int> level = distances(adjacency, end);

  // Sections: connected pieces of each level.
  std::vector<int> parent(size);
  std::iota(parent.begin(), parent.end(), 0);
  for (int u = 0; u < size; ++u)
    for (int v : adjacency[u])
      if (level[u] == level[v]) parent[find_root(parent, u)] = find_root(parent, v);
  std::vector<int> section_of(size, -1), root_section(size, -1);
  std::vector<std::vector<int>> sections;
  for (int u = 0; u < size; ++u) {
    const int r = find_root(parent, u);
    if (root_section[r] < 0) {
      root_section[r] = static_cast<int>(sections.size());
      sections.emplace_back();
    }
    section_of[u] = root_section[r];
    sections[section_of[u]].push_back(component[u]);
  }
  const int count = static_cast<int>(sections.size());
  std::vector<std::set<int>> links(count);
  for (int u = 0; u < size; ++u)
    for (int v : adjacency[u])
      if (level[v] == level[u] + 1) {
        links[section_of[u]].insert(section_of[v]);
        links[section_of[v]].insert(section_of[u]);
      }

  // Remove short spurs, repeatedly (removing one can expose another).
  std::vector<char> alive(count, 1);
  for (bool changed = true; changed;) {
    changed = false;
    for (int s = 0; s < count; ++s) {
      if (!alive[s] || links[s].size() != 1) continue;
      std::vector<int> chain{s};
      int previous = -1, at = s;
      while (links[at].size() <= 2) {
        int next = -1;
        for (int t : links[at])
          if (t != previous) next = t;
        if (next < 0) break;
        previous = at;
        at = next;
        if (links[at].size() <= 2) chain.push_back(at);
        if (chain.size() >= kShortestBranch) break;
      }
      // Only a spur ends at a junction; a chain ending at a leaf is the whole curve.
      if (links[at].size() < 3 || chain.size() >= kShortestBranch) continue;
      for (int c : chain) {
        alive[c] = 0;
        for (int t : links[c]) links[t].erase(c);
        links[c].clear();
      }
      changed = true;
    }
  }

  std::vector<std::vector<int>> section_graph(count);
  for (int s = 0; s < count; ++s)
    if (alive[s]) section_graph[s].assign(links[s].begin(), links[s].end());
  int start = -1;
  bool every_degree_two = true;
  for (int s = 0; s < count; ++s) {
    if (!alive[s]) continue;
    if (start < 0) start = s;
    if (links[s].size() != 2) every_degree_two = false;
  }
  std::vector<int> route;
  if (every_degree_two && count >= 3) {
    // A loop: walk around it.
    order.closed = true;
    int previous = -1, at = start;
    do {
      route.push_back(at);
      const int next =
          section_graph[at][0] != previous ? section_graph[at][0] : section_graph[at][1];
      previous = at;
      at = next;
    } while (at != start && route.size() <= static_cast<std::size_t>(count));
  } else {
    // The longest route (by sections) between two far ends.
    const int a = farthest(distances(section_graph, start), alive);
    const std::vector<int> from_a = distances(section_graph, a);
    int b = farthest(from_a, alive);
    route.push_back(b);
    while (b != a) {
      for (int t : section_graph[b])
        if (from_a[t] == from_a[b] - 1) {
          b = t;
          break;
        }
      route.push_back(b);
    }
  }
  for (std::size_t k = 0; k < route.size(); ++k) {
    if (links[route[k]].size() >= 3) order.branch_sections.push_back(static_cast<int>(k));
    std::vector<int> members = sections[route[k]];
    std::sort(members.begin(), members.end());
    order.sections.push_back(std::move(members));
  }
  return order;
}

namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

double polyline_length(const std::vector<std::vector<double>>& points, bool closed) {
  double length = 0;
  for (std::size_t k = 1; k < points.size(); ++k) length += distance(points[k - 1], points[k]);
  if (closed && points.size() > 2) length += distance(points.back(), points.front());
  return length;
}

// A path point within this of every inequality and domain bound is admissible: the points are
// Newton's, so a limit met is met to rounding. The same for the ends, the crossings and the
// pieces, so that a crossing is always found between an admissible point and one that is not.
constexpr double kLimitTolerance = 1e-9;

// Where the path from `inside` (admissible) to `outside` (not) crosses the inequalities or the
// domain's bounds: bisection between them, each trial projected onto the equations across the
// segment, to the last admissible trial.
std::vector<double> crossing(const EquationProjector& projector, const std::vector<double>& inside,
                             const std::vector<double>& outside) {
  std::vector<double> along(inside.size());
  for (std::size_t i = 0; i < inside.size(); ++i) along[i] = outside[i] - inside[i];
  std::vector<double> best = inside;
  double lo = 0, hi = 1;
  for (int step = 0; step < 40; ++step) {
    const double t = 0.5 * (lo + hi);
    std::vector<double> p(inside.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = inside[i] + t * along[i];
    const auto r = projector.project_across(p, along);
    if (r.converged && projector.admissible(r.point, kLimitTolerance)) {
      lo = t;
      best = r.point;
    } else {
      hi = t;
    }
  }
  return best;
}

// An open path ends where the cover does, and the cover's last boxes may reach past a joint
// limit, where the curve goes on but the hand cannot: the equations alone put the end points
// there. Each end outside the inequalities is moved back along the path to where it crosses
// them (bisection between it and the nearest admissible point, each trial projected onto the
// equations), so a path that ends at a joint limit ends on it; points past that are dropped.
void clip_ends(const EquationProjector& projector, SolutionPath& path) {
  auto& points = path.points;
  for (int end = 0; end < 2; ++end) {
    auto outer_index = [&] { return end == 0 ? std::size_t{0} : points.size() - 1; };
    auto inner_index = [&] { return end == 0 ? std::size_t{1} : points.size() - 2; };
    // Drop end points while the next one in is also outside.
    while (points.size() > 2 && !projector.admissible(points[outer_index()], kLimitTolerance) &&
           !projector.admissible(points[inner_index()], kLimitTolerance)) {
      if (end == 0) {
        points.erase(points.begin());
        for (int& b : path.branch_points) b = std::max(0, b - 1);
      } else {
        points.pop_back();  // branch points past the end: clamped below
      }
    }
    if (points.size() < 2 || projector.admissible(points[outer_index()], kLimitTolerance) ||
        !projector.admissible(points[inner_index()], kLimitTolerance))
      continue;
    points[outer_index()] = crossing(projector, points[inner_index()], points[outer_index()]);
  }
  for (int& b : path.branch_points)
    b = std::clamp(b, 0, std::max(0, static_cast<int>(points.size()) - 1));
}

// SolutionPath::admissible and pieces, a closed path rotated to start where it comes back
// within the limits so that no piece wraps around. Where the path crosses a limit, the
// crossing (on the limit) is inserted between the points either side, so that each piece
// begins and ends on the limit that cuts it off, as clip_ends does for the ends.
void find_pieces(const EquationProjector& projector, SolutionPath& path) {
  auto& points = path.points;
  const std::size_t n = points.size();
  std::vector<char> a(n);
  for (std::size_t k = 0; k < n; ++k) a[k] = projector.admissible(points[k], kLimitTolerance);
  const bool mixed =
      std::find(a.begin(), a.end(), 0) != a.end() && std::find(a.begin(), a.end(), 1) != a.end();
  if (path.closed && mixed) {
    std::size_t start = 0;  // an admissible point whose predecessor is not
    while (!(a[start] && !a[(start + n - 1) % n])) ++start;
    std::rotate(points.begin(), points.begin() + static_cast<long>(start), points.end());
    std::rotate(a.begin(), a.begin() + static_cast<long>(start), a.end());
    for (int& b : path.branch_points)
      b = static_cast<int>((static_cast<std::size_t>(b) + n - start) % n);
  }
  std::vector<std::vector<double>> out;
  std::vector<char> admissible;
  std::vector<int> moved(n);  // each old point's new index
  auto add = [&](std::vector<double> p, char inside) {
    out.push_back(std::move(p));
    admissible.push_back(inside);
  };
  // A rotated loop comes back within the limits between its last point and its first.
  if (path.closed && mixed) add(crossing(projector, points[0], points[n - 1]), 1);
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && a[k] != a[k - 1])
      add(a[k] ? crossing(projector, points[k], points[k - 1])
               : crossing(projector, points[k - 1], points[k]),
          1);
    moved[k] = static_cast<int>(out.size());
    add(points[k], a[k]);
  }
  for (int& b : path.branch_points)
    if (b >= 0 && static_cast<std::size_t>(b) < n) b = moved[static_cast<std::size_t>(b)];
  points = std::move(out);
  path.admissible = std::move(admissible);
  path.pieces.clear();
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!path.admissible[k]) continue;
    if (k == 0 || !path.admissible[k - 1])
      path.pieces.emplace_back(static_cast<int>(k), static_cast<int>(k));
    path.pieces.back().second = static_cast<int>(k);
  }
}

}  // namespace

SolutionPath trace_curve(const EquationProjector& projector, const std::vector<Box>& boxes,
                         const TouchGraph& graph, const Component& component, double spacing) {
  SolutionPath path;
  const std::size_t n = projector.variables();
  const CurveOrder order = order_curve(boxes, graph, component.boxes, n);
  path.closed = order.closed;
  path.sections = order.sections;
  // Section centres; a dense cover has many sections per spacing, so only centres at least
  // half a spacing apart (the ends always) are projected onto the curve: the cost of a path
  // follows its length over the spacing, not the number of boxes.
  std::vector<std::vector<double>> centres;
  for (const auto& section : order.sections) {
    std::vector<double> c(n, 0.0);
    for (int b : section)
      for (std::size_t i = 0; i < n; ++i) c[i] += boxes[b][i].mid();
    for (double& v : c) v /= static_cast<double>(section.size());
    centres.push_back(std::move(c));
  }
  std::vector<int> kept_section;  // index in order.sections of each node
  std::vector<std::vector<double>> nodes;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const bool last = k + 1 == centres.size();
    if (!nodes.empty() && !last && spacing > 0 &&
        distance(centres[k], centres[kept_section.back()]) < 0.5 * spacing)
      continue;
    kept_section.push_back(static_cast<int>(k));
  }
  // Each kept centre projected across the path's local direction (so that it does not slide
  // along the curve), by plain projection where that fails.
  for (std::size_t k = 0; k < kept_section.size(); ++k) {
    const auto& before = centres[kept_section[k > 0 ? k - 1 : k]];
    const auto& after = centres[kept_section[k + 1 < kept_section.size() ? k + 1 : k]];
    std::vector<double> along(n);
    for (std::size_t i = 0; i < n; ++i) along[i] = after[i] - before[i];
    EquationProjector::Result r = projector.project_across(centres[kept_section[k]], along);
    nodes.push_back(r.converged ? std::move(r.point)
                                : projector.project(centres[kept_section[k]]).point);
  }
  // Arc length along the projected nodes.
  std::vector<double> at(nodes.size() + 1, 0.0);
  for (std::size_t k = 1; k < nodes.size(); ++k)
    at[k] = at[k - 1] + distance(nodes[k - 1], nodes[k]);
  const bool wrap = path.closed && nodes.size() > 2;
  double total = nodes.empty() ? 0 : at[nodes.size() - 1];
  if (wrap) {
    at[nodes.size()] = total + distance(nodes.back(), nodes.front());
    total = at[nodes.size()];
  }
  if (!(spacing > 0) || !(total > 0) || nodes.size() < 2) {
    path.points = nodes;
  } else {
    const long segments = std::max<long>(wrap ? 3 : 1, std::lround(total / spacing));
    const double step = total / static_cast<double>(segments);
    const long samples = wrap ? segments : segments + 1;
    std::size_t k = 0;  // the node segment [k, k + 1] holding the sample
    const std::size_t last_segment = wrap ? nodes.size() - 1 : nodes.size() - 2;
    for (long j = 0; j < samples; ++j) {
      const double s = std::min(total, step * static_cast<double>(j));
      while (k < last_segment && at[k + 1] < s) ++k;
      const auto& a = nodes[k];
      const auto& b = nodes[(k + 1) % nodes.size()];
      const double span = at[k + 1] - at[k];
      const double t = span > 0 ? std::clamp((s - at[k]) / span, 0.0, 1.0) : 0.0;
      std::vector<double> p(n), along(n);
      for (std::size_t i = 0; i < n; ++i) {
        p[i] = a[i] + t * (b[i] - a[i]);
        along[i] = b[i] - a[i];
      }
      // Across the path, so that the samples keep their arc-length spacing.
      EquationProjector::Result across = projector.project_across(p, along);
      path.points.push_back(across.converged ? std::move(across.point)
                                             : projector.project(std::move(p)).point);
    }
    for (int section : order.branch_sections) {
      // The node nearest the branch section (at or before it).
      std::size_t node = 0;
      while (node + 1 < kept_section.size() && kept_section[node + 1] <= section) ++node;
      const long j = std::lround(at[node] / step);
      path.branch_points.push_back(static_cast<int>(std::clamp<long>(j, 0, samples - 1)));
    }
  }
  if (path.points.size() == nodes.size() && !(spacing > 0 && total > 0 && nodes.size() >= 2))
    for (int section : order.branch_sections) {
      std::size_t node = 0;
      while (node + 1 < kept_section.size() && kept_section[node + 1] <= section) ++node;
      path.branch_points.push_back(static_cast<int>(node));
    }
  if (!path.closed) clip_ends(projector, path);
  find_pieces(projector, path);
  for (const auto& p : path.points)
    path.largest_residual = std::max(path.largest_residual, projector.residual(p));
  path.length = polyline_length(path.points, path.closed);
  return path;
}

}  // namespace allgrasp

namespace allgrasp {

SolutionAnalysis analyse_solutions(const PolynomialSystem& system, const std::vector<Box>& boxes,
                                   std::size_t count, bool trace_curves, double spacing) {
  SolutionAnalysis analysis;
  const TouchGraph graph = touch_graph(boxes, count);
  analysis.components = classify_components(boxes, graph, count);
  analysis.paths.resize(analysis.components.size());
  analysis.component_of.assign(boxes.size(), -1);
  for (std::size_t c = 0; c < analysis.components.size(); ++c)
    for (int b : analysis.components[c].boxes) analysis.component_of[b] = static_cast<int>(c);
  const EquationProjector projector(system);
  // A component too small for its shape to show (a short piece of a curve, cut off by the
  // domain or by a joint limit, looks like a cluster around a root) is no point when the
  // equations are regular at a solution in it: there the solutions form a manifold of
  // dimension variables - equations.
  const std::size_t dimension = projector.variables() - projector.equations();
  if (projector.equations() > 0 && projector.equations() < projector.variables())
    for (auto& component : analysis.components) {
      if (component.kind != ComponentKind::kPoint) continue;
      for (int b : component.boxes) {
        const auto solution = projector.project(boxes[b].midpoint());
        if (!solution.converged || !boxes[b].contains(solution.point) ||
            !projector.regular(solution.point))
          continue;
        component.local_dimension = static_cast<int>(std::min<std::size_t>(dimension, 2));
        component.kind = dimension == 1 ? ComponentKind::kCurve : ComponentKind::kSurface;
        break;
      }
    }
  if (!trace_curves) return analysis;
  for (std::size_t c = 0; c < analysis.components.size(); ++c)
    if (analysis.components[c].kind == ComponentKind::kCurve)
      analysis.paths[c] = trace_curve(projector, boxes, graph, analysis.components[c], spacing);
  return analysis;
}

}  // namespace allgrasp
