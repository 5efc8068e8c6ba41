#include "passes/plan_ply_meshes.hpp"

#include <fmt/format.h>

namespace scenec {
namespace {

std::vector<float> take_floats(ParamList& params, std::string_view name) {
  Param* p = params.find(name);
  if (!p) return {};
  std::vector<float> v = std::move(p->floats);
  params.erase(name);
  return v;
}

void plan(PassContext& ctx, Shape& sh, const PlyPlanOptions& o, size_t& number) {
  if (sh.type != "trianglemesh") return;
  Param* idx = sh.params.find("indices");
  Param* P = sh.params.find("P");
  if (!P || P->floats.empty()) return;
  size_t triangles = idx ? idx->ints.size() / 3 : P->floats.size() / 9;
  if (triangles < o.min_triangles) return;
  // The PLY files carry positions, normals, uv and faces. Tangents (S) and face indices
  // have no place in them: such meshes stay inline. Other parameters (alpha, emission...)
  // stay on the shape, where plymesh reads them too.
  for (auto& q : sh.params.items())
    if (q.name == "S" || q.name == "faceIndices") return;
  MeshAsset a;
  a.loc = sh.loc;
  a.path = fmt::format("{}/mesh_{:05}.ply", o.folder, number++);
  a.P = take_floats(sh.params, "P");
  a.N = take_floats(sh.params, "N");
  a.uv = take_floats(sh.params, "uv");
  if (a.uv.empty()) a.uv = take_floats(sh.params, "st");
  if (idx) {
    a.indices = std::move(sh.params.find("indices")->ints);
    sh.params.erase("indices");
  } else {
    for (int32_t i = 0; i < int32_t(a.P.size() / 3); ++i) a.indices.push_back(i);
  }
  sh.type = "plymesh";
  sh.params.add(ParamList::make_string("filename", {a.path}, sh.loc));
  ctx.scene.mesh_assets.push_back(std::move(a));
  if (ctx.mesh_planned) ctx.mesh_planned(ctx.scene.mesh_assets.back());
}

}  // namespace

size_t plan_ply_meshes(PassContext& ctx, const PlyPlanOptions& o, size_t number) {
  // Numbered in declaration order (an object's shapes where the object is defined), so that
  // a conversion window by window numbers the files as one of the whole scene does; then
  // whatever the order does not list (nothing, unless a pass added it).
  Scene& s = ctx.scene;
  std::vector<char> shape_done(s.shapes.size(), 0), object_done(s.objects.size(), 0);
  auto object = [&](size_t i) {
    if (i >= s.objects.size() || object_done[i]) return;
    object_done[i] = 1;
    for (auto& sh : s.objects[i].shapes) plan(ctx, sh, o, number);
  };
  for (const EntityRef& e : s.order) {
    if (e.kind == EntityRef::Kind::Shape && e.index < s.shapes.size() && !shape_done[e.index]) {
      shape_done[e.index] = 1;
      plan(ctx, s.shapes[e.index], o, number);
    } else if (e.kind == EntityRef::Kind::Object) {
      object(e.index);
    }
  }
  for (size_t i = 0; i < s.shapes.size(); ++i)
    if (!shape_done[i]) plan(ctx, s.shapes[i], o, number);
  for (size_t i = 0; i < s.objects.size(); ++i) object(i);
  return number;
}

}  // namespace scenec
