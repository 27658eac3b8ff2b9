// Reading hand and grasp YAML files (design.md section 4): the real MA-I files, then each
// malformation from hand-written text, then random mutations.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {
namespace {

namespace fs = std::filesystem;

fs::path ma1_dir() { return fs::path(ALLGRASP_SHARED_DATA) / "ma1"; }

#define SKIP_WITHOUT_SHARED_DATA()          \
  if (!fs::exists(ma1_dir() / "hand.yaml")) \
  GTEST_SKIP() << "no shared data at " << ma1_dir().string()

// A valid two-finger hand in millimetres and degrees.
const std::string kHand = R"(name: test
units: {length: mm, angle: deg}
fingers:
  - name: index
    base: [10, 20, 30]
    abduction_axis: [1, 0, 0]
    zero_flexion_axis: [0, 1, 0]
    phalanges: [50, 40]
    tip: [0, 20, 10]
    tip_normal: [0, 0, 1]
    limits: [[-15, 15], [-90, 0], [0, 90], [0, 90]]
  - name: thumb
    base: [40, 30, 60]
    abduction_axis: [-1, 0, 0]
    zero_flexion_axis: [0, -1, 0]
    phalanges: [70, 60]
    tip: [0, 30, 20]
    tip_normal: [0, 0, 1]
    limits: [[-15, 15], [90, 270], [0, 90], [0, 90]]
couplings: [{finger: index, joints: [3, 4]}]
)";

const std::string kGrasp = R"(hand: hand.yaml
units: {length: mm}
contacts:
  - {finger: index, point: [1, 2, 3], normal: [0, 0, 1]}
  - {finger: thumb, point: [4, 5, 6], normal: [1, 0, 0]}
