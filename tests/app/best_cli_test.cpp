// `allgrasp grasp --best` and `--samples` as a program: a malformed objective is refused before
// the search (exit 2, one line naming --best); on the MA-I grasp with two isolated
// configurations, nearest to the planted one (from its JSON file) returns it, certified, value
// ~0, and --samples gives the two configurations, each refined and labelled; --table shows both.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/program_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using allgrasp::test::read_text;
using nlohmann::json;

const std::string kMa1 = std::string(ALLGRASP_SHARED_DATA) + "/ma1";

using allgrasp::test::Outcome;
using allgrasp::test::quoted;

class BestCli : public allgrasp::test::ProgramTest {
 protected:
  // A search of the MA-I grasp takes seconds; under a loaded machine, more.
  static constexpr int kSeconds = 120;
};

TEST_F(BestCli, MalformedObjectivesAreRefusedNamingTheOption) {
  if (!fs::exists(kMa1)) GTEST_SKIP() << "no MA-I data";
  const std::string grasp = "grasp " + quoted(kMa1 + "/grasp-points.yaml") + " --threads 1 --best ";
  for (const std::string objective :
       {"frobnicate", "nearest:", "nearest:ring_phi2", "nearest:ring_phi2=x",
        "nearest:no_such_joint=3", "nearest:ring_phi2=3@-1", "object:1,2", "object:1,2,z",
        "limits:3", "nearest:/no/such/file.json", "object:1,2,3,4", "object:1,2,3@5",
        "object:1,2,3,0,0,0@-1", "object:1,2,3,0,x,0", "object:/no/such/pose.json"}) {
    const Outcome r = run(grasp + quoted(objective), kSeconds);
    EXPECT_EQ(r.status, 2) << objective << ": " << r.err;
    EXPECT_NE(r.err.find("--best"), std::string::npos) << objective << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << objective << ": one line, " << r.err;
    EXPECT_TRUE(r.out.empty()) << objective;
  }
}

// object:FILE.json takes a configuration's object_pose: the planted one returns the planted
// configuration at distance ~0; a pose that is no rotation, or no pose, is refused naming the file.
TEST_F(BestCli, ObjectPoseFromAFile) {
  if (!fs::exists(kMa1)) GTEST_SKIP() << "no MA-I data";
  const std::string grasp = "grasp " + quoted(kMa1 + "/grasp-points.yaml") + " --threads 2 ";
  const fs::path result = dir_ / "result.json";
  const Outcome r = run(grasp + "--best " + quoted("object:" + kMa1 + "/grasp-points.plant.json") +
                            " --json " + quoted(result.string()),
                        kSeconds);
  ASSERT_EQ(r.status, 0) << r.err;
  const json best = json::parse(read_text(result)).at("best");
  EXPECT_TRUE(best.at("certified").get<bool>());
  EXPECT_EQ(best.at("unit"), "mm");
  EXPECT_LT(best.at("value").get<double>(), 1e-6);
  const json planted = json::parse(read_text(kMa1 + "/grasp-points.plant.json")).at("joints");
  for (const auto& [finger, angles] : planted.items())
    for (std::size_t q = 0; q < angles.size(); ++q)
      EXPECT_NEAR(best.at("joints").at(finger)[q].get<double>(), angles[q].get<double>(), 1e-6);
  const std::vector<std::pair<std::string, std::string>> bad{
      {"{\"object_pose\": [[1,0,0,0],[0,2,0,0],[0,0,1,0],[0,0,0,1]]}", "orthonormal"},
      {"{\"object_pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}", "last row"},
      {"{\"object_pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0]]}", "4 rows"},
      {"{\"joints\": {}}", "object_pose"},
      {"{\"object_pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"radius\": -1}", "radius"},
      {"[1, 2", "not JSON"},
      {"{\"object_pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"units\": 3}", "units"},
      {"{\"object_pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"units\": {\"length\": "
       "\"cm\"}}",
       "units.length"}};
  for (const auto& [text, what] : bad) {
    const fs::path file = dir_ / "pose.json";
    std::ofstream(file) << text;
    const Outcome e = run(grasp + "--best " + quoted("object:" + file.string()), kSeconds);
    EXPECT_EQ(e.status, 2) << text << ": " << e.err;
    EXPECT_NE(e.err.find(file.string()), std::string::npos) << text << ": " << e.err;
    EXPECT_NE(e.err.find(what), std::string::npos) << text << ": " << e.err;
  }
}

