// Reading robot descriptions (design.md section 4): the three shipped hands (facts from
// ../shared/data/hands/README.md), forward kinematics two ways on every finger, and small
// hand-written MJCF and URDF files whose frames are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

#include <unistd.h>

#include "allgrasp/hand/RobotDescription.hpp"
#include "allgrasp/io/MjcfReader.hpp"
#include "allgrasp/io/RobotDescriptionFile.hpp"
#include "allgrasp/io/UrdfReader.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path hands_dir() { return fs::path(ALLGRASP_SHARED_DATA) / "hands"; }
std::string allegro() {
  return (hands_dir() / "allegro/allegro_hand_description_right.urdf").string();
}
std::string leap() { return (hands_dir() / "leap/LEAP_Hand_Sim_robot.urdf").string(); }
std::string shadow() { return (hands_dir() / "shadow/menagerie_right_hand.xml").string(); }

#define SKIP_WITHOUT_HANDS()                  \
  if (!fs::exists(hands_dir() / "README.md")) \
  GTEST_SKIP() << "no shared data at " << hands_dir().string()

std::vector<std::string> names(const DescriptionChain& chain) {
  std::vector<std::string> result;
  for (const ChainJoint& joint : chain.joints) result.push_back(joint.name);
  return result;
}

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b).norm() < 1e-9;
}

Eigen::Isometry3d motion(const DescriptionJoint& joint, double position) {
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      return Eigen::Isometry3d(Eigen::AngleAxisd(position, joint.axis));
    case JointType::kPrismatic:
      return Eigen::Translation3d(position * joint.axis) * Eigen::Isometry3d::Identity();
    default:
      return Eigen::Isometry3d::Identity();
  }
}

// The tip link's frame in the palm's, walking the description's joints (origin, then motion)
// from the palm down; positions by joint name (0 when absent).
Eigen::Isometry3d walk_description(const RobotDescription& description, const std::string& palm,
                                   const std::string& tip,
                                   const std::map<std::string, double>& positions) {
  std::vector<const DescriptionJoint*> path;
  for (std::string link = tip; link != palm;) {
    const DescriptionJoint* parent = nullptr;
    for (const DescriptionJoint& joint : description.joints)
      if (joint.child == link) parent = &joint;
    if (!parent) throw std::logic_error(tip + " not below " + palm);
    path.push_back(parent);
    link = parent->parent;
  }
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    auto position = positions.find((*it)->name);
    frame =
        frame * (*it)->origin * motion(**it, position == positions.end() ? 0.0 : position->second);
  }
  return frame;
}

// The same from the chain alone: a product of exponentials, each a rotation about the line
// through the joint's point along its axis (palm frame, zero configuration).
Eigen::Isometry3d product_of_exponentials(const DescriptionChain& chain,
                                          const std::map<std::string, double>& positions) {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (const ChainJoint& joint : chain.joints)
    frame = frame * Eigen::Translation3d(joint.point) *
            Eigen::AngleAxisd(positions.at(joint.name), joint.axis) *
            Eigen::Translation3d(-joint.point);
  return frame * chain.tip_frame;
}

// Random positions within each chain joint's limits (within [-pi, pi] when unlimited).
std::map<std::string, double> random_positions(const DescriptionChain& chain, test::Rng& rng) {
  std::map<std::string, double> positions;
  for (const ChainJoint& joint : chain.joints) {
    const double lo = std::max(joint.limits.lo(), -kPi), hi = std::min(joint.limits.hi(), kPi);
    positions[joint.name] = test::uniform(rng, lo, hi);
  }
  return positions;
}

