// The shipped real-hand examples (issue 23): examples/allegro-grasp.yaml and
// examples/leap-grasp.yaml were made by `allgrasp plant` from their .plant.json configurations
// (two couplings: isolated). Searched over the object poses within 0.01 of the planted one
// (every joint over its whole range), each returns the planted configuration, every joint
// within 1e-6 rad of it by name, certified, and every configuration it returns is a grasp to
// 1e-9 m and rad. The LEAP hand has no finger of the paper's model: all four go through the
// general chain contractor.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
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

void expect_planted_found(const std::string& example) {
  const GraspProblem problem = read_grasp_problem((kExamples / (example + ".yaml")).string());
  const HandConfiguration planted =
      planted_configuration(problem, kExamples / (example + ".plant.json"));
  GraspFormulation f = formulate_grasp(problem.hand, problem.grasp);
  ASSERT_EQ(f.expected_dimension, 0);
  const std::vector<double> x = configuration_point(f, problem.hand, planted);
  for (int i = 0; i < 9; ++i) {
    auto& variable = f.system.variables()[static_cast<std::size_t>(i)];
    variable.domain = intersect(variable.domain, Interval(x[i] - 0.01, x[i] + 0.01));
  }
  SolverOptions options;
  options.search.threads = 2;
  options.search.time_limit = 600;
  options = grasp_search_options(problem.hand, problem.grasp, f, options);
  const SolveResult r = solve(lift(to_normal_form(f.system)), options);
  ASSERT_EQ(r.status, SolveStatus::kComplete);
  int found = 0;
  for (const auto& box : r.solutions) {
    const HandConfiguration c = decode_configuration(f, box.box);
    const GraspResidual residual = grasp_residual(problem.hand, problem.grasp, c);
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
  EXPECT_EQ(found, 1) << example << ": " << r.solutions.size() << " solutions";
}

TEST(RealHandPlanted, AllegroReturnsThePlantedConfiguration) {
  SKIP_WITHOUT_HANDS();
  expect_planted_found("allegro-grasp");
}

TEST(RealHandPlanted, LeapReturnsThePlantedConfiguration) {
  SKIP_WITHOUT_HANDS();
  expect_planted_found("leap-grasp");
}

}  // namespace
}  // namespace allgrasp
