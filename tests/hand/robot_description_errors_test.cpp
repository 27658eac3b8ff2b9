// Bad robot descriptions: each is refused with an InputError naming the file and the element
// (and the line where the reader knows it), never a crash or a silently wrong tree; then random
// mutations of the shipped hands, which must either read or be refused.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "allgrasp/hand/RobotDescription.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/io/MjcfReader.hpp"
#include "allgrasp/io/RobotDescriptionFile.hpp"
#include "allgrasp/io/UrdfReader.hpp"
#include "allgrasp/system/InputError.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

namespace fs = std::filesystem;

// palm -> a -> b, two revolute joints.
const std::string kUrdf = R"(<robot name="r">
  <link name="palm"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="j1" type="revolute">
    <parent link="palm"/><child link="a"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="a"/><child link="b"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>
)";

// palm -> a -> b, two hinges from a default class, coupled.
const std::string kMjcf = R"(<mujoco model="m">
  <default><default class="flex"><joint axis="0 1 0" range="0 90"/></default></default>
  <worldbody>
    <body name="palm">
      <body name="a" pos="0 0 0.05">
        <joint name="ja" class="flex"/>
        <body name="b" pos="0 0 0.04">
          <joint name="jb" class="flex"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality><joint joint1="jb" joint2="ja"/></equality>
</mujoco>
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in the test text");
  return text.replace(at, from.size(), to);
}

struct BadCase {
  std::string label;
  std::string file_name;  // its extension picks the reader
  std::string text;
  std::string element;              // must appear in the message (a joint, link, body or tag name)
  std::string problem;              // must appear in the message too
  std::string palm = "", tip = "";  // when given, the error comes from chain_between
  bool has_line = false;            // the message's `where` ends with ":LINE"
};

