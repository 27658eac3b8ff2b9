#include "allgrasp/io/MjcfReader.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include <tinyxml2.h>

#include "allgrasp/io/RobotDescriptionFile.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

namespace {

namespace xml = tinyxml2;

// <compiler> settings that change what the numbers mean (MuJoCo's defaults).
struct Compiler {
  double angle_scale = std::numbers::pi / 180;  // angle="degree"
  std::string eulerseq = "xyz";
  bool autolimits = true;
};

// A <default> class: the attributes it sets per element kind ("joint", "equality"), and the
// class it inherits the rest from.
struct DefaultClass {
  std::string name;
  const DefaultClass* parent = nullptr;
  std::map<std::string, std::map<std::string, std::string>> elements;
};

std::string element_label(const xml::XMLElement* element) {
  const char* name = element->Attribute("name");
  return name ? std::string(element->Name()) + " '" + name + "'"
              : "<" + std::string(element->Name()) + ">";
}

class MjcfReader {
 public:
  explicit MjcfReader(const std::string& file) { description_.file = file; }

  RobotDescription read(const xml::XMLElement* root) {
    const char* model = root->Attribute("model");
    description_.name = model ? model : "";
    for (const xml::XMLElement* child = root->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      if (tag == "compiler") read_compiler(child);
      if (tag == "include") fail(child, "<include> is not supported: give one self-contained file");
    }
    for (const xml::XMLElement* child = root->FirstChildElement("default"); child;
         child = child->NextSiblingElement("default")) {
      if (root_class_) fail(child, "a second top-level <default>");
      root_class_ = read_default(child, nullptr);
    }
    if (!root_class_) root_class_ = add_class("main", nullptr, root);
    description_.links.push_back("world");
    for (const xml::XMLElement* world = root->FirstChildElement("worldbody"); world;
         world = world->NextSiblingElement("worldbody"))
      read_children(world, "world", Eigen::Isometry3d::Identity(), nullptr);
    for (const xml::XMLElement* equality = root->FirstChildElement("equality"); equality;
         equality = equality->NextSiblingElement("equality"))
      for (const xml::XMLElement* joint = equality->FirstChildElement("joint"); joint;
           joint = joint->NextSiblingElement("joint"))
        read_joint_equality(joint);
    check_robot_description(description_);
    return std::move(description_);
  }

 private:
  [[noreturn]] void fail(const xml::XMLElement* element, const std::string& what) const {
    throw InputError(description_where(description_, element->GetLineNum()),
                     element_label(element) + ": " + what);
  }

  // `count` finite numbers from `text` (the value of `attribute` on `element`).
  std::vector<double> numbers(const xml::XMLElement* element, const char* attribute,
                              const std::string& text, size_t count) const {
    std::vector<double> values;
    const char* at = text.data();
    const char* end = text.data() + text.size();
    while (true) {
      while (at < end && std::isspace(static_cast<unsigned char>(*at))) ++at;
      if (at == end) break;
      double value = 0;
      auto [next, error] = std::from_chars(at, end, value);
      if (error != std::errc() || (next < end && !std::isspace(static_cast<unsigned char>(*next))))
        fail(element, std::string(attribute) + "=\"" + text + "\" is not a list of numbers");
      if (!std::isfinite(value))
        fail(element, std::string(attribute) + "=\"" + text + "\" has a NaN or infinite number");
      values.push_back(value);
      at = next;
    }
    if (values.size() != count)
      fail(element, std::string(attribute) + "=\"" + text + "\" needs " + std::to_string(count) +
                        " numbers, not " + std::to_string(values.size()));
    return values;
  }

  std::optional<std::vector<double>> optional_numbers(const xml::XMLElement* element,
                                                      const char* attribute, size_t count) const {
    const char* text = element->Attribute(attribute);
    if (!text) return std::nullopt;
    return numbers(element, attribute, text, count);
  }

