#include "allgrasp/io/ObjectiveText.hpp"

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

Targets targets_from_file(const std::string& path, const HandModel& hand, const Grasp& grasp,
                          const std::string& option) {
  // Errors name the option and the file: "--best nearest:q.json: ...".
  const std::string where = option + " nearest:" + path;
  std::ifstream in(path);
  if (!in) throw InputError(where, "cannot read the file");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("not JSON: ") + e.what());
  }
  if (!document.is_object()) throw InputError(where, "must be a JSON object");
  // The file's own units, else the grasp's.
  const double radians = document.contains("units") ? units_from_json(document).radians_per_angle()
                                                    : grasp.units.radians_per_angle();
  Targets targets;
  auto add = [&](const std::string& name, const nlohmann::json& value, const std::string& field) {
    if (!value.is_number()) throw InputError(where, field + ": must be a number");
    targets[name] = {value.get<double>() * radians, 1};
  };
  if (document.contains("joint_positions")) {
    const auto& positions = document["joint_positions"];
    if (!positions.is_object()) throw InputError(where, "joint_positions: must be an object");
    for (const auto& [name, value] : positions.items()) add(name, value, "joint_positions." + name);
  } else if (document.contains("joints")) {
    // {finger: [angles in chain order]}; fingers the grasp does not use are left out.
    const auto& joints = document["joints"];
    if (!joints.is_object()) throw InputError(where, "joints: must be an object");
    for (const auto& [finger, values] : joints.items()) {
      const int index = hand.find(finger);
      if (index < 0) throw InputError(where, "joints." + finger + ": no such finger");
      bool in_grasp = false;
      for (const Contact& c : grasp.contacts) in_grasp = in_grasp || c.finger == finger;
      if (!in_grasp) continue;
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
  if (kind == "object") {
    const auto parts = split(rest, ',');
    Eigen::Vector3d point;
    if (parts.size() != 3)
      throw InputError(
          where, "give the object origin as object:X,Y,Z (palm frame, " + grasp.units.length + ")");
    for (int k = 0; k < 3; ++k) {
      const auto x = number(parts[static_cast<std::size_t>(k)]);
      if (!x)
        throw InputError(where, "'" + parts[static_cast<std::size_t>(k)] + "' is not a number");
      point[k] = *x * grasp.units.metres_per_length();
    }
    return GraspObjective::object(formulation, point, grasp.units.metres_per_length());
  }
  throw InputError(where, "unknown objective '" + kind +
                              "': use nearest:NAME=VALUE,..., nearest:FILE.json, limits or "
                              "object:X,Y,Z");
}

}  // namespace allgrasp
