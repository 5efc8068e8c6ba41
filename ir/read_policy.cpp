#include "ir/read_policy.hpp"

#include <fmt/format.h>

namespace scenec {
namespace fs = std::filesystem;

ReadPolicy ReadPolicy::inside(const fs::path& folder) {
  std::error_code ec;
  fs::path root = fs::weakly_canonical(fs::absolute(folder.empty() ? fs::path(".") : folder, ec), ec);
  return ReadPolicy{root};
}

bool ReadPolicy::allows(const fs::path& file) const {
  if (!root) return true;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(file, ec), ec);
  // Inside when the root is a prefix of the path, element by element.
  auto r = root->begin(), q = p.begin();
  for (; r != root->end(); ++r, ++q)
    if (q == p.end() || *r != *q) {
      if (r != root->end() && r->empty() && std::next(r) == root->end()) return true;  // a trailing separator
      return false;
    }
  return true;
}

std::string ReadPolicy::refusal(const std::string& name, const fs::path& file) const {
  std::error_code ec;
  (void)fs::weakly_canonical(fs::absolute(file, ec), ec);
  if (ec) return fmt::format("\"{}\" cannot be resolved ({}): not read", name, ec.message());
  return fmt::format("\"{}\" is outside the input's folder ({}): not read (--allow-outside reads it)", name,
                     root ? root->string() : std::string());
}

}  // namespace scenec