couplings: [{finger: thumb, joints: [3, 4]}]
object_in_world: [[0, -1, 0, 100], [1, 0, 0, 200], [0, 0, 1, 300], [0, 0, 0, 1]]
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The message of the InputError that parsing throws ("" if none).
template <class F>
std::string error_of(F&& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string hand_error(const std::string& text) {
  return error_of([&] { parse_hand_yaml(text, "myhand.yaml"); });
}
std::string grasp_error(const std::string& text) {
  return error_of([&] { parse_grasp_yaml(text, "dir/mygrasp.yaml"); });
}

#define EXPECT_MESSAGE(message, field, phrase)                            \
  do {                                                                    \
    const std::string m_ = (message);                                     \
    EXPECT_NE(m_.find(field), std::string::npos) << "field in: " << m_;   \
    EXPECT_NE(m_.find(phrase), std::string::npos) << "phrase in: " << m_; \
  } while (0)

#define EXPECT_HAND_ERROR(text, field, phrase)                                         \
  do {                                                                                 \
    const std::string h_ = hand_error(text);                                           \
    EXPECT_NE(h_.find("myhand.yaml"), std::string::npos) << "file in: '" << h_ << "'"; \
    EXPECT_MESSAGE(h_, field, phrase);                                                 \
  } while (0)

#define EXPECT_GRASP_ERROR(text, field, phrase)                                         \
  do {                                                                                  \
    const std::string g_ = grasp_error(text);                                           \
    EXPECT_NE(g_.find("mygrasp.yaml"), std::string::npos) << "file in: '" << g_ << "'"; \
    EXPECT_MESSAGE(g_, field, phrase);                                                  \
  } while (0)

TEST(HandYaml, RealMa1Hand) {
  SKIP_WITHOUT_SHARED_DATA();
  const HandModel hand = read_hand_yaml((ma1_dir() / "hand.yaml").string());
  EXPECT_EQ(hand.name, "ma1");
  EXPECT_EQ(hand.units.length, "mm");
  EXPECT_EQ(hand.units.angle, "deg");
  ASSERT_EQ(hand.fingers.size(), 4u);
  EXPECT_EQ(hand.fingers[0].name, "ring");
  EXPECT_EQ(hand.fingers[1].name, "middle");
  EXPECT_EQ(hand.fingers[2].name, "index");
  EXPECT_EQ(hand.fingers[3].name, "thumb");
  const FingerModel& ring = hand.fingers[0];
  EXPECT_NEAR(ring.paper->base.x(), 0.0095, 1e-15);
  EXPECT_NEAR(ring.paper->base.y(), -0.067, 1e-15);
  EXPECT_NEAR(ring.paper->base.z(), 0.19755, 1e-15);
  EXPECT_NEAR(ring.paper->proximal, 0.07666, 1e-15);
  EXPECT_NEAR(ring.paper->middle, 0.056, 1e-15);
  const FingerModel& thumb = hand.fingers[3];
  EXPECT_NEAR(thumb.paper->limits[1].lo(), M_PI / 2, 1e-12);
  EXPECT_NEAR(thumb.paper->limits[1].hi(), 3 * M_PI / 2, 1e-12);
  EXPECT_NEAR(thumb.paper->limits[0].lo(), -M_PI / 12, 1e-12);
  EXPECT_EQ(thumb.paper->abduction_axis, Eigen::Vector3d(-1, 0, 0));
  EXPECT_TRUE(hand.couplings.empty());
}

TEST(HandYaml, RealMa1Grasps) {
  SKIP_WITHOUT_SHARED_DATA();
  const HandModel hand = read_hand_yaml((ma1_dir() / "hand.yaml").string());
  const Grasp points = read_grasp_yaml((ma1_dir() / "grasp-points.yaml").string());
  ASSERT_EQ(points.contacts.size(), 4u);
  ASSERT_EQ(points.couplings.size(), 2u);
  EXPECT_EQ(points.couplings[0].finger, "ring");
  EXPECT_EQ(points.couplings[0].first_joint, 3);
  EXPECT_EQ(points.couplings[0].second_joint, 4);
  EXPECT_EQ(points.couplings[1].finger, "middle");
  EXPECT_EQ(points.couplings[1].first_joint, 3);
  EXPECT_EQ(points.couplings[1].second_joint, 4);
  EXPECT_TRUE(fs::equivalent(points.hand, ma1_dir() / "hand.yaml")) << points.hand;
  EXPECT_NEAR(points.contacts[0].point.x(), 0.020610674095762587, 1e-15);
  EXPECT_NEAR(points.contacts[0].normal.norm(), 1, 1e-15);
  EXPECT_FALSE(points.object_in_world.has_value());
  EXPECT_NO_THROW(check_grasp_against_hand(points, hand));

  for (const char* name : {"grasp-curve.yaml", "grasp-4contacts.yaml"}) {
    const Grasp g = read_grasp_yaml((ma1_dir() / name).string());
    EXPECT_EQ(g.contacts.size(), 4u) << name;
    EXPECT_NO_THROW(check_grasp_against_hand(g, hand)) << name;
  }
}

TEST(HandYaml, ValidTextInMetresAndRadians) {
  const HandModel hand = parse_hand_yaml(kHand, "myhand.yaml");
  ASSERT_EQ(hand.fingers.size(), 2u);
  EXPECT_EQ(hand.file, "myhand.yaml");
  EXPECT_NEAR(hand.fingers[0].paper->base.z(), 0.03, 1e-17);
  EXPECT_NEAR(hand.fingers[0].tip.y(), 0.02, 1e-17);
  EXPECT_NEAR(hand.fingers[1].paper->limits[1].hi(), 3 * M_PI / 2, 1e-12);
  ASSERT_EQ(hand.couplings.size(), 1u);
  EXPECT_EQ(hand.couplings[0].first, "index_phi3");

  // Default units: metres and radians, values kept as written; name defaults to the stem.
  std::string si = replace(kHand, "units: {length: mm, angle: deg}\n", "");
  si = replace(si, "name: test\n", "");
  si = replace(si, "[[-15, 15], [-90, 0], [0, 90], [0, 90]]",
               "[[-0.2, 0.2], [-1, 0], [0, 1], [0, 1]]");
  si = replace(si, "[[-15, 15], [90, 270], [0, 90], [0, 90]]",
               "[[-0.2, 0.2], [1, 4], [0, 1], [0, 1]]");
  const HandModel h2 = parse_hand_yaml(si, "dir/other.yaml");
  EXPECT_EQ(h2.name, "other");
  EXPECT_EQ(h2.units.length, "m");
  EXPECT_EQ(h2.fingers[0].paper->base.z(), 30.0);
  EXPECT_EQ(h2.fingers[1].paper->limits[1].hi(), 4.0);
}

TEST(HandYaml, ValidGrasp) {
  const Grasp g = parse_grasp_yaml(kGrasp, "dir/mygrasp.yaml");
  EXPECT_EQ(fs::path(g.hand), fs::path("dir") / "hand.yaml");
  ASSERT_EQ(g.contacts.size(), 2u);
  EXPECT_NEAR(g.contacts[1].point.z(), 0.006, 1e-17);
  ASSERT_TRUE(g.object_in_world.has_value());
  EXPECT_NEAR((*g.object_in_world)(1, 3), 0.2, 1e-16);
  EXPECT_EQ((*g.object_in_world)(1, 0), 1.0);
  const Grasp no_hand = parse_grasp_yaml(replace(kGrasp, "hand: hand.yaml\n", ""), "g.yaml");
  EXPECT_EQ(no_hand.hand, "");
  const HandModel hand = parse_hand_yaml(kHand, "myhand.yaml");
  EXPECT_NO_THROW(check_grasp_against_hand(g, hand));
}

TEST(HandYaml, UnreadableFile) {
  const std::string missing = "/nonexistent/dir/hand.yaml";
  EXPECT_MESSAGE(error_of([&] { read_hand_yaml(missing); }), missing, "cannot open the file");
  EXPECT_MESSAGE(error_of([&] { read_grasp_yaml(missing); }), missing, "cannot open the file");
  EXPECT_MESSAGE(error_of([&] { read_hand_yaml(ALLGRASP_SOURCE_DIR); }), ALLGRASP_SOURCE_DIR,
                 "cannot open the file");
}

TEST(HandYaml, ReadFromDisk) {
  const fs::path dir =
      fs::temp_directory_path() / ("allgrasp_hand_yaml_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "hand.yaml") << kHand;
  std::ofstream(dir / "g.yaml") << kGrasp;
  const Grasp g = read_grasp_yaml((dir / "g.yaml").string());
  EXPECT_TRUE(fs::equivalent(g.hand, dir / "hand.yaml"));
  const HandModel hand = read_hand_yaml(g.hand);
  EXPECT_EQ(hand.fingers.size(), 2u);
  EXPECT_NO_THROW(check_grasp_against_hand(g, hand));
  // The same through read_grasp_problem: the grasp's own hand, or the one given instead.
  const GraspProblem p = read_grasp_problem((dir / "g.yaml").string());
  EXPECT_EQ(p.hand.fingers.size(), 2u);
  EXPECT_EQ(p.grasp.contacts.size(), 2u);
  std::ofstream(dir / "nohand.yaml") << replace(kGrasp, "hand: hand.yaml\n", "");
  const std::string nohand = (dir / "nohand.yaml").string();
  EXPECT_MESSAGE(error_of([&] { read_grasp_problem(nohand); }), nohand, "no hand");
  EXPECT_EQ(read_grasp_problem(nohand, (dir / "hand.yaml").string()).hand.fingers.size(), 2u);
  EXPECT_MESSAGE(error_of([&] { read_grasp_problem(nohand, (dir / "missing.yaml").string()); }),
                 (dir / "missing.yaml").string(), "cannot open the file");
  fs::remove_all(dir);
}

TEST(HandYaml, SyntaxError) {
  const std::string h = hand_error("name: x\nfingers: [\n  {name: a,\n");
  EXPECT_NE(h.find("myhand.yaml:"), std::string::npos) << h;
  EXPECT_NE(h.find("YAML syntax error"), std::string::npos) << h;
  // The line is reported (1-based).
  const std::string h2 = hand_error("name: x\nfingers:\n  - name: a\n   base: [1, 2, 3]\n");
  EXPECT_NE(h2.find("myhand.yaml:4"), std::string::npos) << h2;
  EXPECT_NE(grasp_error("contacts: {a: [}").find("YAML syntax error"), std::string::npos);
  EXPECT_HAND_ERROR("", "myhand.yaml", "empty");
  EXPECT_HAND_ERROR("[1, 2]", "myhand.yaml", "expected a mapping");
}

TEST(HandYaml, MissingFields) {
  EXPECT_HAND_ERROR(replace(kHand, "    tip_normal: [0, 0, 1]\n", ""), "fingers[0].tip_normal",
                    "missing");
  EXPECT_HAND_ERROR(replace(kHand, "  - name: thumb\n", "  - nam: thumb\n"), "fingers[1].nam",
                    "unknown key");
  EXPECT_HAND_ERROR("name: x\n", "fingers", "missing");
  EXPECT_HAND_ERROR("name: x\nfingers: []\n", "fingers", "at least one finger");
  EXPECT_GRASP_ERROR("hand: h.yaml\n", "contacts", "missing");
  EXPECT_GRASP_ERROR("contacts: []\n", "contacts", "at least one contact");
  EXPECT_GRASP_ERROR(replace(kGrasp, ", normal: [0, 0, 1]", ""), "contacts[0].normal", "missing");
  EXPECT_GRASP_ERROR(replace(kGrasp, "joints: [3, 4]", "joint: [3, 4]"), "couplings[0].joint",
                     "unknown key");
}

TEST(HandYaml, UnknownTopLevelKey) {
  EXPECT_HAND_ERROR(replace(kHand, "couplings:", "coupling:"), "myhand.yaml: coupling",
                    "unknown key 'coupling'");
  EXPECT_GRASP_ERROR(replace(kGrasp, "object_in_world:", "object_in_wrld:"), "object_in_wrld",
                     "unknown key 'object_in_wrld'");
  EXPECT_HAND_ERROR(kHand + "name: again\n", "name", "twice");
}

TEST(HandYaml, WrongTypes) {
  EXPECT_HAND_ERROR(replace(kHand, "base: [10, 20, 30]", "base: here"), "fingers[0].base",
                    "expected a list of 3 numbers");
  EXPECT_HAND_ERROR(replace(kHand, "base: [10, 20, 30]", "base: [10, 20]"), "fingers[0].base",
                    "got 2 items");
  EXPECT_HAND_ERROR(replace(kHand, "base: [10, 20, 30]", "base: [10, 20, abc]"),
                    "fingers[0].base[2]", "expected a number, got 'abc'");
  EXPECT_HAND_ERROR(replace(kHand, "base: [10, 20, 30]", "base: [10, [20], 30]"),
                    "fingers[0].base[1]", "expected a number");
  EXPECT_HAND_ERROR(replace(kHand, "tip: [0, 20, 10]", "tip: {x: 0}"), "fingers[0].tip",
                    "expected a list of 3 numbers");
  EXPECT_HAND_ERROR(replace(kHand, "fingers:\n", "fingers: 3\nx:\n"), "fingers", "");
  EXPECT_HAND_ERROR(replace(kHand, "  - name: index\n", "  - name: [index]\n"), "fingers[0].name",
                    "expected a name");
  EXPECT_GRASP_ERROR(replace(kGrasp, "point: [1, 2, 3]", "point: [1, 2, true]"),
                     "contacts[0].point[2]", "expected a number");
}

TEST(HandYaml, NonFinite) {
  EXPECT_HAND_ERROR(replace(kHand, "base: [10, 20, 30]", "base: [10, .nan, 30]"),
                    "fingers[0].base[1]", "finite");
  EXPECT_HAND_ERROR(replace(kHand, "base: [10, 20, 30]", "base: [10, 20, .inf]"),
                    "fingers[0].base[2]", "finite");
  EXPECT_HAND_ERROR(replace(kHand, "[-15, 15], [90, 270]", "[-.inf, 15], [90, 270]"),
                    "fingers[1].limits[0][0]", "finite");
  EXPECT_HAND_ERROR(replace(kHand, "base: [10, 20, 30]", "base: [10, 1e999, 30]"),
                    "fingers[0].base[1]", "");
  EXPECT_GRASP_ERROR(replace(kGrasp, "[1, 0, 0, 200]", "[1, 0, 0, -.inf]"), "object_in_world[1][3]",
                     "finite");
}

TEST(HandYaml, Units) {
  EXPECT_HAND_ERROR(replace(kHand, "length: mm", "length: cm"), "units.length",
                    "unknown length unit 'cm'");
  EXPECT_HAND_ERROR(replace(kHand, "angle: deg", "angle: grad"), "units.angle",
                    "unknown angle unit 'grad'");
  EXPECT_HAND_ERROR(replace(kHand, "angle: deg", "angel: deg"), "units.angel", "unknown key");
  EXPECT_GRASP_ERROR(replace(kGrasp, "units: {length: mm}", "units: mm"), "units",
                     "expected a mapping");
  // Grasp lengths in metres by default.
  const Grasp g = parse_grasp_yaml(replace(kGrasp, "units: {length: mm}\n", ""), "g.yaml");
  EXPECT_EQ(g.contacts[0].point.z(), 3.0);
  EXPECT_EQ((*g.object_in_world)(2, 3), 300.0);
}

TEST(HandYaml, AxesNormalisedOrRefused) {
  // Small error: normalised silently.
  const HandModel h = parse_hand_yaml(
      replace(kHand, "abduction_axis: [1, 0, 0]", "abduction_axis: [1.0005, 0.0003, 0]"), "h.yaml");
  EXPECT_NEAR(h.fingers[0].paper->abduction_axis.norm(), 1, 1e-15);
  EXPECT_NEAR(h.fingers[0].paper->zero_flexion_axis.norm(), 1, 1e-15);
  // zero_flexion_axis orthogonalised against the abduction axis.
  EXPECT_NEAR(h.fingers[0].paper->abduction_axis.dot(h.fingers[0].paper->zero_flexion_axis), 0,
              1e-15);
  const HandModel h2 = parse_hand_yaml(
      replace(kHand, "zero_flexion_axis: [0, 1, 0]", "zero_flexion_axis: [0.0008, 1, 0.0002]"),
      "h.yaml");
  EXPECT_NEAR(h2.fingers[0].paper->zero_flexion_axis.norm(), 1, 1e-15);
  EXPECT_NEAR(h2.fingers[0].paper->abduction_axis.dot(h2.fingers[0].paper->zero_flexion_axis), 0,
              1e-15);
  const Grasp g =
      parse_grasp_yaml(replace(kGrasp, "normal: [0, 0, 1]", "normal: [0, 0, 0.9995]"), "g.yaml");
  EXPECT_NEAR(g.contacts[0].normal.norm(), 1, 1e-15);
  // The MA-I grasp files write normals to 4 digits (norm off by ~1e-5).
  EXPECT_NEAR(
      parse_grasp_yaml(replace(kGrasp, "normal: [0, 0, 1]", "normal: [0.7071, 0, 0.7071]"), "g")
          .contacts[0]
          .normal.norm(),
      1, 1e-15);

  // Large error: refused, with the norm.
  EXPECT_HAND_ERROR(replace(kHand, "abduction_axis: [1, 0, 0]", "abduction_axis: [1.01, 0, 0]"),
                    "fingers[0].abduction_axis", "norm is 1.01");
  EXPECT_HAND_ERROR(replace(kHand, "tip_normal: [0, 0, 1]", "tip_normal: [0, 0, 0]"),
                    "fingers[0].tip_normal", "unit vector");
  EXPECT_GRASP_ERROR(replace(kGrasp, "normal: [1, 0, 0]", "normal: [2, 0, 0]"),
                     "contacts[1].normal", "norm is 2");
  // Not orthogonal.
  EXPECT_HAND_ERROR(
      replace(kHand, "zero_flexion_axis: [0, 1, 0]", "zero_flexion_axis: [0.1, 0.99498744, 0]"),
      "fingers[0].zero_flexion_axis", "orthogonal");
  EXPECT_HAND_ERROR(
      replace(kHand, "zero_flexion_axis: [0, -1, 0]", "zero_flexion_axis: [-1, 0, 0]"),
      "fingers[1].zero_flexion_axis", "orthogonal");
}

TEST(HandYaml, Phalanges) {
  EXPECT_HAND_ERROR(replace(kHand, "phalanges: [50, 40]", "phalanges: [50, 0]"),
                    "fingers[0].phalanges[1]", "positive");
  EXPECT_HAND_ERROR(replace(kHand, "phalanges: [70, 60]", "phalanges: [-70, 60]"),
                    "fingers[1].phalanges[0]", "positive");
  EXPECT_HAND_ERROR(replace(kHand, "phalanges: [50, 40]", "phalanges: [50, 40, 30]"),
                    "fingers[0].phalanges", "two phalanx lengths");
  EXPECT_HAND_ERROR(replace(kHand, "phalanges: [50, 40]", "phalanges: 50"), "fingers[0].phalanges",
                    "two phalanx lengths");
}

TEST(HandYaml, Limits) {
  const std::string index_limits = "[[-15, 15], [-90, 0], [0, 90], [0, 90]]";
  EXPECT_HAND_ERROR(replace(kHand, index_limits, "[[-15, 15], [-90, 0], [0, 90]]"),
                    "fingers[0].limits", "four [lo, hi] pairs");
  EXPECT_HAND_ERROR(replace(kHand, index_limits, "[[-15, 15], [-90, 0], [0, 90], [0, 90], [0, 1]]"),
                    "fingers[0].limits", "four [lo, hi] pairs");
  EXPECT_HAND_ERROR(replace(kHand, index_limits, "[[-15, 15], [-90, 0, 3], [0, 90], [0, 90]]"),
                    "fingers[0].limits[1]", "a pair [lo, hi]");
  EXPECT_HAND_ERROR(replace(kHand, index_limits, "[[-15, 15], [-90, 0], [90, 0], [0, 90]]"),
                    "fingers[0].limits[2]", "phi_3");
  EXPECT_HAND_ERROR(replace(kHand, index_limits, "[[-15, 15], [-90, 0], [0, 90], [0, 361]]"),
                    "fingers[0].limits[3]", "full turn");
  // A full turn is allowed.
  EXPECT_NO_THROW(parse_hand_yaml(
      replace(kHand, index_limits, "[[-180, 180], [-90, 0], [0, 90], [0, 90]]"), "h.yaml"));
  std::string rad = replace(kHand, "angle: deg", "angle: rad");
  rad = replace(rad, index_limits, "[[-0.2, 0.2], [-1, 0], [0, 1], [0, 6.3]]");
  rad = replace(rad, "[90, 270]", "[1, 4]");
  EXPECT_HAND_ERROR(rad, "fingers[0].limits[3]", "full turn");
}

TEST(HandYaml, FingerNames) {
  EXPECT_HAND_ERROR(replace(kHand, "name: thumb", "name: index"), "fingers[1].name",
                    "already used by fingers[0]");
  EXPECT_HAND_ERROR(replace(kHand, "name: thumb", "name: ''"), "fingers[1].name", "empty");
  EXPECT_HAND_ERROR(replace(kHand, "name: thumb", "name:"), "fingers[1].name", "");
}

TEST(HandYaml, Couplings) {
  const std::string c = "couplings: [{finger: index, joints: [3, 4]}]";
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: [{finger: index, joints: [3, 5]}]"),
                    "couplings[0].joints[1]", "1 to 4");
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: [{finger: index, joints: [0, 2]}]"),
                    "couplings[0].joints[0]", "1 to 4");
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: [{finger: index, joints: [2, 2]}]"),
                    "couplings[0].joints", "two different joints");
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: [{finger: index, joints: [2]}]"),
                    "couplings[0].joints", "two joint numbers");
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: [{finger: index, joints: [2.5, 3]}]"),
                    "couplings[0].joints[0]", "joint number");
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: [{finger: pinky, joints: [3, 4]}]"),
                    "couplings[0].finger", "no finger named 'pinky'");
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: [{joints: [3, 4]}]"), "couplings[0].finger",
                    "missing");
  EXPECT_HAND_ERROR(replace(kHand, c, "couplings: {finger: index}"), "couplings",
                    "expected a list");
  // Quoted, numbers are joint names (LEAP's joints are named "0" to "15"), as `plant` writes.
  const Grasp named = parse_grasp_yaml(
      replace(kGrasp, "couplings: [{finger: thumb, joints: [3, 4]}]",
              "couplings: [{joints: [\"2\", \"3\"]}, {joints: ['6', '7'], offset: 0.1}]"),
      "g.yaml");
  ASSERT_EQ(named.couplings.size(), 2u);
  EXPECT_EQ(named.couplings[0].first, "2");
  EXPECT_EQ(named.couplings[0].second, "3");
  EXPECT_EQ(named.couplings[1].first, "6");
  EXPECT_EQ(named.couplings[1].finger, "");
  // Grasp couplings: joints checked at parse time, finger must have a contact.
  const std::string gc = "couplings: [{finger: thumb, joints: [3, 4]}]";
  EXPECT_GRASP_ERROR(replace(kGrasp, gc, "couplings: [{finger: thumb, joints: [4, 4]}]"),
                     "couplings[0].joints", "two different joints");
  EXPECT_GRASP_ERROR(replace(kGrasp, gc, "couplings: [{finger: ring, joints: [3, 4]}]"),
                     "couplings[0].finger", "no contact");
}

