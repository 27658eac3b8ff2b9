#include "allgrasp/io/HandYaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <utility>

#include "allgrasp/io/RobotDescriptionFile.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {
namespace {

constexpr double kUnitTolerance = 1e-3;        // | |v| - 1 | allowed (then normalised)
constexpr double kOrthogonalTolerance = 1e-3;  // |r1 . r0| allowed (then orthogonalised)
constexpr double kRotationTolerance = 1e-6;    // max |R^T R - I| of object_in_world

std::string format(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

// What a node holds, for messages ("'abc'", "a list", ...).
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: {
      std::string s = n.Scalar();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "'" + s + "'";
    }
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(n.size());
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

// Reads one file's nodes; every failure names the file and the field.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(field.empty() ? file_ : file_ + ": " + field, what);
  }

  YAML::Node load(const std::string& text) const {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      std::string where = file_;
      if (!e.mark.is_null()) where += ":" + std::to_string(e.mark.line + 1);
      throw InputError(where, "YAML syntax error: " + e.msg);
    }
    if (!root.IsDefined() || root.IsNull()) fail("", "the file is empty (expected a mapping)");
    expect_map(root, "");
    return root;
  }

  void expect_map(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) fail(field, "expected a mapping, got " + describe(n));
  }

  void expect_list(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence()) fail(field, "expected a list, got " + describe(n));
  }

  // Refuses keys not in `allowed` (typos) and keys given twice.
  void check_keys(const YAML::Node& map, const std::string& field,
                  std::initializer_list<const char*> allowed) const {
    std::set<std::string> seen;
    for (const auto& entry : map) {
      if (!entry.first.IsScalar())
        fail(field, "a key must be a name, got " + describe(entry.first));
      const std::string key = entry.first.Scalar();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(join(field, key), "unknown key '" + key + "' (expected one of: " + list + ")");
      }
      if (!seen.insert(key).second) fail(join(field, key), "key '" + key + "' is given twice");
    }
  }

  YAML::Node required(const YAML::Node& map, const char* key, const std::string& field) const {
    YAML::Node n = map[key];
    if (!n.IsDefined()) fail(join(field, key), "missing required field '" + std::string(key) + "'");
    return n;
  }

  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "expected a name, got " + describe(n));
    if (n.Scalar().empty()) fail(field, "must not be empty");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "expected a number, got " + describe(n));
    double x = 0;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a number, got " + describe(n));
    }
    if (!std::isfinite(x)) fail(field, "must be a finite number, got " + describe(n));
    return x;
  }

  int joint(const YAML::Node& n, const std::string& field) const {
    int j = 0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
      j = n.as<int>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a joint number 1..4, got " + describe(n));
    }
    if (j < 1 || j > 7)
      fail(field,
           "joint numbers run from 1 to 4 (7 on a general finger), got " + std::to_string(j));
    return j;
  }

  // A list of exactly `count` items.
  void expect_size(const YAML::Node& n, std::size_t count, const std::string& field,
                   const std::string& what) const {
    if (!n.IsSequence()) fail(field, "expected " + what + ", got " + describe(n));
    if (n.size() != count)
      fail(field, "expected " + what + ", got " + std::to_string(n.size()) + " items");
  }

  Eigen::Vector3d vector3(const YAML::Node& n, const std::string& field) const {
    expect_size(n, 3, field, "a list of 3 numbers [x, y, z]");
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = number(n[i], index(field, i));
    return v;
  }

  // A unit vector: normalised when within kUnitTolerance of unit norm, refused otherwise.
  Eigen::Vector3d unit(const YAML::Node& n, const std::string& field) const {
    const Eigen::Vector3d v = vector3(n, field);
    const double norm = v.norm();
    if (!(std::abs(norm - 1) <= kUnitTolerance))
      fail(field, "must be a unit vector, but its norm is " + format(norm));
    return v / norm;
  }

  // A length that must be positive (a radius, an edge), in metres.
  double positive_length(const YAML::Node& n, const std::string& field, double metres) const {
    const double x = number(n, field);
    if (!(x > 0)) fail(field, "must be a positive length, got " + format(x));
    return x * metres;
  }

  // A collision solid (Solid.hpp): {shape: sphere, center, radius}, {shape: capsule, from, to,
  // radius} or {shape: box, center, size} (edge lengths along the frame's axes).
  Solid solid(const YAML::Node& n, const std::string& field, double metres) const {
    expect_map(n, field);
    const std::string shape = text(required(n, "shape", field), join(field, "shape"));
    Solid s;
    if (shape == "sphere") {
      check_keys(n, field, {"shape", "center", "radius"});
      s.shape = Solid::Shape::kSphere;
      s.center = metres * vector3(required(n, "center", field), join(field, "center"));
      s.radius = positive_length(required(n, "radius", field), join(field, "radius"), metres);
    } else if (shape == "capsule") {
      check_keys(n, field, {"shape", "from", "to", "radius"});
      s.shape = Solid::Shape::kCapsule;
      s.from = metres * vector3(required(n, "from", field), join(field, "from"));
      s.to = metres * vector3(required(n, "to", field), join(field, "to"));
      s.radius = positive_length(required(n, "radius", field), join(field, "radius"), metres);
    } else if (shape == "box") {
      check_keys(n, field, {"shape", "center", "size"});
      s.shape = Solid::Shape::kBox;
      s.center = metres * vector3(required(n, "center", field), join(field, "center"));
      const std::string size_field = join(field, "size");
      const YAML::Node size = required(n, "size", field);
      expect_size(size, 3, size_field, "three edge lengths [x, y, z]");
      for (std::size_t k = 0; k < 3; ++k)
        s.half_size[static_cast<int>(k)] =
            0.5 * positive_length(size[k], index(size_field, k), metres);
    } else {
      fail(join(field, "shape"), "unknown shape '" + shape + "' (expected sphere, capsule or box)");
    }
    return s;
  }

  Units units(const YAML::Node& root) const {
    Units u;
    const YAML::Node n = root["units"];
    if (!n.IsDefined()) return u;
    expect_map(n, "units");
    check_keys(n, "units", {"length", "angle"});
    if (n["length"].IsDefined()) {
      u.length = text(n["length"], "units.length");
      if (u.length != "m" && u.length != "mm")
        fail("units.length", "unknown length unit '" + u.length + "' (expected m or mm)");
    }
    if (n["angle"].IsDefined()) {
      u.angle = text(n["angle"], "units.angle");
      if (u.angle != "rad" && u.angle != "deg")
        fail("units.angle", "unknown angle unit '" + u.angle + "' (expected rad or deg)");
    }
    return u;
  }

  // Couplings by joint name, {joints: [a, b], ratio, offset} (theta_b = ratio theta_a +
  // offset), or by number within a finger, {finger, joints: [i, j]} (phi_j = phi_i).
  std::vector<Coupling> couplings(const YAML::Node& root, const Units& units) const {
    std::vector<Coupling> out;
    const YAML::Node list = root["couplings"];
    if (!list.IsDefined() || list.IsNull()) return out;
    expect_list(list, "couplings");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string field = index("couplings", i);
      const YAML::Node c = list[i];
      expect_map(c, field);
      check_keys(c, field, {"finger", "joints", "ratio", "offset"});
      Coupling coupling;
      coupling.field = field;
      const std::string jfield = join(field, "joints");
      const YAML::Node joints = required(c, "joints", field);
      if (c["finger"].IsDefined()) {
        coupling.finger = text(c["finger"], join(field, "finger"));
        expect_size(joints, 2, jfield, "two joint numbers [a, b]");
        coupling.first_joint = joint(joints[0], index(jfield, 0));
        coupling.second_joint = joint(joints[1], index(jfield, 1));
        if (coupling.first_joint == coupling.second_joint)
          fail(jfield, "a coupling joins two different joints, got [" +
                           std::to_string(coupling.first_joint) + ", " +
                           std::to_string(coupling.second_joint) + "]");
      } else {
        expect_size(joints, 2, jfield, "two joint names [a, b] (or give 'finger' and numbers)");
        int numbered = 0;
        // A quoted scalar ("2": LEAP's joints are named by numbers) is a name, never a number.
        if (joints[0].IsScalar() && joints[0].Tag() != "!" &&
            YAML::convert<int>::decode(joints[0], numbered))
          fail(join(field, "finger"),
               "missing required field 'finger' (joints given by number "
               "are numbers within a finger)");
        coupling.first = text(joints[0], index(jfield, 0));
        coupling.second = text(joints[1], index(jfield, 1));
        if (coupling.first == coupling.second)
          fail(jfield, "a coupling joins two different joints, got '" + coupling.first + "' twice");
      }
      if (c["ratio"].IsDefined()) {
        coupling.ratio = number(c["ratio"], join(field, "ratio"));
        // Only +-1 keeps (cos, sin) of the coupled joint linear in its partner's: another ratio
        // would need cos(m theta) of a non-integer m, which no polynomial gives exactly.
        if (coupling.ratio != 1 && coupling.ratio != -1)
          fail(join(field, "ratio"), "ratio " + format(coupling.ratio) +
                                         " is not supported: only 1 and -1 couplings are exact "
                                         "in the formulation (theta_b = +-theta_a + offset)");
      }
      if (c["offset"].IsDefined())
        coupling.offset = number(c["offset"], join(field, "offset")) * units.radians_per_angle();
      out.push_back(coupling);
    }
    return out;
  }

 private:
  std::string file_;
};

