#include "allgrasp/hand/CollisionScene.hpp"

#include <algorithm>

namespace allgrasp {

namespace {

// Joint points closer than this (metres) are one point: the link between them has no length.
constexpr double kSamePoint = 1e-9;

Solid capsule(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius) {
  Solid s;
  s.shape = Solid::Shape::kCapsule;
  s.from = from;
  s.to = to;
  s.radius = radius;
  return s;
}

}  // namespace

CollisionScene::CollisionScene(const HandModel& hand, const Grasp& grasp) : scale_(hand.reach()) {
  std::vector<std::vector<int>> links;  // per grasp finger, its links' solids in chain order
  std::vector<int> short_tips;          // per grasp finger, the tip link short of the contact
  for (std::size_t j = 0; j < grasp.contacts.size(); ++j) {
    const FingerModel& finger =
        hand.fingers[static_cast<std::size_t>(hand.find(grasp.contacts[j].finger))];
    fingers_.push_back(finger);
    links.emplace_back();
    short_tips.push_back(-1);
    // The fingertip's capsule touches the contact point: its axis ends one radius inside,
    // along the fingertip's normal, so its surface there is tangent to the object's.
    const Eigen::Vector3d tip =
        finger.tip_frame * finger.tip -
        finger.link_radius * (finger.tip_frame.linear() * finger.tip_normal);
    for (int a = 0; a < finger.joint_count(); ++a) {
      const bool last = a + 1 == finger.joint_count();
      const Eigen::Vector3d& from = finger.joints[static_cast<std::size_t>(a)].point;
      const Eigen::Vector3d& to = last ? tip : finger.joints[static_cast<std::size_t>(a + 1)].point;
      if (!last && (to - from).norm() < kSamePoint) continue;
      SceneSolid link;
      link.body = SceneSolid::Body::kLink;
      link.name = finger.joints[static_cast<std::size_t>(a)].name;
      link.finger = static_cast<int>(j);
      link.moved_by = a + 1;
      link.solid = capsule(from, to, finger.link_radius);
      links.back().push_back(static_cast<int>(solids_.size()));
      solids_.push_back(link);
      if (last) {
        // One radius short of its end, along the link (none left: not tested).
        const double length = (tip - from).norm();
        const double keep = length - finger.link_radius;
        if (keep > 0) {
          link.solid = capsule(from, from + (tip - from) * (keep / length), finger.link_radius);
          short_tips.back() = static_cast<int>(solids_.size());
          solids_.push_back(link);
        }
      }
    }
  }
  int palm = -1, object = -1;
  if (hand.palm) {
    palm = static_cast<int>(solids_.size());
    solids_.push_back({SceneSolid::Body::kPalm, "palm", -1, 0, *hand.palm});
  }
  if (grasp.object) {
    object = static_cast<int>(solids_.size());
    solids_.push_back({SceneSolid::Body::kObject, "object", -1, 0, *grasp.object});
  }
  for (std::size_t f = 0; f < links.size(); ++f) {
    const std::vector<int>& own = links[f];
    for (std::size_t a = 0; a < own.size(); ++a) {
      // Links of one finger that share no joint, unless the links between them are together
      // shorter than the two radii: then they meet around those joints by construction (a
      // short link between two joints, as at the Allegro thumb's base).
      double between = 0;
      for (std::size_t b = a + 2; b < own.size(); ++b) {
        const Solid& middle = solids_[static_cast<std::size_t>(own[b - 1])].solid;
        between += (middle.to - middle.from).norm();
        const double radii = solids_[static_cast<std::size_t>(own[a])].solid.radius +
                             solids_[static_cast<std::size_t>(own[b])].solid.radius;
        if (between >= radii) pairs_.push_back({own[a], own[b]});
      }
      for (std::size_t g = f + 1; g < links.size(); ++g)
        for (int other : links[g]) pairs_.push_back({own[a], other});
      if (palm >= 0 && a > 0) pairs_.push_back({own[a], palm});
      if (object >= 0 && a + 1 < own.size()) pairs_.push_back({own[a], object});
    }
    if (object >= 0 && short_tips[f] >= 0) pairs_.push_back({short_tips[f], object});
  }
  if (palm >= 0 && object >= 0) pairs_.push_back({palm, object});
}

}  // namespace allgrasp
