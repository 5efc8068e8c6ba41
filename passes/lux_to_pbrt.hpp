// LuxRender 1.x -> pbrt-v3 (issue #4): the scene in pbrt-v3's vocabulary, which the pbrt
// passes then carry to pbrt-v4 and, through pbrt -> Mitsuba, to Mitsuba. LuxRender grew out
// of pbrt-v1, so most plugins keep their names and parameters; where they differ the
// conventions are DESIGN.md §3's (area light power/efficacy, gain vs scale, point/spot L vs
// I, the float-only checkerboard, volumes), and everything not carried exactly is reported.
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

void lux_to_pbrt(PassContext& ctx);

}  // namespace scenec