void expect_forward_kinematics_agree(const RobotDescription& description, const std::string& palm,
                                     const std::string& tip) {
  const DescriptionChain chain = chain_between(description, palm, tip);
  ASSERT_FALSE(chain.joints.empty()) << tip;
  test::Rng rng(23);
  for (int trial = 0; trial < 50; ++trial) {
    const auto positions = random_positions(chain, rng);
    const Eigen::Matrix4d walked = walk_description(description, palm, tip, positions).matrix();
    const Eigen::Matrix4d exponentials = product_of_exponentials(chain, positions).matrix();
    EXPECT_LT((walked - exponentials).cwiseAbs().maxCoeff(), 1e-12) << tip << " trial " << trial;
  }
  EXPECT_LT((walk_description(description, palm, tip, {}).matrix() - chain.tip_frame.matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
}

TEST(RobotDescriptionAllegro, IndexChainAndPhalanges) {
  SKIP_WITHOUT_HANDS();
  const RobotDescription hand = read_robot_description(allegro());
  EXPECT_EQ(hand.file, allegro());
  const DescriptionChain index = chain_between(hand, "palm_link", "link_3.0_tip");
  EXPECT_EQ(names(index),
            (std::vector<std::string>{"joint_0.0", "joint_1.0", "joint_2.0", "joint_3.0"}));
  const auto& j = index.joints;
  EXPECT_NEAR((j[1].point - j[2].point).norm(), 0.054, 1e-12);
  EXPECT_NEAR((j[2].point - j[3].point).norm(), 0.0384, 1e-12);
  EXPECT_NEAR((index.tip_frame.translation() - j[3].point).norm(), 0.0267, 1e-12);
  // An abduction joint, then three parallel flexions orthogonal to it (the paper's finger).
  EXPECT_TRUE(parallel(j[1].axis, j[2].axis) && parallel(j[2].axis, j[3].axis));
  EXPECT_NEAR(j[0].axis.dot(j[1].axis), 0, 1e-12);
  EXPECT_EQ(j[0].limits, Interval(-0.47, 0.47));
  EXPECT_EQ(j[3].limits, Interval(-0.227, 1.618));
  for (const ChainJoint& joint : j) {
    EXPECT_NEAR(joint.axis.norm(), 1, 1e-15);
    EXPECT_FALSE(joint.mimic);
  }
  // Fingers extend along +z.
  EXPECT_GT(index.tip_frame.translation().z(), 0.1);
}

TEST(RobotDescriptionAllegro, ThumbAndTheOtherFingers) {
  SKIP_WITHOUT_HANDS();
  const RobotDescription hand = read_urdf(allegro());
  const DescriptionChain thumb = chain_between(hand, "palm_link", "link_15.0_tip");
  EXPECT_EQ(names(thumb),
            (std::vector<std::string>{"joint_12.0", "joint_13.0", "joint_14.0", "joint_15.0"}));
  // Only the last two are parallel; the base rotates about (nearly) -z of the palm.
  EXPECT_TRUE(parallel(thumb.joints[2].axis, thumb.joints[3].axis));
  EXPECT_FALSE(parallel(thumb.joints[0].axis, thumb.joints[1].axis));
  EXPECT_FALSE(parallel(thumb.joints[1].axis, thumb.joints[2].axis));
  EXPECT_LT(thumb.joints[0].axis.z(), -0.99);
  EXPECT_EQ(names(chain_between(hand, "palm_link", "link_7.0_tip")),
            (std::vector<std::string>{"joint_4.0", "joint_5.0", "joint_6.0", "joint_7.0"}));
  EXPECT_EQ(names(chain_between(hand, "palm_link", "link_11.0_tip")),
            (std::vector<std::string>{"joint_8.0", "joint_9.0", "joint_10.0", "joint_11.0"}));
  int revolute = 0;
  for (const DescriptionJoint& joint : hand.joints) {
    revolute += joint.type == JointType::kRevolute;
    EXPECT_FALSE(joint.mimic);
  }
  EXPECT_EQ(revolute, 16);
  for (const char* tip : {"link_3.0_tip", "link_7.0_tip", "link_11.0_tip", "link_15.0_tip"})
    expect_forward_kinematics_agree(hand, "palm_link", tip);
}

TEST(RobotDescriptionLeap, JointOrderAndForwardKinematics) {
  SKIP_WITHOUT_HANDS();
  const RobotDescription hand = read_robot_description(leap());
  const std::map<std::string, std::vector<std::string>> fingers{
      {"fingertip", {"1", "0", "2", "3"}},
      {"fingertip_2", {"5", "4", "6", "7"}},
      {"fingertip_3", {"9", "8", "10", "11"}},
      {"thumb_fingertip", {"12", "13", "14", "15"}}};
  for (const auto& [tip, order] : fingers) {
    const DescriptionChain chain = chain_between(hand, "palm_lower", tip);
    EXPECT_EQ(names(chain), order) << tip;
    expect_forward_kinematics_agree(hand, "palm_lower", tip);
  }
  // Fingers: MCP flexion, abduction orthogonal to it, then PIP and DIP parallel to each other
  // and to the MCP flexion at zero abduction.
  const DescriptionChain index = chain_between(hand, "palm_lower", "fingertip");
  const auto& j = index.joints;
  EXPECT_NEAR(j[0].axis.dot(j[1].axis), 0, 1e-9);
  EXPECT_TRUE(parallel(j[2].axis, j[3].axis));
  EXPECT_TRUE(parallel(j[0].axis, j[2].axis));
  // The abduction axis is 38.1 mm from the MCP axis (their common perpendicular).
  EXPECT_NEAR(std::abs((j[1].point - j[0].point).dot(j[0].axis.cross(j[1].axis))), 0.0381, 1e-12);
  // Thumb: three mutually perpendicular axes among the four.
  const DescriptionChain thumb = chain_between(hand, "palm_lower", "thumb_fingertip");
  EXPECT_NEAR(thumb.joints[0].axis.dot(thumb.joints[1].axis), 0, 1e-9);
  EXPECT_NEAR(thumb.joints[1].axis.dot(thumb.joints[2].axis), 0, 1e-9);
}

TEST(RobotDescriptionShadow, FingersThumbAndLittleFinger) {
  SKIP_WITHOUT_HANDS();
  const RobotDescription hand = read_robot_description(shadow());
  EXPECT_EQ(hand.name, "right_shadow_hand");
  const DescriptionChain first = chain_between(hand, "rh_palm", "rh_ffdistal");
  EXPECT_EQ(names(first), (std::vector<std::string>{"rh_FFJ4", "rh_FFJ3", "rh_FFJ2", "rh_FFJ1"}));
  // The first finger's distal frame: knuckle at (33, 0, 95) mm, then 45 and 25 mm along +z, no
  // rotation; the joints' points are the body origins (joint pos 0).
  EXPECT_LT((first.tip_frame.translation() - Eigen::Vector3d(0.033, 0, 0.165)).norm(), 1e-15);
  EXPECT_LT((first.tip_frame.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_LT((first.joints[3].point - Eigen::Vector3d(0.033, 0, 0.165)).norm(), 1e-15);
  EXPECT_LT((first.joints[2].point - Eigen::Vector3d(0.033, 0, 0.140)).norm(), 1e-15);
  EXPECT_LT((first.joints[0].axis - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);  // knuckle class
  for (int i = 1; i < 4; ++i)
    EXPECT_LT((first.joints[i].axis - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);  // right_hand
  EXPECT_EQ(first.joints[0].limits, Interval(-0.349066, 0.349066));
  EXPECT_EQ(first.joints[1].limits, Interval(-0.261799, 1.5708));
  EXPECT_EQ(first.joints[3].limits, Interval(0, 1.5708));
  // The ring finger's knuckle overrides its class's axis.
  EXPECT_LT(
      (chain_between(hand, "rh_palm", "rh_rfdistal").joints[0].axis - Eigen::Vector3d(0, 1, 0))
          .norm(),
      1e-15);

  const DescriptionChain thumb = chain_between(hand, "rh_palm", "rh_thdistal");
  EXPECT_EQ(names(thumb),
            (std::vector<std::string>{"rh_THJ5", "rh_THJ4", "rh_THJ3", "rh_THJ2", "rh_THJ1"}));
  // THJ5 is about -z of rh_thbase, which is turned 45 degrees about y.
  const Eigen::Quaterniond thbase = Eigen::Quaterniond(0.92388, 0, 0.382683, 0).normalized();
  EXPECT_LT((thumb.joints[0].axis - thbase * Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  EXPECT_LT((thumb.joints[0].axis - Eigen::Vector3d(-std::sqrt(0.5), 0, -std::sqrt(0.5))).norm(),
            2e-6);
  EXPECT_EQ(thumb.joints[0].limits, Interval(-1.0472, 1.0472));
  const DescriptionChain little = chain_between(hand, "rh_palm", "rh_lfdistal");
  EXPECT_EQ(names(little),
            (std::vector<std::string>{"rh_LFJ5", "rh_LFJ4", "rh_LFJ3", "rh_LFJ2", "rh_LFJ1"}));
  EXPECT_NEAR(little.joints[0].axis.norm(), 1, 1e-15);
  EXPECT_NEAR(little.joints[0].axis.x() / little.joints[0].axis.z(), 0.573576 / 0.819152, 1e-12);
  // Tendons are not couplings.
  for (const DescriptionJoint& joint : hand.joints) EXPECT_FALSE(joint.mimic) << joint.name;
  // The wrist lies above the palm, not on any finger.
  EXPECT_EQ(names(chain_between(hand, "rh_forearm", "rh_palm")),
            (std::vector<std::string>{"rh_WRJ2", "rh_WRJ1"}));
  for (const char* tip :
       {"rh_ffdistal", "rh_mfdistal", "rh_rfdistal", "rh_lfdistal", "rh_thdistal"})
    expect_forward_kinematics_agree(hand, "rh_palm", tip);
}

// A temporary file holding `text`, removed with the object.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& name, const std::string& text)
      : path_(fs::temp_directory_path() /
              ("allgrasp_description_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path_) << text;
  }
  ~TemporaryFile() { fs::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

Eigen::Isometry3d translation(double x, double y, double z) {
  return Eigen::Translation3d(x, y, z) * Eigen::Isometry3d::Identity();
}
Eigen::Isometry3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis.normalized()));
}
double degrees(double angle) { return angle * kPi / 180; }

// Defaults and childclass, euler / axisangle / xyaxes / zaxis / quat in degrees, a body with
// two joints (one off the body origin), ref, limited, and joint equalities.
const char* kTestMjcf = R"(<mujoco model="test">
  <compiler angle="degree"/>
  <default>
    <joint axis="0 1 0" range="-30 60"/>
    <default class="flex">
      <joint range="0 90"/>
      <default class="tip"><joint axis="2 0 0"/></default>
    </default>
  </default>
  <worldbody>
    <body name="palm" pos="0.1 0 0" euler="0 0 90">
      <body name="a" pos="0 0 0.05" axisangle="1 0 0 90" childclass="flex">
        <joint name="ja"/>
        <body name="b" pos="0 0.04 0" xyaxes="0 1 0 -1 0 0">
          <joint name="jb1" class="tip" ref="30"/>
          <joint name="jb2" pos="0 0 0.01" axis="0 0 2" limited="false"/>
          <body name="c" pos="0 0 0.03" zaxis="1 0 0">
            <joint name="jc" class="main" range="-10 10"/>
            <body name="d" pos="0 0 0.02" quat="0 0 0 2"/>
          </body>
        </body>
      </body>
    </body>
    <body name="floating" pos="0 0.1 0"><freejoint name="free"/>
      <body name="socket"><joint name="ball" type="ball"/></body>
    </body>
    <body name="slider"><joint name="js" type="slide" axis="1 0 0" range="0 0.1" ref="0.02"/></body>
  </worldbody>
  <tendon><fixed name="t"><joint joint="ja" coef="1"/><joint joint="jc" coef="1"/></fixed></tendon>
  <equality>
    <joint joint1="jc" joint2="ja" polycoef="0.1 2 0 0 0"/>
    <joint joint1="jb2" joint2="jb1"/>
    <joint joint1="js" polycoef="0.03 0 0 0 0"/>
  </equality>
</mujoco>
)";

// d's frame in palm's, written from MuJoCo's kinematics: each body at pos/orientation in its
// parent, each hinge turning the body about its anchor by (position - ref).
Eigen::Isometry3d expected_d(double ja, double jb1, double jb2, double jc) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  const Eigen::Isometry3d a = translation(0, 0, 0.05) * rotation(x, degrees(90)) * rotation(y, ja);
  const Eigen::Isometry3d b = a * translation(0, 0.04, 0) * rotation(z, degrees(90)) *
                              rotation(x, jb1 - degrees(30)) * translation(0, 0, 0.01) *
                              rotation(z, jb2) * translation(0, 0, -0.01);
  const Eigen::Isometry3d c =
      b * translation(0, 0, 0.03) * rotation(y, degrees(90)) * rotation(y, jc);
  return c * translation(0, 0, 0.02) * rotation(z, kPi);
}

TEST(RobotDescriptionMjcf, DefaultsFramesAndMultiJointBodies) {
  TemporaryFile file("test.xml", kTestMjcf);
  const RobotDescription description = read_robot_description(file.path());
  EXPECT_EQ(description.name, "test");
  const DescriptionChain chain = chain_between(description, "palm", "d");
  ASSERT_EQ(names(chain), (std::vector<std::string>{"ja", "jb1", "jb2", "jc"}));
  EXPECT_EQ(chain.joints[0].limits, Interval(0, degrees(90)));             // class flex
  EXPECT_EQ(chain.joints[1].limits, Interval(0, degrees(90)));             // tip inherits flex
  EXPECT_EQ(chain.joints[2].limits, Interval::entire());                   // limited="false"
  EXPECT_EQ(chain.joints[3].limits, Interval(degrees(-10), degrees(10)));  // class main
  EXPECT_DOUBLE_EQ(chain.joints[1].reference, degrees(30));
  std::map<std::string, JointType> types;
  for (const DescriptionJoint& joint : description.joints) types[joint.name] = joint.type;
  EXPECT_EQ(types.at("ja"), JointType::kRevolute);
  EXPECT_EQ(types.at("jb2"), JointType::kContinuous);
  EXPECT_EQ(types.at("js"), JointType::kPrismatic);
  EXPECT_EQ(types.at("free"), JointType::kFloating);
  EXPECT_EQ(types.at("ball"), JointType::kBall);
  EXPECT_EQ(types.at("d#fixed"), JointType::kFixed);
  EXPECT_EQ(types.at("b#frame"), JointType::kFixed);  // jb2's anchor back to b's origin
  // Zero configuration, then random ones, against the closed form.
  EXPECT_LT((chain.tip_frame.matrix() - expected_d(0, 0, 0, 0).matrix()).cwiseAbs().maxCoeff(),
            1e-15);
  test::Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = random_positions(chain, rng);
    const Eigen::Matrix4d expected =
        expected_d(q.at("ja"), q.at("jb1"), q.at("jb2"), q.at("jc")).matrix();
    EXPECT_LT((product_of_exponentials(chain, q).matrix() - expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(
        (walk_description(description, "palm", "d", q).matrix() - expected).cwiseAbs().maxCoeff(),
        1e-12);
  }
  // The palm in the world: pos 0.1 along x, euler (0, 0, 90) degrees = 90 degrees about z.
  const DescriptionChain world = chain_between(description, "world", "palm");
  EXPECT_TRUE(world.joints.empty());
  EXPECT_LT((world.tip_frame.matrix() -
             (translation(0.1, 0, 0) * rotation(Eigen::Vector3d::UnitZ(), kPi / 2)).matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
}

TEST(RobotDescriptionMjcf, EqualitiesBecomeMimics) {
  TemporaryFile file("mimic.xml", kTestMjcf);
  const RobotDescription description = read_mjcf(file.path());
  std::map<std::string, Mimic> mimics;
  for (const DescriptionJoint& joint : description.joints)
    if (joint.mimic) mimics[joint.name] = *joint.mimic;
  ASSERT_EQ(mimics.size(), 3u);
  // jc - 0 = 0.1 + 2 (ja - 0).
  EXPECT_EQ(mimics["jc"].joint, "ja");
  EXPECT_EQ(mimics["jc"].multiplier, 2);
  EXPECT_DOUBLE_EQ(mimics["jc"].offset, 0.1);
  // jb2 - 0 = jb1 - ref(jb1): the file's frames are at jb1 = 30 degrees.
  EXPECT_EQ(mimics["jb2"].joint, "jb1");
  EXPECT_EQ(mimics["jb2"].multiplier, 1);
  EXPECT_DOUBLE_EQ(mimics["jb2"].offset, -degrees(30));
  // js locked at ref + 0.03.
  EXPECT_EQ(mimics["js"].joint, "");
  EXPECT_EQ(mimics["js"].multiplier, 0);
  EXPECT_DOUBLE_EQ(mimics["js"].offset, 0.05);
}

TEST(RobotDescriptionMjcf, EulerSequencesAndRadians) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  auto frame_of = [](const std::string& compiler) {
    const std::string text = "<mujoco>" + compiler +
                             R"(<worldbody><body name="b" euler="90 90 0"/></worldbody></mujoco>)";
    return chain_between(parse_mjcf(text, "euler.xml"), "world", "b").tip_frame.matrix();
  };
  // Lower case: axes move with the frame (x, then the new y); upper case: fixed axes.
  EXPECT_LT(
      (frame_of("") - (rotation(x, kPi / 2) * rotation(y, kPi / 2)).matrix()).cwiseAbs().maxCoeff(),
      1e-15);
  EXPECT_LT((frame_of(R"(<compiler eulerseq="XYZ"/>)") -
             (rotation(y, kPi / 2) * rotation(x, kPi / 2)).matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
  EXPECT_LT(
      (frame_of(R"(<compiler angle="radian"/>)") - (rotation(x, 90) * rotation(y, 90)).matrix())
          .cwiseAbs()
          .maxCoeff(),
      1e-13);
  // Radians leave ranges alone; autolimits infers limits from a range.
  const RobotDescription radians = parse_mjcf(R"(<mujoco><compiler angle="radian"/><worldbody>
      <body name="b"><joint name="j" range="-1 2"/></body></worldbody></mujoco>)",
                                              "radian.xml");
  EXPECT_EQ(chain_between(radians, "world", "b").joints.at(0).limits, Interval(-1, 2));
}

TEST(RobotDescriptionMjcf, ZaxisOppositeToZ) {
  const RobotDescription description = parse_mjcf(
      R"(<mujoco><worldbody><body name="b" zaxis="0 0 -3"/></worldbody></mujoco>)", "z.xml");
  const Eigen::Matrix3d rotation = chain_between(description, "world", "b").tip_frame.linear();
  EXPECT_LT((rotation * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_NEAR(rotation.determinant(), 1, 1e-15);
}

TEST(RobotDescriptionUrdf, MimicAxesAndContinuousJoints) {
  const RobotDescription description = parse_urdf(R"(<robot name="r">
  <link name="palm"/><link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="continuous"><parent link="palm"/><child link="a"/>
    <origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/><axis xyz="0 0 2"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0 0.02 0.05"/><axis xyz="-3 0 0"/>
    <limit lower="-0.5" upper="1.5" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="-1" offset="0.25"/></joint>
  <joint name="tip" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 0.03"/></joint>
</robot>)",
                                                  "mimic.urdf");
  EXPECT_EQ(description.name, "r");
  const DescriptionChain chain = chain_between(description, "palm", "c");
  ASSERT_EQ(names(chain), (std::vector<std::string>{"j1", "j2"}));
  EXPECT_EQ(chain.joints[0].limits, Interval::entire());
  EXPECT_EQ(chain.joints[1].limits, Interval(-0.5, 1.5));
  ASSERT_TRUE(chain.joints[1].mimic);
  EXPECT_EQ(chain.joints[1].mimic->joint, "j1");
  EXPECT_EQ(chain.joints[1].mimic->multiplier, -1);
  EXPECT_EQ(chain.joints[1].mimic->offset, 0.25);
  // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll); axes normalised.
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_LT((chain.joints[0].axis - r.col(2)).norm(), 1e-15);
  EXPECT_LT((chain.joints[1].axis + r.col(0)).norm(), 1e-15);
  EXPECT_LT(
      (chain.joints[1].point - (Eigen::Vector3d(0, 0, 0.1) + r * Eigen::Vector3d(0, 0.02, 0.05)))
          .norm(),
      1e-15);
  EXPECT_LT((chain.tip_frame.translation() -
             (Eigen::Vector3d(0, 0, 0.1) + r * Eigen::Vector3d(0, 0.02, 0.08)))
                .norm(),
            1e-15);
}

}  // namespace
}  // namespace allgrasp
