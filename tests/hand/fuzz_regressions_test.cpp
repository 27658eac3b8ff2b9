// The fuzzers' inputs in the normal build (docs/reliability.md): every seed (fuzz/seeds),
// every input of the kept corpora (fuzz/corpus) and every past crash (fuzz/regressions) goes
// through what its libFuzzer harness does (fuzz/reader_targets.hpp) and must end in a result
// or an InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "reader_targets.hpp"

namespace allgrasp {
namespace {

namespace fs = std::filesystem;

// Feeds every file of fuzz/{seeds,corpus,regressions}/HARNESS to `target`; returns how many
// there were.
template <class Target>
int replay(const std::string& harness, Target target) {
  int inputs = 0;
  for (const char* kind : {"seeds", "corpus", "regressions"}) {
    const fs::path folder = fs::path(ALLGRASP_SOURCE_DIR) / "fuzz" / kind / harness;
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      ++inputs;
    }
  }
  return inputs;
}

TEST(FuzzRegressions, MinibexReader) { EXPECT_GT(replay("minibex", fuzz::minibex_input), 0); }
TEST(FuzzRegressions, HandYaml) { EXPECT_GT(replay("hand_yaml", fuzz::hand_yaml_input), 0); }
TEST(FuzzRegressions, GraspYaml) { EXPECT_GT(replay("grasp_yaml", fuzz::grasp_yaml_input), 0); }
TEST(FuzzRegressions, Checkpoint) { EXPECT_GT(replay("checkpoint", fuzz::checkpoint_input), 0); }
TEST(FuzzRegressions, RobotDescription) {
  EXPECT_GT(replay("robot_description", fuzz::robot_description_input), 0);
}

}  // namespace
}  // namespace allgrasp
