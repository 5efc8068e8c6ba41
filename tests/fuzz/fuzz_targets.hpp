// The fuzz targets: each takes any bytes and must return without a crash, a
// hang, a sanitizer report or memory out of proportion to its input. They are built two
// ways: as libFuzzer binaries with clang (tests/fuzz/run.sh, one per target), and into
// fuzz_replay, which the test suite runs over every input kept in tests/fuzz/regressions/
// and over the seeds, in the normal and the sanitized build.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace scenec::fuzz {

struct Target {
  const char* name;
  int (*run)(const uint8_t* data, size_t size);
  // Where its seeds come from: file name endings searched in corpus/ and tests/.
  std::vector<const char*> seed_endings;
};

const std::vector<Target>& targets();
const Target* find_target(std::string_view name);

}  // namespace scenec::fuzz
