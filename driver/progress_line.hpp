// A one-line progress display on stderr for long conversions: shown only when
// stderr is a terminal and not under -q, redrawn at most ten times a second, and erased
// when the work is done, so logs and pipes never see it.
#pragma once
#include <chrono>
#include <string>

namespace scenec {

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  ~ProgressLine() { finish(); }
  void update(size_t done, size_t total, const std::string& what);
  void finish();
  bool enabled() const { return enabled_; }

 private:
  bool enabled_ = false, shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace scenec
