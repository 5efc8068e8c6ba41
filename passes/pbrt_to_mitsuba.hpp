// pbrt-v4 -> Mitsuba 3: the scene in pbrt-v4's
// vocabulary (a pbrt-v3 scene is upgraded first) rewritten in Mitsuba 3's, following
// DESIGN.md §3: camera frame, fov on the shorter axis, maxdepth + 1, materials wrapped in
// twosided (pbrt's are two-sided, Mitsuba's are not), roughness as alpha, checkerboard with
// half the checks, lights with their scale folded in, the envmap axis permutation, and
// triangle meshes moved into PLY files (Mitsuba has no inline meshes). Everything without
// a Mitsuba 3 equivalent is reported; every pbrt parameter the mapping did not use too.
// Mitsuba 0.6 is reached from here by passes/mitsuba_version.
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

// `from_pbrt_v3`: the scene was upgraded from pbrt-v3, whose environment maps are
// equirectangular as Mitsuba's are (pbrt-v4's are equal-area: reported).
void pbrt_to_mitsuba(PassContext& ctx, bool from_pbrt_v3 = false);

// Before the meshes go to PLY (passes/plan_ply_meshes): what a PLY file cannot carry
// (tangents S, face indices) is dropped, with a warning, so that every triangle mesh can go.
void prepare_meshes_for_mitsuba(PassContext& ctx);

}  // namespace scenec
