// fuzz_replay TARGET FILE_OR_FOLDER...: runs a fuzz target over files, as libFuzzer would
// over a crash it found, without needing clang: the test suite replays every kept input
// (tests/fuzz/regressions/) and the seeds in the normal and the sanitized build. A bug shows
// as a crash or a sanitizer report. `fuzz_replay --list` prints each target with the file
// endings its seeds are taken from.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_targets.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--list") {
    for (const auto& t : scenec::fuzz::targets()) {
      std::printf("%s", t.name);
      for (const char* e : t.seed_endings) std::printf(" %s", e);
      std::printf("\n");
    }
    return 0;
  }
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay TARGET FILE_OR_FOLDER... | fuzz_replay --list\n");
    return 2;
  }
  const scenec::fuzz::Target* t = scenec::fuzz::find_target(argv[1]);
  if (!t) {
    std::fprintf(stderr, "fuzz_replay: no target \"%s\"\n", argv[1]);
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    std::error_code ec;
    if (fs::is_directory(argv[i], ec)) {
      for (const auto& e : fs::recursive_directory_iterator(argv[i], ec))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.emplace_back(argv[i]);
    }
  }
  size_t n = 0;
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "fuzz_replay: cannot read %s\n", f.c_str());
      return 3;
    }
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    t->run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  std::printf("fuzz_replay %s: %zu inputs, no crash\n", t->name, n);
  return 0;
}
