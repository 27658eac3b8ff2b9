// The MA-I reference grasps (../shared/data/ma1) against their planted configurations: the
// formulation's conventions must agree with the data's forward kinematics.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/system/InputError.hpp"
#include "ma1_test_support.hpp"

namespace allgrasp {
namespace {

class Ma1Planted : public ::testing::TestWithParam<const char*> {};

TEST_P(Ma1Planted, PlantSatisfiesTheFormulation) {
  if (!std::filesystem::exists(test::kMa1Data)) GTEST_SKIP() << test::kMa1Data << " is absent";
  const std::string name = GetParam();
  const auto [grasp, hand, plant] = test::read_ma1_grasp(name);
  const GraspResidual residual = grasp_residual(hand, grasp, plant);
  EXPECT_LT(residual.distance, 1e-9) << "metres";
  EXPECT_LT(residual.normal_angle, 1e-7) << "radians";
  const GraspFormulation f = formulate_grasp(hand, grasp);
  EXPECT_EQ(f.expected_dimension, name == std::string("grasp-points") ? 0 : 1);
  const std::vector<double> x = configuration_point(f, hand, plant);
  EXPECT_TRUE(f.system.domain().contains(x));
  for (std::size_t c = 0; c < f.system.constraints().size(); ++c) {
    const Constraint& k = f.system.constraints()[c];
    EXPECT_TRUE(k.may_hold(k.polynomial.evaluate(x) + Interval(-1e-9, 1e-9)))
        << "constraint " << c << " = " << k.polynomial.evaluate(x);
  }
}

INSTANTIATE_TEST_SUITE_P(Grasps, Ma1Planted, ::testing::Values("grasp-points", "grasp-curve"));

// A configuration file that is not one is an InputError naming the file and what is wrong
// (before, JSON's own exceptions escaped: a missing finger, not JSON, units not an object).
TEST(ConfigurationFile, MalformedFilesAreRefusedNamingTheFile) {
  if (!std::filesystem::exists(test::kMa1Data)) GTEST_SKIP() << test::kMa1Data << " is absent";
  const auto [grasp, hand, plant] = test::read_ma1_grasp("grasp-points");
  const nlohmann::json good =
      nlohmann::json::parse(std::ifstream(test::kMa1Data + "/grasp-points.plant.json"));
  const std::string file =
      (std::filesystem::temp_directory_path() / "allgrasp-configuration-file.json").string();
  auto edited = [&](const std::string& pointer, const nlohmann::json& value) {
    nlohmann::json d = good;
    const nlohmann::json::json_pointer at(pointer);
    if (value.is_discarded())
      d[at.parent_pointer()].erase(at.back());
    else
      d[at] = value;
    return d.dump();
  };
  const nlohmann::json gone(nlohmann::json::value_t::discarded);
  const std::string first = good["joints"].begin().key();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{\"joints\": ", "not a configuration file"},
      {"[1, 2]", "not a configuration file"},
      {edited("/joints", gone), "joints"},
      {edited("/object_pose", gone), "object_pose"},
      {edited("/joints/" + first, gone), first},
      {edited("/joints/" + first + "/0", "ten"), "not a configuration file"},
      {edited("/object_pose/1/1", 2.0), "orthonormal"},
      {edited("/object_pose/3/2", 1.0), "last row"},
      {edited("/object_pose/2", nlohmann::json::array({1, 2})), "object_pose[2]"},
      {edited("/units", 3), "units"},
      {edited("/units/length", "cm"), "units.length"},
      {edited("/units/angle", "grad"), "units.angle"},
      {edited("/units/time", "s"), "units.time"}};
  for (const auto& [text, what] : cases) {
    std::ofstream(file) << text;
    try {
      read_configuration_file(file, grasp);
      ADD_FAILURE() << "read: " << text << " (expected " << what << ")";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << text << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << " for " << text;
    }
  }
  std::ofstream(file) << good.dump();
  EXPECT_NO_THROW(read_configuration_file(file, grasp));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace allgrasp
