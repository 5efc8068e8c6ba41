// --mesh-format=inline: PLY meshes a scene references become inline triangle
// meshes, so that the scene is one self-contained text file. The file is read by the
// caller's `read` (the passes do not depend on the mesh readers); a file that cannot be
// read is reported and its reference kept.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include "ir/scene.hpp"
#include "passes/pass_manager.hpp"

namespace scenec {

using ReadMesh = std::function<bool(const std::string& path, MeshAsset& mesh, std::string& error)>;
// Whether a file is to be inlined (false with `error` when it cannot be told).
using WantMesh = std::function<bool(const std::string& path, bool& wanted, std::string& error)>;

// Runs on pbrt-v3, pbrt-v4 or LuxRender scenes ("plymesh" shapes); `input_dir` is where
// relative file names resolve. With `want`, only the files it picks are inlined (a Mitsuba
// target's PLY files with polygons, which Mitsuba 3 cannot read: written again as triangles).
void inline_ply_meshes(PassContext& ctx, const std::filesystem::path& input_dir, const ReadMesh& read,
                       const WantMesh& want = {});

}  // namespace scenec