TEST(HandYaml, GraspContacts) {
  EXPECT_GRASP_ERROR(replace(kGrasp, "finger: thumb, point", "finger: index, point"),
                     "contacts[1].finger", "already has a contact");
  EXPECT_GRASP_ERROR(replace(kGrasp, "contacts:\n", "contacts: 1\nx:\n"), "contacts", "");
  EXPECT_GRASP_ERROR(replace(kGrasp, "- {finger: index", "- [finger: index"), "mygrasp.yaml", "");
  EXPECT_GRASP_ERROR(replace(kGrasp, "hand: hand.yaml", "hand: [a]"), "hand", "expected a name");
}

TEST(HandYaml, ObjectInWorld) {
  const std::string t = "[[0, -1, 0, 100], [1, 0, 0, 200], [0, 0, 1, 300], [0, 0, 0, 1]]";
  EXPECT_GRASP_ERROR(
      replace(kGrasp, t, "[[0, -1, 0, 100], [1, 0, 0, 200], [0, 0, 1, 300], [0, 0, 1, 1]]"),
      "object_in_world[3]", "0, 0, 0, 1");
  EXPECT_GRASP_ERROR(replace(kGrasp, t, "[[0, -1, 0, 100], [1, 0, 0, 200], [0, 0, 1, 300]]"),
                     "object_in_world", "4x4");
  EXPECT_GRASP_ERROR(
      replace(kGrasp, t, "[[0, -1, 0, 100], [1, 0, 0], [0, 0, 1, 300], [0, 0, 0, 1]]"),
      "object_in_world[1]", "row of 4");
  EXPECT_GRASP_ERROR(
      replace(kGrasp, t, "[[0, -1, 0, 100], [1, 0.001, 0, 200], [0, 0, 1, 300], [0, 0, 0, 1]]"),
      "object_in_world", "orthonormal");
  EXPECT_GRASP_ERROR(
      replace(kGrasp, t, "[[0, -1, 0, 100], [1, 0, 0, 200], [0, 0, -1, 300], [0, 0, 0, 1]]"),
      "object_in_world", "reflection");
  EXPECT_GRASP_ERROR(replace(kGrasp, t, "identity"), "object_in_world", "4x4");
}