FingerModel read_finger(const Reader& r, const YAML::Node& f, const std::string& field,
                        const Units& units) {
  r.expect_map(f, field);
  r.check_keys(f, field,
               {"name", "base", "abduction_axis", "zero_flexion_axis", "phalanges", "tip",
                "tip_normal", "limits", "link_radius"});
  const double m = units.metres_per_length();
  PaperFinger finger;
  const std::string name = r.text(r.required(f, "name", field), join(field, "name"));
  finger.base = m * r.vector3(r.required(f, "base", field), join(field, "base"));
  finger.abduction_axis =
      r.unit(r.required(f, "abduction_axis", field), join(field, "abduction_axis"));
  const std::string r0_field = join(field, "zero_flexion_axis");
  Eigen::Vector3d r0 = r.unit(r.required(f, "zero_flexion_axis", field), r0_field);
  const double dot = finger.abduction_axis.dot(r0);
  if (!(std::abs(dot) <= kOrthogonalTolerance))
    r.fail(r0_field,
           "must be orthogonal to abduction_axis, but their dot product is " + format(dot));
  r0 -= dot * finger.abduction_axis;  // Gram-Schmidt
  finger.zero_flexion_axis = r0 / r0.norm();

  const std::string pfield = join(field, "phalanges");
  const YAML::Node phalanges = r.required(f, "phalanges", field);
  r.expect_size(phalanges, 2, pfield, "two phalanx lengths [l2, l3]");
  double lengths[2];
  for (std::size_t i = 0; i < 2; ++i) {
    lengths[i] = r.number(phalanges[i], index(pfield, i));
    if (!(lengths[i] > 0))
      r.fail(index(pfield, i), "a phalanx length must be positive, got " + format(lengths[i]));
  }
  finger.proximal = m * lengths[0];
  finger.middle = m * lengths[1];

  finger.tip = m * r.vector3(r.required(f, "tip", field), join(field, "tip"));
  finger.tip_normal = r.unit(r.required(f, "tip_normal", field), join(field, "tip_normal"));

  const std::string lfield = join(field, "limits");
  const YAML::Node limits = r.required(f, "limits", field);
  r.expect_size(limits, 4, lfield, "four [lo, hi] pairs (phi_1 .. phi_4)");
  const double full_turn = units.angle == "deg" ? 360.0 : 2 * M_PI;
  // Degrees to radians with outward rounding: the limits must contain the file's arc.
  const Interval rad = units.angle == "deg" ? Interval::pi() / Interval(180.0) : Interval(1.0);
  for (std::size_t k = 0; k < 4; ++k) {
    const std::string kfield = index(lfield, k);
    const YAML::Node pair = limits[k];
    r.expect_size(pair, 2, kfield, "a pair [lo, hi]");
    const double lo = r.number(pair[0], index(kfield, 0));
    const double hi = r.number(pair[1], index(kfield, 1));
    const std::string joint = "phi_" + std::to_string(k + 1);
    if (lo > hi)
      r.fail(kfield, "lower limit " + format(lo) + " is above upper limit " + format(hi) +
                         " for joint " + joint);
    if (hi - lo > full_turn)
      r.fail(kfield, "the range of joint " + joint + " is wider than a full turn (" +
                         format(hi - lo) + " " + units.angle + ")");
    finger.limits[k] = hull(Interval(lo) * rad, Interval(hi) * rad);
  }
  FingerModel model = paper_finger_model(name, finger);
  if (f["link_radius"].IsDefined())
    model.link_radius = r.positive_length(f["link_radius"], join(field, "link_radius"), m);
  return model;
}

}  // namespace

