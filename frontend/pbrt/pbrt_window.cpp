// Streaming conversion: handing the world over in windows (see WindowSink in
// pbrt_frontend.hpp). A window ends between two directives of the world block, outside
// ObjectBegin/End, once it holds enough entities or shape values.
//
// The passes need the file's dialect, which the whole file decides (pbrt_version.hpp).
// A window is handed over only when what was read so far points to one version; if a
// later sign contradicts it, the sink is told to start again without streaming, so the
// result never depends on where windows ended.
#include <algorithm>

#include "frontend/pbrt/pbrt_parser.hpp"

namespace scenec::pbrt {

std::optional<Dialect> Parser::dialect_so_far(const VersionSigns& signs) const {
  if (opts_.force_dialect) return opts_.force_dialect;
  if (signs.v3.count && signs.v4.count) return std::nullopt;  // the majority may still change
  if (signs.v4.count) return Dialect::PbrtV4;
  if (signs.v3.count) return Dialect::PbrtV3;
  // No sign yet: what the end of the file would decide if none came (Parser::run).
  std::string_view head = sm_.entry(main_file_).buffer->text().substr(0, 64);
  return head.rfind("# pbrt-v4", 0) == 0 ? Dialect::PbrtV4 : Dialect::PbrtV3;
}

void Parser::maybe_hand_over_window() {
  if (!opts_.windows || streaming_off_ || !in_world_ || current_object_ != kNone) return;
  if (scene_.order.size() < std::max(next_window_at_, opts_.window_entities) && window_values_ < opts_.window_values)
    return;
  VersionSigns signs = signs_;
  collect_plugin_signs(scene_, signs);
  std::optional<Dialect> d = dialect_so_far(signs);
  if (committed_ && d != committed_) {
    opts_.windows->abandon();
    throw FatalError("streaming abandoned: the file changes version after the first window");
  }
  if (!d) {
    streaming_off_ = true;  // mixed versions before the first window: read the file whole
    return;
  }
  signs_ = std::move(signs);  // this window's signs are counted now, and only now
  committed_ = d;
  hand_over_window(*d);
}

void Parser::hand_over_window(Dialect d) {
  // Copies of what later windows may refer to, taken before the sink's passes rewrite
  // this window: every later window starts from the definitions as they were read.
  Scene next;
  next.dialect = d;
  next.world_seen = scene_.world_seen;
  next.window = scene_.window + 1;
  if (!render_as_read_) render_as_read_ = scene_.render;
  next.render = *render_as_read_;

  std::vector<char> live(scene_.materials.size(), 0);
  std::vector<char> live_area(scene_.area_lights.size(), 0);
  for (size_t i = 0; i < scene_.materials.size(); ++i) live[i] = scene_.materials[i].named();
  gs_.for_each_state([&](GraphicsState& g) {
    if (g.material != kNone) live[g.material] = 1;
    if (g.area_light != kNone) live_area[g.area_light] = 1;
  });
  auto carry = [](auto& from, auto& to, const std::vector<char>* keep) {
    std::vector<uint32_t> map(from.size(), kNone);
    for (size_t i = 0; i < from.size(); ++i) {
      if (keep && !(*keep)[i]) continue;
      map[i] = uint32_t(to.size());
      to.push_back(from[i]);
      to.back().carried = true;
    }
    return map;
  };
  std::vector<uint32_t> materials = carry(scene_.materials, next.materials, &live);
  std::vector<uint32_t> textures = carry(scene_.textures, next.textures, nullptr);
  std::vector<uint32_t> area_lights = carry(scene_.area_lights, next.area_lights, &live_area);
  carry(scene_.media, next.media, nullptr);
  for (const ObjectDef& o : scene_.objects) next.objects.push_back(ObjectDef{o.name, o.loc, {}, true});

  scene_.dialect = d;
  opts_.windows->window(scene_);
  scene_ = std::move(next);
  material_names_.reset();
  medium_names_.reset();
  object_names_.reset();

  gs_.materials.remap(materials);
  gs_.float_textures.remap(textures);
  gs_.spectrum_textures.remap(textures);
  gs_.for_each_state([&](GraphicsState& g) {
    if (g.material != kNone) g.material = materials[g.material];
    if (g.area_light != kNone) g.area_light = area_lights[g.area_light];
  });
  opts_.windows->materials_moved(materials);
  // Carried definitions are processed again in every window: make windows long enough
  // that this costs at most about half of the work.
  const size_t carried = scene_.materials.size() + scene_.textures.size() + scene_.media.size() + scene_.objects.size();
  next_window_at_ = std::max(opts_.window_entities, 2 * carried);
  window_values_ = 0;
}

}  // namespace scenec::pbrt
