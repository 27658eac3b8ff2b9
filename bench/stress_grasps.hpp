// The planted-grasp part of bench/stress: random jittered hands (random_ma1_like_hand), a
// planted configuration (plant_grasp), the complete grasp search, and its checks. Apart from
// stress.cpp so that a change of the hand model touches only this file.
#pragma once

namespace allgrasp {

struct GraspStressCounts {
  long tried = 0, complete = 0, stopped = 0, lost = 0;
  long certified = 0, certified_not_grasp = 0, duplicates = 0;
  double seconds = 0;
};

GraspStressCounts stress_grasps(long count, unsigned long seed, bool verbose);

}  // namespace allgrasp
