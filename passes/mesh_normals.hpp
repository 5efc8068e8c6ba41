// Vertex normals as Mitsuba computes them for a mesh file without any (its PLY, OBJ and
// .serialized loaders, unless face_normals is set: Mesh::recompute_vertex_normals): each
// face's unit normal added to its three vertices, weighted by the face's angle there
// (Thuermer and Wuethrich, "Computing Vertex Normals from Polygonal Facets", JGT 1998), then
// normalized. pbrt renders a mesh without normals flat, so a Mitsuba mesh needs them
// written out to look the same.
#pragma once
#include <cstdint>
#include <vector>

namespace scenec {

// P: xyz per vertex; indices: three per triangle. A vertex no face reaches with a usable
// angle gets (0, 0, 1), as Mitsuba does.
std::vector<float> angle_weighted_vertex_normals(const std::vector<float>& P, const std::vector<int32_t>& indices);

}  // namespace scenec
