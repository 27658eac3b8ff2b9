#include "allgrasp/hand/CouplingGroups.hpp"

#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

CouplingGroups grasp_coupling_groups(const HandModel& hand, const Grasp& grasp, int& independent) {
  std::vector<int> grasp_finger(hand.fingers.size(), -1), joint_counts;
  for (std::size_t j = 0; j < grasp.contacts.size(); ++j) {
    const int finger = hand.find(grasp.contacts[j].finger);
    grasp_finger[static_cast<std::size_t>(finger)] = static_cast<int>(j);
    joint_counts.push_back(hand.fingers[static_cast<std::size_t>(finger)].joint_count());
  }
  CouplingGroups groups(joint_counts);
  std::vector<Coupling> couplings = hand.couplings;
  couplings.insert(couplings.end(), grasp.couplings.begin(), grasp.couplings.end());
  independent = 0;
  for (const Coupling& k : couplings) {
    // A coupling numbered within a finger (as read, before its names are given) by position.
    JointIndex a = hand.find_joint(k.first), b = hand.find_joint(k.second);
    if (!k.finger.empty()) {
      const int finger = hand.find(k.finger);
      a = {finger, k.first_joint - 1};
      b = {finger, k.second_joint - 1};
    }
    if (!a.found() || !b.found()) continue;
    const int fa = grasp_finger[static_cast<std::size_t>(a.finger)],
              fb = grasp_finger[static_cast<std::size_t>(b.finger)];
    if (fa < 0 || fb < 0) continue;
    bool consistent = true;
    if (groups.join(fa, a.joint, fb, b.joint, k.ratio, k.offset, consistent)) ++independent;
    if (!consistent)
      throw InputError(grasp.file.empty() ? hand.file : grasp.file,
                       "coupling " + k.first + " -> " + k.second +
                           " contradicts the other couplings of these joints");
  }
  return groups;
}

}  // namespace allgrasp
