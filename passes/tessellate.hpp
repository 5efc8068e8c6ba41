// Shapes a target lacks, turned into triangle meshes in their own object space (the shape
// keeps its transform): pbrt-v3's cone, paraboloid and hyperboloid (pbrt-v4 dropped them)
// and heightfield, pbrt-v4's bilinear patches for the targets without them, and spheres
// where a target renders a sphere badly (LuxRender's sphere lights). The triangles wind so
// that their geometric normal points where the quadric's dp/du x dp/dv does, so
// ReverseOrientation and area lights keep their side.
#pragma once
#include <optional>
#include <string>

#include "ir/diagnostics.hpp"
#include "ir/params.hpp"
#include "ir/scene.hpp"

namespace scenec {

struct Tessellation {
  ParamList params;       // trianglemesh parameters: indices, P, uv (and N for smooth quadrics)
  std::string how;        // for the diagnostic, e.g. "64 x 16 quads"
  bool exact = false;     // the same surface and uv (pbrt-v4's flat bilinear patches)
};

// nullopt when `type` is not one of these shapes (or its parameters make no surface).
std::optional<Tessellation> tessellate(const std::string& type, const ParamList& params, SourceLoc loc);

// A bilinearmesh shape made a trianglemesh for `target` (reported unless exact; dropped,
// with a warning, when it has no patches).
void bilinear_to_triangles(Shape& sh, DiagnosticEngine& d, std::string_view target);

}  // namespace scenec
