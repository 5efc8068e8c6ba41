// Where scenec may read: by default only inside the input scene's folder tree,
// so that a scene cannot make a conversion read /etc/passwd or a neighbour's files
// (`--allow-outside` lifts it). Paths are compared after resolving symlinks and `..`: a link
// inside the tree that points out of it is outside.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

namespace scenec {

struct ReadPolicy {
  std::optional<std::filesystem::path> root;  // canonical; nullopt: anywhere

  static ReadPolicy anywhere() { return {}; }
  static ReadPolicy inside(const std::filesystem::path& folder);
  bool allows(const std::filesystem::path& file) const;
  // The message for a refused `file` (allows() was false), with the way out; `name` is the
  // file as the scene wrote it. A path that cannot be resolved (a symlink loop, a name too
  // long) is refused too, and says so: it is not known to be outside.
  std::string refusal(const std::string& name, const std::filesystem::path& file) const;
};

}  // namespace scenec
