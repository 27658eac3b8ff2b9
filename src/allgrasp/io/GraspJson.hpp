// The JSON result of `allgrasp grasp` (design.md section 4).
#pragma once

#include <nlohmann/json.hpp>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"

namespace allgrasp {

// {"status", "dimension", "solutions": [{"box", "certified", "component", "joints": {finger:
// [phi_1..phi_4] in the grasp file's angle unit}, "object_pose" (T_ho, file length unit),
// "wrist_pose" (T_wh, when the grasp gives T_wo), "residual": {"distance", "normal_angle"}}],
// "components", "stats"}.
nlohmann::json grasp_json(const HandModel& hand, const Grasp& grasp,
                          const GraspFormulation& formulation, const SolveResult& result,
                          const nlohmann::json& solve_json);

}  // namespace allgrasp
