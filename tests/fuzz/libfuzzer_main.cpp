// One libFuzzer binary per target (tests/fuzz/run.sh builds fuzz_<name> with
// -DSCENEC_FUZZ_TARGET="name").
#include "tests/fuzz/fuzz_targets.hpp"

#ifndef SCENEC_FUZZ_TARGET
#error "SCENEC_FUZZ_TARGET names the target"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const scenec::fuzz::Target* target = scenec::fuzz::find_target(SCENEC_FUZZ_TARGET);
  return target->run(data, size);
}
