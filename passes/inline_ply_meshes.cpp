#include "passes/inline_ply_meshes.hpp"

#include <fmt/format.h>

namespace scenec {

void inline_ply_meshes(PassContext& ctx, const std::filesystem::path& input_dir, const ReadMesh& read, const WantMesh& want) {
  auto inline_one = [&](Shape& sh) {
    if (sh.type != "plymesh") return;
    const Param* f = sh.params.find("filename");
    if (!f || f->strings.empty()) return;
    std::filesystem::path path(f->strings[0]);
    if (path.is_relative()) path = input_dir / path;
    MeshAsset m;
    std::string err;
    if (want) {
      bool wanted = false;
      // A file that cannot be read is reported by the asset plan, which copies it.
      if (!want(path.string(), wanted, err) || !wanted) return;
      ctx.diags.note(Group::Assumption, f->loc, f->strings[0],
                     fmt::format("\"{}\" has faces of more than 3 vertices, which Mitsuba 3 cannot read: written again as triangles",
                                 f->strings[0]));
    }
    if (!read(path.string(), m, err)) {
      ctx.diags.warning(Group::Io, f->loc, f->strings[0],
                        fmt::format("\"{}\" cannot be read ({}): kept as a PLY reference", f->strings[0], err));
      return;
    }
    const SourceLoc at = f->loc;
    ParamList out;
    out.add(ParamList::make_int("indices", std::move(m.indices), at));
    out.add(ParamList::make_typed(ParamType::Point3, "P", std::move(m.P), at));
    if (!m.N.empty()) out.add(ParamList::make_typed(ParamType::Normal3, "N", std::move(m.N), at));
    if (!m.uv.empty()) out.add(ParamList::make_typed(ParamType::Point2, "uv", std::move(m.uv), at));
    // The shape's other parameters (alpha, a LuxRender subdivision...) stay with it.
    for (Param& q : sh.params.items())
      if (q.name != "filename") out.add(std::move(q));
    sh.params = std::move(out);
    sh.type = "trianglemesh";
  };
  for (Shape& sh : ctx.scene.shapes) inline_one(sh);
  for (ObjectDef& od : ctx.scene.objects)
    for (Shape& sh : od.shapes) inline_one(sh);
}

}  // namespace scenec
