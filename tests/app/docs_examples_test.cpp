// The complete examples of docs/formats.md and the README are files the program reads: the
// hand and grasp YAML blocks of docs/formats.md, the grasp of the README's first grasp (with the
// shipped examples/ma1-hand.yaml), and formats.md's hand equals that shipped file, so that a
// newcomer who copies them gets a grasp the program accepts, of the dimension the text says; and
// formats.md's planted configuration gives, through `allgrasp plant`, its grasp example.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "allgrasp/io/HandYaml.hpp"
#include "app/program_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using allgrasp::test::read_text;

const fs::path kSource(ALLGRASP_SOURCE_DIR);

// The ```yaml (or other `language`) blocks of a Markdown file, in order.
std::vector<std::string> yaml_blocks(const fs::path& file, const std::string& language = "yaml") {
  const std::string text = read_text(file);
  EXPECT_FALSE(text.empty()) << "cannot read " << file;
  std::vector<std::string> blocks;
  const std::regex block("```" + language + "\n([\\s\\S]*?)```");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), block);
       it != std::sregex_iterator(); ++it)
    blocks.push_back((*it)[1]);
  return blocks;
}

// The file's lines other than comment lines (a shipped file may carry a header).
std::string without_comment_lines(const std::string& text) {
  std::string out, line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.rfind('#', 0) != 0) out += line + "\n";
  return out;
}

class DocsExamples : public allgrasp::test::ProgramTest {
 protected:
  // `allgrasp export GRASP` from the folder `folder`: exit status and first line of stdout.
  std::pair<int, std::string> export_grasp(const fs::path& folder, const std::string& grasp) {
    const fs::path out = dir_ / "export.txt";
    const std::string command = "cd '" + folder.string() + "' && '" + ALLGRASP_BINARY +
                                "' export '" + grasp + "' > '" + out.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    const std::string text = read_text(out);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.substr(0, text.find('\n'))};
  }
};

// The same fingers in the same order, points and normals within 1e-12 (metres).
void expect_same_contacts(const allgrasp::Grasp& a, const allgrasp::Grasp& b) {
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].finger, b.contacts[i].finger);
    EXPECT_LT((a.contacts[i].point - b.contacts[i].point).norm(), 1e-12);
    EXPECT_LT((a.contacts[i].normal - b.contacts[i].normal).norm(), 1e-12);
  }
}

TEST_F(DocsExamples, FormatsHandAndGraspAreReadAsTheTextSays) {
  const auto blocks = yaml_blocks(kSource / "docs" / "formats.md");
  ASSERT_GE(blocks.size(), 2u) << "docs/formats.md: a hand and a grasp example";
  EXPECT_EQ(blocks[0], without_comment_lines(read_text(kSource / "examples" / "ma1-hand.yaml")))
      << "the hand example of docs/formats.md is examples/ma1-hand.yaml";
  std::ofstream(dir_ / "ma1-hand.yaml") << blocks[0];
  std::ofstream(dir_ / "grasp.yaml") << blocks[1];
  const auto [status, head] = export_grasp(dir_, "grasp.yaml");
  EXPECT_EQ(status, 0) << head;
  EXPECT_NE(head.find("on hand ma1"), std::string::npos) << head;
  EXPECT_NE(head.find("expected dimension 2"), std::string::npos) << head;
}

TEST_F(DocsExamples, FormatsPlantedConfigurationGivesTheGraspExample) {
  const auto grasps = yaml_blocks(kSource / "docs" / "formats.md");
  const auto configurations = yaml_blocks(kSource / "docs" / "formats.md", "json");
  ASSERT_GE(grasps.size(), 2u);
  ASSERT_GE(configurations.size(), 1u) << "docs/formats.md: a planted configuration";
  fs::copy_file(kSource / "examples" / "ma1-hand.yaml", dir_ / "ma1-hand.yaml");
  std::ofstream(dir_ / "example.yaml") << grasps[1];
  std::ofstream(dir_ / "configuration.json") << configurations.back();
  const std::string command = "cd '" + dir_.string() + "' && '" + ALLGRASP_BINARY +
                              "' plant ma1-hand.yaml configuration.json > planted.yaml";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const allgrasp::Grasp planted = allgrasp::read_grasp_yaml((dir_ / "planted.yaml").string());
  const allgrasp::Grasp example = allgrasp::read_grasp_yaml((dir_ / "example.yaml").string());
  expect_same_contacts(planted, example);
  EXPECT_EQ(planted.couplings.size(), example.couplings.size());
}

TEST_F(DocsExamples, ReadmeFirstGraspIsReadWithTheShippedHand) {
  const auto blocks = yaml_blocks(kSource / "README.md");
  ASSERT_GE(blocks.size(), 1u) << "README.md: the first grasp";
  fs::create_directories(dir_ / "examples");
  fs::copy_file(kSource / "examples" / "ma1-hand.yaml", dir_ / "examples" / "ma1-hand.yaml");
  std::ofstream(dir_ / "pinch.yaml") << blocks[0];
  const auto [status, head] = export_grasp(dir_, "pinch.yaml");
  EXPECT_EQ(status, 0) << head;
  EXPECT_NE(head.find("expected dimension 2"), std::string::npos) << head;
}

// Every shipped grasp made by `allgrasp plant` (examples/NAME.yaml beside NAME.plant.json) is
// still what its configuration makes: a change to how hands are read (URDF, MJCF, YAML) or to
// the forward kinematics shows here, not as an example whose planted configuration is lost.
TEST_F(DocsExamples, ShippedPlantedGraspsAreTheirConfigurationsGrasps) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "examples")) {
    const std::string file = entry.path().filename().string();
    const std::string suffix = ".plant.json";
    if (file.size() <= suffix.size() ||
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const fs::path grasp_file =
        kSource / "examples" / (file.substr(0, file.size() - suffix.size()) + ".yaml");
    ASSERT_TRUE(fs::exists(grasp_file)) << file << " has no grasp beside it";
    SCOPED_TRACE(grasp_file.string());
    const allgrasp::Grasp shipped = allgrasp::read_grasp_yaml(grasp_file.string());
    const fs::path hand = fs::path(shipped.hand);
    // The real hands' files name their descriptions in ../shared/data/hands.
    if (read_text(hand).find("description:") != std::string::npos &&
        !fs::exists(fs::path(ALLGRASP_SHARED_DATA) / "hands" / "README.md")) {
      std::printf("%s: its hand's description is in the shared data, absent: skipped\n",
                  file.c_str());
      continue;
    }
    const std::string command = "cd '" + (kSource / "examples").string() + "' && '" +
                                ALLGRASP_BINARY + "' plant '" + hand.filename().string() + "' '" +
                                file + "' > '" + (dir_ / "planted.yaml").string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const allgrasp::Grasp planted = allgrasp::read_grasp_yaml((dir_ / "planted.yaml").string());
    expect_same_contacts(planted, shipped);
    ASSERT_EQ(planted.couplings.size(), shipped.couplings.size());
    for (std::size_t i = 0; i < planted.couplings.size(); ++i) {
      EXPECT_EQ(planted.couplings[i].first, shipped.couplings[i].first);
      EXPECT_EQ(planted.couplings[i].second, shipped.couplings[i].second);
    }
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

}  // namespace
