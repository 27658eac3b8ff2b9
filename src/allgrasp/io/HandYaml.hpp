// Reading hand and grasp files (YAML, design.md section 4) into HandModel and Grasp.
//
// Values in the models are in metres and radians whatever the file's `units`. Every problem
// in a file is an InputError whose `where` is "file: field path" (e.g.
// "hand.yaml: fingers[2].limits[1]") or "file:line" for YAML syntax errors.
#pragma once

#include <string>

#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp {

// Reads the hand file at `path`; InputError(path, "cannot open the file") when unreadable.
HandModel read_hand_yaml(const std::string& path);
// Parses hand YAML `text`; `file` names it in errors and is stored in HandModel::file.
HandModel parse_hand_yaml(const std::string& text, const std::string& file);

// Reads the grasp file at `path`. Grasp::hand is the `hand:` path resolved against the folder
// of the grasp file ("" when the file has no `hand:`).
Grasp read_grasp_yaml(const std::string& path);
// Parses grasp YAML `text`; `hand:` is resolved against the folder of `file`.
Grasp parse_grasp_yaml(const std::string& text, const std::string& file);

// Checks a grasp against a hand: every contact's finger is a finger of the hand, no finger
// has two contacts, every coupling of the grasp names joints of the hand on fingers used by
// the grasp. Throws InputError naming the grasp file and field.
void check_grasp_against_hand(const Grasp& grasp, const HandModel& hand);

// Gives numbered couplings ({finger, joints: [i, j]}) the names of those joints and checks that
// every named joint is a joint of the hand; InputError naming `file` and the coupling's field.
void resolve_coupling_names(std::vector<Coupling>& couplings, const HandModel& hand,
                            const std::string& file);

// A grasp file with its hand, checked against each other: the hand is `hand_file`, or the
// grasp file's `hand:` when `hand_file` is empty (InputError naming the grasp file when
// neither gives one).
struct GraspProblem {
  HandModel hand;
  Grasp grasp;
};
GraspProblem read_grasp_problem(const std::string& grasp_file, const std::string& hand_file = "");

}  // namespace allgrasp
