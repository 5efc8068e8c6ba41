// Records, before any conversion changes the scene, how the source renderer reads each
// environment map's image (Light::env_mapping, Light::env_gamma): pbrt-v4 an equal-area
// square decoded as its file says; pbrt-v3 an equirect image with 8-bit values taken raw
// (lights/infinite.cpp never linearizes); Mitsuba an equirect image decoded as its file
// says (0.6's "gamma" overrides); LuxRender its "mapping" and "gamma" (default 1, raw).
// Goniometric lights' images are marked the same way (pbrt and LuxRender read them as
// their environment maps).
// The asset plan compares these with the target's (passes/plan_assets.cpp).
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

void mark_environment_maps(PassContext& ctx);

// What the target renderer assumes of an environment map's file.
EnvMapping env_mapping_read_by(Dialect target);
float env_gamma_read_by(Dialect target);

}  // namespace scenec
