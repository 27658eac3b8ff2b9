#include "allgrasp/io/ConfigurationJson.hpp"

#include <fstream>

namespace allgrasp {

HandConfiguration configuration_from_json(const nlohmann::json& joints, const nlohmann::json& pose,
                                          const Grasp& grasp, const Units& units) {
  const double radians = units.radians_per_angle(), metres = units.metres_per_length();
  HandConfiguration c;
  for (const Contact& contact : grasp.contacts) {
    std::vector<double> phi;
    for (const auto& angle : joints.at(contact.finger))
      phi.push_back(angle.get<double>() * radians);
    c.joints.push_back(phi);
  }
  for (int row = 0; row < 3; ++row)
    for (int k = 0; k < 4; ++k)
      c.object_pose(row, k) = pose[row][k].get<double>() * (k == 3 ? metres : 1.0);
  return c;
}

Units units_from_json(const nlohmann::json& document) {
  Units u;
  if (document.contains("units")) {
    u.length = document["units"].value("length", "m");
    u.angle = document["units"].value("angle", "rad");
  }
  return u;
}

HandConfiguration read_configuration_file(const std::string& path, const Grasp& grasp) {
  const auto document = nlohmann::json::parse(std::ifstream(path));
  return configuration_from_json(document["joints"], document["object_pose"], grasp,
                                 units_from_json(document));
}

}  // namespace allgrasp