void resolve_coupling_names(std::vector<Coupling>& couplings, const HandModel& hand,
                            const std::string& file) {
  const Reader r(file);
  std::string names;
  for (const auto& f : hand.fingers) names += (names.empty() ? "" : ", ") + f.name;
  const std::string hand_name = hand.name.empty() ? hand.file : hand.name;
  for (Coupling& c : couplings) {
    if (!c.finger.empty()) {
      const int f = hand.find(c.finger);
      if (f < 0)
        r.fail(join(c.field, "finger"), "no finger named '" + c.finger + "' in hand '" + hand_name +
                                            "' (fingers: " + names + ")");
      const FingerModel& finger = hand.fingers[static_cast<std::size_t>(f)];
      for (std::size_t k = 0; k < 2; ++k) {
        const int j = k == 0 ? c.first_joint : c.second_joint;
        if (j < 1 || j > finger.joint_count())
          r.fail(index(join(c.field, "joints"), k),
                 "joint numbers of finger '" + finger.name + "' run from 1 to " +
                     std::to_string(finger.joint_count()) + ", got " + std::to_string(j));
      }
      c.first = finger.joints[static_cast<std::size_t>(c.first_joint - 1)].name;
      c.second = finger.joints[static_cast<std::size_t>(c.second_joint - 1)].name;
      c.finger.clear();
    }
    for (const std::string* joint : {&c.first, &c.second})
      if (!hand.find_joint(*joint).found())
        r.fail(join(c.field, "joints"),
               "no joint named '" + *joint + "' in hand '" + hand_name + "'");
    if (c.first == c.second)
      r.fail(join(c.field, "joints"),
             "a coupling joins two different joints, got '" + c.first + "' twice");
  }
}