  void read_compiler(const xml::XMLElement* compiler) {
    if (const char* angle = compiler->Attribute("angle")) {
      const std::string value = angle;
      if (value == "degree")
        compiler_.angle_scale = std::numbers::pi / 180;
      else if (value == "radian")
        compiler_.angle_scale = 1;
      else
        fail(compiler, "angle=\"" + value + "\" is neither degree nor radian");
    }
    if (const char* sequence = compiler->Attribute("eulerseq")) {
      const std::string value = sequence;
      if (value.size() != 3 || value.find_first_not_of("xyzXYZ") != std::string::npos)
        fail(compiler, "eulerseq=\"" + value + "\" is not three of x, y, z, X, Y, Z");
      compiler_.eulerseq = value;
    }
    if (const char* autolimits = compiler->Attribute("autolimits"))
      compiler_.autolimits = boolean(compiler, "autolimits", autolimits);
  }

  bool boolean(const xml::XMLElement* element, const char* attribute,
               const std::string& value) const {
    if (value == "true") return true;
    if (value == "false") return false;
    fail(element, std::string(attribute) + "=\"" + value + "\" is neither true nor false");
  }

  const DefaultClass* add_class(const std::string& name, const DefaultClass* parent,
                                const xml::XMLElement* element) {
    auto [it, inserted] = classes_.emplace(name, nullptr);
    if (!inserted) fail(element, "two default classes named '" + name + "'");
    it->second = std::make_unique<DefaultClass>();
    it->second->name = name;
    it->second->parent = parent;
    return it->second.get();
  }

  const DefaultClass* read_default(const xml::XMLElement* element, const DefaultClass* parent) {
    const char* name = element->Attribute("class");
    if (!name && parent) fail(element, "a nested <default> needs a class name");
    const DefaultClass* added = add_class(name ? name : "main", parent, element);
    DefaultClass& default_class = *classes_.at(added->name);
    for (const xml::XMLElement* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      if (tag == "default") {
        read_default(child, added);
        continue;
      }
      auto& attributes = default_class.elements[tag];
      for (const xml::XMLAttribute* attribute = child->FirstAttribute(); attribute;
           attribute = attribute->Next())
        attributes[attribute->Name()] = attribute->Value();
    }
    return added;
  }

  const DefaultClass* find_class(const xml::XMLElement* element, const char* name) const {
    auto it = classes_.find(name);
    if (it == classes_.end()) fail(element, std::string("unknown class '") + name + "'");
    return it->second.get();
  }

  // The class of an element: its own `class`, else the nearest enclosing `childclass`, else the
  // top-level default.
  const DefaultClass* class_of(const xml::XMLElement* element,
                               const DefaultClass* childclass) const {
    if (const char* name = element->Attribute("class")) return find_class(element, name);
    return childclass ? childclass : root_class_;
  }

  // An attribute of `element` (kind `tag`), else from its class and the classes above it.
  static std::optional<std::string> attribute(const xml::XMLElement* element,
                                              const DefaultClass* default_class,
                                              const std::string& tag, const char* name) {
    if (const char* value = element->Attribute(name)) return std::string(value);
    for (const DefaultClass* c = default_class; c; c = c->parent) {
      auto kind = c->elements.find(tag);
      if (kind == c->elements.end()) continue;
      auto value = kind->second.find(name);
      if (value != kind->second.end()) return value->second;
    }
    return std::nullopt;
  }

  Eigen::Vector3d unit(const xml::XMLElement* element, const char* attribute,
                       const Eigen::Vector3d& vector) const {
    if (vector.norm() < 1e-14) fail(element, std::string(attribute) + " is a zero vector");
    return vector.normalized();
  }

