// The shipped real-hand examples (issue 23): examples/allegro-grasp.yaml, leap-grasp.yaml and
// shadow-grasp.yaml were made by `allgrasp plant` from their .plant.json configurations
// (couplings enough to isolate them). Searched over the object poses within 0.01 of the planted
// one (every joint over its whole range), each returns the planted configuration, every joint
// within 1e-6 rad of it by name, certified, and every configuration it returns is a grasp to
// 1e-9 m and rad. The LEAP and Shadow hands' fingers, the Allegro thumb, and every finger of
// the mirrored (left) and jittered variants go through the general chain contractor; three-finger
// grasps (the thumb and two fingers) are made from the same configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = fs::path(ALLGRASP_SOURCE_DIR) / "examples";

#define SKIP_WITHOUT_HANDS()                                               \
  if (!fs::exists(fs::path(ALLGRASP_SHARED_DATA) / "hands" / "README.md")) \
  GTEST_SKIP() << "no shared data at " << ALLGRASP_SHARED_DATA

// The .plant.json configuration (joint_positions in rad, object_pose in mm, as both examples
// write them), per grasp contact in chain order.
HandConfiguration planted_configuration(const GraspProblem& problem, const fs::path& file) {
  std::ifstream in(file);
  const nlohmann::json document = nlohmann::json::parse(in);
  HandConfiguration c;
  for (const Contact& contact : problem.grasp.contacts) {
    std::vector<double> theta;
    for (const FingerJoint& joint : problem.hand.fingers[problem.hand.find(contact.finger)].joints)
      theta.push_back(document["joint_positions"].at(joint.name).get<double>());
    c.joints.push_back(theta);
  }
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k)
      c.object_pose(r, k) =
          document["object_pose"][r][k].get<double>() * (k == 3 && r < 3 ? 1e-3 : 1);
  return c;
}

// Searched over the object poses within 0.01 of the planted one: the planted configuration
// comes back once, certified, and every configuration returned is a grasp.
void expect_planted_found(const HandModel& hand, const Grasp& grasp,
                          const HandConfiguration& planted, const std::string& label) {
  SCOPED_TRACE(label);
  GraspFormulation f = formulate_grasp(hand, grasp);
  ASSERT_EQ(f.expected_dimension, 0);
  const std::vector<double> x = configuration_point(f, hand, planted);
  for (int i = 0; i < 9; ++i) {
    auto& variable = f.system.variables()[static_cast<std::size_t>(i)];
    variable.domain = intersect(variable.domain, Interval(x[i] - 0.01, x[i] + 0.01));
  }
  SolverOptions options;
  options.search.threads = 2;
  options.search.time_limit = 600;
  options = grasp_search_options(hand, grasp, f, options);
  const SolveResult r = solve(lift(to_normal_form(f.system)), options);
  ASSERT_EQ(r.status, SolveStatus::kComplete);
  int found = 0;
  for (const auto& box : r.solutions) {
    const HandConfiguration c = decode_configuration(f, box.box);
    const GraspResidual residual = grasp_residual(hand, grasp, c);
    EXPECT_LT(residual.distance, 1e-9);
    EXPECT_LT(residual.normal_angle, 1e-9);
    EXPECT_TRUE(box.certified);
    bool same = (c.object_pose - planted.object_pose).cwiseAbs().maxCoeff() < 1e-6;
    for (std::size_t j = 0; j < c.joints.size(); ++j)
      for (std::size_t i = 0; i < c.joints[j].size(); ++i)
        if (std::abs(std::remainder(c.joints[j][i] - planted.joints[j][i], 2 * M_PI)) > 1e-6)
          same = false;
    if (same) ++found;
  }
  EXPECT_EQ(found, 1) << label << ": " << r.solutions.size() << " solutions";
}

void expect_planted_found(const std::string& example) {
  const GraspProblem problem = read_grasp_problem((kExamples / (example + ".yaml")).string());
  expect_planted_found(problem.hand, problem.grasp,
                       planted_configuration(problem, kExamples / (example + ".plant.json")),
                       example);
}

// The left hand: the shipped right hand mirrored in the palm's x = 0 plane by M = diag(-1, 1,
// 1). A joint's rotation conjugated by a reflection is the rotation by the same angle about
// -M a, so with every axis turned so the mirrored finger at the same angles is the mirror image
// of the shipped one; the tip frame's rotation R becomes M R M (proper again), its contact and
// normal M t, M n. Fingers are the paper's only if they still fit it.
HandModel mirrored(HandModel hand) {
  const Eigen::Matrix3d M = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  for (FingerModel& finger : hand.fingers) {
    for (FingerJoint& joint : finger.joints) {
      joint.point = M * joint.point;
      joint.axis = -(M * joint.axis);
    }
    finger.tip_frame.linear() = M * finger.tip_frame.linear() * M;
    finger.tip_frame.translation() = M * finger.tip_frame.translation();
    finger.tip = M * finger.tip;
    finger.tip_normal = M * finger.tip_normal;
    finger.paper = paper_finger_of_chain(finger);
  }
  hand.palm.reset();
  return hand;
}

