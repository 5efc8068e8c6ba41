// Which plugins each Mitsuba version has, per kind of object (Mitsuba 0.6: its
// documentation and src/; Mitsuba 3: src/<kind>/CMakeLists.txt, 3.7 release notes).
// The version pass and the lint use it to say what the target will refuse.
#pragma once
#include <string_view>
#include <vector>

#include "ir/diagnostics.hpp"
#include "ir/scene.hpp"
#include "passes/pbrt_schema.hpp"

namespace scenec {

// The category Mitsuba files a plugin under: float textures are textures, area lights emitters.
PluginCategory mitsuba_category(PluginCategory c);
// The XML tag for a category ("bsdf", "emitter", "rfilter"...).
std::string_view mitsuba_tag(PluginCategory c);
bool mitsuba_has_plugin(Dialect version, PluginCategory c, std::string_view type);
std::vector<std::string_view> mitsuba_plugins(Dialect version, PluginCategory c);

// Reports every plugin of `scene` (in the Mitsuba dialect `version`) that `version` lacks.
void check_mitsuba_plugins(Scene& scene, Dialect version, DiagnosticEngine& diags);

}  // namespace scenec