  // The frame of a body or <frame> in its parent's: `pos` and at most one orientation.
  Eigen::Isometry3d pose(const xml::XMLElement* element) const {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    if (auto pos = optional_numbers(element, "pos", 3)) position = Eigen::Vector3d(pos->data());
    int orientations = 0;
    for (const char* name : {"quat", "axisangle", "euler", "xyaxes", "zaxis"})
      if (element->Attribute(name)) ++orientations;
    if (orientations > 1) fail(element, "more than one of quat, axisangle, euler, xyaxes, zaxis");
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    if (auto quat = optional_numbers(element, "quat", 4)) {
      rotation = Eigen::Quaterniond((*quat)[0], (*quat)[1], (*quat)[2], (*quat)[3]);
      if (rotation.norm() < 1e-14) fail(element, "quat is zero");
      rotation.normalize();
    } else if (auto axisangle = optional_numbers(element, "axisangle", 4)) {
      const Eigen::Vector3d axis =
          unit(element, "axisangle's axis", Eigen::Vector3d(axisangle->data()));
      rotation = Eigen::AngleAxisd((*axisangle)[3] * compiler_.angle_scale, axis);
    } else if (auto euler = optional_numbers(element, "euler", 3)) {
      // MuJoCo's convention: a lower-case axis rotates with the frame (multiplied on the
      // right), an upper-case one is fixed in the parent (multiplied on the left).
      for (int i = 0; i < 3; ++i) {
        const char name = compiler_.eulerseq[i];
        Eigen::Vector3d axis = Eigen::Vector3d::Zero();
        axis[std::tolower(name) - 'x'] = 1;
        const Eigen::Quaterniond step(Eigen::AngleAxisd((*euler)[i] * compiler_.angle_scale, axis));
        rotation = std::islower(name) ? rotation * step : step * rotation;
      }
      rotation.normalize();
    } else if (auto xyaxes = optional_numbers(element, "xyaxes", 6)) {
      const Eigen::Vector3d x = unit(element, "xyaxes' x axis", Eigen::Vector3d(xyaxes->data()));
      Eigen::Vector3d y(xyaxes->data() + 3);
      y -= x * x.dot(y);
      y = unit(element, "xyaxes' y axis (orthogonalised to x)", y);
      Eigen::Matrix3d matrix;
      matrix << x, y, x.cross(y);
      rotation = Eigen::Quaterniond(matrix);
    } else if (auto zaxis = optional_numbers(element, "zaxis", 3)) {
      // The smallest rotation taking (0, 0, 1) to zaxis (MuJoCo's mju_quatZ2Vec).
      const Eigen::Vector3d z = unit(element, "zaxis", Eigen::Vector3d(zaxis->data()));
      const Eigen::Vector3d cross = Eigen::Vector3d::UnitZ().cross(z);
      const double sine = cross.norm();
      if (sine < 1e-15)
        rotation = z.z() < 0 ? Eigen::Quaterniond(0, 1, 0, 0) : Eigen::Quaterniond::Identity();
      else
        rotation = Eigen::AngleAxisd(std::atan2(sine, z.z()), cross / sine);
    }
    return Eigen::Translation3d(position) * rotation;
  }

  // Bodies and frames below `parent` (a body, a frame or the world body), whose frame in
  // `parent_link`'s is `frame`.
  void read_children(const xml::XMLElement* parent, const std::string& parent_link,
                     const Eigen::Isometry3d& frame, const DefaultClass* childclass) {
    const std::string parent_tag = parent->Name();
    for (const xml::XMLElement* child = parent->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      if (tag == "body") {
        read_body(child, parent_link, frame, childclass);
      } else if (tag == "frame") {
        const char* name = child->Attribute("childclass");
        read_children(child, parent_link, frame * pose(child),
                      name ? find_class(child, name) : childclass);
      } else if (tag == "joint" || tag == "freejoint") {
        if (parent_tag == "frame") fail(child, "a joint inside a <frame> is not supported");
        if (parent_tag == "worldbody") fail(child, "the world body cannot have joints");
      } else if (tag == "include" || tag == "attach" || tag == "replicate") {
        fail(child, "<" + tag + "> is not supported: give the bodies themselves");
      }
    }
  }

