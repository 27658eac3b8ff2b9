#include "allgrasp/io/SolutionJson.hpp"

#include <cmath>

#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

// The bound itself: the JSON writer prints the shortest decimal that reads back to this very
// double, so a reader gets the exact bound; infinities, which JSON lacks, as strings.
nlohmann::json bound(double x) {
  if (std::isinf(x)) return x > 0 ? "oo" : "-oo";
  return x;
}

nlohmann::json interval_json(const Interval& x) { return {bound(x.lo()), bound(x.hi())}; }

nlohmann::json box_json(const PolynomialSystem& system, const Box& box, std::size_t count) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < count && i < box.size(); ++i)
    out[system.name_of(static_cast<int>(i))] = interval_json(box[i]);
  return out;
}

}  // namespace

nlohmann::json solution_json(const PolynomialSystem& system, const SolveResult& result) {
  const std::size_t count = system.reported_count();
  nlohmann::json out;
  out["status"] = result.status == SolveStatus::kComplete ? "complete" : "stopped";
  nlohmann::json names = nlohmann::json::array();
  for (std::size_t i = 0; i < count; ++i) names.push_back(system.name_of(static_cast<int>(i)));
  out["variables"] = names;
  nlohmann::json solutions = nlohmann::json::array();
  for (const auto& s : result.solutions) {
    nlohmann::json j;
    j["box"] = box_json(system, s.box, count);
    if (!system.angles().empty()) {
      nlohmann::json angles = nlohmann::json::object();
      for (const auto& a : system.angles())
        angles[a.name] = interval_json(angle_enclosure(s.box[a.cosine], s.box[a.sine], a.domain));
      j["angles"] = angles;
    }
    j["certified"] = s.certified;
    solutions.push_back(j);
  }
  out["solutions"] = solutions;
  if (result.status == SolveStatus::kStopped) {
    nlohmann::json open = nlohmann::json::array();
    for (const auto& b : result.open_boxes) open.push_back(box_json(system, b, count));
    out["open_boxes"] = open;
  }
  const auto& st = result.statistics;
  out["stats"] = {
      {"boxes_processed", st.boxes_processed},
      {"boxes_split", st.boxes_split},
      {"boxes_as_graphs", st.boxes_as_graphs},
      {"lp_solved", st.lp_solved},
      {"lp_pivots", st.lp_pivots},
      {"lp_per_box", st.boxes_processed ? double(st.lp_solved) / st.boxes_processed : 0.0},
      {"certified", std::count_if(result.solutions.begin(), result.solutions.end(),
                                  [](const SolutionBox& s) { return s.certified; })},
      {"lp_infeasible_uncertified", st.infeasible_uncertified},
      {"lp_bounds_dropped", st.bounds_dropped},
      {"peak_open_boxes", st.peak_open_boxes},
      {"peak_memory_mb", st.peak_memory_mb},
      {"wall_seconds", st.seconds}};
  return out;
}

void add_components(nlohmann::json& result, const SolutionAnalysis& analysis) {
  nlohmann::json components = nlohmann::json::array();
  for (const Component& c : analysis.components)
    components.push_back(
        {{"kind", to_string(c.kind)}, {"boxes", c.boxes}, {"local_dimension", c.local_dimension}});
  result["components"] = components;
  auto& solutions = result["solutions"];
  for (std::size_t k = 0; k < solutions.size() && k < analysis.component_of.size(); ++k)
    solutions[k]["component"] = analysis.component_of[k];
}

}  // namespace allgrasp