std::vector<BadCase> bad_cases() {
  const std::string j2_open = R"(<joint name="j2" type="revolute">)";
  const std::string j2_limit = R"(<limit lower="0" upper="2" effort="1" velocity="1"/>)";
  return {
      // URDF
      {"urdf malformed XML", "m.urdf", replaced(kUrdf, "</joint>", ""), "", "malformed XML", "", "",
       true},
      {"urdf cycle", "c.urdf",
       replaced(kUrdf, "</robot>", R"(<joint name="j3" type="fixed"><parent link="b"/>
         <child link="palm"/></joint></robot>)"),
       "j3", "cycle", "", "", true},
      {"urdf two parents", "p.urdf",
       replaced(kUrdf, "</robot>", R"(<joint name="j3" type="fixed"><parent link="palm"/>
         <child link="b"/></joint></robot>)"),
       "j3", "at most one parent", "", "", true},
      {"urdf unknown parent link", "u.urdf",
       replaced(kUrdf, R"(<parent link="a"/>)", R"(<parent link="nowhere"/>)"), "nowhere",
       "unknown parent link", "", "", true},
      {"urdf joint without child", "nc.urdf", replaced(kUrdf, R"(<child link="b"/>)", ""), "j2",
       "no <child", "", "", true},
      {"urdf two links with one name", "dl.urdf",
       replaced(kUrdf, R"(<link name="b"/>)", R"(<link name="a"/>)"), "'a'", "two links", "", "",
       true},
      {"urdf missing tip link", "t.urdf", kUrdf, "ghost", "not in the description", "palm",
       "ghost"},
      {"urdf missing palm link", "pl.urdf", kUrdf, "ghost", "not in the description", "ghost", "b"},
      {"urdf tip not below the palm", "nb.urdf", kUrdf, "'palm'", "not below", "a", "palm"},
      {"urdf tip is the palm", "tp.urdf", kUrdf, "'a'", "palm itself", "a", "a"},
      {"urdf prismatic on the path", "pr.urdf",
       replaced(kUrdf, j2_open, R"(<joint name="j2" type="prismatic">)"), "j2", "prismatic", "palm",
       "b", true},
      {"urdf floating on the path", "fl.urdf",
       replaced(replaced(kUrdf, j2_open, R"(<joint name="j2" type="floating">)"), j2_limit, ""),
       "j2", "floating", "palm", "b", true},
      {"urdf planar on the path", "pn.urdf",
       replaced(kUrdf, j2_open, R"(<joint name="j2" type="planar">)"), "j2", "planar", "palm", "b",
       true},
      {"urdf zero axis", "z.urdf",
       replaced(kUrdf, R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 0 0"/>)"), "j1", "zero", "", "",
       true},
      {"urdf NaN origin", "n.urdf", replaced(kUrdf, R"(xyz="0 0 0.1")", R"(xyz="0 nan 0.1")"), "j1",
       "URDF", "", "", true},
      {"urdf NaN axis", "na.urdf",
       replaced(kUrdf, R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 NaN 0"/>)"), "j1", "URDF", "", "",
       true},
      {"urdf infinite limit", "i.urdf", replaced(kUrdf, R"(upper="2")", R"(upper="inf")"), "j2",
       "URDF", "", "", true},
      {"urdf lower above upper", "l.urdf",
       replaced(kUrdf, R"(lower="0" upper="2")", R"(lower="3" upper="2")"), "j2", "lower", "", "",
       true},
      {"urdf unknown mimic target", "mi.urdf",
       replaced(kUrdf, j2_limit, j2_limit + R"(<mimic joint="ghost" multiplier="1"/>)"), "ghost",
       "mimics unknown joint", "", "", true},
      {"urdf revolute without limits", "nl.urdf", replaced(kUrdf, j2_limit, ""), "j2", "limits", "",
       "", true},
      {"urdf unknown joint type", "ty.urdf",
       replaced(kUrdf, j2_open, R"(<joint name="j2" type="hinge">)"), "j2", "type", "", "", true},
      {"urdf root element", "r.urdf", "<robots/>", "robots", "root element"},
      // MJCF
      {"mjcf malformed XML", "m.xml", replaced(kMjcf, "</body>", ""), "", "malformed XML", "", "",
       true},
      {"mjcf unknown class", "uc.xml",
       replaced(kMjcf, R"(name="jb" class="flex")", R"(name="jb" class="flexx")"), "jb",
       "unknown class 'flexx'", "", "", true},
      {"mjcf unknown childclass", "ucc.xml",
       replaced(kMjcf, R"(<body name="palm">)", R"(<body name="palm" childclass="hand">)"), "palm",
       "unknown class 'hand'", "", "", true},
      {"mjcf nonlinear polycoef", "po.xml",
       replaced(kMjcf, R"(joint2="ja")", R"(joint2="ja" polycoef="0 1 0.5 0 0")"), "jb",
       "nonlinear", "", "", true},
      {"mjcf equality on an unknown joint", "eq.xml",
       replaced(kMjcf, R"(joint2="ja")", R"(joint2="ghost")"), "ghost", "unknown joint", "", "",
       true},
      {"mjcf zero axis", "z.xml",
       replaced(kMjcf, R"(name="jb" class="flex")", R"(name="jb" class="flex" axis="0 0 0")"), "jb",
       "zero", "", "", true},
      {"mjcf NaN position", "n.xml", replaced(kMjcf, R"(pos="0 0 0.04")", R"(pos="0 nan 0.04")"),
       "'b'", "NaN", "", "", true},
      {"mjcf infinite range", "i.xml",
       replaced(kMjcf, R"(name="jb" class="flex")", R"(name="jb" class="flex" range="0 inf")"),
       "jb", "infinite", "", "", true},
      {"mjcf lower above upper", "l.xml",
       replaced(kMjcf, R"(name="jb" class="flex")", R"(name="jb" class="flex" range="10 5")"), "jb",
       "lower > upper", "", "", true},
      {"mjcf wrong number count", "w.xml", replaced(kMjcf, R"(pos="0 0 0.04")", R"(pos="0 0.04")"),
       "'b'", "needs 3 numbers", "", "", true},
      {"mjcf not a number", "nn.xml", replaced(kMjcf, R"(pos="0 0 0.04")", R"(pos="0 0 4cm")"),
       "'b'", "not a list of numbers", "", "", true},
      {"mjcf slide on the path", "s.xml",
       replaced(kMjcf, R"(name="jb" class="flex")",
                R"(name="jb" class="flex" type="slide" range="0 0.1")"),
       "jb", "prismatic", "palm", "b", true},
      {"mjcf ball on the path", "ba.xml",
       replaced(kMjcf, R"(name="ja" class="flex")", R"(name="ja" class="flex" type="ball")"), "ja",
       "ball", "palm", "b", true},
      {"mjcf free joint on the path", "fr.xml",
       replaced(kMjcf, R"(<body name="palm">)", R"(<body name="palm"><freejoint name="float"/>)"),
       "float", "floating", "world", "b", true},
      {"mjcf two orientations", "o.xml",
       replaced(kMjcf, R"(pos="0 0 0.04")", R"(pos="0 0 0.04" quat="1 0 0 0" euler="0 0 1")"),
       "'b'", "more than one", "", "", true},
      {"mjcf bad eulerseq", "e.xml",
       replaced(kMjcf, "<default>", R"(<compiler eulerseq="xyw"/><default>)"), "compiler",
       "eulerseq", "", "", true},
      {"mjcf bad angle unit", "an.xml",
       replaced(kMjcf, "<default>", R"(<compiler angle="grad"/><default>)"), "compiler", "angle",
       "", "", true},
      {"mjcf two bodies with one name", "db.xml",
       replaced(kMjcf, R"(<body name="b")", R"(<body name="a")"), "'a'", "two bodies", "", "",
       true},
      {"mjcf two joints with one name", "dj.xml", replaced(kMjcf, R"(name="jb")", R"(name="ja")"),
       "ja", "two joints", "", "", true},
      {"mjcf range without limited under autolimits false", "al.xml",
       replaced(kMjcf, "<default>", R"(<compiler autolimits="false"/><default>)"), "ja",
       "autolimits", "", "", true},
      {"mjcf limited without range", "lr.xml",
       replaced(kMjcf, R"(name="jb" class="flex")", R"(name="jb" limited="true")"), "jb",
       "without a range", "", "", true},
      {"mjcf unknown joint type", "jt.xml",
       replaced(kMjcf, R"(name="jb" class="flex")", R"(name="jb" class="flex" type="screw")"), "jb",
       "screw", "", "", true},
      {"mjcf include", "in.xml",
       replaced(kMjcf, "<default>", R"(<include file="other.xml"/><default>)"), "include",
       "not supported", "", "", true},
      {"mjcf joint in the world body", "jw.xml",
       replaced(kMjcf, "<worldbody>", R"(<worldbody><joint name="wj"/>)"), "wj", "world body", "",
       "", true},
      {"mjcf zero quaternion", "q.xml",
       replaced(kMjcf, R"(pos="0 0 0.04")", R"(pos="0 0 0.04" quat="0 0 0 0")"), "'b'", "zero", "",
       "", true},
      {"mjcf root element", "r.xml", "<mujocoo/>", "mujocoo", "root element"},
      {"mjcf empty file", "empty.xml", "", "", "malformed XML"},
  };
}

