#include "ir/scene.hpp"

#include <algorithm>

namespace scenec {

std::string_view dialect_name(Dialect d) {
  switch (d) {
    case Dialect::PbrtV3: return "pbrt-v3";
    case Dialect::PbrtV4: return "pbrt-v4";
    case Dialect::Mitsuba06: return "mitsuba-0.6";
    case Dialect::Mitsuba3: return "mitsuba-3";
    case Dialect::Lux: return "lux";
  }
  return "?";
}

namespace {
template <class V>
uint32_t find_named(const V& v, std::string_view name) {
  for (size_t i = v.size(); i-- > 0;)
    if (v[i].name == name) return uint32_t(i);
  return kNone;
}
}  // namespace

void Scene::drop_untyped_shapes() {
  auto untyped = [](const Shape& x) { return x.type.empty(); };
  for (auto& o : objects) std::erase_if(o.shapes, untyped);
  if (std::none_of(shapes.begin(), shapes.end(), untyped)) return;
  std::vector<uint32_t> remap(shapes.size(), kNone);
  for (size_t i = 0, kept = 0; i < shapes.size(); ++i)
    if (!shapes[i].type.empty()) remap[i] = uint32_t(kept++);
  shapes.filter([&](const Shape& x) { return !untyped(x); });
  std::erase_if(order, [&](EntityRef& e) {
    if (e.kind != EntityRef::Kind::Shape) return false;
    if (remap[e.index] == kNone) return true;
    e.index = remap[e.index];
    return false;
  });
}

uint32_t Scene::find_material(std::string_view name) const { return find_named(materials, name); }
uint32_t Scene::find_texture(std::string_view name) const { return find_named(textures, name); }
uint32_t Scene::find_object(std::string_view name) const { return find_named(objects, name); }
const Medium* Scene::find_medium(std::string_view name) const {
  uint32_t i = find_named(media, name);
  return i == kNone ? nullptr : &media[i];
}

}  // namespace scenec
