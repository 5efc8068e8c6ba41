// The file table: every text the compiler read, with its inclusion chain, so that a
// diagnostic can say file:line:col, show the line, and say where the file was included from.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ir/source_loc.hpp"

namespace scenec {

// The bytes of one input file: memory-mapped when plain, decompressed when gzip.
class FileBuffer {
 public:
  virtual ~FileBuffer() = default;
  virtual std::string_view text() const = 0;
  // Tell the OS that bytes before `offset` will not be read again (lets a streaming
  // parse of a huge file keep its resident memory small). Default: nothing.
  virtual void release_before(uint64_t offset) {}
};

struct LoadResult {
  std::shared_ptr<FileBuffer> buffer;
  std::string error;  // empty on success
};

// Reads a file (gzip when it starts with the gzip magic), refusing to expand gzip
// input beyond `max_bytes`. Only the file the user named may be a pipe or a device
// (`scenec <(gen) ...`), read up to `max_bytes`; a file a scene refers to must be a regular
// one: "/dev/stdin" or a FIFO there would block, "/dev/zero" never end.
enum class FileKind : uint8_t { Referenced, Named };
LoadResult load_file(const std::string& path, uint64_t max_bytes = uint64_t(8) << 30, FileKind kind = FileKind::Referenced);
// The folder a file's relative references resolve against: the one it is in (its path's
// parent, empty for a bare name, as parent_path()). For standard input or a pipe (`-`, `/dev/stdin`, `<(...)`, which live in /dev or
// /proc) it is the file redirected in, if it is one, else the working folder.
std::filesystem::path reference_folder(const std::string& path);
// A buffer that owns a string (tests, stdin, generated text).
std::shared_ptr<FileBuffer> make_string_buffer(std::string text);

class SourceManager {
 public:
  struct Entry {
    std::string path;          // as opened (absolute or relative to the working directory)
    std::string display_name;  // as printed in diagnostics
    std::shared_ptr<FileBuffer> buffer;
    SourceLoc included_from;   // invalid for the main file
    mutable std::vector<uint64_t> line_starts;  // built on first use
  };

  uint32_t add(std::string path, std::string display_name, std::shared_ptr<FileBuffer> buffer,
               SourceLoc included_from = {});
  const Entry& entry(uint32_t id) const { return entries_[id]; }
  size_t size() const { return entries_.size(); }

  LineCol line_col(SourceLoc loc) const;
  std::string_view line_text(SourceLoc loc) const;
  // "file:line:col"
  std::string format(SourceLoc loc) const;
  // Depth of the inclusion chain for `file` (0 for the main file).
  int include_depth(uint32_t file) const;

 private:
  void build_lines(const Entry& e) const;
  std::vector<Entry> entries_;
};

}  // namespace scenec
