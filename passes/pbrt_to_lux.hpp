// pbrt-v3 -> LuxRender 1.x: the inverse of lux_to_pbrt. pbrt-v4 and Mitsuba scenes
// reach it through pbrt-v3 (the pbrt and Mitsuba -> pbrt passes run first). DESIGN.md §3's
// conventions: area lights keep L with "float power" [0], pbrt's scale is LuxRender's gain,
// point/spot I is its L, colour checkerboards become a float checkerboard driving a colour
// mix, media become volumes.
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

void pbrt_to_lux(PassContext& ctx);

}  // namespace scenec
