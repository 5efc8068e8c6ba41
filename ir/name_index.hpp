// Names to indices, for a loop that looks many names up in one of a Scene's vectors
// (materials, textures, objects). Scene::find_* compare every element from the back: a
// lookup per element of the scene made conversions quadratic (100,000 chained Mitsuba bsdfs
// took 57 s; 40,000 pbrt named materials 8 s to Mitsuba).
//
// Elements appended after the index was made are picked up at the next lookup; of equal
// names the last wins, as in Scene::find_*. An element renamed or removed is not noticed:
// use it only over a stretch of code that appends and nothing else, or call reset() after.
// Builds with SCENEC_CHECK_NAME_INDEX (the sanitized test build) check every answer against
// the linear search, so a misuse fails the tests.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ir/scene.hpp"

namespace scenec {

template <class T>
class NameIndex {
 public:
  explicit NameIndex(const std::vector<T>& v) : v_(&v) {}

  uint32_t find(std::string_view name) {
    for (; seen_ < v_->size(); ++seen_) last_[(*v_)[seen_].name] = uint32_t(seen_);
    const auto it = last_.find(name);
    const uint32_t i = it == last_.end() ? kNone : it->second;
#ifdef SCENEC_CHECK_NAME_INDEX
    uint32_t linear = kNone;
    for (size_t k = v_->size(); k-- > 0;)
      if ((*v_)[k].name == name) {
        linear = uint32_t(k);
        break;
      }
    if (linear != i) std::abort();  // renamed or removed behind the index's back
#endif
    return i;
  }
  // After elements were renamed or removed.
  void reset() {
    last_.clear();
    seen_ = 0;
  }

 private:
  struct Hash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  const std::vector<T>* v_;
  size_t seen_ = 0;
  std::unordered_map<std::string, uint32_t, Hash, std::equal_to<>> last_;
};

}  // namespace scenec
