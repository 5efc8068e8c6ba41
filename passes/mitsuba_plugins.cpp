#include "passes/mitsuba_plugins.hpp"

#include <fmt/format.h>

#include "passes/plugin_walk.hpp"

namespace scenec {
namespace {

struct Row {
  PluginCategory c;
  std::vector<std::string_view> v06, v3;
};

const std::vector<Row>& table() {
  using C = PluginCategory;
  static const std::vector<Row> rows = {
      {C::Material,
       {"diffuse", "roughdiffuse", "dielectric", "thindielectric", "roughdielectric", "conductor", "roughconductor",
        "plastic", "roughplastic", "coating", "roughcoating", "bumpmap", "phong", "ward", "mixturebsdf", "blendbsdf",
        "mask", "twosided", "difftrans", "hk", "irawan", "null", "normalmap"},
       {"diffuse", "dielectric", "thindielectric", "roughdielectric", "conductor", "roughconductor", "plastic",
        "roughplastic", "bumpmap", "normalmap", "blendbsdf", "mask", "twosided", "null", "hair", "measured", "polarizer",
        "retarder", "circular", "measured_polarized", "pplastic", "principled", "principledthin"}},
      {C::SpectrumTexture,
       {"bitmap", "checkerboard", "gridtexture", "scale", "vertexcolors", "wireframe", "curvature"},
       {"bitmap", "checkerboard", "mesh_attribute", "volume", "uniform", "regular", "irregular", "srgb", "d65",
        "blackbody", "rawconstant"}},
      {C::Light,
       {"point", "area", "spot", "directional", "collimated", "sky", "sun", "sunsky", "envmap", "constant"},
       {"area", "point", "constant", "envmap", "directional", "directionalarea", "spot", "projector", "sunsky"}},
      {C::Shape,
       {"cube", "sphere", "cylinder", "rectangle", "disk", "shapegroup", "instance", "hair", "heightfield", "obj", "ply",
        "serialized"},
       {"obj", "ply", "blender", "serialized", "cylinder", "disk", "rectangle", "sdfgrid", "sphere", "cube", "bsplinecurve",
        "linearcurve", "shapegroup", "instance", "merge", "ellipsoids", "ellipsoidsmesh"}},
      {C::Camera,
       {"perspective", "thinlens", "orthographic", "telecentric", "spherical", "irradiancemeter", "radiancemeter",
        "fluencemeter", "perspective_rdist"},
       {"perspective", "orthographic", "thinlens", "radiancemeter", "irradiancemeter", "distant", "batch"}},
      {C::Film, {"hdrfilm", "ldrfilm", "tiledhdrfilm", "mfilm"}, {"hdrfilm", "specfilm"}},
      {C::Sampler,
       {"independent", "stratified", "ldsampler", "halton", "hammersley", "sobol"},
       {"independent", "stratified", "multijitter", "orthogonal", "ldsampler"}},
      {C::Integrator,
       {"ao", "direct", "path", "volpath", "volpath_simple", "bdpt", "photonmapper", "ppm", "sppm", "pssmlt", "mlt",
        "erpt", "ptracer", "adaptive", "vpl", "irrcache", "multichannel", "field"},
       {"aov", "depth", "direct", "moment", "path", "ptracer", "stokes", "volpath", "volpathmis", "prb", "prb_basic",
        "direct_projective", "prb_projective", "prbvolpath", "volprim_rf_basic"}},
      {C::Filter,
       {"box", "tent", "gaussian", "mitchell", "catmullrom", "lanczos"},
       {"box", "tent", "gaussian", "mitchell", "catmullrom", "lanczos"}},
      {C::Medium, {"homogeneous", "heterogeneous"}, {"homogeneous", "heterogeneous"}},
  };
  return rows;
}

}  // namespace

PluginCategory mitsuba_category(PluginCategory c) {
  if (c == PluginCategory::FloatTexture) return PluginCategory::SpectrumTexture;
  if (c == PluginCategory::AreaLight) return PluginCategory::Light;
  return c;
}

std::string_view mitsuba_tag(PluginCategory c) {
  switch (mitsuba_category(c)) {
    case PluginCategory::Camera: return "sensor";
    case PluginCategory::Sampler: return "sampler";
    case PluginCategory::Film: return "film";
    case PluginCategory::Filter: return "rfilter";
    case PluginCategory::Integrator: return "integrator";
    case PluginCategory::Shape: return "shape";
    case PluginCategory::Light: return "emitter";
    case PluginCategory::Material: return "bsdf";
    case PluginCategory::SpectrumTexture: return "texture";
    case PluginCategory::Medium: return "medium";
    case PluginCategory::Phase: return "phase";
    default: return "object";
  }
}

std::vector<std::string_view> mitsuba_plugins(Dialect version, PluginCategory c) {
  c = mitsuba_category(c);
  for (const Row& r : table())
    if (r.c == c) return version == Dialect::Mitsuba3 ? r.v3 : r.v06;
  return {};
}

bool mitsuba_has_plugin(Dialect version, PluginCategory c, std::string_view type) {
  for (std::string_view n : mitsuba_plugins(version, c))
    if (n == type) return true;
  return false;
}

void check_mitsuba_plugins(Scene& scene, Dialect version, DiagnosticEngine& diags) {
  if (version == Dialect::Mitsuba3)
    for_each_transform(scene, [&](const Plugin& holder, AnimatedTransform& t) {
      if (t.animated())
        diags.warning(Group::Unsupported, holder.loc, "animation",
                      "Mitsuba 3 has no animated transforms (<animation>): the transform at the shutter's opening "
                      "(the first keyframe) is written, without motion blur");
    });
  for_each_plugin(scene, [&](PluginCategory c, Plugin& p, const Material*) {
    if (c == PluginCategory::Accelerator || p.type.empty() || mitsuba_has_plugin(version, c, p.type)) return;
    diags.warning(Group::Unsupported, p.loc, p.type,
                  fmt::format("{} has no {} \"{}\": kept as it is, and {} will refuse it", dialect_name(version),
                              mitsuba_tag(c), p.type, dialect_name(version)));
  });
}

}  // namespace scenec
