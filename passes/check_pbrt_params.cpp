#include "passes/check_pbrt_params.hpp"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "passes/pbrt_schema.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {

namespace {
void check(PassContext& ctx, bool drop) {
  const Dialect d = ctx.scene.dialect;
  for_each_plugin(ctx.scene, [&](PluginCategory cat, Plugin& p, const Material* shape_material) {
    const PluginSchema* schema = find_plugin_schema(d, cat, p.type);
    // LuxRender's fresnel textures (IOR for glass2 and metal2) are not in its table.
    if (!schema && d == Dialect::Lux && cat == PluginCategory::SpectrumTexture) {
      for (std::string_view f : {"cauchy", "abbe", "fresnelcolor", "sellmeier", "sopra", "luxpop", "preset", "fresnelname"})
        if (p.type == f) return;
    }
    if (!schema) {
      // pbrt-v3 reads an empty material type, or "none", as "no material"; v4 as interface.
      if (cat == PluginCategory::Material && (p.type.empty() || p.type == "none")) return;
      ctx.diags.warning(Group::Invalid, p.loc, p.type,
                        fmt::format("{} has no {} \"{}\"", dialect_name(d), category_name(cat), p.type));
      return;
    }
    // pbrt-v3 lets a shape carry parameters of its material (api.cpp GetMaterialForShape).
    const PluginSchema* extra = nullptr;
    if (cat == PluginCategory::Shape && d == Dialect::PbrtV3)
      extra = find_plugin_schema(d, PluginCategory::Material, shape_material ? shape_material->type : "matte");
    std::vector<std::string> unread;
    for (auto& q : p.params.items()) {
      const SchemaParam* sp;
      const ParamUse use = schema_param_use(*schema, q, extra, &sp);
      if (use != ParamUse::Read) unread.push_back(q.name);
      switch (use) {
        case ParamUse::Read: break;
        case ParamUse::UnknownName:
          ctx.diags.warning(Group::UnusedParameter, q.loc, q.name,
                            fmt::format("\"{}\": unused parameter ({} {} \"{}\" does not read it)", q.name,
                                        dialect_name(d), category_name(cat), p.type));
          break;
        case ParamUse::WrongType:
          ctx.diags.warning(Group::UnusedParameter, q.loc, q.name,
                            fmt::format("\"{}\": unused parameter: {} \"{}\" reads it as {}, not {}", q.name,
                                        category_name(cat), p.type, sp->type, param_type_name(q.type)));
          break;
      }
    }
    if (drop)
      for (const std::string& n : unread) p.params.erase(n);
  });
}
}  // namespace

void check_pbrt_params(PassContext& ctx) { check(ctx, false); }
void check_and_drop_unread_params(PassContext& ctx) { check(ctx, true); }

}  // namespace scenec
