// The solids of a grasp for collision tests (issue 29): a capsule along each link of the grasp's
// fingers, the palm's and the object's solids when the files give them, and the pairs of them
// that must not overlap.
//
// A finger's link after joint a runs from joint a's point to the next joint's point (links of
// length zero, such as between the paper finger's abduction and first flexion joints, are left
// out); the first a + 1 joints move it. The last one ends one radius inside the fingertip
// contact point along the fingertip normal, so that the capsule's surface passes through the
// contact point tangent to the object's there. Pairs that share a joint touch by construction
// and are not tested: consecutive links of a finger (and two links of a finger whose links
// between are together shorter than their two radii), and the palm with each finger's first
// link. The fingertip touches the object: against the object its link is tested only up to
// one radius short of its end, which clears a convex object wherever the link leaves the
// contact at an angle (the same fraction of the rigid link at every configuration).
#pragma once

#include <string>
#include <vector>

#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp {

struct SceneSolid {
  enum class Body { kLink, kPalm, kObject };
  Body body = Body::kLink;
  std::string name;  // a link is named by the joint at its start; "palm", "object"
  int finger = -1;   // links: the grasp's finger (index into its contacts)
  int moved_by = 0;  // links: the finger's first `moved_by` joints move it
  // Links: a capsule at the zero configuration (palm frame); the palm in the palm frame, the
  // object in the object frame.
  Solid solid;
};

struct SolidPair {
  int first = 0, second = 0;  // indices into CollisionScene::solids
};

class CollisionScene {
 public:
  CollisionScene(const HandModel& hand, const Grasp& grasp);

  const std::vector<SceneSolid>& solids() const { return solids_; }
  const std::vector<SolidPair>& pairs() const { return pairs_; }
  // The grasp's fingers, in the order of its contacts.
  const std::vector<FingerModel>& fingers() const { return fingers_; }
  // A length for tolerances (metres): the hand's reach.
  double scale() const { return scale_; }

 private:
  std::vector<SceneSolid> solids_;
  std::vector<SolidPair> pairs_;
  std::vector<FingerModel> fingers_;
  double scale_ = 1;
};

}  // namespace allgrasp