// Every joint point and the tip frame moved by up to 1 mm and every axis turned by up to
// 0.02 rad, each on its own (a hand as built, not as drawn: no two axes parallel any more, so
// every finger is a general chain).
HandModel jittered(HandModel hand, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto shift = [&] {
    return Eigen::Vector3d(1e-3 * unit(rng), 1e-3 * unit(rng), 1e-3 * unit(rng));
  };
  const auto turn = [&] {
    return Eigen::AngleAxisd(0.02 * unit(rng),
                             Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized())
        .toRotationMatrix();
  };
  for (FingerModel& finger : hand.fingers) {
    for (FingerJoint& joint : finger.joints) {
      joint.point += shift();
      joint.axis = (turn() * joint.axis).normalized();
    }
    finger.tip_frame.translation() += shift();
    finger.tip_frame.linear() = turn() * finger.tip_frame.linear();
    finger.paper = paper_finger_of_chain(finger);
  }
  hand.palm.reset();
  return hand;
}

// The shipped examples' configurations on the left hands and on jittered right hands: the
// grasp each configuration makes there (allgrasp plant's forward kinematics) searched as the
// shipped one is.
void expect_variants_found(const std::string& example) {
  const GraspProblem problem = read_grasp_problem((kExamples / (example + ".yaml")).string());
  const HandConfiguration planted =
      planted_configuration(problem, kExamples / (example + ".plant.json"));
  std::mt19937_64 rng(23);
  const int fingers = static_cast<int>(problem.grasp.contacts.size());
  for (int variant = 0; variant < 3; ++variant) {
    const HandModel hand = variant == 0 ? mirrored(problem.hand) : jittered(problem.hand, rng);
    if (variant == 0)  // the mirror image at the same angles
      for (int j = 0; j < fingers; ++j) {
        const FingertipContact right = finger_contact(problem.hand.fingers[j], planted.joints[j]),
                               left = finger_contact(hand.fingers[j], planted.joints[j]);
        const Eigen::Vector3d flip(-1, 1, 1);
        EXPECT_LT((left.point - flip.cwiseProduct(right.point)).norm(), 1e-12) << example;
        EXPECT_LT((left.normal - flip.cwiseProduct(right.normal)).norm(), 1e-12) << example;
      }
    Grasp grasp = grasp_of_configuration(hand, planted, fingers);
    grasp.couplings = problem.grasp.couplings;
    expect_planted_found(
        hand, grasp, planted,
        example + (variant == 0 ? ", mirrored" : ", jittered " + std::to_string(variant)));
  }
}

TEST(RealHandPlanted, AllegroReturnsThePlantedConfiguration) {
  SKIP_WITHOUT_HANDS();
  expect_planted_found("allegro-grasp");
}

TEST(RealHandPlanted, LeapReturnsThePlantedConfiguration) {
  SKIP_WITHOUT_HANDS();
  expect_planted_found("leap-grasp");
}

// An MJCF hand: three general fingers (the abduction across the finger, not along it as in
// the paper's) with J1 = J2 coupled as the tendon drives them, and the five-joint thumb.
TEST(RealHandPlanted, ShadowReturnsThePlantedConfiguration) {
  SKIP_WITHOUT_HANDS();
  expect_planted_found("shadow-grasp");
}

// Three fingers, thumb included: the shipped example without its third finger (the ring, or
// Shadow's ring), the couplings of the fingers left kept, and thumb joint q + 1 coupled to
// joint q with the plant's offset (theta_{q+1} = theta_q + o) until the configurations are
// isolated again.
void expect_three_fingers_found(const std::string& example) {
  const GraspProblem problem = read_grasp_problem((kExamples / (example + ".yaml")).string());
  HandConfiguration planted = planted_configuration(problem, kExamples / (example + ".plant.json"));
  HandModel hand = problem.hand;
  ASSERT_EQ(hand.fingers.size(), 4u);
  const std::string dropped = hand.fingers[2].name;
  hand.fingers.erase(hand.fingers.begin() + 2);
  planted.joints.erase(planted.joints.begin() + 2);
  Grasp grasp = grasp_of_configuration(hand, planted, 3);
  int free = 6 - 5 * 3;
  for (const FingerModel& f : hand.fingers) free += f.joint_count();
  for (const Coupling& c : problem.grasp.couplings)
    if (hand.find_joint(c.first).found() && hand.find_joint(c.second).found()) {
      grasp.couplings.push_back(c);
      --free;
    }
  const FingerModel& thumb = hand.fingers[2];
  for (int q = 0; q + 1 < thumb.joint_count() && free > 0; ++q, --free) {
    Coupling c;
    c.first = thumb.joints[static_cast<std::size_t>(q)].name;
    c.second = thumb.joints[static_cast<std::size_t>(q) + 1].name;
    c.offset = planted.joints[2][static_cast<std::size_t>(q) + 1] -
               planted.joints[2][static_cast<std::size_t>(q)];
    grasp.couplings.push_back(c);
  }
  expect_planted_found(hand, grasp, planted, example + ", without " + dropped);
}

TEST(RealHandPlanted, ThreeFingerGraspsWithTheThumbReturnThePlantedConfiguration) {
  SKIP_WITHOUT_HANDS();
  for (const char* example : {"allegro-grasp", "leap-grasp", "shadow-grasp"})
    expect_three_fingers_found(example);
}

TEST(RealHandPlanted, MirroredAndJitteredHandsReturnThePlantedConfiguration) {
  SKIP_WITHOUT_HANDS();
  for (const char* example : {"allegro-grasp", "leap-grasp", "shadow-grasp"})
    expect_variants_found(example);
}

}  // namespace
}  // namespace allgrasp
