// Inline meshes as a renderer would check them before it renders (pbrt-v4's TriangleMesh
// and BilinearPatchMesh constructors; pbrt-v3's CreateTriangleMeshShape; LuxRender's mesh):
// indices in range and in whole faces, one uv pair, normal and tangent per vertex, one face
// index per face. A mesh that fails is a located error: converted, it would be a file every
// target rejects, or one that reads memory it does not own. Runs on the source, first.
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

void check_mesh_arrays(PassContext& ctx);

}  // namespace scenec
