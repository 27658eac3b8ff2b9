#include "allgrasp/io/ConfigurationJson.hpp"

#include <cmath>
#include <fstream>

#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

HandConfiguration configuration_from_json(const nlohmann::json& joints, const nlohmann::json& pose,
                                          const Grasp& grasp, const Units& units,
                                          const std::string& where) {
  const double radians = units.radians_per_angle();
  HandConfiguration c;
  for (const Contact& contact : grasp.contacts) {
    std::vector<double> phi;
    for (const auto& angle : joints.at(contact.finger))
      phi.push_back(angle.get<double>() * radians);
    c.joints.push_back(phi);
  }
  c.object_pose = pose_from_json(pose, units.metres_per_length(), where);
  return c;
}

Units units_from_json(const nlohmann::json& document, const std::string& where,
                      const Units& defaults) {
  Units u = defaults;
  if (!document.is_object() || !document.contains("units")) return u;
  const auto& units = document["units"];
  if (!units.is_object()) throw InputError(where, "units: must be {length, angle}");
  for (const auto& [field, value] : units.items()) {
    if (field != "length" && field != "angle")
      throw InputError(where, "units." + field + ": unknown (length or angle)");
    if (!value.is_string()) throw InputError(where, "units." + field + ": must be a string");
  }
  u.length = units.value("length", u.length);
  u.angle = units.value("angle", u.angle);
  if (u.length != "m" && u.length != "mm") throw InputError(where, "units.length: m or mm");
  if (u.angle != "rad" && u.angle != "deg") throw InputError(where, "units.angle: rad or deg");
  return u;
}

Eigen::Matrix4d pose_from_json(const nlohmann::json& pose, double metres,
                               const std::string& where) {
  if (!pose.is_array() || pose.size() != 4)
    throw InputError(where, "object_pose: must be a 4x4 matrix, 4 rows of 4 numbers");
  Eigen::Matrix4d m;
  for (std::size_t r = 0; r < 4; ++r) {
    const std::string row = "object_pose[" + std::to_string(r) + "]";
    if (!pose[r].is_array() || pose[r].size() != 4)
      throw InputError(where, row + ": must be a row of 4 numbers");
    for (std::size_t k = 0; k < 4; ++k) {
      if (!pose[r][k].is_number() || !std::isfinite(pose[r][k].get<double>()))
        throw InputError(where, row + "[" + std::to_string(k) + "]: must be a finite number");
      m(static_cast<long>(r), static_cast<long>(k)) = pose[r][k].get<double>();
    }
  }
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  if ((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() >
          1e-6 ||
      rotation.determinant() < 0)
    throw InputError(where,
                     "object_pose: its rotation is not orthonormal and right-handed (to 1e-6)");
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-12)
    throw InputError(where, "object_pose: its last row must be 0 0 0 1");
  m.topRightCorner<3, 1>() *= metres;
  return m;
}

HandConfiguration read_configuration_file(const std::string& path, const Grasp& grasp) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read the file");
  try {
    const auto document = nlohmann::json::parse(in);
    const Units units = units_from_json(document, path);
    return configuration_from_json(document.at("joints"), document.at("object_pose"), grasp, units,
                                   path);
  } catch (const nlohmann::json::exception& e) {
    // Not JSON, or a field missing or of another type.
    throw InputError(path, std::string("not a configuration file: ") + e.what());
  }
}

}  // namespace allgrasp
