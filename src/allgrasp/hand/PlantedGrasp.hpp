// Random planted grasps for tests and benchmarks: a four-finger hand with jittered MA-I-like
// geometry, a configuration drawn inside its joint limits, and the contacts that this
// configuration realises (made by forward kinematics), so that a solution is known to exist.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp {

// A hand of four fingers (ring, middle, index, thumb) near the MA-I's proportions, in metres
// and radians; the thumb's second joint has a range wider than pi, as the MA-I thumb. A fifth
// finger ("little", beside the ring finger) when `finger_count` is 5; fewer fingers: the first.
HandModel random_ma1_like_hand(std::mt19937_64& rng, int finger_count = 4);

// The structures of real fingers, as runs of parallel joints from the palm: {1, 1, 2} (the
// Allegro thumb, LEAP fingers), {1, 3} (a paper-like finger whose phalanges leave the
// abduction axis), {1, 1, 1, 1} (the LEAP thumb), {2, 1}, {1, 1, 1, 2} (the Shadow thumb),
// {1, 2}.
const std::vector<std::vector<int>>& general_finger_structures();

// A general finger (design.md section 2) of the given runs from `base`: random axes and joint
// points (tens of millimetres apart), parallel joints of a run turning either way, random
// limits (some wider than pi), a random tip frame, contact point and normal. Never the paper's.
FingerModel random_general_finger(std::mt19937_64& rng, const std::string& name,
                                  const std::vector<int>& runs, const Eigen::Vector3d& base);

// `fingers` general fingers f0, f1, ..., finger j of structure (structure + j) modulo the
// structures' count, their bases a few centimetres apart.
HandModel random_general_hand(std::mt19937_64& rng, int fingers, int structure);

struct PlantedGrasp {
  HandModel hand;
  Grasp grasp;
  HandConfiguration configuration;  // realises the grasp; satisfies the couplings
};

// The grasp of `configuration` by the hand's first `finger_count` fingers: contact points and
// outward object normals in the object frame, from forward kinematics.
Grasp grasp_of_configuration(const HandModel& hand, const HandConfiguration& configuration,
                             int finger_count);

// A random configuration of the first `finger_count` fingers inside the joint limits (the
// coupled joints of `couplings` equal), a random object pose in front of the palm, and its grasp
// carrying `couplings`. Each joint is put exactly at one of its limits with probability
// `at_limit` (a root on the domain's boundary; 0 draws nothing more, so the streams of callers
// that do not ask stay as they were).
PlantedGrasp plant_grasp(const HandModel& hand, std::mt19937_64& rng, int finger_count,
                         const std::vector<Coupling>& couplings, double at_limit = 0);

// The hand and grasp as YAML files (design.md section 4, metres and radians), so that the
// command line can solve a planted grasp. The grasp file names the hand file by its path.
// Round-trip exact text of a double ("%.17g") and of a vector ("[x, y, z]"), so that files
// describe exactly the grasp they were made from.
std::string round_trip_text(double x);
std::string round_trip_text(const Eigen::Vector3d& v);

// The hand must have the paper's fingers only.
void write_hand_yaml(const HandModel& hand, const std::string& path);
// phi_second = phi_first on the paper's finger `finger` (joints 1..4).
Coupling paper_coupling(const std::string& finger, int first, int second);
void write_grasp_yaml(const Grasp& grasp, const std::string& hand_path, const std::string& path);

}  // namespace allgrasp
