#include "allgrasp/io/GraspJson.hpp"

#include <cmath>
#include <sstream>

#include "allgrasp/hand/BoxCollision.hpp"
#include "allgrasp/hand/CollisionQuery.hpp"
#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

nlohmann::json vector_json(const Eigen::Vector3d& v, double unit) {
  return {v[0] / unit, v[1] / unit, v[2] / unit};
}

// The hand's geometry as the viewer draws it (file units, like the rest of the result): each
// finger's joints at the zero configuration (point and axis, palm frame) and its contact point
// there, from which the viewer computes the product of exponentials; the paper's parameters
// where the finger is the paper's.
nlohmann::json hand_json(const HandModel& hand, double length_unit, double angle_unit) {
  nlohmann::json fingers = nlohmann::json::array();
  for (const FingerModel& m : hand.fingers) {
    nlohmann::json joints = nlohmann::json::array();
    for (const FingerJoint& joint : m.joints)
      joints.push_back(
          {{"name", joint.name},
           {"point", vector_json(joint.point, length_unit)},
           {"axis", vector_json(joint.axis, 1)},
           {"limits", {joint.limits.lo() / angle_unit, joint.limits.hi() / angle_unit}}});
    nlohmann::json finger = {{"name", m.name},
                             {"joints", joints},
                             {"tip_point", vector_json(m.tip_frame * m.tip, length_unit)},
                             {"tip_normal", vector_json(m.tip_frame.linear() * m.tip_normal, 1)}};
    if (m.paper) {
      const PaperFinger& p = *m.paper;
      nlohmann::json limits = nlohmann::json::array();
      for (const Interval& l : p.limits)
        limits.push_back({l.lo() / angle_unit, l.hi() / angle_unit});
      finger["paper"] = {{"base", vector_json(p.base, length_unit)},
                         {"abduction_axis", vector_json(p.abduction_axis, 1)},
                         {"zero_flexion_axis", vector_json(p.zero_flexion_axis, 1)},
                         {"phalanges", {p.proximal / length_unit, p.middle / length_unit}},
                         {"tip", vector_json(p.tip, length_unit)},
                         {"tip_normal", vector_json(p.tip_normal, 1)},
                         {"limits", limits}};
    }
    fingers.push_back(finger);
  }
  return {{"name", hand.name}, {"fingers", fingers}};
}

// A collision solid in the file's length unit, with the keys of the YAML files.
nlohmann::json solid_json(const Solid& s, double length_unit) {
  nlohmann::json j = {{"shape", to_string(s.shape)}};
  if (s.shape == Solid::Shape::kCapsule) {
    j["from"] = vector_json(s.from, length_unit);
    j["to"] = vector_json(s.to, length_unit);
  } else {
    j["center"] = vector_json(s.center, length_unit);
  }
  if (s.shape == Solid::Shape::kBox)
    j["size"] = vector_json(2 * s.half_size, length_unit);
  else
    j["radius"] = s.radius / length_unit;
  return j;
}

// The configuration's class, closest pair and clearance (null where the scene has no pair).
void add_collision(nlohmann::json& j, const CollisionScene& scene, const HandConfiguration& c,
                   double length_unit) {
  const CollisionVerdict v = classify_configuration(scene, c);
  j["collision"] = to_string(v.kind);
  j["closest_pair"] = v.first.empty() ? nlohmann::json(nullptr) : nlohmann::json{v.first, v.second};
  j["clearance"] = std::isfinite(v.distance) ? nlohmann::json(v.distance / length_unit)
                                             : nlohmann::json(nullptr);
}

// The angle moved by whole turns into the limit range when it fits there (atan2 gives
// (-pi, pi], a range such as [0, 4] rad needs the other representative).
double into_limits(double phi, const Interval& limits) {
  if (phi < limits.lo()) phi += 2 * M_PI;
  if (phi > limits.hi()) phi -= 2 * M_PI;
  return phi >= limits.lo() - 1e-9 && phi <= limits.hi() + 1e-9 ? phi
                                                                : std::remainder(phi, 2 * M_PI);
}

