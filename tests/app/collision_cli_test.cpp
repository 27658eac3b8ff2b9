// `grasp --collisions` and `--collision-free` (issue 29) as a program: without them the result
// is the same as before, byte for byte but for the run's statistics; a planted configuration
// that is free stays free and is kept; bad geometry exits 2 naming the file and field.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/program_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using allgrasp::test::read_text;
using nlohmann::json;

const fs::path kMa1(std::string(ALLGRASP_SHARED_DATA) + "/ma1");

class CollisionCli : public allgrasp::test::ProgramTest {
 protected:
  // Exit status of `allgrasp <arguments>`, its stderr in err_.
  int run(const std::string& arguments) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = "/usr/bin/timeout 300 '" + std::string(ALLGRASP_BINARY) + "' " +
                                arguments + " > /dev/null 2> '" + err.string() + "' < /dev/null";
    const int raw = std::system(command.c_str());
    err_ = read_text(err);
    return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  json grasp(const fs::path& file, const std::string& flags, const std::string& name) {
    const fs::path out = dir_ / name;
    EXPECT_EQ(
        run("grasp '" + file.string() + "' --threads 1 --json '" + out.string() + "' " + flags), 0)
        << err_;
    return json::parse(read_text(out));
  }
  std::string err_;
};

// The result less what differs between two runs of one search (time, memory) and, when asked,
// less the collision keys.
json comparable(json result, bool drop_collisions) {
  result.erase("stats");
  if (!drop_collisions) return result;
  result.erase("object");
  result["hand"].erase("palm_shape");
  for (auto& finger : result["hand"]["fingers"]) finger.erase("link_radius");
  for (auto& s : result["solutions"])
    for (const char* key : {"collision", "closest_pair", "clearance", "box_collision"})
      s.erase(key);
  for (auto& c : result["components"]) {
    c.erase("collision_free_pieces");
    if (c.contains("path"))
      for (auto& p : c["path"])
        for (const char* key : {"collision", "closest_pair", "clearance"}) p.erase(key);
  }
  return result;
}

TEST_F(CollisionCli, PlantedFreeGraspStaysFreeAndUnchangedWithoutTheFlags) {
  if (!fs::exists(kMa1 / "grasp-points.yaml")) GTEST_SKIP() << "no shared data at " << kMa1;
  const fs::path file = kMa1 / "grasp-points.yaml";
  const json plain = grasp(file, "", "plain.json");
  const json classified = grasp(file, "--collisions", "classified.json");
  const json filtered = grasp(file, "--collision-free", "filtered.json");
  // Without the flags, no collision key anywhere; with them, the same result besides them.
  EXPECT_EQ(plain.dump().find("collision"), std::string::npos);
  EXPECT_EQ(comparable(plain, false), comparable(classified, true));
  // The planted configuration (index -1.5, -71, 80, 39 deg, object origin (73, 3, 204) mm) is
  // free with the default link radius, so --collision-free keeps it, certified, free.
  auto planted = [](const json& result) -> const json* {
    for (const auto& s : result["solutions"])
      if (std::abs(s["object_pose"][0][3].get<double>() - 73) < 1e-6 &&
          std::abs(s["object_pose"][2][3].get<double>() - 204) < 1e-6)
        return &s;
    return nullptr;
  };
  for (const json* result : {&classified, &filtered}) {
    const json* s = planted(*result);
    ASSERT_TRUE(s) << result->dump(1);
    EXPECT_TRUE((*s)["certified"].get<bool>());
    EXPECT_EQ((*s)["collision"], "free");
    EXPECT_EQ((*s)["box_collision"], "free");
    EXPECT_GT((*s)["clearance"].get<double>(), 0);
    EXPECT_EQ((*s)["closest_pair"].size(), 2u);
  }
  // --collision-free drops only solutions proven colliding.
  std::size_t colliding = 0;
  for (const auto& s : classified["solutions"]) colliding += s["box_collision"] == "colliding";
  EXPECT_EQ(filtered["solutions"].size(), classified["solutions"].size() - colliding);
}

TEST_F(CollisionCli, BadGeometryExitsTwoNamingTheField) {
  const fs::path hand = fs::path(ALLGRASP_SOURCE_DIR) / "examples" / "ma1-hand.yaml";
  std::string text = read_text(hand);
  text += "palm_shape: {shape: box, center: [0, 0, 100], size: [10, -140, 200]}\n";
  std::ofstream(dir_ / "hand.yaml") << text;
  std::ofstream(dir_ / "grasp.yaml")
      << "hand: hand.yaml\nunits: {length: mm, angle: deg}\ncontacts:\n"
         "  - {finger: index, point: [0, 0, 0], normal: [1, 0, 0]}\n"
         "object: {shape: sphere, center: [0, 0, 0], radius: 20}\n";
  EXPECT_EQ(run("grasp '" + (dir_ / "grasp.yaml").string() + "' --collisions"), 2);
  EXPECT_NE(err_.find("hand.yaml: palm_shape.size[1]"), std::string::npos) << err_;
  EXPECT_NE(err_.find("positive length"), std::string::npos) << err_;
  std::ofstream(dir_ / "hand.yaml") << read_text(hand);
  std::ofstream(dir_ / "bad-object.yaml")
      << "hand: hand.yaml\ncontacts:\n  - {finger: index, point: [0, 0, 0], normal: [1, 0, 0]}\n"
         "object: {shape: cylinder, center: [0, 0, 0], radius: 0.02}\n";
  EXPECT_EQ(run("grasp '" + (dir_ / "bad-object.yaml").string() + "'"), 2);
  EXPECT_NE(err_.find("bad-object.yaml: object.shape"), std::string::npos) << err_;
  EXPECT_NE(err_.find("unknown shape 'cylinder'"), std::string::npos) << err_;
}

}  // namespace
