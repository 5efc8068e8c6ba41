#include "frontend/pbrt/graphics_state.hpp"

#include <fmt/format.h>

namespace scenec::pbrt {

std::string_view block_begin_name(BlockKind k) {
  switch (k) {
    case BlockKind::Attribute: return "AttributeBegin";
    case BlockKind::Transform: return "TransformBegin";
    case BlockKind::Object: return "ObjectBegin";
  }
  return "?";
}

std::string_view block_end_name(BlockKind k) {
  switch (k) {
    case BlockKind::Attribute: return "AttributeEnd";
    case BlockKind::Transform: return "TransformEnd";
    case BlockKind::Object: return "ObjectEnd";
  }
  return "?";
}

uint32_t ScopedNames::lookup(const std::string& name) const {
  auto it = bound_.find(name);
  return it == bound_.end() ? kNone : it->second;
}

uint32_t ScopedNames::lookup_any(const std::string& name) const {
  uint32_t i = lookup(name);
  if (i != kNone) return i;
  auto it = latest_.find(name);
  return it == latest_.end() ? kNone : it->second;
}

void ScopedNames::bind(const std::string& name, uint32_t index) {
  auto [it, inserted] = bound_.try_emplace(name, index);
  undo_.push_back({name, inserted ? kNone : it->second});
  it->second = index;
  latest_[name] = index;
}

void ScopedNames::remap(const std::vector<uint32_t>& old_to_new) {
  auto map = [&](uint32_t& i) {
    if (i != kNone) i = i < old_to_new.size() ? old_to_new[i] : kNone;
  };
  for (auto& [n, i] : bound_) map(i);
  for (auto& [n, i] : latest_) map(i);
  for (auto& u : undo_) map(u.previous);
}

void ScopedNames::undo_to(size_t mark) {
  while (undo_.size() > mark) {
    Undo& u = undo_.back();
    if (u.previous == kNone) bound_.erase(u.name);
    else bound_[u.name] = u.previous;
    undo_.pop_back();
  }
}

void GraphicsStateStack::push(BlockKind k, SourceLoc loc) {
  stack_.push_back({k, loc, cur_, {materials.mark(), float_textures.mark(), spectrum_textures.mark()}});
}

bool GraphicsStateStack::pop(BlockKind k, SourceLoc loc, DiagnosticEngine& diags) {
  if (stack_.empty()) {
    diags.error(Group::Syntax, loc, {}, fmt::format("{} without a matching {}", block_end_name(k), block_begin_name(k)));
    return false;
  }
  Saved& s = stack_.back();
  bool ok = true;
  if (s.kind != k) {
    diags.report({Severity::Warning, Group::Invalid, loc, "nesting",
                  fmt::format("{} closes the {} opened here", block_end_name(k), block_begin_name(s.kind)),
                  {{s.loc, fmt::format("{} is here", block_begin_name(s.kind))}}});
    ok = false;
  }
  if (s.kind == BlockKind::Transform) {
    // pbrt-v3: TransformBegin/End save only the transform and the active-transform bits.
    cur_.ctm = s.state.ctm;
    cur_.active = s.state.active;
  } else {
    cur_ = std::move(s.state);
    materials.undo_to(s.marks[0]);
    float_textures.undo_to(s.marks[1]);
    spectrum_textures.undo_to(s.marks[2]);
  }
  stack_.pop_back();
  return ok;
}

void GraphicsStateStack::report_unclosed(DiagnosticEngine& diags) const {
  // The innermost few by place; beyond them one count (100,000 unclosed blocks are one mistake).
  constexpr size_t kListed = 8;
  const size_t n = stack_.size();
  for (size_t i = 0; i < n && i < kListed; ++i) {
    const auto& s = stack_[n - 1 - i];
    diags.warning(Group::Invalid, s.loc, "unclosed",
                  fmt::format("{} has no matching {} before the end of the file", block_begin_name(s.kind),
                              block_end_name(s.kind)));
  }
  if (n > kListed)
    diags.warning(Group::Invalid, stack_.front().loc, "unclosed",
                  fmt::format("and {} more blocks have no matching end, the outermost here", n - kListed));
}

}  // namespace scenec::pbrt