TEST(RobotDescriptionErrors, EachBadDescriptionNamesFileAndElement) {
  const fs::path folder =
      fs::temp_directory_path() / ("allgrasp_bad_descriptions_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const std::vector<BadCase> cases = bad_cases();
  EXPECT_GE(cases.size(), 20u);
  for (const BadCase& bad : cases) {
    SCOPED_TRACE(bad.label);
    const std::string path = (folder / bad.file_name).string();
    std::ofstream(path) << bad.text;
    try {
      const RobotDescription description = read_robot_description(path);
      if (bad.tip.empty()) {
        ADD_FAILURE() << "read without an error";
        continue;
      }
      chain_between(description, bad.palm, bad.tip);
      ADD_FAILURE() << "chain without an error";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(bad.element), std::string::npos) << message;
      EXPECT_NE(message.find(bad.problem), std::string::npos) << message;
      if (bad.has_line) {
        const std::string where = e.where();
        EXPECT_GT(where.size(), path.size() + 1) << message;
        if (where.size() > path.size() + 1) {
          EXPECT_EQ(where.substr(0, path.size() + 1), path + ":") << message;
          EXPECT_GT(std::stoi(where.substr(path.size() + 1)), 0) << message;
        }
      }
    }
  }
  fs::remove_all(folder);
}

