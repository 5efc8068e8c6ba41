#include "ir/params.hpp"

#include <algorithm>

namespace scenec {

std::string_view param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Integer: return "integer";
    case ParamType::Float: return "float";
    case ParamType::Point2: return "point2";
    case ParamType::Vector2: return "vector2";
    case ParamType::Point3: return "point3";
    case ParamType::Vector3: return "vector3";
    case ParamType::Normal3: return "normal";
    case ParamType::Rgb: return "rgb";
    case ParamType::Xyz: return "xyz";
    case ParamType::Spectrum: return "spectrum";
    case ParamType::Blackbody: return "blackbody";
    case ParamType::Bool: return "bool";
    case ParamType::String: return "string";
    case ParamType::Texture: return "texture";
  }
  return "?";
}

int param_type_arity(ParamType t) {
  switch (t) {
    case ParamType::Point2:
    case ParamType::Vector2: return 2;
    case ParamType::Point3:
    case ParamType::Vector3:
    case ParamType::Normal3:
    case ParamType::Rgb:
    case ParamType::Xyz: return 3;
    default: return 1;
  }
}

bool param_type_is_numeric(ParamType t) {
  return t != ParamType::Bool && t != ParamType::String && t != ParamType::Texture;
}

const Param* ParamList::peek(std::string_view name) const {
  for (auto& p : items_)
    if (p.name == name) return &p;
  return nullptr;
}

const Param* ParamList::find(std::string_view name) const {
  for (auto& p : items_)
    if (p.name == name) {
      p.looked_up = true;
      return &p;
    }
  return nullptr;
}

Param* ParamList::find(std::string_view name) {
  return const_cast<Param*>(static_cast<const ParamList*>(this)->find(name));
}

const Param* ParamList::find(std::string_view name, ParamType type) const {
  for (auto& p : items_)
    if (p.name == name && p.type == type) {
      p.looked_up = true;
      return &p;
    }
  return nullptr;
}

std::optional<float> ParamList::get_float(std::string_view name) const {
  const Param* p = find(name);
  if (!p) return std::nullopt;
  if (!p->floats.empty()) return p->floats[0];
  if (p->type == ParamType::Integer && !p->ints.empty()) return float(p->ints[0]);
  return std::nullopt;
}

std::optional<int32_t> ParamList::get_int(std::string_view name) const {
  const Param* p = find(name);
  if (!p || p->type != ParamType::Integer || p->ints.empty()) return std::nullopt;
  return p->ints[0];
}

std::optional<bool> ParamList::get_bool(std::string_view name) const {
  const Param* p = find(name);
  if (!p || p->type != ParamType::Bool || p->ints.empty()) return std::nullopt;
  return p->ints[0] != 0;
}

std::optional<std::string> ParamList::get_string(std::string_view name) const {
  const Param* p = find(name);
  if (!p || p->strings.empty()) return std::nullopt;
  return p->strings[0];
}

void ParamList::set(Param p) {
  for (auto& q : items_)
    if (q.name == p.name) {
      q = std::move(p);
      return;
    }
  add(std::move(p));
}

bool ParamList::erase(std::string_view name) {
  auto it = std::remove_if(items_.begin(), items_.end(), [&](const Param& p) { return p.name == name; });
  bool any = it != items_.end();
  items_.erase(it, items_.end());
  return any;
}

bool ParamList::rename(std::string_view from, std::string_view to) {
  for (auto& p : items_)
    if (p.name == from) {
      p.name = std::string(to);
      return true;
    }
  return false;
}

Param ParamList::make_float(std::string name, std::vector<float> v, SourceLoc loc) {
  return make_typed(ParamType::Float, std::move(name), std::move(v), loc);
}

Param ParamList::make_typed(ParamType t, std::string name, std::vector<float> v, SourceLoc loc) {
  Param p;
  p.type = t;
  p.name = std::move(name);
  p.loc = loc;
  p.floats = std::move(v);
  return p;
}

Param ParamList::make_texture(std::string name, std::string texture, SourceLoc loc) {
  Param p = make_string(std::move(name), {std::move(texture)}, loc);
  p.type = ParamType::Texture;
  return p;
}

Param ParamList::make_ref(std::string name, std::string id, SourceLoc loc) {
  Param p = make_string(std::move(name), {std::move(id)}, loc);
  p.spelled_type = "ref";
  return p;
}

Param ParamList::make_int(std::string name, std::vector<int32_t> v, SourceLoc loc) {
  Param p;
  p.type = ParamType::Integer;
  p.name = std::move(name);
  p.loc = loc;
  p.ints = std::move(v);
  return p;
}

Param ParamList::make_bool(std::string name, bool v, SourceLoc loc) {
  Param p;
  p.type = ParamType::Bool;
  p.name = std::move(name);
  p.loc = loc;
  p.ints = {int32_t(v)};
  return p;
}

Param ParamList::make_string(std::string name, std::vector<std::string> v, SourceLoc loc) {
  Param p;
  p.type = ParamType::String;
  p.name = std::move(name);
  p.loc = loc;
  p.strings = std::move(v);
  return p;
}

}  // namespace scenec