TEST(HandYaml, CheckGraspAgainstHand) {
  const HandModel hand = parse_hand_yaml(kHand, "myhand.yaml");
  const Grasp good = parse_grasp_yaml(kGrasp, "dir/mygrasp.yaml");
  const auto check = [&](const Grasp& g) {
    return error_of([&] { check_grasp_against_hand(g, hand); });
  };
  Grasp g = good;
  g.contacts[1].finger = "pinky";
  EXPECT_MESSAGE(check(g), "mygrasp.yaml: contacts[1].finger", "no finger named 'pinky'");
  g = good;
  g.contacts[1].finger = "index";
  EXPECT_MESSAGE(check(g), "mygrasp.yaml: contacts[1].finger", "already has a contact");
  g = good;
  g.couplings[0].finger = "pinky";
  EXPECT_MESSAGE(check(g), "mygrasp.yaml: couplings[0].finger", "no finger named 'pinky'");
  // A finger of the hand without a contact in this grasp.
  g = good;
  g.contacts.pop_back();
  EXPECT_MESSAGE(check(g), "mygrasp.yaml: couplings[0].finger", "no contact");
  g = good;
  g.couplings[0].second_joint = 5;
  EXPECT_MESSAGE(check(g), "mygrasp.yaml: couplings[0].joints", "1 to 4");
  g = good;
  g.couplings[0].second_joint = g.couplings[0].first_joint;
  EXPECT_MESSAGE(check(g), "mygrasp.yaml: couplings[0].joints", "two different joints");
  // A parsed grasp naming a finger the hand lacks.
  const Grasp ring =
      parse_grasp_yaml(replace(replace(kGrasp, "finger: thumb, point", "finger: ring, point"),
                               "finger: thumb, joints", "finger: ring, joints"),
                       "dir/mygrasp.yaml");
  EXPECT_MESSAGE(check(ring), "contacts[1].finger", "no finger named 'ring'");
}