  void read_body(const xml::XMLElement* body, const std::string& parent_link,
                 const Eigen::Isometry3d& frame, const DefaultClass* inherited) {
    const char* given_name = body->Attribute("name");
    const std::string name =
        given_name ? given_name : "(body at line " + std::to_string(body->GetLineNum()) + ")";
    if (!body_names_.emplace(name).second) fail(body, "two bodies have this name");
    description_.links.push_back(name);
    const char* childclass_name = body->Attribute("childclass");
    const DefaultClass* childclass =
        childclass_name ? find_class(body, childclass_name) : inherited;

    std::vector<const xml::XMLElement*> joints;
    for (const xml::XMLElement* child = body->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      if (tag == "joint" || tag == "freejoint") joints.push_back(child);
    }
    const Eigen::Isometry3d body_frame = frame * pose(body);
    if (joints.empty()) add_fixed_joint(name + "#fixed", parent_link, name, body_frame, body);
    std::string link = joints.empty() ? name : parent_link;
    Eigen::Isometry3d origin = body_frame;
    for (size_t i = 0; i < joints.size(); ++i) {
      DescriptionJoint joint = read_joint(joints[i], childclass);
      if (joint_index_.count(joint.name)) fail(joints[i], "two joints have this name");
      const Eigen::Vector3d position = joint.origin.translation();  // the anchor, body frame
      joint.origin = origin * joint.origin;
      joint.parent = link;
      const bool last = i + 1 == joints.size();
      joint.child = last && position.isZero(0) ? name : name + "#" + joint.name;
      if (joint.child != name) description_.links.push_back(joint.child);
      link = joint.child;
      origin = Eigen::Translation3d(-position) * Eigen::Isometry3d::Identity();
      joint_index_[joint.name] = description_.joints.size();
      description_.joints.push_back(joint);
    }
    if (link != name) add_fixed_joint(name + "#frame", link, name, origin, body);
    read_children(body, name, Eigen::Isometry3d::Identity(), childclass);
  }

  void add_fixed_joint(const std::string& name, const std::string& parent, const std::string& child,
                       const Eigen::Isometry3d& origin, const xml::XMLElement* body) {
    DescriptionJoint joint;
    joint.name = name;
    joint.parent = parent;
    joint.child = child;
    joint.origin = origin;
    joint.line = body->GetLineNum();
    description_.joints.push_back(joint);
  }

  // A joint with its origin in the body frame: the anchor `pos`, turned back by `ref` so that
  // position 0 is the zero configuration (parent, child and the body pose are set by the body).
  DescriptionJoint read_joint(const xml::XMLElement* element, const DefaultClass* childclass) {
    DescriptionJoint joint;
    joint.line = element->GetLineNum();
    const char* name = element->Attribute("name");
    joint.name = name ? name : "(joint at line " + std::to_string(joint.line) + ")";
    if (std::string(element->Name()) == "freejoint") {
      joint.type = JointType::kFloating;
      return joint;
    }
    const DefaultClass* default_class = class_of(element, childclass);
    auto get = [&](const char* attribute_name) {
      return attribute(element, default_class, "joint", attribute_name);
    };
    const std::string type = get("type").value_or("hinge");
    if (type == "hinge")
      joint.type = JointType::kRevolute;
    else if (type == "slide")
      joint.type = JointType::kPrismatic;
    else if (type == "ball")
      joint.type = JointType::kBall;
    else if (type == "free")
      joint.type = JointType::kFloating;
    else
      fail(element, "type=\"" + type + "\" is none of hinge, slide, ball, free");
    const bool hinge = joint.type == JointType::kRevolute;
    const double scale = hinge ? compiler_.angle_scale : 1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    if (auto pos = get("pos"); pos && joint.type != JointType::kFloating)
      position = Eigen::Vector3d(numbers(element, "pos", *pos, 3).data());
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    if (auto text = get("axis")) axis = Eigen::Vector3d(numbers(element, "axis", *text, 3).data());
    if (hinge || joint.type == JointType::kPrismatic) joint.axis = unit(element, "axis", axis);
    if (auto ref = get("ref"); ref && (hinge || joint.type == JointType::kPrismatic))
      joint.reference = numbers(element, "ref", *ref, 1)[0] * scale;
    Eigen::Isometry3d back = Eigen::Isometry3d::Identity();
    if (hinge)
      back = Eigen::AngleAxisd(-joint.reference, joint.axis);
    else if (joint.type == JointType::kPrismatic)
      back = Eigen::Translation3d(-joint.reference * joint.axis) * back;
    joint.origin = Eigen::Translation3d(position) * back;

    const std::string limited = get("limited").value_or("auto");
    const std::optional<std::string> range = get("range");
    bool has_limits = false;
    if (limited == "true") {
      if (!range) fail(element, "limited=\"true\" without a range");
      has_limits = true;
    } else if (limited == "auto") {
      if (range && !compiler_.autolimits)
        fail(element, "a range without limited=\"true\" while the compiler's autolimits is false");
      has_limits = range.has_value();
    } else if (limited != "false") {
      fail(element, "limited=\"" + limited + "\" is none of true, false, auto");
    }
    if (has_limits && (hinge || joint.type == JointType::kPrismatic)) {
      const std::vector<double> bounds = numbers(element, "range", *range, 2);
      if (bounds[0] > bounds[1]) fail(element, "range=\"" + *range + "\" has lower > upper");
      joint.limits = Interval(bounds[0] * scale, bounds[1] * scale);
    } else if (hinge) {
      joint.type = JointType::kContinuous;
    }
    return joint;
  }