// Each grasp finger's joint angles in chain order, taken into their limits, in the file's unit.
nlohmann::json joints_json(const HandModel& hand, const GraspFormulation& f,
                           const HandConfiguration& c, double angle_unit) {
  nlohmann::json joints = nlohmann::json::object();
  for (std::size_t i = 0; i < f.fingers.size(); ++i) {
    const FingerModel& m = hand.fingers[f.fingers[i].finger];
    nlohmann::json angles = nlohmann::json::array();
    for (int q = 0; q < m.joint_count(); ++q)
      angles.push_back(into_limits(c.joints[i][q], m.joints[q].limits) / angle_unit);
    joints[m.name] = angles;
  }
  return joints;
}

// {joint name: angle} over the grasp's fingers (what a robot's controller takes).
nlohmann::json joint_positions_json(const HandModel& hand, const GraspFormulation& f,
                                    const HandConfiguration& c, double angle_unit) {
  nlohmann::json positions = nlohmann::json::object();
  for (std::size_t i = 0; i < f.fingers.size(); ++i) {
    const FingerModel& m = hand.fingers[f.fingers[i].finger];
    for (int q = 0; q < m.joint_count(); ++q)
      positions[m.joints[q].name] = into_limits(c.joints[i][q], m.joints[q].limits) / angle_unit;
  }
  return positions;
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
    for (int q = 0; q < m.joint_count(); ++q) {
      const Interval& limits = m.joints[q].limits;
      Interval range = Interval::empty();
      for (int b : component.boxes)
        range = hull(
            range, angle_in_domain(angle_enclosure(box(b)[v.cosine[q]], box(b)[v.sine[q]], limits),
                                   limits));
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

// What every configuration of a result carries: joints per finger and by name, the object
// (and wrist) pose and the residuals, in the grasp's units.
nlohmann::json configuration_fields(const HandModel& hand, const Grasp& grasp,
                                    const GraspFormulation& f, const HandConfiguration& c) {
  const double length_unit = grasp.units.metres_per_length();
  const double angle_unit = grasp.units.radians_per_angle();
  nlohmann::json j;
  j["joints"] = joints_json(hand, f, c, angle_unit);
  j["joint_positions"] = joint_positions_json(hand, f, c, angle_unit);
  j["object_pose"] = matrix_json(c.object_pose, length_unit);
  if (grasp.object_in_world)
    j["wrist_pose"] = matrix_json(*grasp.object_in_world * c.object_pose.inverse(), length_unit);
  const GraspResidual r = grasp_residual(hand, grasp, c);
  j["residual"] = {{"distance", r.distance / length_unit}, {"normal_angle", r.normal_angle}};
  return j;
}

}  // namespace

nlohmann::json grasp_json(const HandModel& hand, const Grasp& grasp, const GraspFormulation& f,
                          const SolveResult& result, const nlohmann::json& solve_json,
                          const SolutionAnalysis& analysis, double limit_tolerance,
                          const CollisionScene* collisions) {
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
    nlohmann::json j = configuration_fields(hand, grasp, f, c);
    j["box"] = solve_json["solutions"][k]["box"];
    j["certified"] = s.certified;
    j["component"] =
        k < analysis.component_of.size() ? analysis.component_of[k] : static_cast<int>(k);
    if (collisions) {
      add_collision(j, *collisions, c, length_unit);
      j["box_collision"] = to_string(classify_box(*collisions, f, s.box));
    }
    solutions.push_back(j);
  }
  out["solutions"] = solutions;
  out["hand"] = hand_json(hand, length_unit, angle_unit);
  if (collisions) {
    for (std::size_t i = 0; i < hand.fingers.size(); ++i)
      out["hand"]["fingers"][i]["link_radius"] = hand.fingers[i].link_radius / length_unit;
    if (hand.palm) out["hand"]["palm_shape"] = solid_json(*hand.palm, length_unit);
    if (grasp.object) out["object"] = solid_json(*grasp.object, length_unit);
  }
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
        nlohmann::json at_limit = nlohmann::json::array();
        for (std::size_t i = 0; i < f.fingers.size(); ++i) {
          const FingerModel& m = hand.fingers[f.fingers[i].finger];
          for (int q = 0; q < m.joint_count(); ++q) {
            const Interval& limits = m.joints[q].limits;
            const double phi = into_limits(config.joints[i][q], limits);
            // At a limit: within the tolerance of it (a path that meets a limit ends on it,
            // trace_curve), or past it (a closed path is not clipped).
            const char* side = phi <= limits.lo() + limit_tolerance   ? "lower"
                               : phi >= limits.hi() - limit_tolerance ? "upper"
                                                                      : nullptr;
            if (side)
              at_limit.push_back({{"finger", m.name},
                                  {"joint", q + 1},
                                  {"name", m.joints[q].name},
                                  {"side", side}});
          }
        }
        points.push_back(
            {{"joints", joints_json(hand, f, config, angle_unit)},
             {"joint_positions", joint_positions_json(hand, f, config, angle_unit)},
             {"object_pose", matrix_json(config.object_pose, length_unit)},
             {"arc_length", arc},
             {"at_limit", at_limit},
             {"within_limits", p < path.admissible.size() ? path.admissible[p] != 0 : true}});
        if (collisions) add_collision(points.back(), *collisions, config, length_unit);
      }
      j["path"] = points;
      if (collisions) {
        // Runs of points a hand can follow without a collision (not wrapped around).
        nlohmann::json free_pieces = nlohmann::json::array();
        long first = -1;
        for (std::size_t p = 0; p <= points.size(); ++p) {
          const bool ok = p < points.size() && points[p]["within_limits"].get<bool>() &&
                          points[p]["collision"] == "free";
          if (ok && first < 0) first = static_cast<long>(p);
          if (!ok && first >= 0) {
            free_pieces.push_back({first, static_cast<long>(p) - 1});
            first = -1;
          }
        }
        j["collision_free_pieces"] = free_pieces;
      }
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

