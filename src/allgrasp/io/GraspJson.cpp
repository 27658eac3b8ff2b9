#include "allgrasp/io/GraspJson.hpp"

namespace allgrasp {

namespace {

nlohmann::json matrix_json(const Eigen::Matrix4d& m, double length_unit) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 4; ++j) row.push_back(j == 3 && i < 3 ? m(i, j) / length_unit : m(i, j));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

nlohmann::json grasp_json(const HandModel& hand, const Grasp& grasp, const GraspFormulation& f,
                          const SolveResult& result, const nlohmann::json& solve_json) {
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
    j["component"] = static_cast<int>(k);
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
  out["stats"] = solve_json["stats"];
  if (solve_json.contains("open_boxes")) out["open_boxes"] = solve_json["open_boxes"];
  return out;
}

}  // namespace allgrasp
