// libFuzzer harness of the checkpoint reader (docs/reliability.md; fuzz/run.sh runs it).
#include "reader_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  allgrasp::fuzz::checkpoint_input(data, size);
  return 0;
}
