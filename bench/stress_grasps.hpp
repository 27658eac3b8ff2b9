// The planted-grasp part of bench/stress: random hands, a planted configuration (plant_grasp),
// the grasp search, and its checks. Apart from stress.cpp so that a change of the hand model
// touches only this file.
#pragma once

#include <vector>

#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

// Whether the first point.size() variables of `box` hold `point`, each bound widened by
// `relative_slack` (1 + |x_i|) (a grasp's plant is computed in floating point); shared with
// the system checks of stress.cpp.
bool holds_point(const Box& box, const std::vector<double>& point, double relative_slack = 0);

struct GraspStressCounts {
  long tried = 0, complete = 0, stopped = 0, lost = 0;
  long certified = 0, certified_not_grasp = 0, duplicates = 0;
  long not_isolated = 0;  // general hands whose couplings left a set of positive dimension
  long at_limits = 0;     // plants with a joint exactly at one of its limits
  double seconds = 0;
};

// Two-finger grasps of the paper's fingers on jittered MA-I-like hands (random_ma1_like_hand),
// the flexions coupled, searched whole. In both kinds, every third plant puts each joint at one
// of its limits with probability 1/2 (a configuration on the domain's boundary).
GraspStressCounts stress_grasps(long count, unsigned long seed, bool verbose);

// Two- and three-finger grasps of general fingers (random_general_hand, every structure of
// general_finger_structures), coupled until isolated, searched over the object poses within a
// box of 0.02 (in the formulation's pose variables) placed at random around the plant: a whole
// search of these hands takes minutes to hours (docs/reliability.md).
GraspStressCounts stress_general_grasps(long count, unsigned long seed, bool verbose);

}  // namespace allgrasp
