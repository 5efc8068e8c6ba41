#include "passes/check_mitsuba_params.hpp"

#include <fmt/format.h>

#include "ir/name_index.hpp"
#include "passes/mitsuba_plugins.hpp"
#include "passes/pbrt_schema.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {
namespace {

// The scene's objects by name: the pass looks up every reference, and renames none.
struct ObjectNames {
  NameIndex<Material> materials;
  NameIndex<Medium> media;
  NameIndex<Texture> textures;
  explicit ObjectNames(const Scene& s) : materials(s.materials), media(s.media), textures(s.textures) {}
};

// The object kind a parameter refers to ("texture", "bsdf", "medium"), or "" for a value.
std::string_view object_kind(ObjectNames& names, const Param& p) {
  if (p.type == ParamType::Texture) return "texture";
  if (p.spelled_type != "ref" || p.strings.empty()) return {};
  if (names.materials.find(p.strings[0]) != kNone) return "bsdf";
  if (names.media.find(p.strings[0]) != kNone) return "medium";
  if (names.textures.find(p.strings[0]) != kNone) return "texture";
  return "object";
}

// Whether the plugin reads `p`: by name, or as one of the objects it takes under any name
// (a twosided's BSDFs, a bumpmap's texture: NAME "-" in the table).
bool reads(const PluginSchema& schema, const Param& p, std::string_view kind) {
  if (const SchemaParam* sp = schema.find(p.name)) return sp->name != "-";
  if (kind.empty()) return false;
  for (const SchemaParam& sp : schema.params)
    if (sp.name == "-" && (sp.type == kind || kind == "object")) return true;
  return false;
}

}  // namespace

void check_mitsuba_params(Scene& scene, Dialect version, DiagnosticEngine& diags, UnreadProperty what) {
  ObjectNames names(scene);
  auto check = [&](PluginCategory c, Plugin& p, std::string_view tag) {
    if (p.type.empty() || p.carried) return;
    const PluginSchema* schema = find_plugin_schema(version, mitsuba_category(c), p.type);
    if (!schema) return;  // a plugin that reads nothing, or one the version lacks (reported elsewhere)
    auto& items = p.params.items();
    for (auto it = items.begin(); it != items.end();) {
      if (reads(*schema, *it, object_kind(names, *it))) {
        ++it;
        continue;
      }
      const bool refuses = version == Dialect::Mitsuba3;
      std::string why;
      switch (what) {
        case UnreadProperty::Keep: why = refuses ? ", and Mitsuba 3 will refuse the scene" : " (Mitsuba 0.6 ignores it)"; break;
        case UnreadProperty::DropInput:
          why = refuses ? ": not converted (Mitsuba 3 refuses the scene for it)" : ": not converted, as Mitsuba 0.6 ignores it";
          break;
        case UnreadProperty::DropOutput:
          why = refuses ? ": dropped (Mitsuba 3 refuses properties its plugins do not read)" : ": dropped";
          break;
      }
      diags.warning(Group::UnusedParameter, it->loc.valid() ? it->loc : p.loc, it->name,
                    fmt::format("\"{}\": unused parameter ({} {} \"{}\" does not read it){}", it->name, dialect_name(version),
                                tag, p.type, why));
      const bool drop = what != UnreadProperty::Keep;
      it = drop ? items.erase(it) : it + 1;
    }
  };
  for_each_plugin(scene, [&](PluginCategory c, Plugin& p, const Material*) {
    if (c == PluginCategory::Accelerator) return;
    check(c, p, mitsuba_tag(c));
  });
  for (Medium& m : scene.media)
    if (m.phase) check(PluginCategory::Phase, *m.phase, "phase");
}

}  // namespace scenec
