// libFuzzer harness of the robot description readers, URDF and MJCF, and the hands built on
// a description (docs/reliability.md; fuzz/run.sh runs it).
#include "reader_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  allgrasp::fuzz::robot_description_input(data, size);
  return 0;
}
