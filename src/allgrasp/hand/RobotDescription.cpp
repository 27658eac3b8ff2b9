#include "allgrasp/hand/RobotDescription.hpp"

#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

namespace {

bool moves(JointType type) { return type != JointType::kFixed && type != JointType::kFloating; }

bool finite(const Eigen::Isometry3d& transform) { return transform.matrix().allFinite(); }

// The parent joint of every link that has one, by link name (the tree checks come first).
std::unordered_map<std::string, const DescriptionJoint*> parent_joints(
    const RobotDescription& description) {
  std::unordered_map<std::string, const DescriptionJoint*> parent_of;
  for (const DescriptionJoint& joint : description.joints) parent_of[joint.child] = &joint;
  return parent_of;
}

}  // namespace

std::string joint_type_name(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
    case JointType::kFloating:
      return "floating";
    case JointType::kPlanar:
      return "planar";
    case JointType::kBall:
      return "ball";
  }
  return "unknown";
}

std::string description_where(const RobotDescription& description, int line) {
  return line > 0 ? description.file + ":" + std::to_string(line) : description.file;
}

void check_robot_description(const RobotDescription& description) {
  auto fail = [&](const DescriptionJoint& joint, const std::string& what) {
    throw InputError(description_where(description, joint.line),
                     "joint '" + joint.name + "': " + what);
  };
  std::unordered_set<std::string> links;
  for (const std::string& link : description.links) {
    if (!links.insert(link).second)
      throw InputError(description.file, "two links named '" + link + "'");
  }
  std::unordered_map<std::string, const DescriptionJoint*> by_name, parent_of;
  for (const DescriptionJoint& joint : description.joints) {
    if (!by_name.emplace(joint.name, &joint).second) fail(joint, "two joints have this name");
    if (!links.count(joint.parent)) fail(joint, "unknown parent link '" + joint.parent + "'");
    if (!links.count(joint.child)) fail(joint, "unknown child link '" + joint.child + "'");
    if (joint.parent == joint.child) fail(joint, "its parent and child are the same link");
    auto [other, inserted] = parent_of.emplace(joint.child, &joint);
    if (!inserted)
      fail(joint, "link '" + joint.child + "' is already the child of joint '" +
                      other->second->name + "': a link has at most one parent");
    if (!finite(joint.origin)) fail(joint, "origin is not finite (NaN or infinity)");
    if (moves(joint.type)) {
      if (!joint.axis.allFinite()) fail(joint, "axis is not finite (NaN or infinity)");
      if (std::abs(joint.axis.norm() - 1) > 1e-12) fail(joint, "axis is not a unit vector");
    }
    if (std::isnan(joint.limits.lo()) || std::isnan(joint.limits.hi()) || joint.limits.is_empty())
      fail(joint, "empty limits (lower > upper, or NaN)");
    if (!std::isfinite(joint.reference)) fail(joint, "reference is not finite");
  }
  for (const DescriptionJoint& joint : description.joints) {
    if (!joint.mimic) continue;
    const Mimic& mimic = *joint.mimic;
    if (!std::isfinite(mimic.multiplier) || !std::isfinite(mimic.offset))
      fail(joint, "mimic multiplier or offset is not finite");
    if (mimic.joint.empty()) {
      if (mimic.multiplier != 0) fail(joint, "mimic names no joint but has a multiplier");
      continue;
    }
    if (!by_name.count(mimic.joint)) fail(joint, "mimics unknown joint '" + mimic.joint + "'");
    if (mimic.joint == joint.name) fail(joint, "mimics itself");
  }
  // A cycle: walking up from any link revisits a link. Each link has at most one parent, so a
  // walk is a path or ends in a loop; stamps make the whole check linear.
  std::unordered_map<std::string, int> stamp;
  int walk = 0;
  for (const std::string& start : description.links) {
    ++walk;
    std::string link = start;
    while (true) {
      auto seen = stamp.find(link);
      if (seen != stamp.end()) {
        if (seen->second == walk) {
          const DescriptionJoint& joint = *parent_of.at(link);
          fail(joint, "closes a cycle through link '" + link + "': the description is not a tree");
        }
        break;  // joined a walk already checked
      }
      stamp[link] = walk;
      auto parent = parent_of.find(link);
      if (parent == parent_of.end()) break;
      link = parent->second->parent;
    }
  }
}

DescriptionChain chain_between(const RobotDescription& description, const std::string& palm,
                               const std::string& tip_link) {
  std::unordered_set<std::string> links(description.links.begin(), description.links.end());
  if (!links.count(palm))
    throw InputError(description.file, "palm link '" + palm + "' is not in the description");
  if (!links.count(tip_link))
    throw InputError(description.file, "tip link '" + tip_link + "' is not in the description");
  if (palm == tip_link)
    throw InputError(description.file, "tip link '" + tip_link + "' is the palm itself");
  const auto parent_of = parent_joints(description);
  std::vector<const DescriptionJoint*> path;  // tip to palm
  std::unordered_set<std::string> visited;
  std::string link = tip_link;
  while (link != palm) {
    auto parent = parent_of.find(link);
    if (parent == parent_of.end() || !visited.insert(link).second)
      throw InputError(description.file, "tip link '" + tip_link + "' is not below the palm '" +
                                             palm + "' (the path up from it ends at '" + link +
                                             "')");
    path.push_back(parent->second);
    link = parent->second->parent;
  }
  DescriptionChain chain;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const DescriptionJoint& joint = **it;
    frame = frame * joint.origin;
    switch (joint.type) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute:
      case JointType::kContinuous: {
        ChainJoint chain_joint;
        chain_joint.name = joint.name;
        chain_joint.point = frame.translation();
        chain_joint.axis = (frame.linear() * joint.axis).normalized();
        chain_joint.limits = joint.limits;
        chain_joint.reference = joint.reference;
        chain_joint.mimic = joint.mimic;
        chain_joint.frame = frame;
        chain_joint.line = joint.line;
        chain.joints.push_back(chain_joint);
        break;
      }
      default:
        throw InputError(description_where(description, joint.line),
                         "joint '" + joint.name + "' is " + joint_type_name(joint.type) +
                             " and lies on the path from the palm '" + palm + "' to tip link '" +
                             tip_link + "': a finger's joints must be revolute or fixed");
    }
  }
  chain.tip_frame = frame;
  return chain;
}

}  // namespace allgrasp