namespace {

// A hand from a robot description (design.md section 4): the description file, the palm link
// and per finger its tip link, contact point and normal in that link's frame. Each finger's
// joints are the revolute joints on the path palm -> tip link; mimic joints become couplings.
HandModel parse_description_hand(const Reader& r, const YAML::Node& root, const std::string& file) {
  r.check_keys(root, "",
               {"name", "units", "description", "palm", "fingers", "couplings", "palm_shape"});
  HandModel hand;
  hand.file = file;
  hand.units = r.units(root);
  const double m = hand.units.metres_per_length();
  const std::filesystem::path relative = r.text(r.required(root, "description", ""), "description");
  hand.description = (std::filesystem::path(file).parent_path() / relative).string();
  const RobotDescription description = read_robot_description(hand.description);
  hand.name = root["name"].IsDefined() ? r.text(root["name"], "name") : description.name;
  const std::string palm = r.text(r.required(root, "palm", ""), "palm");
  const YAML::Node fingers = r.required(root, "fingers", "");
  r.expect_list(fingers, "fingers");
  if (fingers.size() == 0) r.fail("fingers", "a hand needs at least one finger");
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    const std::string field = index("fingers", i);
    const YAML::Node f = fingers[i];
    r.expect_map(f, field);
    r.check_keys(f, field, {"name", "tip_link", "tip", "tip_normal", "link_radius"});
    FingerModel finger;
    finger.name = r.text(r.required(f, "name", field), join(field, "name"));
    if (hand.find(finger.name) >= 0)
      r.fail(join(field, "name"), "finger name '" + finger.name + "' is already used");
    const std::string tip_link = r.text(r.required(f, "tip_link", field), join(field, "tip_link"));
    const DescriptionChain chain = chain_between(description, palm, tip_link);
    if (chain.joints.empty())
      r.fail(join(field, "tip_link"), "no revolute joint between '" + palm + "' and '" + tip_link +
                                          "' in " + hand.description);
    if (chain.joints.size() > 7)
      r.fail(join(field, "tip_link"), "a finger has at most 7 joints, the path to '" + tip_link +
                                          "' has " + std::to_string(chain.joints.size()));
    for (const ChainJoint& joint : chain.joints) {
      if (hand.find_joint(joint.name).found())
        r.fail(join(field, "tip_link"), "joint '" + joint.name + "' is on two fingers' paths");
      // An unlimited joint takes every position within one turn.
      const Interval limits = joint.limits.is_bounded() && joint.limits.width() <= 2 * M_PI
                                  ? joint.limits
                                  : Interval(-M_PI, M_PI);
      finger.joints.push_back({joint.name, joint.point, joint.axis.normalized(), limits});
      if (joint.mimic) {
        const Mimic& mimic = *joint.mimic;
        const std::string where = description_where(description, joint.line);
        if (mimic.joint.empty())
          throw InputError(where, "joint '" + joint.name +
                                      "' is locked (an equality without a second joint): not "
                                      "supported on a finger");
        if (mimic.multiplier != 1 && mimic.multiplier != -1)
          throw InputError(where, "joint '" + joint.name + "' follows '" + mimic.joint +
                                      "' with multiplier " + format(mimic.multiplier) +
                                      ": only 1 and -1 are exact in the formulation");
        Coupling coupling;
        coupling.first = mimic.joint;
        coupling.second = joint.name;
        coupling.ratio = mimic.multiplier;
        coupling.offset = mimic.offset;
        coupling.field = "description " + joint.name;
        hand.couplings.push_back(coupling);
      }
    }
    finger.tip_frame = chain.tip_frame;
    finger.tip = m * r.vector3(r.required(f, "tip", field), join(field, "tip"));
    finger.tip_normal = r.unit(r.required(f, "tip_normal", field), join(field, "tip_normal"));
    finger.paper = paper_finger_of_chain(finger);
    if (f["link_radius"].IsDefined())
      finger.link_radius = r.positive_length(f["link_radius"], join(field, "link_radius"), m);
    hand.fingers.push_back(std::move(finger));
  }
  // A mimic joint whose leader is on no finger moves with a joint the hand does not model: it
  // is left free (a superset of the configurations, never fewer).
  std::vector<Coupling> couplings;
  for (const Coupling& c : hand.couplings)
    if (hand.find_joint(c.first).found()) couplings.push_back(c);
  hand.couplings = couplings;
  std::vector<Coupling> extra = r.couplings(root, hand.units);
  resolve_coupling_names(extra, hand, file);
  hand.couplings.insert(hand.couplings.end(), extra.begin(), extra.end());
  if (root["palm_shape"].IsDefined()) hand.palm = r.solid(root["palm_shape"], "palm_shape", m);
  return hand;
}

