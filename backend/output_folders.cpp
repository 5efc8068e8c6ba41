#include "backend/output_folders.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

namespace scenec {
namespace fs = std::filesystem;
namespace {

// Streamed conversions open files from the window worker too.
std::mutex made_mutex;
std::vector<fs::path> made;  // in the order made: a parent before its children

}  // namespace

bool make_output_folder(const fs::path& dir, std::error_code& ec) {
  ec.clear();
  std::vector<fs::path> missing;  // deepest first
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    std::error_code st_ec;  // set also when it is not there (file_type::not_found)
    const fs::file_status st = fs::symlink_status(p, st_ec);
    if (fs::exists(st)) break;
    if (st.type() != fs::file_type::not_found) return (ec = st_ec, false);
    missing.push_back(p);
    if (p == p.parent_path()) break;  // the root
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    const bool created = fs::create_directory(*it, ec);  // false without an error: it exists now
    if (ec) return false;
    if (created) {
      std::lock_guard<std::mutex> lock(made_mutex);
      made.push_back(*it);
    }
  }
  return true;
}

void remove_empty_output_folders() {
  std::lock_guard<std::mutex> lock(made_mutex);
  for (auto it = made.rbegin(); it != made.rend(); ++it) {
    std::error_code ec;
    // Only a folder, and only an empty one: whatever is in it now is not ours to remove.
    if (fs::is_directory(fs::symlink_status(*it, ec)) && fs::is_empty(*it, ec) && !ec) fs::remove(*it, ec);
  }
  made.clear();
}

}  // namespace scenec
