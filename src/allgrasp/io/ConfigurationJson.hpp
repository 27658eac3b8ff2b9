// Hand configurations written as JSON: joint angles per finger name and a 4x4 object pose, in
// the units the JSON names (the planted configurations of ../shared/data/ma1, and the
// solutions `allgrasp grasp` writes).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "allgrasp/hand/GraspFormulation.hpp"

namespace allgrasp {

// `joints` maps finger names to their angles, `pose` is T_ho (rows, checked as by
// pose_from_json); the angles are multiplied by `units.radians_per_angle()` and the translation
// by `units.metres_per_length()`. The fingers are taken in the order of the grasp's contacts.
// Errors name `where`; a missing finger or a non-number angle is a JSON exception.
HandConfiguration configuration_from_json(const nlohmann::json& joints, const nlohmann::json& pose,
                                          const Grasp& grasp, const Units& units,
                                          const std::string& where);

// The units of a JSON document's "units" object ({length: m|mm, angle: rad|deg}), a field
// or the whole object taken from `defaults` where absent. Errors name `where` and the field.
Units units_from_json(const nlohmann::json& document, const std::string& where,
                      const Units& defaults = {});

// An object pose T_ho from its JSON rows: 4 rows of 4 finite numbers, the rotation orthonormal
// and right-handed to 1e-6, the last row 0 0 0 1; the translation times `metres`. Errors name
// `where` and the field (object_pose[r][k]).
Eigen::Matrix4d pose_from_json(const nlohmann::json& pose, double metres, const std::string& where);

// A file with "joints", "object_pose" and optional "units" (a planted configuration); an
// InputError naming the file when it is not such a file.
HandConfiguration read_configuration_file(const std::string& path, const Grasp& grasp);

}  // namespace allgrasp