TEST_F(BestCli, NearestThePlantReturnsItAndSamplesGiveBothConfigurations) {
  if (!fs::exists(kMa1)) GTEST_SKIP() << "no MA-I data";
  const std::string plant = kMa1 + "/grasp-points.plant.json";
  const fs::path result = dir_ / "result.json";
  const Outcome r =
      run("grasp " + quoted(kMa1 + "/grasp-points.yaml") + " --threads 2 --best " +
              quoted("nearest:" + plant) + " --samples 5 --table --json " + quoted(result.string()),
          kSeconds);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("best nearest:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 samples"), std::string::npos) << r.out;
  const json j = json::parse(read_text(result));
  const json& best = j.at("best");
  ASSERT_TRUE(best.at("found").get<bool>());
  EXPECT_TRUE(best.at("certified").get<bool>());
  EXPECT_TRUE(best.at("complete").get<bool>());
  EXPECT_EQ(best.at("sense"), "minimise");
  EXPECT_LT(best.at("value").get<double>(), 1e-12);
  EXPECT_LE(best.at("bound").get<double>(), best.at("value").get<double>());
  EXPECT_LE(best.at("residual").at("equations").get<double>(), 1e-9);
  // The planted joints, in degrees.
  const json planted = json::parse(read_text(plant)).at("joints");
  for (const auto& [finger, angles] : planted.items())
    for (std::size_t q = 0; q < angles.size(); ++q)
      EXPECT_NEAR(best.at("joints").at(finger)[q].get<double>(), angles[q].get<double>(), 1e-6)
          << finger << " " << q;
  const json& samples = j.at("samples");
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_NE(samples[0].at("component"), samples[1].at("component"));
  for (const auto& s : samples) {
    EXPECT_LE(s.at("residual").at("equations").get<double>(), 1e-9);
    EXPECT_LT(s.at("residual").at("distance").get<double>(), 1e-9);
  }
}

// --time-limit bounds the whole run, the refinement of --best included: on the three-finger
// MA-I example (dimension 3; its whole search and refinement take about two minutes on two
// threads) a 3 s limit ends the run in seconds, stopped, with a best configuration that is a
// grasp and its proven bound, and says it is not certified. Before, the refinement ignored the
// limit and ran on over the stopped search's open boxes for minutes.
TEST_F(BestCli, TimeLimitBoundsTheRefinementOfTheBest) {
  const fs::path result = dir_ / "result.json";
  const auto start = std::chrono::steady_clock::now();
  const Outcome r =
      run("grasp " + quoted(std::string(ALLGRASP_SOURCE_DIR) + "/examples/ma1-three-finger.yaml") +
              " --threads 2 --time-limit 3 --best limits --json " + quoted(result.string()),
          kSeconds);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LT(seconds, 60) << "the limit was 3 s";
  const json j = json::parse(read_text(result));
  EXPECT_EQ(j.at("status"), "stopped");
  const json& best = j.at("best");
  ASSERT_TRUE(best.at("found").get<bool>());
  EXPECT_FALSE(best.at("complete").get<bool>());
  EXPECT_EQ(best.at("sense"), "maximise");
  // Maximised: the bound is above the value.
  EXPECT_GE(best.at("bound").get<double>(), best.at("value").get<double>());
  EXPECT_LE(best.at("residual").at("equations").get<double>(), 1e-9);
}

}  // namespace
