// Reads a PLY mesh (ascii, binary little- or big-endian) into positions, normals, uv and
// triangles (polygons fanned), as pbrt reads plymesh files. Errors say what is wrong and
// at which element.
#pragma once
#include <string>

#include "ir/scene.hpp"

namespace scenec {

struct PlyMesh {
  std::vector<float> P, N, uv;
  std::vector<int32_t> indices;
  bool polygons = false;  // a face had more than 3 vertices (fanned into triangles)
};

// Returns false and sets `error` on a malformed or unsupported file.
bool read_ply(const std::string& path, PlyMesh& out, std::string& error);
bool read_ply_text(std::string_view bytes, PlyMesh& out, std::string& error);

// Whether a PLY file may hold faces of more than 3 vertices, which Mitsuba 3's PLY reader
// refuses ("trailing tokens", "is this a triangle mesh?!"), without reading its body where
// possible: a binary file whose size is exactly that of its header plus triangles is
// triangles only. Otherwise (ascii, other face properties, another size) the body is read.
// False, with `error`, when the file cannot be read.
bool ply_has_polygons(const std::string& path, bool& polygons, std::string& error);

// Whether a PLY file's vertices carry normals (nx, ny, nz), from its header alone. Without
// them pbrt renders the faces flat and Mitsuba 3 computes smooth vertex normals.
bool ply_has_normals(const std::string& path, bool& normals, std::string& error);

}  // namespace scenec
