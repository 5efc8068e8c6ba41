// Legalization for a pbrt target after a version conversion: parameters the target's
// plugin does not read are dropped and reported (pbrt-v4 refuses a scene with an unused
// parameter), and plugins the target lacks are reported. Same-version conversions skip
// this pass: they keep the input as it is, and lint reports its unused parameters.
#pragma once
#include "ir/diagnostics.hpp"
#include "ir/scene.hpp"
#include "passes/pass_manager.hpp"

namespace scenec {

void legalize_pbrt(PassContext& ctx);
// pbrt-v3 lets a shape override parameters of its material; pbrt-v4 does not. Moves such
// parameters into a copy of the material (run on the pbrt-v3 scene before the upgrade).
void split_shape_material_params(PassContext& ctx);

// pbrt-v4 ignores an area light on a shape whose material is "interface" ("Ignoring area
// light specification": such a scene renders without that light), where pbrt-v3's "none",
// LuxRender's null and Mitsuba's null BSDF emit and are otherwise invisible. Such emitters
// get a black diffuse material instead: they emit as before and now also block the light
// behind them (reported). Run on pbrt-v4 targets (legalize_pbrt does).
void give_emitters_a_surface(Scene& s, DiagnosticEngine& d);

}  // namespace scenec
