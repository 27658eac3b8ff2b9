// The MA-I hand written as a URDF (issue 23): every finger's chain as revolute joints with
// palm-aligned frames and its tip frame as a fixed joint, read back through the robot
// description path of the hand file. It must be the paper's finger again (the formulation and
// the closed-form inverse kinematics apply) and give exactly the configurations of the YAML hand
// on the paper's isolated grasp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/LocalGraspSolver.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "ma1_test_support.hpp"

namespace allgrasp {
namespace {

namespace fs = std::filesystem;

// Round-trip decimal text of a double.
std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string triple(const Eigen::Vector3d& v) {
  return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}

std::string yaml_triple(const Eigen::Vector3d& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}

// The hand as a URDF: per finger a link per joint, each joint's frame parallel to the palm's at
// its axis point (so the joint's axis is its palm-frame axis), then the tip link by a fixed
// joint carrying the tip frame's rotation as roll-pitch-yaw.
std::string hand_urdf(const HandModel& hand) {
  std::string urdf =
      "<?xml version=\"1.0\"?>\n<robot name=\"ma1_urdf\">\n  <link name=\"palm\"/>\n";
  for (const FingerModel& finger : hand.fingers) {
    std::string parent = "palm";
    Eigen::Vector3d parent_origin = Eigen::Vector3d::Zero();
    for (const FingerJoint& joint : finger.joints) {
      const std::string child = joint.name + "_link";
      urdf += "  <link name=\"" + child + "\"/>\n  <joint name=\"" + joint.name +
              "\" type=\"revolute\">\n    <parent link=\"" + parent + "\"/>\n    <child link=\"" +
              child + "\"/>\n    <origin xyz=\"" + triple(joint.point - parent_origin) +
              "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"" + triple(joint.axis) +
              "\"/>\n    <limit lower=\"" + number(joint.limits.lo()) + "\" upper=\"" +
              number(joint.limits.hi()) + "\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n";
      parent = child;
      parent_origin = joint.point;
    }
    // URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
    const Eigen::Vector3d ypr = finger.tip_frame.rotation().eulerAngles(2, 1, 0);
    const std::string tip = finger.name + "_tip";
    urdf += "  <link name=\"" + tip + "\"/>\n  <joint name=\"" + finger.name +
            "_tip_joint\" type=\"fixed\">\n    <parent link=\"" + parent +
            "\"/>\n    <child link=\"" + tip + "\"/>\n    <origin xyz=\"" +
            triple(finger.tip_frame.translation() - parent_origin) + "\" rpy=\"" + number(ypr[2]) +
            " " + number(ypr[1]) + " " + number(ypr[0]) + "\"/>\n  </joint>\n";
  }
  return urdf + "</robot>\n";
}

std::string hand_file(const HandModel& hand) {
  std::string yaml =
      "name: ma1_urdf\ndescription: ma1.urdf\npalm: palm\nunits: {length: m, angle: "
      "rad}\nfingers:\n";
  for (const FingerModel& finger : hand.fingers)
    yaml += "  - {name: " + finger.name + ", tip_link: " + finger.name +
            "_tip, tip: " + yaml_triple(finger.tip) +
            ", tip_normal: " + yaml_triple(finger.tip_normal) + "}\n";
  return yaml;
}

std::vector<HandConfiguration> configurations(const HandModel& hand, const Grasp& grasp,
                                              SolveResult* result) {
  const GraspFormulation f = formulate_grasp(hand, grasp);
  const LiftedSystem lifted = lift(to_normal_form(f.system));
  SolverOptions options;
  options.search.threads = 1;
  options.search.sigma = 1e-6;
  options.search.time_limit = 300;
  options = grasp_search_options(hand, grasp, f, options);
  *result = solve(lifted, options);
  std::vector<HandConfiguration> out;
  for (const auto& s : result->solutions) out.push_back(decode_configuration(f, s.box));
  return out;
}

TEST(Ma1Urdf, GivesTheConfigurationsOfTheYamlHand) {
  if (!fs::exists(test::kMa1Data)) GTEST_SKIP() << test::kMa1Data << " is absent";
  const auto [grasp, yaml_hand, plant] = test::read_ma1_grasp("grasp-points");
  const fs::path dir =
      fs::temp_directory_path() / ("allgrasp-ma1-urdf-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ma1.urdf") << hand_urdf(yaml_hand);
  std::ofstream(dir / "ma1-urdf-hand.yaml") << hand_file(yaml_hand);
  const HandModel urdf_hand = read_hand_yaml((dir / "ma1-urdf-hand.yaml").string());
  fs::remove_all(dir);

  ASSERT_EQ(urdf_hand.fingers.size(), yaml_hand.fingers.size());
  for (std::size_t i = 0; i < urdf_hand.fingers.size(); ++i) {
    const FingerModel& read = urdf_hand.fingers[i];
    const FingerModel& written = yaml_hand.fingers[i];
    ASSERT_TRUE(read.paper.has_value()) << read.name << ": not recognised as the paper's finger";
    ASSERT_EQ(read.joint_count(), written.joint_count());
    for (int k = 0; k < read.joint_count(); ++k) {
      EXPECT_EQ(read.joints[k].name, written.joints[k].name);
      EXPECT_LT((read.joints[k].point - written.joints[k].point).norm(), 1e-12);
      EXPECT_LT((read.joints[k].axis - written.joints[k].axis).norm(), 1e-12);
    }
    // The same fingertip everywhere: at the zero configuration and at the planted one.
    std::vector<double> planted(read.joints.size(), 0.0);
    for (std::size_t j = 0; j < grasp.contacts.size(); ++j)
      if (grasp.contacts[j].finger == read.name) planted = plant.joints[j];
    for (const std::vector<double>& theta :
         {std::vector<double>(read.joints.size(), 0.0), planted}) {
      const FingertipContact a = finger_contact(read, theta), b = finger_contact(written, theta);
      EXPECT_LT((a.point - b.point).norm(), 1e-12) << read.name;
      EXPECT_LT((a.normal - b.normal).norm(), 1e-12) << read.name;
    }
  }

  Grasp urdf_grasp = grasp;
  check_grasp_against_hand(urdf_grasp, urdf_hand);
  resolve_coupling_names(urdf_grasp.couplings, urdf_hand, urdf_grasp.file);
  SolveResult from_yaml, from_urdf;
  const auto expected = configurations(yaml_hand, grasp, &from_yaml);
  const auto found = configurations(urdf_hand, urdf_grasp, &from_urdf);
  ASSERT_EQ(from_urdf.status, SolveStatus::kComplete);
  ASSERT_EQ(found.size(), 2u);
  ASSERT_EQ(found.size(), expected.size());
  for (std::size_t s = 0; s < found.size(); ++s) {
    EXPECT_TRUE(from_urdf.solutions[s].certified);
    int matches = 0;
    for (const auto& e : expected) matches += same_configuration(found[s], e, 1e-9, 1e-9);
    EXPECT_EQ(matches, 1) << "configuration " << s << " of the URDF hand";
  }
}

}  // namespace
}  // namespace allgrasp