HandModel parse_hand(const std::string& text, const std::string& file) {
  const Reader r(file);
  const YAML::Node root = r.load(text);
  if (root["description"].IsDefined()) return parse_description_hand(r, root, file);
  r.check_keys(root, "", {"name", "units", "fingers", "couplings", "palm_shape"});
  HandModel hand;
  hand.file = file;
  hand.units = r.units(root);
  hand.name = root["name"].IsDefined() ? r.text(root["name"], "name")
                                       : std::filesystem::path(file).stem().string();
  const YAML::Node fingers = r.required(root, "fingers", "");
  r.expect_list(fingers, "fingers");
  if (fingers.size() == 0) r.fail("fingers", "a hand needs at least one finger");
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    const std::string field = index("fingers", i);
    FingerModel finger = read_finger(r, fingers[i], field, hand.units);
    const int other = hand.find(finger.name);
    if (other >= 0)
      r.fail(join(field, "name"), "finger name '" + finger.name + "' is already used by " +
                                      index("fingers", static_cast<std::size_t>(other)));
    hand.fingers.push_back(std::move(finger));
  }
  hand.couplings = r.couplings(root, hand.units);
  resolve_coupling_names(hand.couplings, hand, file);
  if (root["palm_shape"].IsDefined())
    hand.palm = r.solid(root["palm_shape"], "palm_shape", hand.units.metres_per_length());
  return hand;
}

