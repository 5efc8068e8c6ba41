#include "driver/window_merge.hpp"

#include "ir/name_index.hpp"

namespace scenec {

void WindowMerge::materials_moved(const std::vector<uint32_t>& old_to_new) {
  std::vector<uint32_t> next;
  for (size_t old = 0; old < old_to_new.size(); ++old) {
    const uint32_t n = old_to_new[old];
    if (n == kNone) continue;
    if (next.size() <= n) next.resize(n + 1, kNone);
    next[n] = old < material_of_.size() ? material_of_[old] : kNone;
  }
  material_of_ = std::move(next);
}

void WindowMerge::add(Scene& w) {
  Scene& m = merged_;
  if (first_) {
    m.dialect = w.dialect;
    first_ = false;
  }
  // Every window has the render options as read, converted alike; the last one's are
  // final (a LuxRender camera's volume is known at WorldEnd).
  m.render = std::move(w.render);
  m.world_seen = m.world_seen || w.world_seen;

  // Definitions: carried ones are found in the merged scene (by name; an anonymous
  // material through the parser's renumbering), the others are appended.
  std::vector<uint32_t> textures(w.textures.size(), kNone), materials(w.materials.size(), kNone),
      media(w.media.size(), kNone), objects(w.objects.size(), kNone), area_lights(w.area_lights.size(), kNone),
      lights(w.lights.size(), kNone), shapes(w.shapes.size(), kNone), instances(w.instances.size(), kNone);
  // Every window carries the definitions in scope: found by name in what this loop only
  // appends to.
  NameIndex<Texture> merged_textures(m.textures);
  NameIndex<Material> merged_materials(m.materials);
  for (size_t i = 0; i < w.textures.size(); ++i) {
    Texture& t = w.textures[i];
    if (t.carried) {
      textures[i] = merged_textures.find(t.name);
      continue;
    }
    textures[i] = uint32_t(m.textures.size());
    m.textures.push_back(std::move(t));
  }
  for (size_t i = 0; i < w.materials.size(); ++i) {
    Material& mat = w.materials[i];
    if (mat.carried) {
      materials[i] = mat.named() ? merged_materials.find(mat.name) : i < material_of_.size() ? material_of_[i] : kNone;
      if (materials[i] != kNone) continue;
      mat.carried = false;  // not found (cannot happen): kept, so that its shapes keep it
    }
    materials[i] = uint32_t(m.materials.size());
    m.materials.push_back(std::move(mat));
  }
  material_of_ = materials;
  for (size_t i = 0; i < w.media.size(); ++i) {
    if (w.media[i].carried) continue;
    media[i] = uint32_t(m.media.size());
    m.media.push_back(std::move(w.media[i]));
  }
  // An area light the graphics state carries is one per window here: each shape gets its
  // own emitter in Mitsuba anyway, and its diagnostics (same place, same text) appear once.
  for (size_t i = 0; i < w.area_lights.size(); ++i) {
    area_lights[i] = uint32_t(m.area_lights.size());
    m.area_lights.push_back(std::move(w.area_lights[i]));
    m.area_lights.back().carried = false;
  }
  auto remap_shape = [&](Shape& sh) {
    if (sh.material != kNone) sh.material = sh.material < materials.size() ? materials[sh.material] : kNone;
    if (sh.area_light != kNone) sh.area_light = sh.area_light < area_lights.size() ? area_lights[sh.area_light] : kNone;
  };
  NameIndex<ObjectDef> merged_objects(m.objects);
  for (size_t i = 0; i < w.objects.size(); ++i) {
    ObjectDef& od = w.objects[i];
    if (od.carried) {
      objects[i] = merged_objects.find(od.name);
      continue;
    }
    for (Shape& sh : od.shapes) remap_shape(sh);
    objects[i] = uint32_t(m.objects.size());
    m.objects.push_back(std::move(od));
  }
  for (size_t i = 0; i < w.lights.size(); ++i) {
    lights[i] = uint32_t(m.lights.size());
    m.lights.push_back(std::move(w.lights[i]));
  }
  for (size_t i = 0; i < w.shapes.size(); ++i) {
    Shape& sh = w.shapes[i];
    remap_shape(sh);
    shapes[i] = uint32_t(m.shapes.size());
    m.shapes.push_back(std::move(sh));
  }
  for (size_t i = 0; i < w.instances.size(); ++i) {
    Instance& in = w.instances[i];
    in.object = in.object < objects.size() ? objects[in.object] : kNone;
    instances[i] = uint32_t(m.instances.size());
    m.instances.push_back(std::move(in));
  }
  // The declaration order, without the carried entities (they were declared earlier).
  for (const EntityRef& e : w.order) {
    const std::vector<uint32_t>* map = nullptr;
    bool carried = false;
    switch (e.kind) {
      case EntityRef::Kind::Texture: map = &textures, carried = e.index < w.textures.size() && w.textures[e.index].carried; break;
      case EntityRef::Kind::Material: map = &materials, carried = e.index < w.materials.size() && w.materials[e.index].carried; break;
      case EntityRef::Kind::Medium: map = &media, carried = e.index < w.media.size() && w.media[e.index].carried; break;
      case EntityRef::Kind::Light: map = &lights; break;
      case EntityRef::Kind::Shape: map = &shapes; break;
      case EntityRef::Kind::Object: map = &objects, carried = e.index < w.objects.size() && w.objects[e.index].carried; break;
      case EntityRef::Kind::Instance: map = &instances; break;
    }
    if (carried || e.index >= map->size() || (*map)[e.index] == kNone) continue;
    m.order.push_back({e.kind, (*map)[e.index]});
  }
  for (MeshAsset& a : w.mesh_assets) m.mesh_assets.push_back(std::move(a));
  for (auto& c : w.asset_copies) m.asset_copies.push_back(std::move(c));
  for (auto& c : w.asset_conversions) m.asset_conversions.push_back(std::move(c));
}

}  // namespace scenec