// Random byte flips, insertions and deletions never crash: the result parses or is refused
// with an InputError.
// Collision geometry (issue 29): link radii per finger, the palm's and the object's solids,
// in the file's length unit; bad values refused naming the field.
TEST(HandYaml, CollisionGeometry) {
  const HandModel plain = parse_hand_yaml(kHand, "myhand.yaml");
  EXPECT_EQ(plain.fingers[0].link_radius, kDefaultLinkRadius);
  EXPECT_FALSE(plain.palm);
  const std::string tip = "tip_normal: [0, 0, 1]\n    limits: [[-15, 15], [-90, 0]";
  std::string text = replace(kHand, tip,
                             "tip_normal: [0, 0, 1]\n    link_radius: 8\n    limits: [[-15, 15], "
                             "[-90, 0]");
  text += "palm_shape: {shape: box, center: [0, 0, 40], size: [20, 100, 80]}\n";
  const HandModel hand = parse_hand_yaml(text, "myhand.yaml");
  EXPECT_DOUBLE_EQ(hand.fingers[0].link_radius, 0.008);
  EXPECT_EQ(hand.fingers[1].link_radius, kDefaultLinkRadius);
  ASSERT_TRUE(hand.palm);
  EXPECT_EQ(hand.palm->shape, Solid::Shape::kBox);
  EXPECT_DOUBLE_EQ(hand.palm->center.z(), 0.04);
  EXPECT_DOUBLE_EQ(hand.palm->half_size.y(), 0.05);
  const std::string capsule_palm =
      "palm_shape: {shape: capsule, from: [0, -50, 0], to: [0, 50, 0], radius: 15}\n";
  const HandModel capsule = parse_hand_yaml(kHand + capsule_palm, "myhand.yaml");
  ASSERT_TRUE(capsule.palm);
  EXPECT_EQ(capsule.palm->shape, Solid::Shape::kCapsule);
  EXPECT_DOUBLE_EQ(capsule.palm->from.y(), -0.05);
  EXPECT_DOUBLE_EQ(capsule.palm->radius, 0.015);

  EXPECT_HAND_ERROR(replace(text, "link_radius: 8", "link_radius: -2"), "fingers[0].link_radius",
                    "positive length");
  EXPECT_HAND_ERROR(replace(text, "link_radius: 8", "link_radius: 0"), "fingers[0].link_radius",
                    "positive length");
  EXPECT_HAND_ERROR(replace(text, "link_radius: 8", "link_radius: thick"), "fingers[0].link_radius",
                    "expected a number");
  EXPECT_HAND_ERROR(replace(text, "size: [20, 100, 80]", "size: [20, -100, 80]"),
                    "palm_shape.size[1]", "positive length");
  EXPECT_HAND_ERROR(replace(text, "size: [20, 100, 80]", "size: [20, 100]"), "palm_shape.size",
                    "three edge lengths");
  EXPECT_HAND_ERROR(replace(text, "shape: box", "shape: cone"), "palm_shape.shape",
                    "unknown shape 'cone'");
  EXPECT_HAND_ERROR(replace(text, "shape: box, ", ""), "palm_shape.shape", "missing");
  EXPECT_HAND_ERROR(replace(text, "size:", "radius:"), "palm_shape.radius", "unknown key");
  EXPECT_HAND_ERROR(replace(kHand + capsule_palm, "radius: 15", "radius: -15"), "palm_shape.radius",
                    "positive length");
  EXPECT_HAND_ERROR(replace(kHand + capsule_palm, "to: [0, 50, 0], ", ""), "palm_shape.to",
                    "missing");
  EXPECT_HAND_ERROR(kHand + "palm_shape: box\n", "palm_shape", "expected a mapping");

  const std::string sphere = "object: {shape: sphere, center: [0, 0, 5], radius: 30}\n";
  const Grasp grasp = parse_grasp_yaml(kGrasp + sphere, "dir/mygrasp.yaml");
  ASSERT_TRUE(grasp.object);
  EXPECT_EQ(grasp.object->shape, Solid::Shape::kSphere);
  EXPECT_DOUBLE_EQ(grasp.object->radius, 0.03);
  EXPECT_DOUBLE_EQ(grasp.object->center.z(), 0.005);
  EXPECT_FALSE(parse_grasp_yaml(kGrasp, "dir/mygrasp.yaml").object);
  EXPECT_GRASP_ERROR(kGrasp + replace(sphere, "radius: 30", "radius: -30"), "object.radius",
                     "positive length");
  EXPECT_GRASP_ERROR(kGrasp + replace(sphere, "center: [0, 0, 5]", "center: [0, 5]"),
                     "object.center", "3 numbers");
  EXPECT_GRASP_ERROR(kGrasp + replace(sphere, "center: [0, 0, 5]", "centre: [0, 0, 5]"),
                     "object.centre", "unknown key");
  EXPECT_GRASP_ERROR(kGrasp + replace(sphere, "radius: 30", "radius: .inf"), "object.radius",
                     "finite");
}

