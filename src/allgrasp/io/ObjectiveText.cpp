#include "allgrasp/io/ObjectiveText.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "allgrasp/io/ConfigurationJson.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

// A whole finite number, or none.
std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

using Targets = std::map<std::string, GraspObjective::Target>;

Targets targets_from_text(const std::string& list, double radians, const std::string& where) {
  Targets targets;
  for (const std::string& item : split(list, ',')) {
    const auto equals = item.find('=');
    if (equals == std::string::npos || equals == 0)
      throw InputError(where, "'" + item + "' is not NAME=VALUE or NAME=VALUE@WEIGHT");
    const std::string name = item.substr(0, equals);
    std::string value = item.substr(equals + 1), weight = "1";
    if (const auto at = value.find('@'); at != std::string::npos) {
      weight = value.substr(at + 1);
      value = value.substr(0, at);
    }
    const auto v = number(value), w = number(weight);
    if (!v) throw InputError(where, "joint '" + name + "': '" + value + "' is not a number");
    if (!w || *w < 0)
      throw InputError(where, "joint '" + name + "': weight '" + weight + "' is not a number >= 0");
    if (targets.count(name)) throw InputError(where, "joint '" + name + "' is given twice");
    targets[name] = {*v * radians, *w};
  }
  return targets;
}

bool in_grasp(const Grasp& grasp, const std::string& finger) {
  for (const Contact& c : grasp.contacts)
    if (c.finger == finger) return true;
  return false;
}

// The hand's finger with a joint of that name (-1: none).
int finger_of_joint(const HandModel& hand, const std::string& joint) {
  for (std::size_t f = 0; f < hand.fingers.size(); ++f)
    for (const auto& j : hand.fingers[f].joints)
      if (j.name == joint) return static_cast<int>(f);
  return -1;
}

// A JSON file's document; errors name `where` (the option and the file).
nlohmann::json read_json(const std::string& path, const std::string& where) {
  std::ifstream in(path);
  if (!in) throw InputError(where, "cannot read the file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("not JSON: ") + e.what());
  }
}

Targets targets_from_file(const std::string& path, const HandModel& hand, const Grasp& grasp,
                          const std::string& option) {
  // Errors name the option and the file: "--best nearest:q.json: ...".
  const std::string where = option + " nearest:" + path;
  const nlohmann::json document = read_json(path, where);
  if (!document.is_object()) throw InputError(where, "must be a JSON object");
  // The file's own units, else the grasp's.
  const double radians = units_from_json(document, where, grasp.units).radians_per_angle();
  Targets targets;
  auto add = [&](const std::string& name, const nlohmann::json& value, const std::string& field) {
    if (!value.is_number()) throw InputError(where, field + ": must be a number");
    targets[name] = {value.get<double>() * radians, 1};
  };
  if (document.contains("joint_positions")) {
    const auto& positions = document["joint_positions"];
    if (!positions.is_object()) throw InputError(where, "joint_positions: must be an object");
    // The hand's whole pose may be given (where it is now): joints of fingers the grasp does
    // not use are left out, names of no joint of the hand are refused (by nearest()).
    for (const auto& [name, value] : positions.items()) {
      const int finger = finger_of_joint(hand, name);
      if (finger >= 0 && !in_grasp(grasp, hand.fingers[static_cast<std::size_t>(finger)].name))
        continue;
      add(name, value, "joint_positions." + name);
    }
  } else if (document.contains("joints")) {
    // {finger: [angles in chain order]}; fingers the grasp does not use are left out.
    const auto& joints = document["joints"];
    if (!joints.is_object()) throw InputError(where, "joints: must be an object");
    for (const auto& [finger, values] : joints.items()) {
      const int index = hand.find(finger);
      if (index < 0) throw InputError(where, "joints." + finger + ": no such finger");
      if (!in_grasp(grasp, finger)) continue;
      const FingerModel& m = hand.fingers[static_cast<std::size_t>(index)];
      if (!values.is_array() || static_cast<int>(values.size()) != m.joint_count())
        throw InputError(where, "joints." + finger + ": must be a list of " +
                                    std::to_string(m.joint_count()) + " angles");
      for (int q = 0; q < m.joint_count(); ++q)
        add(m.joints[q].name, values[static_cast<std::size_t>(q)],
            "joints." + finger + "[" + std::to_string(q) + "]");
    }
  } else {
    throw InputError(where, "needs 'joint_positions' or 'joints'");
  }
  if (document.contains("weights")) {
    const auto& weights = document["weights"];
    if (!weights.is_object()) throw InputError(where, "weights: must be an object");
    for (const auto& [name, w] : weights.items()) {
      if (!w.is_number() || w.get<double>() < 0)
        throw InputError(where, "weights." + name + ": must be a number >= 0");
      const auto t = targets.find(name);
      if (t == targets.end()) throw InputError(where, "weights." + name + ": no such joint given");
      t->second.weight = w.get<double>();
    }
  }
  return targets;
}

