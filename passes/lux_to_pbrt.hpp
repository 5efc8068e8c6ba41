// LuxRender 1.x -> pbrt-v3: the scene in pbrt-v3's vocabulary, which the pbrt
// passes then carry to pbrt-v4 and, through pbrt -> Mitsuba, to Mitsuba. LuxRender grew out
// of pbrt-v1, so most plugins keep their names and parameters; where they differ the
// conventions are DESIGN.md §3's (area light power/efficacy, gain vs scale, point/spot L vs
// I, the float-only checkerboard, volumes), and everything not carried exactly is reported.
#pragma once
#include <map>
#include <string>

#include "passes/pass_manager.hpp"

namespace scenec {

// glass2 has no index of its own: LuxRender takes its shapes' interior volume's
// "fresnel". pbrt's glass has one, so per glass2 material the first shape in the file that
// sits in a volume gives it. Keyed by glass2_key, which a streamed conversion's windows
// share: the driver scans a LuxRender file's windows for these first (a later window may
// decide a material an earlier one printed).
struct Glass2Index {
  double index;
  SourceLoc at;  // the shape that gave it
};
using Glass2Indices = std::map<std::string, Glass2Index>;
std::string glass2_key(const Material& m);
// Adds what `s`'s shapes give (a shape earlier in the file replaces a later one's).
void find_glass2_indices(const Scene& s, Glass2Indices& into);

// `known`: the indices of the whole file (else found in ctx.scene).
void lux_to_pbrt(PassContext& ctx, const Glass2Indices* known = nullptr);

}  // namespace scenec