nlohmann::json configuration_json(const HandModel& hand, const Grasp& grasp,
                                  const GraspFormulation& f, const std::vector<double>& point) {
  std::vector<Interval> box(point.begin(), point.end());
  return configuration_fields(hand, grasp, f, decode_configuration(f, Box(std::move(box))));
}

std::string path_csv(const nlohmann::json& result) {
  std::ostringstream out;
  out.precision(12);
  // The grasp's fingers, in contact order (the joints of each path point).
  std::vector<std::string> names;
  std::vector<std::size_t> counts;
  for (const auto& c : result.at("contacts")) {
    names.push_back(c.at("finger").get<std::string>());
    std::size_t count = 0;
    for (const auto& finger : result.at("hand").at("fingers"))
      if (finger.at("name") == names.back()) count = finger.at("joints").size();
    counts.push_back(count);
  }
  out << "component,point,arc_length";
  for (std::size_t f = 0; f < names.size(); ++f)
    for (std::size_t q = 1; q <= counts[f]; ++q) out << "," << names[f] << "_phi" << q;
  out << ",object_x,object_y,object_z,at_limit,within_limits\n";
  const auto& components = result.at("components");
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (!components[c].contains("path")) continue;
    const auto& path = components[c]["path"];
    for (std::size_t p = 0; p < path.size(); ++p) {
      const auto& point = path[p];
      out << c << "," << p << "," << point.at("arc_length").get<double>();
      for (std::size_t f = 0; f < names.size(); ++f)
        for (std::size_t q = 0; q < counts[f]; ++q)
          out << "," << point.at("joints").at(names[f])[q].get<double>();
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