// The object's extent as the grasp sees it: the farthest contact from its origin (metres).
double contact_radius(const Grasp& grasp) {
  double radius = 0;
  for (const Contact& c : grasp.contacts) radius = std::max(radius, c.point.norm());
  return radius;
}

// A rotation from a rotation vector (axis times angle, radians).
Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

// `object:FILE.json`: "object_pose" (4x4 rows), optional "units" and "radius".
GraspObjective object_from_file(const std::string& path, const Grasp& grasp,
                                const GraspFormulation& formulation, const std::string& option) {
  const std::string where = option + " object:" + path;
  const nlohmann::json document = read_json(path, where);
  if (!document.is_object() || !document.contains("object_pose"))
    throw InputError(where, "needs 'object_pose' (a 4x4 matrix, rows)");
  const Units units = units_from_json(document, where, grasp.units);
  const Eigen::Matrix4d m =
      pose_from_json(document["object_pose"], units.metres_per_length(), where);
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  double radius = contact_radius(grasp);
  if (document.contains("radius")) {
    const auto& r = document["radius"];
    if (!r.is_number() || !(r.get<double>() >= 0) || !std::isfinite(r.get<double>()))
      throw InputError(where, "radius: must be a number >= 0");
    radius = r.get<double>() * units.metres_per_length();
  }
  const Eigen::Vector3d point = m.topRightCorner<3, 1>();
  return GraspObjective::object_pose(formulation, rotation, point, radius,
                                     grasp.units.metres_per_length());
}

// `object:X,Y,Z` (the origin), `object:X,Y,Z,RX,RY,RZ[@RADIUS]` (the pose, its rotation as a
// rotation vector in the grasp's angle unit) or `object:FILE.json`.
GraspObjective object_objective(const std::string& rest, const Grasp& grasp,
                                const GraspFormulation& formulation, const std::string& option,
                                const std::string& where) {
  if (rest.find(',') == std::string::npos && !rest.empty())
    return object_from_file(rest, grasp, formulation, option);
  std::string list = rest, radius_text;
  if (const auto at = rest.find('@'); at != std::string::npos) {
    list = rest.substr(0, at);
    radius_text = rest.substr(at + 1);
  }
  const auto parts = split(list, ',');
  if (parts.size() != 3 && parts.size() != 6)
    throw InputError(where,
                     "give the object origin as object:X,Y,Z or its pose as "
                     "object:X,Y,Z,RX,RY,RZ[@RADIUS] (palm frame, " +
                         grasp.units.length + ", rotation vector in " + grasp.units.angle + ")");
  if (parts.size() == 3 && !radius_text.empty())
    throw InputError(where, "@RADIUS goes with an orientation: object:X,Y,Z,RX,RY,RZ@RADIUS");
  double values[6];
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const auto x = number(parts[k]);
    if (!x) throw InputError(where, "'" + parts[k] + "' is not a number");
    values[k] = *x;
  }
  const double metres = grasp.units.metres_per_length();
  const Eigen::Vector3d point = Eigen::Vector3d(values[0], values[1], values[2]) * metres;
  if (parts.size() == 3) return GraspObjective::object(formulation, point, metres);
  double radius = contact_radius(grasp);
  if (!radius_text.empty()) {
    const auto r = number(radius_text);
    if (!r || *r < 0) throw InputError(where, "radius '" + radius_text + "' is not a number >= 0");
    radius = *r * metres;
  }
  const Eigen::Vector3d rotation_vector =
      Eigen::Vector3d(values[3], values[4], values[5]) * grasp.units.radians_per_angle();
  return GraspObjective::object_pose(formulation, rotation_from_vector(rotation_vector), point,
                                     radius, metres);
}

}  // namespace

GraspObjective parse_grasp_objective(const std::string& text, const HandModel& hand,
                                     const Grasp& grasp, const GraspFormulation& formulation,
                                     const std::string& option) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  const std::string where = option + " " + text;
  if (kind == "limits") {
    if (colon != std::string::npos) throw InputError(where, "'limits' takes no argument");
    return GraspObjective::limits(hand, formulation);
  }
  if (kind == "nearest") {
    if (rest.empty())
      throw InputError(where, "give the joint values: nearest:NAME=VALUE,... or nearest:FILE.json");
    const bool file = rest.find('=') == std::string::npos;
    const Targets targets = file ? targets_from_file(rest, hand, grasp, option)
                                 : targets_from_text(rest, grasp.units.radians_per_angle(), where);
    try {
      return GraspObjective::nearest(hand, formulation, targets);
    } catch (const std::invalid_argument& e) {
      throw InputError(where, e.what());
    }
  }
  if (kind == "object") return object_objective(rest, grasp, formulation, option, where);
  throw InputError(where, "unknown objective '" + kind +
                              "': use nearest:NAME=VALUE,..., nearest:FILE.json, limits or "
                              "object:X,Y,Z[,RX,RY,RZ[@RADIUS]] or object:FILE.json");
}

}  // namespace allgrasp
