// The JSON result of `allgrasp solve` (design.md section 4).
#pragma once

#include <nlohmann/json.hpp>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/SolutionPath.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// {"status", "variables", "solutions": [{"box": {name: [lo, hi]}, "angles": {t: [lo, hi]},
//  "certified"}], "open_boxes", "stats"}; bounds are written so that they enclose the box
// (each bound is the box's own double, written so that it reads back exactly).
nlohmann::json solution_json(const PolynomialSystem& system, const SolveResult& result);

// Adds "components": [{"kind": point|curve|surface, "boxes": [solution indices],
// "local_dimension"}] to a result and "component" (its index) to each solution.
void add_components(nlohmann::json& result, const SolutionAnalysis& analysis);

}  // namespace allgrasp
