// Where a backend's text goes: a file written under a temporary name and renamed into
// place only when the whole conversion succeeded (a failed run leaves no partial scene),
// or standard output, or a string (tests).
#pragma once
#include <memory>
#include <vector>
#include <cstdio>
#include <string>
#include <string_view>

namespace scenec {

class OutputSink {
 public:
  static constexpr size_t kFlushAt = size_t(1) << 20;

  OutputSink() = default;  // to a string: see str()
  ~OutputSink();
  OutputSink(const OutputSink&) = delete;
  OutputSink& operator=(const OutputSink&) = delete;

  // Opens `path` for writing through a temporary file beside it; "-" is stdout.
  bool open(const std::string& path, std::string& error);
  // Flushes, closes and renames into place. Without commit() the temporary is removed.
  bool commit(std::string& error) { return close(error) && publish(error); }
  // The two halves of commit(), for a set of files that must appear together: close every
  // one, and only when all succeeded, publish every one.
  bool close(std::string& error);
  bool publish(std::string& error);

  // Appends what `closed` holds (a file sink closed and not published; it stays so).
  bool append_contents_of(const OutputSink& closed, std::string& error);

  const std::string& path() const { return path_; }  // as opened ("-": stdout; empty: a string)
  std::string& buffer() { return buf_; }
  void write(std::string_view s) { buf_ += s; maybe_flush(); }
  void maybe_flush() {
    if (file_ && buf_.size() >= kFlushAt) flush();
  }
  const std::string& str() const { return buf_; }  // string mode only

 private:
  void flush();
  std::FILE* file_ = nullptr;
  bool is_stdout_ = false;
  std::string path_, tmp_path_, buf_;
  bool failed_ = false;
  bool closed_ = false;
};

// A scene and the files beside it (meshes, included files) appear together or not at all:
// every one is closed, and only when all closed, every one is published (the scene last).
bool commit_together(OutputSink& scene, std::vector<std::unique_ptr<OutputSink>>& others, std::string& error);

}  // namespace scenec
