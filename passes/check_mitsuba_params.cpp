#include "passes/check_mitsuba_params.hpp"

#include <fmt/format.h>

#include "passes/mitsuba_plugins.hpp"
#include "passes/pbrt_schema.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {
namespace {

// The object kind a parameter refers to ("texture", "bsdf", "medium"), or "" for a value.
std::string_view object_kind(const Scene& s, const Param& p) {
  if (p.type == ParamType::Texture) return "texture";
  if (p.spelled_type != "ref" || p.strings.empty()) return {};
  if (s.find_material(p.strings[0]) != kNone) return "bsdf";
  if (s.find_medium(p.strings[0])) return "medium";
  if (s.find_texture(p.strings[0]) != kNone) return "texture";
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
  auto check = [&](PluginCategory c, Plugin& p, std::string_view tag) {
    if (p.type.empty() || p.carried) return;
    const PluginSchema* schema = find_plugin_schema(version, mitsuba_category(c), p.type);
    if (!schema) return;  // a plugin that reads nothing, or one the version lacks (reported elsewhere)
    auto& items = p.params.items();
    for (auto it = items.begin(); it != items.end();) {
      if (reads(*schema, *it, object_kind(scene, *it))) {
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