Grasp parse_grasp(const std::string& text, const std::string& file) {
  const Reader r(file);
  const YAML::Node root = r.load(text);
  r.check_keys(root, "", {"hand", "units", "contacts", "couplings", "object_in_world", "object"});
  Grasp grasp;
  grasp.file = file;
  grasp.units = r.units(root);
  const double m = grasp.units.metres_per_length();
  if (root["hand"].IsDefined()) {
    const std::filesystem::path hand = r.text(root["hand"], "hand");
    grasp.hand = (std::filesystem::path(file).parent_path() / hand).string();
  }

  const YAML::Node contacts = r.required(root, "contacts", "");
  r.expect_list(contacts, "contacts");
  if (contacts.size() == 0) r.fail("contacts", "a grasp needs at least one contact");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string field = index("contacts", i);
    const YAML::Node c = contacts[i];
    r.expect_map(c, field);
    r.check_keys(c, field, {"finger", "point", "normal"});
    Contact contact;
    contact.finger = r.text(r.required(c, "finger", field), join(field, "finger"));
    for (std::size_t k = 0; k < grasp.contacts.size(); ++k)
      if (grasp.contacts[k].finger == contact.finger)
        r.fail(join(field, "finger"),
               "finger '" + contact.finger + "' already has a contact at " + index("contacts", k));
    contact.point = m * r.vector3(r.required(c, "point", field), join(field, "point"));
    contact.normal = r.unit(r.required(c, "normal", field), join(field, "normal"));
    grasp.contacts.push_back(std::move(contact));
  }

  grasp.couplings = r.couplings(root, grasp.units);
  for (const Coupling& k : grasp.couplings) {
    if (k.finger.empty()) continue;
    bool used = false;
    for (const auto& c : grasp.contacts) used = used || c.finger == k.finger;
    if (!used)
      r.fail(join(k.field, "finger"), "finger '" + k.finger + "' has no contact in this grasp");
  }

  const YAML::Node pose = root["object_in_world"];
  if (pose.IsDefined()) {
    const std::string field = "object_in_world";
    r.expect_size(pose, 4, field, "a 4x4 matrix (a list of 4 rows)");
    Eigen::Matrix4d t;
    for (std::size_t i = 0; i < 4; ++i) {
      r.expect_size(pose[i], 4, index(field, i), "a row of 4 numbers");
      for (std::size_t j = 0; j < 4; ++j)
        t(static_cast<int>(i), static_cast<int>(j)) =
            r.number(pose[i][j], index(index(field, i), j));
    }
    if (t(3, 0) != 0 || t(3, 1) != 0 || t(3, 2) != 0 || t(3, 3) != 1)
      r.fail(index(field, 3), "the last row of a rigid transform must be [0, 0, 0, 1]");
    const Eigen::Matrix3d rot = t.topLeftCorner<3, 3>();
    const double error =
        (rot.transpose() * rot - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (!(error <= kRotationTolerance))
      r.fail(field,
             "the rotation part is not orthonormal (max |R^T R - I| = " + format(error) + ")");
    if (rot.determinant() < 0)
      r.fail(field, "the rotation part is a reflection (determinant -1), not a rotation");
    t.topRightCorner<3, 1>() *= m;
    grasp.object_in_world = t;
  }
  if (root["object"].IsDefined()) grasp.object = r.solid(root["object"], "object", m);
  return grasp;
}

