#include "allgrasp/io/GraspJson.hpp"

#include <cmath>
#include <sstream>

#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

nlohmann::json vector_json(const Eigen::Vector3d& v, double unit) {
  return {v[0] / unit, v[1] / unit, v[2] / unit};
}

// The hand's geometry as the viewer draws it (file units, like the rest of the result).
nlohmann::json hand_json(const HandModel& hand, double length_unit, double angle_unit) {
  nlohmann::json fingers = nlohmann::json::array();
  for (const FingerModel& m : hand.fingers) {
    nlohmann::json limits = nlohmann::json::array();
    for (const Interval& l : m.limits) limits.push_back({l.lo() / angle_unit, l.hi() / angle_unit});
    fingers.push_back({{"name", m.name},
                       {"base", vector_json(m.base, length_unit)},
                       {"abduction_axis", vector_json(m.abduction_axis, 1)},
                       {"zero_flexion_axis", vector_json(m.zero_flexion_axis, 1)},
                       {"phalanges", {m.proximal / length_unit, m.middle / length_unit}},
                       {"tip", vector_json(m.tip, length_unit)},
                       {"tip_normal", vector_json(m.tip_normal, 1)},
                       {"limits", limits}});
  }
  return {{"name", hand.name}, {"fingers", fingers}};
}

// The angle moved by whole turns into the limit range when it fits there (atan2 gives
// (-pi, pi], a range such as [0, 4] rad needs the other representative).
double into_limits(double phi, const Interval& limits) {
  if (phi < limits.lo()) phi += 2 * M_PI;
  if (phi > limits.hi()) phi -= 2 * M_PI;
  return phi >= limits.lo() - 1e-9 && phi <= limits.hi() + 1e-9 ? phi
                                                                : std::remainder(phi, 2 * M_PI);
}

nlohmann::json matrix_json(const Eigen::Matrix4d& m, double length_unit) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 4; ++j) row.push_back(j == 3 && i < 3 ? m(i, j) / length_unit : m(i, j));
    rows.push_back(row);
  }
  return rows;
}

// Each joint's range over a component's boxes (from their cosine and sine, within the
// joint's limits) and the object origin's, in the file's units.
nlohmann::json component_extent(const HandModel& hand, const GraspFormulation& f,
                                const SolveResult& result, const Component& component,
                                double angle_unit, double length_unit) {
  auto box = [&](int b) -> const Box& { return result.solutions[static_cast<std::size_t>(b)].box; };
  nlohmann::json joints = nlohmann::json::object(), origin = nlohmann::json::array();
  for (const FingerVariables& v : f.fingers) {
    const FingerModel& m = hand.fingers[v.finger];
    nlohmann::json ranges = nlohmann::json::array();
    for (int q = 0; q < 4; ++q) {
      Interval range = Interval::empty();
      for (int b : component.boxes)
        range = hull(range, angle_in_domain(angle_enclosure(box(b)[v.cosine[q]], box(b)[v.sine[q]],
                                                            m.limits[q]),
                                            m.limits[q]));
      ranges.push_back({range.lo() / angle_unit, range.hi() / angle_unit});
    }
    joints[m.name] = ranges;
  }
  for (int k = 0; k < 3; ++k) {
    Interval range = Interval::empty();
    for (int b : component.boxes) range = hull(range, box(b)[f.origin[k]]);
    origin.push_back(
        {range.lo() * f.length_scale / length_unit, range.hi() * f.length_scale / length_unit});
  }
  return {{"joints", joints}, {"object_origin", origin}};
}

}  // namespace

