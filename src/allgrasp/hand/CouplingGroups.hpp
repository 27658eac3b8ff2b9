// The joints tied together by couplings (theta_b = m theta_a + o, m = +-1): each joint of a
// grasp's fingers as a map of the lowest-numbered joint of its group, by union-find over
// (finger, joint). The formulation and the local solver share it.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp {

// theta_joint = ratio * theta_root + offset: how the couplings tie each joint of the grasp's
// fingers to the lowest-numbered joint of its group (union-find over (finger, joint)).
struct JointTie {
  int root_finger = -1, root_joint = -1;
  double ratio = 1, offset = 0;
  bool identity() const { return ratio == 1 && offset == 0; }
};

class CouplingGroups {
 public:
  explicit CouplingGroups(const std::vector<int>& joint_counts) {
    for (std::size_t f = 0; f < joint_counts.size(); ++f) {
      ties_.emplace_back();
      for (int j = 0; j < joint_counts[f]; ++j)
        ties_.back().push_back({static_cast<int>(f), j, 1.0, 0.0});
    }
  }
  // The joint's root and its map, composed along the path.
  JointTie find(int finger, int joint) const {
    JointTie t = ties_[finger][joint];
    while (t.root_finger != finger || t.root_joint != joint) {
      finger = t.root_finger;
      joint = t.root_joint;
      const JointTie& up = ties_[finger][joint];
      t = {up.root_finger, up.root_joint, t.ratio * up.ratio, t.ratio * up.offset + t.offset};
    }
    return t;
  }
  // theta_b = ratio theta_a + offset, ratio +-1. False when a and b are tied already (the
  // coupling then adds nothing when it agrees and contradicts the others when it does not).
  bool join(int fa, int ja, int fb, int jb, double ratio, double offset, bool& consistent) {
    const JointTie a = find(fa, ja), b = find(fb, jb);
    if (a.root_finger == b.root_finger && a.root_joint == b.root_joint) {
      // theta_b = b.ratio r + b.offset must equal ratio (a.ratio r + a.offset) + offset.
      consistent = b.ratio == ratio * a.ratio &&
                   std::abs(std::remainder(b.offset - ratio * a.offset - offset, 2 * M_PI)) < 1e-12;
      return false;
    }
    consistent = true;
    // theta_rb = b.ratio (theta_b - b.offset) (b.ratio = +-1), theta_b in terms of root a.
    const double m = b.ratio * ratio * a.ratio;
    const double o = b.ratio * (ratio * a.offset + offset - b.offset);
    const bool a_first =
        std::pair(a.root_finger, a.root_joint) < std::pair(b.root_finger, b.root_joint);
    if (a_first) {
      ties_[b.root_finger][b.root_joint] = {a.root_finger, a.root_joint, m, o};
    } else {
      // theta_ra = m (theta_rb - o)
      ties_[a.root_finger][a.root_joint] = {b.root_finger, b.root_joint, m, -m * o};
    }
    return true;
  }

 private:
  std::vector<std::vector<JointTie>> ties_;
};

// The groups of the couplings among the joints of the grasp's fingers, in contact order (the
// hand's, then the grasp's; a coupling naming a finger without a contact ties nothing).
// `independent` counts the couplings that tied two groups. Throws InputError when a coupling
// contradicts the others.
CouplingGroups grasp_coupling_groups(const HandModel& hand, const Grasp& grasp, int& independent);

}  // namespace allgrasp
