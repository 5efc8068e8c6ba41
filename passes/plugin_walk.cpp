#include "passes/plugin_walk.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ir/image.hpp"

namespace scenec {

void for_each_plugin(Scene& s, const PluginVisitor& visit) {
  RenderOptions& r = s.render;
  if (r.camera) visit(PluginCategory::Camera, *r.camera, nullptr);
  if (r.film) visit(PluginCategory::Film, *r.film, nullptr);
  if (r.filter) visit(PluginCategory::Filter, *r.filter, nullptr);
  if (r.sampler) visit(PluginCategory::Sampler, *r.sampler, nullptr);
  if (r.integrator) visit(PluginCategory::Integrator, *r.integrator, nullptr);
  if (r.inner_integrator) visit(PluginCategory::Integrator, *r.inner_integrator, nullptr);
  if (r.volume_integrator) visit(PluginCategory::VolumeIntegrator, *r.volume_integrator, nullptr);
  if (r.renderer) visit(PluginCategory::Renderer, *r.renderer, nullptr);
  if (r.accelerator) visit(PluginCategory::Accelerator, *r.accelerator, nullptr);
  for (auto& m : s.materials) visit(PluginCategory::Material, m, nullptr);
  // A texture without a type was dropped by a pass (LuxRender's fresnel textures, folded
  // into their metals): nothing to visit.
  for (auto& t : s.textures)
    if (!t.type.empty()) visit(t.cls == Texture::Class::Float ? PluginCategory::FloatTexture : PluginCategory::SpectrumTexture, t, nullptr);
  for (auto& m : s.media) visit(PluginCategory::Medium, m, nullptr);
  for (auto& l : s.lights) visit(PluginCategory::Light, l, nullptr);
  for (auto& a : s.area_lights) visit(PluginCategory::AreaLight, a, nullptr);
  auto shape = [&](Shape& sh) {
    visit(PluginCategory::Shape, sh, sh.material == kNone ? nullptr : &s.materials[sh.material]);
  };
  for (auto& sh : s.shapes) shape(sh);
  for (auto& o : s.objects)
    for (auto& sh : o.shapes) shape(sh);
}

}  // namespace scenec

namespace scenec {

void for_each_transform(Scene& s, const TransformVisitor& visit) {
  if (s.render.camera) visit(*s.render.camera, s.render.camera->camera_to_world);
  for (auto& t : s.textures) visit(t, t.object_to_world);
  for (auto& m : s.media) visit(m, m.medium_to_world);
  for (auto& l : s.lights) visit(l, l.light_to_world);
  for (auto& sh : s.shapes) visit(sh, sh.object_to_world);
  for (auto& o : s.objects)
    for (auto& sh : o.shapes) visit(sh, sh.object_to_world);
  for (auto& in : s.instances) {
    Plugin p;  // instances are no plugins: a stand-in that carries the location
    p.type = "instance";
    p.loc = in.loc;
    visit(p, in.instance_to_world);
  }
}

}  // namespace scenec

namespace scenec {

bool material_uses_textures(const Scene& s, uint32_t material, int depth) {
  if (material == kNone || material >= s.materials.size() || depth > 16) return false;
  for (const Param& p : s.materials[material].params.items()) {
    if (p.type == ParamType::Texture) return true;
    // Nested materials: Mitsuba refs, pbrt-v4 mix "materials", pbrt-v3 namedmaterial1/2.
    if (p.type == ParamType::String)
      for (const std::string& name : p.strings)
        if (uint32_t m = s.find_material(name); m != kNone && m != material && material_uses_textures(s, m, depth + 1))
          return true;
  }
  return false;
}

}  // namespace scenec

namespace scenec {

void decode_srgb_params(Scene& s) {
  for_each_plugin(s, [](PluginCategory, Plugin& p, const Material*) {
    for (Param& q : p.params.items())
      if (q.type == ParamType::Rgb && q.spelled_type == "srgb") {
        for (float& c : q.floats) c = srgb_to_linear(c);
        q.spelled_type = {};
      }
  });
}

void forget_dropped_media(Scene& s) {
  std::vector<std::string> gone;
  for (const Medium& m : s.media)
    if (m.type.empty()) gone.push_back(m.name);
  if (gone.empty()) return;
  auto forget = [&](std::string& name) {
    if (std::find(gone.begin(), gone.end(), name) != gone.end()) name.clear();
  };
  for (Shape& sh : s.shapes) forget(sh.inside_medium), forget(sh.outside_medium);
  for (ObjectDef& od : s.objects)
    for (Shape& sh : od.shapes) forget(sh.inside_medium), forget(sh.outside_medium);
  for (Light& l : s.lights) forget(l.medium);
  if (s.render.camera) forget(s.render.camera->medium);
  std::erase_if(s.order, [&](const EntityRef& e) { return e.kind == EntityRef::Kind::Medium && s.media[e.index].type.empty(); });
}

bool unwrap_inner_integrator(RenderOptions& r, DiagnosticEngine& d, std::string_view target) {
  if (!r.integrator || !r.inner_integrator) return false;
  const std::string outer = r.integrator->type;
  if (outer != "moment" && outer != "aov" && outer != "stokes") return false;
  d.note(Group::Approximated, r.integrator->loc, outer,
         fmt::format("{} has no \"{}\" integrator: the \"{}\" it holds renders the same image (without its extra channels)",
                     target, outer, r.inner_integrator->type));
  r.integrator = std::move(r.inner_integrator);
  r.inner_integrator.reset();
  return true;
}

}  // namespace scenec
