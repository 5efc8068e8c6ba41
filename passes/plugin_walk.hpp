// Every plugin of a scene with its category, in one walk: render options, materials,
// textures, media, lights, area lights, shapes (also those inside object definitions).
// The passes that check or legalize plugins one by one all use it.
#pragma once
#include <functional>

#include "ir/diagnostics.hpp"
#include "ir/scene.hpp"
#include "passes/pbrt_schema.hpp"

namespace scenec {

// `shape_material` is the shape's material for shapes (nullptr otherwise, and for the default).
using PluginVisitor = std::function<void(PluginCategory, Plugin&, const Material* shape_material)>;
void for_each_plugin(Scene& s, const PluginVisitor& visit);

// Every shape of a scene: the world's, then those inside object definitions.
template <class F>
void for_each_shape(Scene& s, F&& visit) {
  for (Shape& sh : s.shapes) visit(sh);
  for (ObjectDef& o : s.objects)
    for (Shape& sh : o.shapes) visit(sh);
}

// Every transform of a scene with the entity that holds it (camera, textures, media,
// lights, shapes, object shapes, instances).
using TransformVisitor = std::function<void(const Plugin& holder, AnimatedTransform&)>;
void for_each_transform(Scene& s, const TransformVisitor& visit);

// A pass dropped some media (their type cleared): every reference to them (shapes' insides
// and outsides, the camera, lights) becomes "no medium", and they leave the declaration order.
void forget_dropped_media(Scene& s);

// Mitsuba 0.6's <srgb> values (gamma-encoded, as its #rrggbb form) decoded to linear rgb,
// in every plugin: what Mitsuba 3 and pbrt read.
void decode_srgb_params(Scene& s);

// Mitsuba's moment, aov and stokes integrators render the integrator nested in them and add
// channels of their own: for a target without them, the nested integrator renders the same
// image (its first channels). Replaces the integrator by it (with a note); false when there
// is nothing to unwrap. `target` names the target for the note.
bool unwrap_inner_integrator(RenderOptions& r, DiagnosticEngine& d, std::string_view target);

// Whether a material, or one nested in it, reads a texture.
bool material_uses_textures(const Scene& s, uint32_t material, int depth = 0);

}  // namespace scenec
