#include "backend/output_sink.hpp"

#include "backend/output_folders.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace scenec {

OutputSink::~OutputSink() {
  if (file_ && !is_stdout_) std::fclose(file_);
  if ((file_ && !is_stdout_) || closed_) std::remove(tmp_path_.c_str());  // never published
}

bool OutputSink::open(const std::string& path, std::string& error) {
  path_ = path;
  if (path == "-") {
    file_ = stdout;
    is_stdout_ = true;
    return true;
  }
  // What is there already must be a file: the rename below would put a regular file in
  // place of a device, a FIFO or a socket (as root, /dev/null or /dev/full itself).
  std::error_code ec;
  if (const auto st = std::filesystem::status(path, ec); !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    error = std::filesystem::is_directory(st) ? "it is a folder" : "it is not a regular file (for standard output write -, to check without writing use --lint)";
    return false;
  }
  // The output's folder is made if it is missing, as for every file written beside it (and
  // noted: a run that fails removes the folders it made).
  if (const auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) make_output_folder(dir, ec);
  // A temporary name of our own: "x" (O_EXCL) never opens what is there already, so a file
  // or a symlink found under the name we would pick (the pid is no secret) is neither
  // written through nor removed; the next number is tried instead.
  const std::string stem = path + ".scenec-tmp-" + std::to_string(::getpid());
  for (int n = 0; n < 100 && !file_; ++n) {
    tmp_path_ = n == 0 ? stem : stem + "-" + std::to_string(n);
    file_ = std::fopen(tmp_path_.c_str(), "wbx");
    if (!file_ && errno != EEXIST) break;
  }
  if (!file_) {
    error = std::strerror(errno);
    return false;
  }
  return true;
}

void OutputSink::flush() {
  if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), file_) != buf_.size()) failed_ = true;
  buf_.clear();
}

bool OutputSink::close(std::string& error) {
  if (!file_) return true;
  flush();
  std::string().swap(buf_);  // a closed sink waiting to be published holds no memory
  if (is_stdout_) {
    // Standard output buffers: a full disk or a closed descriptor shows only when flushed.
    const bool ok = !failed_ && std::fflush(stdout) == 0 && !std::ferror(stdout);
    if (!ok) error = "write failed: " + std::string(std::strerror(errno));
    file_ = nullptr;
    return ok;
  }
  bool ok = !failed_ && std::fflush(file_) == 0;
  ok = (std::fclose(file_) == 0) && ok;
  file_ = nullptr;
  closed_ = true;
  if (!ok) {
    error = "write failed: " + std::string(std::strerror(errno));
    std::remove(tmp_path_.c_str());
    closed_ = false;
    return false;
  }
  return true;
}

bool OutputSink::publish(std::string& error) {
  if (!closed_) return true;  // stdout, string mode, or already published
  closed_ = false;
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    error = "cannot rename into place: " + std::string(std::strerror(errno));
    std::remove(tmp_path_.c_str());
    return false;
  }
  return true;
}

bool OutputSink::append_contents_of(const OutputSink& closed, std::string& error) {
  if (!closed.closed_) return (error = "internal: appending a sink that is not closed", false);
  std::FILE* f = std::fopen(closed.tmp_path_.c_str(), "rb");
  if (!f) return (error = "cannot read back " + closed.tmp_path_ + ": " + std::strerror(errno), false);
  std::string chunk(kFlushAt, '\0');
  size_t n;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), f)) > 0) write(std::string_view(chunk.data(), n));
  const bool ok = !std::ferror(f);
  std::fclose(f);
  if (!ok) error = "cannot read back " + closed.tmp_path_;
  return ok;
}

bool commit_together(OutputSink& scene, std::vector<std::unique_ptr<OutputSink>>& others, std::string& error) {
  if (!scene.close(error)) return false;
  for (auto& f : others)
    if (!f->close(error)) return false;
  for (auto& f : others)
    if (!f->publish(error)) return false;
  return scene.publish(error);
}

}  // namespace scenec