  // <equality><joint joint1 joint2 polycoef>: joint1 - ref1 = c0 + c1 (joint2 - ref2) when c2..c4
  // are 0 (MuJoCo's polynomial relates positions relative to the reference configuration).
  void read_joint_equality(const xml::XMLElement* element) {
    const DefaultClass* default_class = class_of(element, nullptr);
    auto get = [&](const char* name) {
      return attribute(element, default_class, "equality", name);
    };
    if (auto active = get("active"); active && !boolean(element, "active", *active)) return;
    const char* joint1 = element->Attribute("joint1");
    if (!joint1) fail(element, "an equality <joint> without joint1");
    const char* joint2 = element->Attribute("joint2");
    std::vector<double> coefficients{0, 1, 0, 0, 0};
    if (const char* polycoef = element->Attribute("polycoef"))
      coefficients = numbers(element, "polycoef", polycoef, 5);
    const std::string label = std::string("equality on joint '") + joint1 + "'";
    auto refuse = [&](const std::string& what) {
      throw InputError(description_where(description_, element->GetLineNum()), label + ": " + what);
    };
    if (coefficients[2] != 0 || coefficients[3] != 0 || coefficients[4] != 0)
      refuse("polycoef \"" + std::string(element->Attribute("polycoef")) +
             "\" is nonlinear (c2, c3 or c4 non-zero): only joint1 = c0 + c1 joint2 is supported");
    auto find = [&](const char* name) -> DescriptionJoint& {
      auto it = joint_index_.find(name);
      if (it == joint_index_.end()) refuse(std::string("unknown joint '") + name + "'");
      DescriptionJoint& joint = description_.joints[it->second];
      if (joint.type != JointType::kRevolute && joint.type != JointType::kContinuous &&
          joint.type != JointType::kPrismatic)
        refuse("joint '" + joint.name + "' is " + joint_type_name(joint.type) +
               ": a coupling needs hinge or slide joints");
      return joint;
    };
    DescriptionJoint& first = find(joint1);
    if (first.mimic) refuse("joint '" + first.name + "' already has a coupling");
    if (!joint2) {
      first.mimic = Mimic{"", 0, coefficients[0] + first.reference};
      return;
    }
    const DescriptionJoint& second = find(joint2);
    first.mimic = Mimic{second.name, coefficients[1],
                        coefficients[0] + first.reference - coefficients[1] * second.reference};
  }

  Compiler compiler_;
  std::map<std::string, std::unique_ptr<DefaultClass>> classes_;
  const DefaultClass* root_class_ = nullptr;
  RobotDescription description_;
  std::unordered_set<std::string> body_names_{"world"};
  std::unordered_map<std::string, size_t> joint_index_;
};

}  // namespace

RobotDescription parse_mjcf(const std::string& text, const std::string& file) {
  xml::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != xml::XML_SUCCESS)
    throw InputError(
        document.ErrorLineNum() > 0 ? file + ":" + std::to_string(document.ErrorLineNum()) : file,
        std::string("malformed XML: ") + document.ErrorStr());
  const xml::XMLElement* root = document.RootElement();
  if (!root || std::string(root->Name()) != "mujoco")
    throw InputError(file, std::string("an MJCF file's root element is <mujoco>, not <") +
                               (root ? root->Name() : "") + ">");
  return MjcfReader(file).read(root);
}

RobotDescription read_mjcf(const std::string& path) {
  return parse_mjcf(read_description_text(path), path);
}

}  // namespace allgrasp