nlohmann::json grasp_json(const HandModel& hand, const Grasp& grasp, const GraspFormulation& f,
                          const SolveResult& result, const nlohmann::json& solve_json,
                          const SolutionAnalysis& analysis, double limit_tolerance) {
  nlohmann::json out;
  out["status"] = solve_json["status"];
  out["dimension"] = f.expected_dimension;
  out["units"] = {{"length", grasp.units.length}, {"angle", grasp.units.angle}};
  const double length_unit = grasp.units.metres_per_length();
  const double angle_unit = grasp.units.radians_per_angle();
  nlohmann::json solutions = nlohmann::json::array();
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    const SolutionBox& s = result.solutions[k];
    const HandConfiguration c = decode_configuration(f, s.box);
    nlohmann::json j;
    j["box"] = solve_json["solutions"][k]["box"];
    j["certified"] = s.certified;
    j["component"] =
        k < analysis.component_of.size() ? analysis.component_of[k] : static_cast<int>(k);
    nlohmann::json joints = nlohmann::json::object();
    for (std::size_t i = 0; i < f.fingers.size(); ++i) {
      nlohmann::json angles = nlohmann::json::array();
      for (double phi : c.joints[i]) angles.push_back(phi / angle_unit);
      joints[hand.fingers[f.fingers[i].finger].name] = angles;
    }
    j["joints"] = joints;
    j["object_pose"] = matrix_json(c.object_pose, length_unit);
    if (grasp.object_in_world)
      j["wrist_pose"] = matrix_json(*grasp.object_in_world * c.object_pose.inverse(), length_unit);
    const GraspResidual r = grasp_residual(hand, grasp, c);
    j["residual"] = {{"distance", r.distance / length_unit}, {"normal_angle", r.normal_angle}};
    solutions.push_back(j);
  }
  out["solutions"] = solutions;
  out["hand"] = hand_json(hand, length_unit, angle_unit);
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : grasp.contacts)
    contacts.push_back({{"finger", c.finger},
                        {"point", vector_json(c.point, length_unit)},
                        {"normal", vector_json(c.normal, 1)}});
  out["contacts"] = contacts;
  nlohmann::json components = nlohmann::json::array();
  for (std::size_t c = 0; c < analysis.components.size(); ++c) {
    const Component& component = analysis.components[c];
    nlohmann::json j = {{"kind", to_string(component.kind)},
                        {"boxes", component.boxes},
                        {"local_dimension", component.local_dimension},
                        {"matches_dimension", component.local_dimension == f.expected_dimension}};
    if (!component.boxes.empty() &&
        static_cast<std::size_t>(component.boxes.back()) < result.solutions.size())
      j["extent"] = component_extent(hand, f, result, component, angle_unit, length_unit);
    const SolutionPath& path = c < analysis.paths.size() ? analysis.paths[c] : SolutionPath{};
    if (!path.points.empty()) {
      nlohmann::json points = nlohmann::json::array();
      double arc = 0;
      for (std::size_t p = 0; p < path.points.size(); ++p) {
        if (p > 0) {
          double d = 0;
          for (std::size_t i = 0; i < path.points[p].size(); ++i)
            d += std::pow(path.points[p][i] - path.points[p - 1][i], 2);
          arc += std::sqrt(d);
        }
        std::vector<Interval> point;
        for (double x : path.points[p]) point.emplace_back(x);
        const HandConfiguration config = decode_configuration(f, Box(std::move(point)));
        nlohmann::json joints = nlohmann::json::object(), at_limit = nlohmann::json::array();
        for (std::size_t i = 0; i < f.fingers.size(); ++i) {
          const FingerModel& m = hand.fingers[f.fingers[i].finger];
          nlohmann::json angles = nlohmann::json::array();
          for (int q = 0; q < 4; ++q) {
            const double phi = into_limits(config.joints[i][q], m.limits[q]);
            angles.push_back(phi / angle_unit);
            // At a limit: within the tolerance of it (a path that meets a limit ends on it,
            // trace_curve), or past it (a closed path is not clipped).
            if (phi <= m.limits[q].lo() + limit_tolerance)
              at_limit.push_back({{"finger", m.name}, {"joint", q + 1}, {"side", "lower"}});
            else if (phi >= m.limits[q].hi() - limit_tolerance)
              at_limit.push_back({{"finger", m.name}, {"joint", q + 1}, {"side", "upper"}});
          }
          joints[m.name] = angles;
        }
        points.push_back(
            {{"joints", joints},
             {"object_pose", matrix_json(config.object_pose, length_unit)},
             {"arc_length", arc},
             {"at_limit", at_limit},
             {"within_limits", p < path.admissible.size() ? path.admissible[p] != 0 : true}});
      }
      j["path"] = points;
      j["closed"] = path.closed;
      j["branch_points"] = path.branch_points;
      nlohmann::json pieces = nlohmann::json::array();
      for (const auto& [first, last] : path.pieces) pieces.push_back({first, last});
      j["pieces"] = pieces;
      j["sections"] = path.sections;
      j["length"] = path.length;
      j["largest_residual"] = path.largest_residual;
    }
    components.push_back(j);
  }
  out["components"] = components;
  out["stats"] = solve_json["stats"];
  if (solve_json.contains("open_boxes")) out["open_boxes"] = solve_json["open_boxes"];
  return out;
}

std::string path_csv(const nlohmann::json& result) {
  std::ostringstream out;
  out.precision(12);
  // The grasp's fingers, in contact order (the joints of each path point).
  std::vector<std::string> names;
  for (const auto& c : result.at("contacts")) names.push_back(c.at("finger").get<std::string>());
  out << "component,point,arc_length";
  for (const auto& n : names)
    for (int q = 1; q <= 4; ++q) out << "," << n << "_phi" << q;
  out << ",object_x,object_y,object_z,at_limit,within_limits\n";
  const auto& components = result.at("components");
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (!components[c].contains("path")) continue;
    const auto& path = components[c]["path"];
    for (std::size_t p = 0; p < path.size(); ++p) {
      const auto& point = path[p];
      out << c << "," << p << "," << point.at("arc_length").get<double>();
      for (const auto& n : names)
        for (int q = 0; q < 4; ++q) out << "," << point.at("joints").at(n)[q].get<double>();
      for (int r = 0; r < 3; ++r) out << "," << point.at("object_pose")[r][3].get<double>();
      out << ",";
      const auto& limits = point.at("at_limit");
      for (std::size_t k = 0; k < limits.size(); ++k)
        out << (k ? ";" : "") << limits[k].at("finger").get<std::string>() << ":"
            << limits[k].at("joint").get<int>() << ":" << limits[k].at("side").get<std::string>();
      out << "," << (point.value("within_limits", true) ? 1 : 0) << "\n";
    }
  }
  return out.str();
}

}  // namespace allgrasp
