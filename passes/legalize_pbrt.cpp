#include "passes/legalize_pbrt.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "passes/pbrt_schema.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {
void legalize_pbrt(PassContext& ctx) {
  const Dialect d = ctx.scene.dialect;
  if (d == Dialect::PbrtV4) {
    give_emitters_a_surface(ctx.scene, ctx.diags);
    // pbrt-v4 makes every named spectrum texture as a reflectance too, and refuses an RGB
    // value above 1 there ("RGB parameter ... used as an albedo has > 1 component").
    for (Texture& t : ctx.scene.textures) {
      if (t.type == "checkerboard" && t.params.find("aamode")) {  // "none", kept by the upgrade
        ctx.diags.warning(Group::Approximated, t.params.find("aamode")->loc, "aamode",
                          "a point-sampled checkerboard (aamode \"none\"): pbrt-v4 always filters it over each pixel");
        t.params.erase("aamode");
      }
      if (t.cls != Texture::Class::Spectrum || t.type.empty()) continue;
      for (Param& q : t.params.items())
        if (q.type == ParamType::Rgb && std::any_of(q.floats.begin(), q.floats.end(), [](float v) { return v > 1; })) {
          ctx.diags.warning(Group::Approximated, q.loc, q.name,
                            fmt::format("\"{}\" of texture \"{}\" is above 1, which pbrt-v4 refuses in a spectrum texture: "
                                        "clamped to 1",
                                        q.name, t.name));
          for (float& v : q.floats) v = std::min(v, 1.0f);
        }
    }
  }
  for_each_plugin(ctx.scene, [&](PluginCategory cat, Plugin& p, const Material*) {
    if (cat == PluginCategory::Material && (p.type.empty() || p.type == "interface")) {
      if (!p.params.empty() && d == Dialect::PbrtV4) p.params = ParamList();
      return;
    }
    const PluginSchema* schema = find_plugin_schema(d, cat, p.type);
    if (!schema) {
      ctx.diags.warning(Group::Unsupported, p.loc, p.type,
                        fmt::format("{} has no {} \"{}\": kept as it is, and {} will reject it", dialect_name(d),
                                    category_name(cat), p.type, dialect_name(d)));
      return;
    }
    std::erase_if(p.params.items(), [&](const Param& q) {
      const SchemaParam* sp;
      ParamUse use = schema_param_use(*schema, q, nullptr, &sp);
      if (use == ParamUse::Read) return false;
      ctx.diags.warning(Group::Unsupported, q.loc, q.name,
                        use == ParamUse::WrongType
                            ? fmt::format("\"{}\" dropped: {} {} \"{}\" reads it as {}, not {}", q.name, dialect_name(d),
                                          category_name(cat), p.type, sp->type, param_type_name(q.type))
                            : fmt::format("\"{}\" dropped: {} {} \"{}\" has no such parameter", q.name, dialect_name(d),
                                          category_name(cat), p.type));
      return true;
    });
  });
}

void split_shape_material_params(PassContext& ctx) {
  Scene& s = ctx.scene;
  if (s.dialect != Dialect::PbrtV3) return;
  auto run = [&](Shape& sh) {
    const PluginSchema* shape = find_plugin_schema(Dialect::PbrtV3, PluginCategory::Shape, sh.type);
    std::string mtype = sh.material == kNone ? "matte" : s.materials[sh.material].type;
    const PluginSchema* mat = find_plugin_schema(Dialect::PbrtV3, PluginCategory::Material, mtype);
    if (!shape || !mat) return;
    ParamList moved;
    auto& items = sh.params.items();
    for (size_t i = 0; i < items.size();) {
      if (!shape->find(items[i].name) && mat->find(items[i].name)) {
        moved.add(std::move(items[i]));
        items.erase(items.begin() + long(i));
      } else {
        ++i;
      }
    }
    if (moved.empty()) return;
    Material m;
    if (sh.material != kNone) {
      m = s.materials[sh.material];
      m.name.clear();  // an anonymous copy: the named one stays as it was for other shapes
    } else {
      m.type = "matte";
      m.loc = sh.loc;
    }
    for (auto& p : moved.items()) m.params.set(std::move(p));
    s.materials.push_back(std::move(m));
    sh.material = uint32_t(s.materials.size() - 1);
  };
  for (auto& sh : s.shapes) run(sh);
  for (auto& o : s.objects)
    for (auto& sh : o.shapes) run(sh);
}

void give_emitters_a_surface(Scene& s, DiagnosticEngine& d) {
  uint32_t black = kNone;
  auto fix = [&](Shape& sh) {
    if (sh.area_light == kNone || sh.material == kNone || s.materials[sh.material].type != "interface") return;
    if (black == kNone) {
      // Named, and defined first: every writer prints it before the shapes that use it.
      Material m;
      m.type = "diffuse";
      m.name = "emitter-surface";
      while (s.find_material(m.name) != kNone) m.name += "-";
      m.params.add(ParamList::make_typed(ParamType::Rgb, "reflectance", {0, 0, 0}));
      s.materials.push_back(std::move(m));
      black = uint32_t(s.materials.size() - 1);
    }
    d.warning(Group::Approximated, sh.loc, "interface-emitter",
              "pbrt-v4 ignores an area light on an \"interface\" material: the emitter gets a black diffuse surface, which "
              "also blocks the light behind it");
    sh.material = black;
  };
  for_each_shape(s, fix);
  if (black == kNone) return;
  // Defined just before its first user (a streamed window defines it where the whole file does).
  auto uses = [&](const EntityRef& e) {
    if (e.kind == EntityRef::Kind::Shape) return s.shapes[e.index].material == black;
    if (e.kind == EntityRef::Kind::Object)
      for (const Shape& sh : s.objects[e.index].shapes)
        if (sh.material == black) return true;
    return false;
  };
  auto it = std::find_if(s.order.begin(), s.order.end(), uses);
  s.order.insert(it, {EntityRef::Kind::Material, black});
}

}  // namespace scenec
