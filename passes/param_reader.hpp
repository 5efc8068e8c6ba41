// Reading a source plugin's parameters during a conversion: under any of their spellings,
// marking each one read, so that report_unused_params (plugin_edit.hpp) can say which ones
// the conversion did not carry. Shared by the format-to-format passes.
#pragma once
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "ir/params.hpp"

namespace scenec {

struct ParamReader {
  const ParamList& p;
  const Param* get(std::initializer_list<std::string_view> names) const {
    for (auto n : names)
      if (const Param* q = p.find(n)) return q;
    return nullptr;
  }
  // Marks parameters as handled (they need nothing in the target).
  void consume(std::initializer_list<std::string_view> names) const {
    for (auto n : names) p.find(n);
  }
  // Marks every parameter as handled: the plugin is carried over whole, or replaced whole
  // (with its own diagnostic).
  void consume_all() const {
    for (const Param& q : p.items()) p.find(q.name);  // by name: a repeated one stays unread, as before
  }
  std::optional<double> num(std::initializer_list<std::string_view> names) const {
    const Param* q = get(names);
    if (!q) return std::nullopt;
    if (!q->floats.empty()) return q->floats[0];
    if (q->type == ParamType::Integer && !q->ints.empty()) return q->ints[0];
    return std::nullopt;
  }
  std::optional<std::string> str(std::initializer_list<std::string_view> names) const {
    const Param* q = get(names);
    return q && !q->strings.empty() ? std::optional(q->strings[0]) : std::nullopt;
  }
  std::optional<bool> flag(std::initializer_list<std::string_view> names) const {
    const Param* q = get(names);
    if (!q) return std::nullopt;
    if (q->type == ParamType::Bool && !q->ints.empty()) return q->ints[0] != 0;
    if (!q->strings.empty()) return q->strings[0] == "true";
    return std::nullopt;
  }
};

// A copy of `q` (if any) under another name, without its source spelling: a parameter
// carried over unchanged but for its name.
inline std::optional<Param> renamed(const Param* q, std::string name) {
  if (!q) return std::nullopt;
  Param p = *q;
  p.name = std::move(name);
  p.spelled_type = {};
  return p;
}

}  // namespace scenec
