// LuxRender reads an image map with t = 0 at the image's first (top) row; pbrt-v3 flips
// images as it loads them, so that t = 0 is the bottom row (checked by rendering the same
// textured quad in both: the image comes out upside down without this). Converting an
// imagemap between them mirrors t: t' = 1 - t, in the texture's own mapping parameters.
#pragma once
#include "ir/diagnostics.hpp"
#include "ir/scene.hpp"

namespace scenec {

// For the uv mapping (pbrt-v1's, which both keep: t = vscale v + vdelta) and the planar one
// (t = vdelta + dot(v2, p)); a spherical or cylindrical mapping is reported.
void mirror_image_t(Texture& t, DiagnosticEngine& d);

}  // namespace scenec
