// Streaming into a target printed whole (pbrt to Mitsuba): each converted window is moved
// into one scene, without what earlier windows already gave (the parser's `carried`
// copies), so that the result is the scene a whole conversion would have had at this
// point. Mesh data is not in it: each window's meshes were written and released first.
#pragma once
#include <cstdint>
#include <vector>

#include "ir/scene.hpp"

namespace scenec {

class WindowMerge {
 public:
  // Moves `w`'s entities into the merged scene (the last window gives the render
  // options). `w` is left in a valid but unspecified state.
  void add(Scene& w);
  // The parser's renumbering of materials between this window and the next
  // (pbrt::WindowSink::materials_moved): an anonymous material carried into the next
  // window is found through it.
  void materials_moved(const std::vector<uint32_t>& old_to_new);
  Scene& scene() { return merged_; }

 private:
  Scene merged_;
  bool first_ = true;
  std::vector<uint32_t> material_of_;  // the last window's material index -> merged index
};

}  // namespace scenec
