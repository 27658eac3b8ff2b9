// What `allgrasp hand` prints: a hand as it was read (fingers, their joints in chain order with
// limits, couplings, and which fingers are the paper's), so that a user can check a description
// before a long search.
#pragma once

#include <string>

#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp {

// Lengths and angles in the hand file's units.
std::string hand_summary(const HandModel& hand);

}  // namespace allgrasp