// A hand from a description takes link radii and a palm solid as a YAML hand does (issue 29).
TEST(RobotDescriptionErrors, LinkRadiusAndPalmShape) {
  const fs::path folder =
      fs::temp_directory_path() / ("allgrasp_description_radius_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / "r.urdf") << kUrdf;
  const std::string hand = R"(description: r.urdf
palm: palm
units: {length: mm}
fingers:
  - {name: f, tip_link: b, tip: [0, 0, 10], tip_normal: [1, 0, 0], link_radius: 6}
palm_shape: {shape: sphere, center: [0, 0, 0], radius: 20}
)";
  const HandModel model = parse_hand_yaml(hand, (folder / "h.yaml").string());
  EXPECT_DOUBLE_EQ(model.fingers[0].link_radius, 0.006);
  ASSERT_TRUE(model.palm);
  EXPECT_DOUBLE_EQ(model.palm->radius, 0.02);
  for (const auto& [from, to, field] : std::vector<std::array<std::string, 3>>{
           {"link_radius: 6", "link_radius: -6", "fingers[0].link_radius"},
           {"radius: 20", "radius: 0", "palm_shape.radius"}}) {
    std::string bad = hand;
    bad.replace(bad.find(from), from.size(), to);
    try {
      parse_hand_yaml(bad, (folder / "h.yaml").string());
      ADD_FAILURE() << "no error for " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("positive length"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(folder);
}

TEST(RobotDescriptionErrors, MissingFileAndFolder) {
  const std::string missing = "/nonexistent/allgrasp/hand.urdf";
  for (auto read : {read_robot_description, read_urdf, read_mjcf}) {
    try {
      read(missing);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), missing);
      EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_robot_description(fs::temp_directory_path().string()), InputError);
}

// urdfdom's messages go to our collector while it parses and nowhere else afterwards: a second
// bad file carries its own message, not the first one's.
TEST(RobotDescriptionErrors, UrdfdomMessagesDoNotLeak) {
  const std::string no_limits =
      replaced(kUrdf, R"(<limit lower="0" upper="2" effort="1" velocity="1"/>)", "");
  const std::string bad_type =
      replaced(kUrdf, R"(<joint name="j1" type="revolute">)", R"(<joint name="j1" type="x">)");
  try {
    parse_urdf(no_limits, "first.urdf");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("j2"), std::string::npos) << e.what();
  }
  try {
    parse_urdf(bad_type, "second.urdf");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("limits"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("j1"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_urdf(kUrdf, "good.urdf"));
}

// Random deletions, duplications and digit changes in the shipped hands: every result is a
// description that passes the tree checks, or an InputError; never a crash or another exception.
TEST(RobotDescriptionErrors, MutatedHandsReadOrAreRefused) {
  const fs::path hands = fs::path(ALLGRASP_SHARED_DATA) / "hands";
  if (!fs::exists(hands / "README.md")) GTEST_SKIP() << "no shared data at " << hands;
  test::Rng rng(2323);
  int refused = 0, read = 0;
  for (const char* name : {"allegro/allegro_hand_description_right.urdf",
                           "leap/LEAP_Hand_Sim_robot.urdf", "shadow/menagerie_right_hand.xml"}) {
    const std::string original = read_description_text((hands / name).string());
    const bool urdf = std::string(name).ends_with(".urdf");
    for (int trial = 0; trial < 60; ++trial) {
      std::string text = original;
      const size_t at = test::uniform_int(rng, 0, static_cast<int>(text.size()) - 1);
      const size_t length = test::uniform_int(rng, 1, 40);
      switch (trial % 3) {
        case 0:
          text.erase(at, length);
          break;
        case 1:
          text.insert(at, text.substr(at, length));
          break;
        default:
          for (size_t i = at; i < std::min(text.size(), at + length); ++i)
            if (std::isdigit(static_cast<unsigned char>(text[i])))
              text[i] = "0123456789-"[test::uniform_int(rng, 0, 10)];
      }
      try {
        const RobotDescription description =
            urdf ? parse_urdf(text, "mutated.urdf") : parse_mjcf(text, "mutated.xml");
        check_robot_description(description);
        ++read;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mutated"), std::string::npos) << e.what();
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(read, 0);
}

}  // namespace
}  // namespace allgrasp
