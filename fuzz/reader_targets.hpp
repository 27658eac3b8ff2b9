// What each fuzz harness does with one input (fuzz/*_fuzzer.cpp), shared with the regression
// test that replays the kept corpora and past crashes in the normal build
// (tests/hand/fuzz_regressions_test.cpp). Each reader must turn any bytes into a result or
// an InputError; anything else escaping (another exception, a crash, a sanitizer report, a
// hang) is a bug.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/hand/RobotDescription.hpp"
#include "allgrasp/io/Checkpoint.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/io/RobotDescriptionFile.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp::fuzz {

// Read, brought to the normal form and lifted, as `allgrasp solve` does before it searches.
inline void minibex_input(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  MinibexOptions options;
  // Both readings of powered sums (by the parity of the length), so both paths are fuzzed.
  options.name_powered_sums = size % 2 == 0;
  // Small expansion limits: an input may ask for a huge but legal expansion, which is slow,
  // not wrong; the limits themselves are what is tested.
  options.max_terms = 20'000;
  options.max_exponent = 64;
  try {
    (void)lift(to_normal_form(read_minibex(text, "fuzz.mbx", options)));
  } catch (const InputError&) {
  }
}

inline void hand_yaml_input(const std::uint8_t* data, std::size_t size) {
  try {
    (void)parse_hand_yaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz-hand.yaml");
  } catch (const InputError&) {
  }
}

// A grasp read is also checked against a fixed four-finger hand (ring, middle, index, thumb).
inline void grasp_yaml_input(const std::uint8_t* data, std::size_t size) {
  static const HandModel hand = [] {
    std::mt19937_64 rng(28);
    return random_ma1_like_hand(rng);
  }();
  try {
    const Grasp grasp =
        parse_grasp_yaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz/grasp.yaml");
    check_grasp_against_hand(grasp, hand);
  } catch (const InputError&) {
  }
}

// Checkpoints of the project's planar 2R arm at the default solution width, so that inputs
// carrying its fingerprint (the seeds fuzz/run.sh writes with `allgrasp solve --checkpoint`)
// reach past the fingerprint check; a state read is resumed for a few boxes.
inline void checkpoint_input(const std::uint8_t* data, std::size_t size) {
  struct Target {
    LiftedSystem lifted;
    std::string fingerprint, file;
  };
  static const Target t = [] {
    Target out{
        lift(to_normal_form(read_minibex_file(ALLGRASP_SOURCE_DIR "/examples/planar-2r-ik.mbx"))),
        {},
        "/tmp/allgrasp-fuzz-" + std::to_string(::getpid()) + ".checkpoint"};
    out.fingerprint = search_fingerprint(out.lifted, SolverOptions{}.search.sigma);
    return out;
  }();
  {  // through a file, as `allgrasp solve --resume` reads it
    std::ofstream out(t.file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)read_checkpoint(t.file, t.fingerprint, t.lifted.size);
  } catch (const InputError&) {
  }
  // The content checks behind the checksum (which a mutated file seldom passes): the same
  // bytes as JSON straight to checkpoint_from_json, and a state it accepts resumed.
  const auto json = nlohmann::json::parse(data, data + size, nullptr, false);
  if (json.is_discarded()) return;
  try {
    const SearchState state = checkpoint_from_json(json, t.fingerprint, t.lifted.size, "fuzz");
    SolverOptions options;
    options.search.max_boxes = 20;  // a bounded resume: the state must be usable, not searched out
    (void)resume(t.lifted, state, options);
  } catch (const InputError&) {
  }
}

// A hand file on the description `file` (named relative to the hand file's folder): the palm
// link and one finger per tip link, each with its contact at the tip link's origin.
inline std::string description_hand_yaml(const std::string& file, const std::string& palm,
                                         const std::vector<std::string>& tips) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << file
      << YAML::Key << "palm" << YAML::Value << YAML::DoubleQuoted << palm << YAML::Key << "fingers"
      << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < tips.size(); ++i)
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
        << "f" + std::to_string(i) << YAML::Key << "tip_link" << YAML::Value << YAML::DoubleQuoted
        << tips[i] << YAML::Key << "tip" << YAML::Value << YAML::Flow
        << std::vector<double>{0, 0, 0} << YAML::Key << "tip_normal" << YAML::Value << YAML::Flow
        << std::vector<double>{1, 0, 0} << YAML::EndMap;
  out << YAML::EndSeq << YAML::EndMap;
  return out.c_str();
}

// A URDF or MuJoCo MJCF robot description read as a hand file's `description:` is: through a
// file, whose root element picks the reader (when the XML does not parse, the extension does:
// .urdf or .xml by the input's parity, so both readers see malformed XML). A description read
// then gives the chains between its links (the first 16 links to the first 8 leaves) and hands
// on it, as parse_hand_yaml builds them: one finger per leaf link, then one hand with the first
// five leaves, the palm the parent link of the first revolute or continuous joint.
inline void robot_description_input(const std::uint8_t* data, std::size_t size) {
  static const std::string stem = "allgrasp-fuzz-" + std::to_string(::getpid());
  static const std::string folder = "/tmp/";
  const std::string name = stem + (size % 2 == 0 ? ".urdf" : ".xml");
  {
    std::ofstream out(folder + name, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  RobotDescription description;
  try {
    description = read_robot_description(folder + name);
  } catch (const InputError&) {
    return;
  }
  std::unordered_set<std::string> parents;
  for (const DescriptionJoint& joint : description.joints) parents.insert(joint.parent);
  std::vector<std::string> leaves;
  for (const std::string& link : description.links)
    if (!parents.count(link) && leaves.size() < 8) leaves.push_back(link);
  for (std::size_t i = 0; i < description.links.size() && i < 16; ++i) {
    for (const std::string& leaf : leaves) {
      try {
        (void)chain_between(description, description.links[i], leaf);
      } catch (const InputError&) {
      }
    }
  }
  std::string palm = description.links.empty() ? "" : description.links.front();
  for (const DescriptionJoint& joint : description.joints)
    if (joint.type == JointType::kRevolute || joint.type == JointType::kContinuous) {
      palm = joint.parent;
      break;
    }
  const std::string hand_file = folder + stem + "-hand.yaml";
  for (std::size_t i = 0; i <= leaves.size(); ++i) {
    const std::vector<std::string> tips =
        i < leaves.size()
            ? std::vector<std::string>{leaves[i]}
            : std::vector<std::string>(
                  leaves.begin(), leaves.begin() + std::min<std::ptrdiff_t>(5, std::ssize(leaves)));
    try {
      (void)parse_hand_yaml(description_hand_yaml(name, palm, tips), hand_file);
    } catch (const InputError&) {
    }
  }
}

}  // namespace allgrasp::fuzz
