#include "allgrasp/io/GraspOfConfiguration.hpp"

#include <cmath>
#include <cstdio>

#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/io/ConfigurationJson.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

std::string grasp_of_configuration_yaml(const HandModel& hand, const std::string& hand_path,
                                        const nlohmann::json& c, const std::string& file) {
  auto fail = [&](const std::string& field, const std::string& what) -> void {
    throw InputError(file + ": " + field, what);
  };
  if (!c.is_object()) throw InputError(file, "expected a JSON object");
  const Units units = units_from_json(c, file, hand.units);
  const double metres = units.metres_per_length(), radians = units.radians_per_angle();
  if (!c.contains("joint_positions") || !c["joint_positions"].is_object())
    fail("joint_positions", "missing: expected {joint name: angle}");
  const auto& positions = c["joint_positions"];
  for (const auto& [name, value] : positions.items()) {
    if (!hand.find_joint(name).found())
      fail("joint_positions." + name, "no joint named '" + name + "' in hand '" + hand.name + "'");
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      fail("joint_positions." + name, "expected a finite number");
  }
  if (!c.contains("object_pose")) fail("object_pose", "missing: expected a 4x4 matrix (rows)");
  const Eigen::Matrix4d pose = pose_from_json(c["object_pose"], metres, file);
  const Eigen::Matrix3d rotation = pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d origin = pose.topRightCorner<3, 1>();

  std::string text =
      "# Contacts made by forward kinematics from a known configuration (allgrasp "
      "plant).\nhand: \"" +
      hand_path + "\"\nunits: {length: " + units.length + ", angle: " + units.angle +
      "}\ncontacts:\n";
  int fingers = 0;
  for (const FingerModel& f : hand.fingers) {
    std::vector<double> theta;
    for (const FingerJoint& j : f.joints)
      if (positions.contains(j.name)) theta.push_back(positions[j.name].get<double>() * radians);
    if (theta.empty()) continue;
    if (theta.size() != f.joints.size())
      fail("joint_positions", "finger '" + f.name + "' has some of its joints only");
    const FingertipContact tip = finger_contact(f, theta);
    const Eigen::Vector3d point = rotation.transpose() * (tip.point - origin) / metres;
    const Eigen::Vector3d normal = -(rotation.transpose() * tip.normal).normalized();
    text += "  - {finger: " + f.name + ", point: " + round_trip_text(point) +
            ", normal: " + round_trip_text(normal) + "}\n";
    ++fingers;
  }
  if (fingers == 0) fail("joint_positions", "no finger has its joints given");
  if (c.contains("couplings")) {
    const auto& list = c["couplings"];
    if (!list.is_array()) fail("couplings", "expected a list of [joint a, joint b]");
    if (!list.empty()) text += "couplings:\n";
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto& pair = list[k];
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
        fail("couplings[" + std::to_string(k) + "]", "expected [joint a, joint b]");
      text += "  - {joints: [\"" + pair[0].get<std::string>() + "\", \"" +
              pair[1].get<std::string>() + "\"]}\n";
    }
  }
  return text;
}

}  // namespace allgrasp
