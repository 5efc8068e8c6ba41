// Asset planning for Mitsuba's OBJ, .serialized and PLY shapes: pbrt reads no OBJ or
// .serialized file, so each one is read (relative to the scene file that names it, as
// Mitsuba resolves it) and becomes a binary PLY next to the output, with Mitsuba's
// conventions applied: texture v flipped unless flip_tex_coords is false, normals dropped
// with face_normals, computed as Mitsuba computes them where the file has none
// (mesh_normals.hpp; pbrt would render the mesh flat), and flip_normals reversing winding
// and normals (pbrt orients a mesh with normals by them). A PLY file is kept as it is unless
// its normals differ from Mitsuba's that way. Runs after mitsuba_to_pbrt.
#pragma once
#include <functional>
#include <string>

#include "ir/source_manager.hpp"
#include "passes/pass_manager.hpp"

namespace scenec {

// Reads a mesh file ("obj", "serialized" with the shape index, or "ply") into P,
// N, uv and indices. Given by the driver (the readers live in frontend/mesh; passes know
// only the IR).
using MeshFileReader = std::function<bool(const std::string& type, const std::string& path, int shape_index, MeshAsset& out,
                                          std::string& error)>;

// Whether a PLY file has vertex normals, from its header (false when it cannot be read).
using PlyHasNormals = std::function<bool(const std::string& path, bool& normals, std::string& error)>;

void plan_mitsuba_meshes(PassContext& ctx, const SourceManager& sm, const std::string& folder, const MeshFileReader& read,
                         const PlyHasNormals& has_normals = {});

}  // namespace scenec
