// The answers for a planner in the JSON result of `allgrasp grasp` (docs/formats.md, "Best
// configuration and samples"): "best" from --best, "samples" from --samples.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "allgrasp/hand/BestConfiguration.hpp"
#include "allgrasp/hand/SampleConfigurations.hpp"

namespace allgrasp {

// {"objective" (as given), "sense" (minimise or maximise), "unit", "tolerance", "found",
// "complete", "certified", "bound" (proven: a lower bound of a minimised objective over every
// configuration, an upper bound of a maximised one; absent where no box was left), and where
// found "value", "gap" and the configuration as configuration_json gives it, its "residual"
// with "equations" (the largest |equation|), "boxes_processed", "rounds"}.
nlohmann::json best_json(const HandModel& hand, const Grasp& grasp,
                         const GraspFormulation& formulation, const GraspObjective& objective,
                         const std::string& text, const BestConfiguration& best, double tolerance);

// One entry per sample as configuration_json gives it, with "component" (of the solution box
// it came from, from component_of), "solution" (that box's index) and "residual"."equations".
nlohmann::json samples_json(const HandModel& hand, const Grasp& grasp,
                            const GraspFormulation& formulation,
                            const std::vector<SampledConfiguration>& samples,
                            const std::vector<int>& component_of);

}  // namespace allgrasp
