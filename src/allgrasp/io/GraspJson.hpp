// The JSON result of `allgrasp grasp` (design.md section 4).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "allgrasp/hand/CollisionScene.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/SolutionPath.hpp"

namespace allgrasp {

// {"status", "dimension", "units", "solutions": [{"box", "certified", "component", "joints":
// {finger: [phi_1..phi_4] in the grasp file's angle unit}, "object_pose" (T_ho, file length
// unit), "wrist_pose" (T_wh, when the grasp gives T_wo), "residual": {"distance",
// "normal_angle"}}], "components", "stats"}, and what a viewer needs to draw it: "hand" (the
// fingers' geometry and limits) and "contacts" (object frame), in the file's units.
//
// With an analysis, "components" lists each component's "kind", "boxes", "local_dimension",
// "matches_dimension" (local dimension = expected) and "extent": {"joints": {finger: [[lo, hi]
// per joint]}, "object_origin": [[lo, hi] per axis]} over its boxes, in the grasp file's units
// (joints within their limits); a traced curve adds "path": [{"joints",
// "object_pose", "arc_length", "at_limit": [{"finger", "joint" (1..4), "side": lower|upper}],
// "within_limits"}], "closed", "branch_points" (indices into the path), "pieces" ([first, last]
// index pairs: the runs of points within every limit, the stretches a hand can follow; a
// closed path's single piece [0, last] wraps around), "sections" (the solution boxes in the
// walk's order, one list per cross-section of the cover), "length" and "largest_residual". A
// joint is at a limit when within `limit_tolerance` radians of it, or past it.
// "within_limits" is false for a point past any bound of the formulation by more than 1e-9: a
// joint limit (the others, such as the fingertips' distances, hold wherever the equations do).
//
// With a collision scene (`grasp --collisions`, issue 29), each solution adds "collision" (free,
// colliding or unknown at its configuration, CollisionQuery), "closest_pair" (the two solids'
// names, or null), "clearance" (their signed distance, file length unit, or null) and
// "box_collision" (the rigorous verdict over its whole box, BoxCollision); each path point the
// first three; each traced curve "collision_free_pieces" ([first, last] runs of points within
// every limit and free); "hand" each finger's "link_radius" and the "palm_shape", and the result
// the "object" solid, for the viewer. Without one the result is as before, byte for byte.
nlohmann::json grasp_json(const HandModel& hand, const Grasp& grasp,
                          const GraspFormulation& formulation, const SolveResult& result,
                          const nlohmann::json& solve_json, const SolutionAnalysis& analysis = {},
                          double limit_tolerance = 1e-3,
                          const CollisionScene* collisions = nullptr);

// The traced paths of a grasp result as CSV (one row per path point: component, point, arc
// length, each finger's joints in the file's angle unit, the object origin, the joints at a
// limit), for plotting.
std::string path_csv(const nlohmann::json& grasp_result);

}  // namespace allgrasp
