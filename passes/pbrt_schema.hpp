// What each pbrt-v3, pbrt-v4, Mitsuba 0.6 and Mitsuba 3 plugin reads: its parameters, their
// types and defaults. The tables are data (passes/schema/*.params, read off each renderer's
// Create functions or constructors; the files' headers say from which source files),
// compiled into the binary. Mitsuba's tables are keyed by XML tag (bsdf, emitter, ...).
// Used to find input parameters nothing reads and to check what a target accepts.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/params.hpp"
#include "ir/scene.hpp"

namespace scenec {

enum class PluginCategory : uint8_t {
  Camera, Sampler, Film, Filter, Integrator, Accelerator, Shape, Light, AreaLight, Material,
  FloatTexture, SpectrumTexture, Medium,
  Phase,  // Mitsuba's phase functions (nested in a medium)
  VolumeIntegrator, Renderer,  // LuxRender's
};
constexpr size_t kPluginCategoryCount = size_t(PluginCategory::Renderer) + 1;
std::string_view category_name(PluginCategory c);

struct SchemaParam {
  std::string type;  // as in the table: "float", "spectrum|texture", ...
  std::string name;
  std::string default_value;
};

struct PluginSchema {
  std::string plugin;
  std::vector<SchemaParam> params;
  const SchemaParam* find(std::string_view name) const;
};

// nullptr when `plugin` is not a plugin of that category in that version.
const PluginSchema* find_plugin_schema(Dialect d, PluginCategory c, std::string_view plugin);
std::vector<std::string> plugin_names(Dialect d, PluginCategory c);

// Whether a parameter written with type `t` is found by a lookup of schema type `schema_type`.
bool schema_type_accepts(std::string_view schema_type, ParamType t);

// Whether a plugin reads a parameter. `extra` is a second schema to look in (pbrt-v3
// shapes also read their material's parameters). `found` is set when the name is known.
enum class ParamUse : uint8_t { Read, UnknownName, WrongType };
ParamUse schema_param_use(const PluginSchema& schema, const Param& p, const PluginSchema* extra,
                          const SchemaParam** found);

}  // namespace scenec
