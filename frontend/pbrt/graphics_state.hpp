// pbrt's graphics state: what AttributeBegin saves and AttributeEnd restores, plus the
// scoped name tables of pbrt-v3 (named materials and textures live in the graphics state
// there; pbrt-v4 makes them global, which the fallback lookup covers: a valid v4 file
// never redefines a name, so both rules agree on it).
#pragma once
#include <array>
#include <string>
#include <unordered_map>
#include <vector>

#include "ir/diagnostics.hpp"
#include "ir/params.hpp"
#include "ir/scene.hpp"

namespace scenec::pbrt {

enum class BlockKind : uint8_t { Attribute, Transform, Object };
enum class AttributeTarget : uint8_t { Shape, Light, Material, Medium, Texture, Count };

struct GraphicsState {
  AnimatedTransform ctm;
  uint8_t active = 3;  // bit 0: start transform, bit 1: end transform
  uint32_t material = kNone;
  uint32_t area_light = kNone;
  bool reverse_orientation = false;
  std::string inside_medium, outside_medium;
  std::string light_group;  // LuxRender's LightGroup
  std::array<ParamList, size_t(AttributeTarget::Count)> attribute_defaults;  // pbrt-v4 Attribute
};

// Names bound in scopes: each binding remembers what it shadowed, so AttributeEnd undoes
// in O(bindings made in the block), not O(all names).
class ScopedNames {
 public:
  uint32_t lookup(const std::string& name) const;   // the binding in scope
  uint32_t lookup_any(const std::string& name) const;  // the latest definition, in scope or not
  void bind(const std::string& name, uint32_t index);
  size_t mark() const { return undo_.size(); }
  void undo_to(size_t mark);
  // Streaming: the entities moved; `old_to_new[i]` is the new index of entity i.
  void remap(const std::vector<uint32_t>& old_to_new);

 private:
  struct Undo {
    std::string name;
    uint32_t previous;
  };
  std::unordered_map<std::string, uint32_t> bound_, latest_;
  std::vector<Undo> undo_;
};

class GraphicsStateStack {
 public:
  GraphicsState& top() { return cur_; }
  void reset() { cur_ = GraphicsState{}; stack_.clear(); }
  void push(BlockKind k, SourceLoc loc);
  // Returns false (and reports) when the block being closed is not of kind `k`.
  bool pop(BlockKind k, SourceLoc loc, DiagnosticEngine& diags);
  void report_unclosed(DiagnosticEngine& diags) const;
  size_t depth() const { return stack_.size(); }
  // The current state and every saved one (streaming remaps the indices they hold).
  template <class F>
  void for_each_state(F&& f) {
    f(cur_);
    for (auto& s : stack_) f(s.state);
  }

  ScopedNames materials, float_textures, spectrum_textures;

 private:
  struct Saved {
    BlockKind kind;
    SourceLoc loc;
    GraphicsState state;
    size_t marks[3];
  };
  GraphicsState cur_;
  std::vector<Saved> stack_;
};

std::string_view block_begin_name(BlockKind k);
std::string_view block_end_name(BlockKind k);

}  // namespace scenec::pbrt
