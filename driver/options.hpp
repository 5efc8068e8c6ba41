// The command line (README "Usage" documents it; `scenec --help` prints it).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "frontend/format_detect.hpp"
#include "ir/diagnostics.hpp"

namespace scenec {

// Exit codes (README "Exit codes").
enum ExitCode : int {
  kExitOk = 0,
  kExitInputErrors = 1,  // the input has errors (or warnings under -Werror); nothing written
  kExitUsage = 2,        // bad command line
  kExitIo = 3,           // a file cannot be read or written
  kExitUnsupported = 4,  // the input or target format is not supported (yet)
};

struct Options {
  std::string input;
  std::string output;  // empty: standard output
  std::optional<Format> to, from;
  bool lint = false;
  std::optional<std::string> emit_ir;  // "text" or "json"
  bool ir_full_arrays = false;
  bool ir_no_locations = false;
  bool ir_canonical = false;
  bool diagnostics_json = false;
  bool time_passes = false;
  bool quiet = false, verbose = false;
  unsigned threads = 2;
  std::string mesh_format = "keep";  // keep | ply
  std::string assets = "convert";  // reference | convert | copy
  bool force = false;              // assets may be written into the input's folder
  std::string includes = "flatten";  // flatten | keep | split (LuxRender .lxs + .lxm + .lxo)
  size_t ply_min_triangles = 64;
  int digits = 0;
  bool allow_outside = false;  // --allow-outside: read files outside the input's folder tree  // --digits: significant digits of printed numbers (0: shortest exact)
  // pbrt to pbrt into a file: the world is converted in windows of this many entities
  // (streaming; memory bounded by a window). 0 reads the whole scene first.
  size_t stream_window = 4096;
  std::map<std::string, std::string> defines;  // -D name=value (Mitsuba parameters)
  DiagnosticOptions diag;
};

// Parses argv. Returns an exit code to stop with (help, version, usage errors), or nullopt to go on.
std::optional<int> parse_options(int argc, char** argv, Options& out);

}  // namespace scenec
