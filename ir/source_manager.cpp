#include "ir/source_manager.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

#include <fmt/format.h>

namespace scenec {
namespace {

class StringBuffer final : public FileBuffer {
 public:
  explicit StringBuffer(std::string s) : text_(std::move(s)) {}
  std::string_view text() const override { return text_; }

 private:
  std::string text_;
};

// A read-only private mapping: the kernel pages the file in as the parser walks it, and
// release_before() drops pages already parsed so resident memory stays small.
class MappedBuffer final : public FileBuffer {
 public:
  MappedBuffer(void* base, size_t size) : base_(static_cast<char*>(base)), size_(size) {}
  ~MappedBuffer() override {
    if (base_) munmap(base_, size_);
  }
  std::string_view text() const override { return {base_, size_}; }
  void release_before(uint64_t offset) override {
    const uint64_t page = uint64_t(sysconf(_SC_PAGESIZE));
    uint64_t end = std::min<uint64_t>(offset, size_) / page * page;
    if (end > released_) {
      madvise(base_ + released_, end - released_, MADV_DONTNEED);
      released_ = end;
    }
  }

 private:
  char* base_;
  size_t size_;
  uint64_t released_ = 0;
};

std::string errno_text() { return std::strerror(errno); }

LoadResult load_gzip(const std::string& path, uint64_t max_bytes) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return {nullptr, fmt::format("cannot open: {}", errno_text())};
  std::string out;
  char chunk[1 << 16];
  for (;;) {
    int n = gzread(f, chunk, sizeof chunk);
    if (n < 0) {
      int err = 0;
      std::string msg = gzerror(f, &err);
      gzclose(f);
      return {nullptr, fmt::format("corrupt gzip data: {}", msg)};
    }
    if (n == 0) break;
    if (out.size() + size_t(n) > max_bytes) {
      gzclose(f);
      return {nullptr, fmt::format("gzip data expands beyond the limit of {} bytes", max_bytes)};
    }
    out.append(chunk, size_t(n));
  }
  gzclose(f);
  return {make_string_buffer(std::move(out)), {}};
}

}  // namespace

std::shared_ptr<FileBuffer> make_string_buffer(std::string text) {
  return std::make_shared<StringBuffer>(std::move(text));
}

std::filesystem::path reference_folder(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.rfind("/dev/", 0) == 0 || path.rfind("/proc/", 0) == 0) {
    const fs::path real = fs::canonical(path, ec);  // `< scene.pbrt`: that file's folder
    if (!ec && fs::is_regular_file(real, ec)) return real.parent_path();
    return fs::current_path(ec);
  }
  return fs::path(path).parent_path();
}

LoadResult load_file(const std::string& path, uint64_t max_bytes, FileKind kind) {
  // Looked at before opening: opening a FIFO blocks until someone writes to it.
  struct stat st {};
  const bool stream = ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
  if (stream && kind == FileKind::Referenced)
    return {nullptr, "not a regular file (a device or pipe is read only as the input itself)"};
  // A pipe can be read once, but the driver looks at the input more than once (the format,
  // then a streamed try that may start again whole): what was read is kept for the process.
  static std::mutex streams_mutex;
  static std::map<std::string, std::shared_ptr<FileBuffer>> streams;
  if (stream) {
    std::lock_guard lock(streams_mutex);
    if (auto it = streams.find(path); it != streams.end()) return {it->second, {}};
  }
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {nullptr, fmt::format("cannot open: {}", errno_text())};
  if (fstat(fd, &st) != 0) {
    std::string e = errno_text();
    ::close(fd);
    return {nullptr, fmt::format("cannot stat: {}", e)};
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    return {nullptr, "is a directory"};
  }
  if (!S_ISREG(st.st_mode) && kind == FileKind::Referenced) {
    ::close(fd);
    return {nullptr, "not a regular file (a device or pipe is read only as the input itself)"};
  }
  unsigned char magic[2] = {0, 0};
  ssize_t got = ::pread(fd, magic, 2, 0);
  if (got == 2 && magic[0] == 0x1f && magic[1] == 0x8b) {
    ::close(fd);
    return load_gzip(path, max_bytes);
  }
  if (!S_ISREG(st.st_mode)) {  // a pipe or device: read it whole, up to the limit (/dev/zero never ends)
    std::string out;
    char chunk[1 << 16];
    ssize_t n;
    while ((n = ::read(fd, chunk, sizeof chunk)) > 0) {
      out.append(chunk, size_t(n));
      if (out.size() > max_bytes) {
        ::close(fd);
        return {nullptr, fmt::format("not a regular file, and longer than the limit of {} bytes", max_bytes)};
      }
    }
    ::close(fd);
    auto buffer = make_string_buffer(std::move(out));
    std::lock_guard lock(streams_mutex);
    streams[path] = buffer;
    return {buffer, {}};
  }
  if (st.st_size == 0) {
    ::close(fd);
    return {make_string_buffer(""), {}};
  }
  void* base = mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (base == MAP_FAILED) return {nullptr, fmt::format("cannot map: {}", errno_text())};
  madvise(base, size_t(st.st_size), MADV_SEQUENTIAL);
  return {std::make_shared<MappedBuffer>(base, size_t(st.st_size)), {}};
}

uint32_t SourceManager::add(std::string path, std::string display_name,
                            std::shared_ptr<FileBuffer> buffer, SourceLoc included_from) {
  entries_.push_back(Entry{std::move(path), std::move(display_name), std::move(buffer),
                           included_from, {}});
  return uint32_t(entries_.size() - 1);
}

void SourceManager::build_lines(const Entry& e) const {
  if (!e.line_starts.empty()) return;
  std::string_view t = e.buffer->text();
  e.line_starts.push_back(0);
  const char* p = t.data();
  const char* end = p + t.size();
  while (p < end) {
    const void* nl = std::memchr(p, '\n', size_t(end - p));
    if (!nl) break;
    p = static_cast<const char*>(nl) + 1;
    e.line_starts.push_back(uint64_t(p - t.data()));
  }
}

LineCol SourceManager::line_col(SourceLoc loc) const {
  if (!loc.valid() || loc.file >= entries_.size()) return {};
  const Entry& e = entries_[loc.file];
  build_lines(e);
  auto it = std::upper_bound(e.line_starts.begin(), e.line_starts.end(), loc.offset);
  size_t line = size_t(it - e.line_starts.begin());  // 1-based
  uint64_t start = e.line_starts[line - 1];
  return {uint32_t(line), uint32_t(loc.offset - start + 1)};
}

std::string_view SourceManager::line_text(SourceLoc loc) const {
  if (!loc.valid() || loc.file >= entries_.size()) return {};
  const Entry& e = entries_[loc.file];
  LineCol lc = line_col(loc);
  std::string_view t = e.buffer->text();
  uint64_t start = e.line_starts[lc.line - 1];
  uint64_t end = start;
  while (end < t.size() && t[end] != '\n' && t[end] != '\r') ++end;
  return t.substr(start, end - start);
}

std::string SourceManager::format(SourceLoc loc) const {
  if (!loc.valid() || loc.file >= entries_.size()) return "<unknown>";
  LineCol lc = line_col(loc);
  return fmt::format("{}:{}:{}", entries_[loc.file].display_name, lc.line, lc.col);
}

int SourceManager::include_depth(uint32_t file) const {
  int d = 0;
  while (file < entries_.size() && entries_[file].included_from.valid()) {
    file = entries_[file].included_from.file;
    ++d;
  }
  return d;
}

}  // namespace scenec