TEST(HandYaml, FuzzMutationsNeverCrash) {
  std::mt19937 rng(12345);
  const std::string alphabet = "[]{}:,-#'\"\n 0123456789.e+-abcxyz&*!|>%@`\t\\";
  int parsed = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const bool grasp = trial % 4 == 3;
    std::string text = grasp ? kGrasp : kHand;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = static_cast<char>(rng() % 256);
          break;
        case 1:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 2:
          text.erase(at, 1 + rng() % 8);
          break;
        default:
          text.insert(at, 1, alphabet[rng() % alphabet.size()]);
      }
    }
    try {
      if (grasp) {
        const Grasp g = parse_grasp_yaml(text, "fuzz.yaml");
        for (const auto& c : g.contacts) EXPECT_NEAR(c.normal.norm(), 1, 1e-12);
      } else {
        const HandModel h = parse_hand_yaml(text, "fuzz.yaml");
        EXPECT_FALSE(h.fingers.empty());
        for (const auto& f : h.fingers) {
          EXPECT_NEAR(f.paper->abduction_axis.norm(), 1, 1e-12);
          EXPECT_GT(f.paper->proximal, 0);
          for (const auto& l : f.paper->limits) EXPECT_FALSE(l.is_empty());
        }
      }
      ++parsed;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("fuzz.yaml"), std::string::npos) << e.what();
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << text;
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace allgrasp
