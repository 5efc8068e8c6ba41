#include "passes/plan_mitsuba_meshes.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "passes/mesh_normals.hpp"


namespace scenec {

void plan_mitsuba_meshes(PassContext& ctx, const SourceManager& sm, const std::string& folder, const MeshFileReader& read,
                         const PlyHasNormals& has_normals) {
  namespace fs = std::filesystem;
  Scene& s = ctx.scene;
  auto plan = [&](Shape& sh) {
    if (sh.type != "obj" && sh.type != "serialized" && sh.type != "ply") return;
    const std::string type = sh.type;
    auto file = sh.params.get_string("filename");
    const int shape_index = sh.params.get_int("shapeIndex").value_or(sh.params.get_int("shape_index").value_or(0));
    // Mitsuba flips v when it imports OBJ files; .serialized stores uv as Mitsuba uses them.
    const bool flip_v = type == "obj" &&
                        sh.params.get_bool("flipTexCoords").value_or(sh.params.get_bool("flip_tex_coords").value_or(true));
    const bool face_normals = sh.params.get_bool("faceNormals").value_or(sh.params.get_bool("face_normals").value_or(false));
    sh.type.clear();  // dropped unless the mesh is read below
    if (!file) {
      ctx.diags.error(Group::Invalid, sh.loc, type, fmt::format("{} shape without a filename", type));
      return;
    }
    fs::path p(*file);
    const std::string as_written = *file;
    if (p.is_relative()) {
      // Mitsuba's resolver: the <path> folders (latest first), then the file's own folder.
      fs::path own = sh.loc.valid() ? reference_folder(sm.entry(sh.loc.file).path) / p : p;
      std::error_code ec;
      fs::path found;
      for (const std::string& dir : s.search_paths)
        if (fs::exists(fs::path(dir) / p, ec)) {
          found = fs::path(dir) / p;
          break;
        }
      p = found.empty() ? own : found;
    }
    if (type == "ply") {
      // pbrt reads the file itself: kept unless Mitsuba's normals differ from the file's.
      bool normals = true;
      std::string e;
      const bool known = has_normals && has_normals(p.string(), normals, e);
      if (!known || normals != face_normals) {
        sh.type = "plymesh";
        sh.params = ParamList();
        sh.params.add(ParamList::make_string("filename", {as_written}, sh.loc));
        return;
      }
    }
    MeshAsset m;
    std::string err;
    if (!read(type, p.string(), shape_index, m, err)) {
      ctx.diags.error(Group::Io, sh.loc, *file, fmt::format("cannot read mesh \"{}\": {}", *file, err));
      return;
    }
    if (flip_v)
      for (size_t i = 1; i < m.uv.size(); i += 2) m.uv[i] = 1 - m.uv[i];
    if (face_normals) m.N.clear();
    else if (m.N.empty() && !m.indices.empty()) m.N = angle_weighted_vertex_normals(m.P, m.indices);
    // mitsuba_to_pbrt set ReverseOrientation to Mitsuba's flip_normals XOR the transform's
    // handedness swap. With normals, both renderers orient the surface by them (Mitsuba
    // flipping them under flip_normals) and pbrt ignores ReverseOrientation: flip them here.
    const bool swaps = sh.object_to_world.start.block<3, 3>(0, 0).determinant() < 0;
    if (!m.N.empty()) {
      if (sh.reverse_orientation != swaps) {
        for (float& n : m.N) n = -n;
        for (size_t i = 0; i + 2 < m.indices.size(); i += 3) std::swap(m.indices[i + 1], m.indices[i + 2]);
      }
      sh.reverse_orientation = false;
    }
    MeshAsset a;
    a.loc = sh.loc;
    a.path = fmt::format("{}/mesh_{:05}.ply", folder, s.mesh_assets.size());
    a.P = std::move(m.P);
    a.N = std::move(m.N);
    a.uv = std::move(m.uv);
    a.indices = std::move(m.indices);
    sh.type = "plymesh";
    sh.params = ParamList();
    sh.params.add(ParamList::make_string("filename", {a.path}, sh.loc));
    s.mesh_assets.push_back(std::move(a));
    if (ctx.mesh_planned) ctx.mesh_planned(s.mesh_assets.back());
  };
  for (auto& sh : s.shapes) plan(sh);
  for (auto& od : s.objects)
    for (auto& sh : od.shapes) plan(sh);
  s.drop_untyped_shapes();  // those whose mesh could not be read (each reported above)
}

}  // namespace scenec