std::string read_text(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec))
    throw InputError(path, "cannot open the file");
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot open the file");
  return out.str();
}

// Safety net: a yaml-cpp failure not caught where it happened still becomes an InputError.
template <class F>
auto guarded(const std::string& file, F&& parse) {
  try {
    return parse();
  } catch (const YAML::Exception& e) {
    throw InputError(file, "invalid YAML: " + e.msg);
  }
}

}  // namespace

HandModel parse_hand_yaml(const std::string& text, const std::string& file) {
  return guarded(file, [&] { return parse_hand(text, file); });
}

HandModel read_hand_yaml(const std::string& path) { return parse_hand_yaml(read_text(path), path); }

Grasp parse_grasp_yaml(const std::string& text, const std::string& file) {
  return guarded(file, [&] { return parse_grasp(text, file); });
}

Grasp read_grasp_yaml(const std::string& path) { return parse_grasp_yaml(read_text(path), path); }

void check_grasp_against_hand(const Grasp& grasp, const HandModel& hand) {
  const Reader r(grasp.file);
  std::string names;
  for (const auto& f : hand.fingers) names += (names.empty() ? "" : ", ") + f.name;
  const std::string hand_name = hand.name.empty() ? hand.file : hand.name;
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const std::string& finger = grasp.contacts[i].finger;
    const std::string field = join(index("contacts", i), "finger");
    if (hand.find(finger) < 0)
      r.fail(field, "no finger named '" + finger + "' in hand '" + hand_name +
                        "' (fingers: " + names + ")");
    for (std::size_t k = 0; k < i; ++k)
      if (grasp.contacts[k].finger == finger)
        r.fail(field, "finger '" + finger + "' already has a contact at " + index("contacts", k));
  }
  for (const Coupling& c : grasp.couplings) {
    if (c.finger.empty()) continue;
    if (hand.find(c.finger) < 0)
      r.fail(join(c.field, "finger"), "no finger named '" + c.finger + "' in hand '" + hand_name +
                                          "' (fingers: " + names + ")");
    bool used = false;
    for (const auto& contact : grasp.contacts) used = used || contact.finger == c.finger;
    if (!used)
      r.fail(join(c.field, "finger"), "finger '" + c.finger + "' has no contact in this grasp");
  }
  std::vector<Coupling> couplings = grasp.couplings;
  resolve_coupling_names(couplings, hand, grasp.file);
  for (const Coupling& c : couplings) {
    for (const std::string* joint : {&c.first, &c.second}) {
      const JointIndex at = hand.find_joint(*joint);
      bool used = false;
      for (const auto& contact : grasp.contacts)
        used = used || contact.finger == hand.fingers[static_cast<std::size_t>(at.finger)].name;
      if (!used)
        r.fail(join(c.field, "joints"), "joint '" + *joint + "' is on finger '" +
                                            hand.fingers[static_cast<std::size_t>(at.finger)].name +
                                            "', which has no contact in this grasp");
    }
  }
}

GraspProblem read_grasp_problem(const std::string& grasp_file, const std::string& hand_file) {
  GraspProblem p;
  p.grasp = read_grasp_yaml(grasp_file);
  const std::string hand_path = hand_file.empty() ? p.grasp.hand : hand_file;
  if (hand_path.empty())
    throw InputError(grasp_file, "no hand: give 'hand:' in the grasp file or --hand HAND.yaml");
  p.hand = read_hand_yaml(hand_path);
  check_grasp_against_hand(p.grasp, p.hand);
  resolve_coupling_names(p.grasp.couplings, p.hand, p.grasp.file);
  return p;
}

}  // namespace allgrasp
