#include "passes/check_mesh_arrays.hpp"

#include <fmt/format.h>

namespace scenec {
namespace {

// The per-vertex arrays (name, values per vertex) of each mesh shape.
struct MeshKind {
  const char* type;
  int corners;  // indices per face
};
constexpr MeshKind kMeshes[] = {{"trianglemesh", 3}, {"mesh", 3} /* LuxRender */, {"bilinearmesh", 4}, {"loopsubdiv", 3}};

void check(const Shape& sh, DiagnosticEngine& d) {
  int corners = 0;
  for (const MeshKind& k : kMeshes)
    if (sh.type == k.type) corners = k.corners;
  if (!corners) return;
  const Param* P = sh.params.peek("P");
  if (!P) return;  // the parameter check reports a missing P
  const size_t nv = P->floats.size() / 3;
  // LuxRender's meshes may give triangles as triindices and quads as quadindices too.
  const Param* idx = sh.params.peek("indices");
  bool any = false;
  for (auto [name, per_face] : {std::pair{"indices", corners}, std::pair{"triindices", 3}, std::pair{"quadindices", 4}}) {
    const Param* q = sh.params.peek(name);
    if (!q) continue;
    any = true;
    if (q->ints.size() % size_t(per_face))
      d.error(Group::Invalid, q->loc, q->name,
              fmt::format("\"{}\" has {} values, not whole faces of {} ({} shape)", q->name, q->ints.size(), per_face, sh.type));
    for (size_t i = 0; i < q->ints.size(); ++i)
      if (q->ints[i] < 0 || size_t(q->ints[i]) >= nv) {
        d.error(Group::Invalid, q->loc, q->name,
                fmt::format("\"{}\" value {} (number {}) is out of range: the mesh has {} vertices", q->name, q->ints[i], i, nv));
        break;  // one error per array
      }
  }
  if (!any && sh.type != "loopsubdiv" && nv != size_t(corners)) {
    d.error(Group::Invalid, P->loc, "indices",
            fmt::format("{} without \"indices\" needs exactly {} vertices, not {}", sh.type, corners, nv));
  }
  for (auto [name, per] : {std::pair{"uv", 2}, std::pair{"st", 2}, std::pair{"N", 3}, std::pair{"S", 3}}) {
    const Param* q = sh.params.peek(name);
    if (!q || q->type == ParamType::Texture || q->floats.empty()) continue;
    if (q->floats.size() != nv * size_t(per))
      d.error(Group::Invalid, q->loc, name,
              fmt::format("\"{}\" has {} values for {} vertices (want {})", name, q->floats.size(), nv, nv * size_t(per)));
  }
  if (const Param* f = sh.params.peek("faceIndices"); f && idx && f->ints.size() != idx->ints.size() / size_t(corners))
    d.error(Group::Invalid, f->loc, "faceIndices",
            fmt::format("\"faceIndices\" has {} values for {} faces", f->ints.size(), idx->ints.size() / size_t(corners)));
}

}  // namespace

void check_mesh_arrays(PassContext& ctx) {
  for (const Shape& sh : ctx.scene.shapes) check(sh, ctx.diags);
  for (const ObjectDef& od : ctx.scene.objects)
    for (const Shape& sh : od.shapes) check(sh, ctx.diags);
}

}  // namespace scenec
