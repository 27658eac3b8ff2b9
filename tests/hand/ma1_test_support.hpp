// The MA-I reference data of ../shared/data/ma1 (the developers' data, absent on users'
// machines: tests that need it skip when kMa1Data does not exist).
#pragma once

#include <string>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/HandModel.hpp"
#include "allgrasp/io/ConfigurationJson.hpp"
#include "allgrasp/io/HandYaml.hpp"

namespace allgrasp::test {

inline const std::string kMa1Data = std::string(ALLGRASP_SHARED_DATA) + "/ma1";

struct Ma1Grasp {
  Grasp grasp;
  HandModel hand;
  HandConfiguration plant;
};

// `name`.yaml with its hand, checked against each other, and the planted configuration of
// `name`.plant.json.
inline Ma1Grasp read_ma1_grasp(const std::string& name) {
  Ma1Grasp g;
  g.grasp = read_grasp_yaml(kMa1Data + "/" + name + ".yaml");
  g.hand = read_hand_yaml(g.grasp.hand);
  check_grasp_against_hand(g.grasp, g.hand);
  g.plant = read_configuration_file(kMa1Data + "/" + name + ".plant.json", g.grasp);
  return g;
}

}  // namespace allgrasp::test
