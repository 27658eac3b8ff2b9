#include "allgrasp/io/UrdfReader.hpp"

#include <cmath>
#include <mutex>
#include <unordered_map>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "allgrasp/io/RobotDescriptionFile.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

namespace {

// urdfdom reports through console_bridge and returns null: collect its messages while parsing.
// console_bridge's handler is process-wide, hence the mutex.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!messages.empty()) messages += "; ";
    messages += text;
  }
  std::string messages;
};

std::mutex console_mutex;

class HandlerGuard {
 public:
  explicit HandlerGuard(console_bridge::OutputHandler* handler)
      : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(handler);
  }
  ~HandlerGuard() { console_bridge::useOutputHandler(previous_); }
  HandlerGuard(const HandlerGuard&) = delete;
  HandlerGuard& operator=(const HandlerGuard&) = delete;

 private:
  console_bridge::OutputHandler* previous_;
};

// The tree's names and lines straight from the XML, before urdfdom (which gives no lines).
struct Skeleton {
  RobotDescription description;
  std::unordered_map<std::string, int> link_lines;
};

std::string where(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

const char* link_attribute(const tinyxml2::XMLElement* joint, const char* child) {
  const tinyxml2::XMLElement* element = joint->FirstChildElement(child);
  return element ? element->Attribute("link") : nullptr;
}

Skeleton read_skeleton(const tinyxml2::XMLElement* robot, const std::string& file) {
  Skeleton skeleton;
  skeleton.description.file = file;
  for (const tinyxml2::XMLElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (!name || !*name) throw InputError(where(file, link->GetLineNum()), "<link> without a name");
    if (!skeleton.link_lines.emplace(name, link->GetLineNum()).second)
      throw InputError(where(file, link->GetLineNum()),
                       std::string("link '") + name + "': two links have this name");
    skeleton.description.links.push_back(name);
  }
  for (const tinyxml2::XMLElement* element = robot->FirstChildElement("joint"); element;
       element = element->NextSiblingElement("joint")) {
    const char* name = element->Attribute("name");
    const int line = element->GetLineNum();
    if (!name || !*name) throw InputError(where(file, line), "<joint> without a name");
    DescriptionJoint joint;
    joint.name = name;
    joint.line = line;
    const char* parent = link_attribute(element, "parent");
    const char* child = link_attribute(element, "child");
    if (!parent || !child)
      throw InputError(where(file, line), "joint '" + joint.name + "': no <" +
                                              (parent ? "child" : "parent") + " link=...>");
    joint.parent = parent;
    joint.child = child;
    skeleton.description.joints.push_back(joint);
  }
  check_robot_description(skeleton.description);
  return skeleton;
}

// urdfdom's messages name elements as "[name]": the first joint or link so named gives a line.
int line_in_message(const std::string& message, const Skeleton& skeleton) {
  for (size_t open = message.find('['); open != std::string::npos;
       open = message.find('[', open + 1)) {
    const size_t close = message.find(']', open);
    if (close == std::string::npos) break;
    const std::string name = message.substr(open + 1, close - open - 1);
    for (const DescriptionJoint& joint : skeleton.description.joints)
      if (joint.name == name) return joint.line;
    auto link = skeleton.link_lines.find(name);
    if (link != skeleton.link_lines.end()) return link->second;
  }
  return 0;
}

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, const std::string& file,
                                                 const Skeleton& skeleton) {
  std::lock_guard<std::mutex> lock(console_mutex);
  CollectingHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    HandlerGuard guard(&handler);
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      handler.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, "", 0);
      model.reset();
    }
  }
  if (!model) {
    const std::string message =
        handler.messages.empty() ? "urdfdom refused the file" : handler.messages;
    throw InputError(where(file, line_in_message(message, skeleton)), "URDF: " + message);
  }
  return model;
}

JointType joint_type(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    case urdf::Joint::FLOATING:
      return JointType::kFloating;
    case urdf::Joint::PLANAR:
      return JointType::kPlanar;
    case urdf::Joint::FIXED:
      return JointType::kFixed;
    default:
      throw std::invalid_argument("unknown URDF joint type");
  }
}

void fill_joint(DescriptionJoint& joint, const urdf::Joint& source, const std::string& file) {
  auto fail = [&](const std::string& what) {
    throw InputError(where(file, joint.line), "joint '" + joint.name + "': " + what);
  };
  if (source.type == urdf::Joint::UNKNOWN) fail("unknown joint type");
  joint.type = joint_type(source.type);
  const urdf::Pose& pose = source.parent_to_joint_origin_transform;
  const Eigen::Vector3d position(pose.position.x, pose.position.y, pose.position.z);
  Eigen::Quaterniond rotation(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  if (!position.allFinite() || !rotation.coeffs().allFinite() || rotation.norm() == 0)
    fail("<origin> is not finite");
  joint.origin = Eigen::Translation3d(position) * rotation.normalized();
  if (joint.type != JointType::kFixed && joint.type != JointType::kFloating) {
    const Eigen::Vector3d axis(source.axis.x, source.axis.y, source.axis.z);
    if (!axis.allFinite()) fail("<axis> is not finite");
    if (axis.norm() == 0) fail("zero <axis> (give a non-zero xyz)");
    joint.axis = axis.normalized();
  }
  if ((joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) &&
      source.limits) {
    const double lower = source.limits->lower, upper = source.limits->upper;
    if (std::isnan(lower) || std::isnan(upper)) fail("<limit> lower or upper is NaN");
    if (lower > upper)
      fail("<limit> lower " + std::to_string(lower) + " > upper " + std::to_string(upper));
    joint.limits = Interval(lower, upper);
  }
  if (source.mimic && !source.mimic->joint_name.empty())
    joint.mimic = Mimic{source.mimic->joint_name, source.mimic->multiplier, source.mimic->offset};
}

}  // namespace

RobotDescription parse_urdf(const std::string& text, const std::string& file) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(where(file, document.ErrorLineNum()),
                     std::string("malformed XML: ") + document.ErrorStr());
  const tinyxml2::XMLElement* robot = document.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    throw InputError(file, std::string("a URDF file's root element is <robot>, not <") +
                               (robot ? robot->Name() : "") + ">");
  Skeleton skeleton = read_skeleton(robot, file);
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(text, file, skeleton);
  RobotDescription description = std::move(skeleton.description);
  description.name = model->getName();
  for (DescriptionJoint& joint : description.joints) {
    const urdf::JointConstSharedPtr source = model->getJoint(joint.name);
    if (!source)
      throw InputError(where(file, joint.line), "joint '" + joint.name + "': urdfdom lost it");
    fill_joint(joint, *source, file);
  }
  check_robot_description(description);
  return description;
}

RobotDescription read_urdf(const std::string& path) {
  return parse_urdf(read_description_text(path), path);
}

}  // namespace allgrasp
