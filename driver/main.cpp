#include <malloc.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <iostream>

#include "backend/output_folders.hpp"
#include "driver/diff_command.hpp"
#include "driver/options.hpp"
#include "driver/pipeline.hpp"
#include "driver/support_table.hpp"

namespace {

// What was printed to standard output (a converted scene, --emit-ir, a diff, a table) must
// have arrived: a full disk or a closed descriptor shows only when the buffer is flushed,
// and a run that lost its output must not exit 0.
int check_stdout(int code) {
  std::cout.flush();
  if (std::cout.good() && std::fflush(stdout) == 0 && !std::ferror(stdout)) return code;
  if (code == 0) {
    std::cerr << "scenec: error: cannot write standard output: " << std::strerror(errno) << "\n";
    code = scenec::kExitIo;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  // A streamed conversion frees each window and allocates the next one just as big. By
  // default glibc gives freed memory back to the OS at once (and maps big arrays one by
  // one), so every window pays the page faults again: keep up to 64 MiB for reuse
  // (measured on the benchmark's block scene: lint 0.34 s -> 0.23 s).
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  if (argc == 2 && std::strcmp(argv[1], "--support-parameters") == 0) {  // passes/schema/support-parameters.md
    std::cout << scenec::support_parameters_markdown();
    return check_stdout(0);
  }
  if (argc == 2 && std::strcmp(argv[1], "--support-table") == 0) {  // the README's support table
    std::cout << scenec::support_table_markdown();
    return check_stdout(0);
  }
  // An exception that reaches here (memory ran out; or a defect of ours) is reported and
  // ends the run with code 5. Caught, it unwinds the stack: the temporary output files are
  // removed as the sinks are destroyed, so nothing is left (uncaught, the program would abort
  // and leave them).
  int code = 5;
  try {
    if (argc >= 2 && std::strcmp(argv[1], "diff") == 0) return check_stdout(scenec::run_diff(argc - 1, argv + 1));
    scenec::Options opts;
    if (auto usage = scenec::parse_options(argc, argv, opts)) return check_stdout(*usage);
    code = check_stdout(scenec::run_pipeline(opts));
  } catch (const std::bad_alloc&) {
    std::cerr << "scenec: error: out of memory (no output file is left behind)\n";
  } catch (const std::exception& e) {
    std::cerr << "scenec: internal error: " << e.what() << " (no output file is left behind; please report it, with the input)\n";
  }
  // A run that fails publishes no file; the folders it made for them go too.
  if (code != 0) scenec::remove_empty_output_folders();
  return code;
}
