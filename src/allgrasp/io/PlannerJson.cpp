#include "allgrasp/io/PlannerJson.hpp"

#include <cmath>

#include "allgrasp/io/GraspJson.hpp"

namespace allgrasp {

nlohmann::json best_json(const HandModel& hand, const Grasp& grasp, const GraspFormulation& f,
                         const GraspObjective& objective, const std::string& text,
                         const BestConfiguration& best, double tolerance) {
  nlohmann::json j;
  if (best.found) j = configuration_json(hand, grasp, f, best.point);
  j["objective"] = text;
  j["sense"] = objective.maximised() ? "maximise" : "minimise";
  switch (objective.kind()) {
    case GraspObjective::Kind::kNearest:
      j["unit"] = "rad^2";
      break;
    case GraspObjective::Kind::kLimits:
      j["unit"] = "fraction of the joint's range";
      break;
    case GraspObjective::Kind::kObject:
      j["unit"] = grasp.units.length;
      break;
  }
  j["tolerance"] = tolerance;
  j["found"] = best.found;
  j["complete"] = best.complete;
  j["certified"] = best.certified;
  if (std::isfinite(best.bound)) j["bound"] = objective.reported(best.bound);
  if (best.found) {
    j["value"] = objective.reported(best.value);
    if (std::isfinite(best.bound)) j["gap"] = best.value - best.bound;
    j["residual"]["equations"] = best.residual;
  }
  j["boxes_processed"] = best.boxes_processed;
  j["rounds"] = best.rounds;
  return j;
}

nlohmann::json samples_json(const HandModel& hand, const Grasp& grasp, const GraspFormulation& f,
                            const std::vector<SampledConfiguration>& samples,
                            const std::vector<int>& component_of) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : samples) {
    nlohmann::json j = configuration_json(hand, grasp, f, s.point);
    j["solution"] = s.solution;
    j["component"] = static_cast<std::size_t>(s.solution) < component_of.size()
                         ? component_of[static_cast<std::size_t>(s.solution)]
                         : s.solution;
    j["residual"]["equations"] = s.residual;
    out.push_back(j);
  }
  return out;
}

}  // namespace allgrasp
