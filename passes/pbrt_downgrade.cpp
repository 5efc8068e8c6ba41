#include "passes/pbrt_downgrade.hpp"
#include "passes/v3_mix_amount.hpp"

#include <cmath>

#include "passes/photometry.hpp"
#include "passes/plugin_edit.hpp"
#include "passes/roughness.hpp"
#include "passes/tessellate.hpp"

namespace scenec {
namespace {

constexpr std::string_view kV3 = "pbrt-v3";

// v4 roughness (sqrt-remapped unless remaproughness false) -> v3 alpha with remaproughness false.
void downgrade_roughness(PluginEdit& e, std::initializer_list<std::string_view> names, std::string_view rename_to = {}) {
  bool remap = e.params().get_bool("remaproughness").value_or(true);
  bool any = false;
  for (auto name : names) {
    Param* p = e.get(name);
    if (!p) continue;
    if (p->type == ParamType::Texture) {
      if (remap)
        e.approximated(p->loc, std::string(name),
                       fmt::format("\"{}\" is a texture: pbrt-v3 and pbrt-v4 remap roughness textures differently; kept as it is", name));
      continue;
    }
    if (remap)
      for (float& v : p->floats) v = float(pbrt_v4_roughness_to_alpha(v));
    any = true;
  }
  if (!rename_to.empty()) e.rename(names.begin()[0], rename_to);
  if (any && remap) e.params().set(ParamList::make_bool("remaproughness", false, e.plugin().loc));
}

// Named spectra of pbrt-v4 that pbrt-v3 cannot read by name.
bool is_named_spectrum(const Param* p) {
  return p && p->type == ParamType::Spectrum && !p->strings.empty() && p->strings[0].rfind("metal-", 0) == 0;
}

void downgrade_material(Material& m, DiagnosticEngine& d) {
  // No type: not a material any more (a Mitsuba twosided wrapper whose BSDF took its name),
  // or pbrt-v3's own `Material ""`. Nothing to downgrade.
  if (m.type.empty()) return;
  SubjectScope about(Subject::Material);  // --materials=exact
  PluginEdit e(m, d, kV3);
  e.rename("displacement", "bumpmap");
  if (Param* nm = e.get("normalmap"))
    e.unsupported(nm->loc, "normalmap", "pbrt-v3 has no normal maps: \"normalmap\" dropped"), e.params().erase("normalmap");
  if (m.type == "coatedconductor") {
    // pbrt-v3 has no coated conductor: its conductor, without the coat (then as below).
    for (auto [from, to] : {std::pair{"conductor.eta", "eta"}, {"conductor.roughness", "roughness"},
                            {"conductor.uroughness", "uroughness"}, {"conductor.vroughness", "vroughness"}})
      e.rename(from, to);
    for (auto n : {"interface.eta", "interface.roughness", "interface.uroughness", "interface.vroughness", "thickness", "g",
                   "albedo", "maxdepth", "nsamples"})
      e.params().erase(n);
    e.approximated({}, "coatedconductor", "coatedconductor -> metal: pbrt-v3 has no coated conductor; the dielectric coat is dropped");
    m.type = "conductor";
  }
  const std::string t = m.type;
  if (t == "diffuse") {
    e.retype("matte");
    e.rename("reflectance", "Kd");
  } else if (t == "coateddiffuse") {
    // pbrt-v3 substrate: a diffuse base under a glossy Fresnel coat, Ks = ((eta-1)/(eta+1))^2.
    e.retype("substrate");
    e.rename("reflectance", "Kd");
    float eta = e.constant("eta").value_or(1.5f);
    float ks = ((eta - 1) / (eta + 1)) * ((eta - 1) / (eta + 1));
    if (!e.get("roughness") && !e.get("uroughness")) e.params().add(ParamList::make_float("roughness", {0}));
    downgrade_roughness(e, {"roughness"}, "uroughness");
    if (Param* r = e.get("uroughness"); r && !e.get("vroughness")) {
      Param v = *r;
      v.name = "vroughness";
      e.params().add(v);
    }
    e.params().erase("eta");
    e.params().add(ParamList::make_typed(ParamType::Rgb, "Ks", {ks, ks, ks}, m.loc));
    for (auto n : {"thickness", "g", "albedo", "maxdepth", "nsamples"}) e.params().erase(n);
    e.approximated({}, "coateddiffuse", "coateddiffuse -> substrate (Ks from eta): the same kind of coat, not a layered simulation");
    // pbrt-v3's substrate is a microfacet FresnelBlend with no smooth limit: alpha 0 divides
    // by zero. 0.001 is as smooth as it renders (and what Bitterli's converter writes).
    for (const char* n : {"uroughness", "vroughness"})
      if (Param* r = e.get(n); r && r->type == ParamType::Float && !r->floats.empty() && r->floats[0] < 1e-3f) {
        if (!e.get("remaproughness") || e.params().get_bool("remaproughness") == std::optional<bool>(false)) r->floats[0] = 1e-3f;
      }
  } else if (t == "conductor") {
    e.retype("metal");
    // pbrt-v4's conductor is smooth unless told; pbrt-v3's metal defaults to roughness 0.01.
    if (!e.get("roughness") && !e.get("uroughness") && !e.get("vroughness")) e.params().add(ParamList::make_float("roughness", {0}));
    downgrade_roughness(e, {"roughness", "uroughness", "vroughness"});
    if (Param* r = e.get("reflectance")) {
      e.retype("mirror");
      r->name = "Kr";
      for (auto n : {"roughness", "uroughness", "vroughness", "remaproughness"}) e.params().erase(n);
      e.approximated({}, "conductor", "conductor by reflectance -> mirror Kr (exact at normal incidence)");
    }
    for (auto n : {"eta", "k"})
      if (Param* p = e.get(n); is_named_spectrum(p)) {
        if (p->strings[0].rfind("metal-Cu-", 0) == 0) e.params().erase(n);  // v3 metal's default is copper
        else e.unsupported(p->loc, n, fmt::format("pbrt-v3 has no named spectrum \"{}\": dropped (copper is used)", p->strings[0]));
        e.params().erase(n);
      }
  } else if (t == "dielectric" || t == "thindielectric") {
    if (t == "thindielectric") e.approximated({}, t, "pbrt-v3 has no thin dielectric: glass is used");
    e.retype("glass");
    downgrade_roughness(e, {"roughness", "uroughness", "vroughness"});
    if (Param* r = e.get("roughness")) {
      Param v = *r;
      r->name = "uroughness";
      v.name = "vroughness";
      e.params().add(v);
    }
  } else if (t == "diffusetransmission") {
    e.retype("translucent");
    e.rename("reflectance", "Kd");
    e.params().erase("transmittance");
    e.approximated({}, t, "diffusetransmission -> translucent: transmittance is taken equal to reflectance");
  } else if (t == "interface") {
    e.retype("");
  } else if (t == "mix") {
    if (auto ms = e.get("materials"); ms && ms->strings.size() == 2) {
      std::string a = ms->strings[0], b = ms->strings[1];
      e.params().erase("materials");
      e.params().add(ParamList::make_string("namedmaterial1", {b}, m.loc));
      e.params().add(ParamList::make_string("namedmaterial2", {a}, m.loc));
    }
    // pbrt-v3 reads the amount as a spectrum (a float texture in v4): a number becomes gray.
    if (Param* amt = e.get("amount"); amt && amt->type == ParamType::Float && amt->floats.size() == 1) {
      const float a = amt->floats[0];
      e.params().set(ParamList::make_typed(ParamType::Rgb, "amount", {a, a, a}, amt->loc));
    }
  } else if (t == "subsurface" || t == "hair") {
    if (t == "hair") e.rename("reflectance", "color");
  } else {
    e.unsupported({}, t, fmt::format("pbrt-v3 has no \"{}\" material: replaced by matte 0.5", t));
    m.type = "matte";
    m.params = ParamList();
  }
}

void downgrade_options(Scene& s, DiagnosticEngine& d) {
  RenderOptions& r = s.render;
  if (!r.film) r.film = Plugin{"rgb", {}, {}};
  {
    PluginEdit e(*r.film, d, kV3);
    if (r.film->type != "rgb") e.approximated({}, r.film->type, fmt::format("film \"{}\" -> image", r.film->type));
    r.film->type = "image";
    if (!e.get("xresolution")) e.params().add(ParamList::make_int("xresolution", {1280}));
    if (!e.get("yresolution")) e.params().add(ParamList::make_int("yresolution", {720}));
    e.rename("maxcomponentvalue", "maxsampleluminance");
    // pbrt-v4's image is scaled by iso / 100 and by the exposure time (shutterclose -
    // shutteropen); pbrt-v3's by the film's scale only.
    const double t = camera_exposure_time(r);
    const std::optional<float> iso = e.constant("iso");
    if (iso || (t > 0 && t != 1)) {
      e.params().erase("iso");
      e.params().add(ParamList::make_float("scale", {float(iso.value_or(100) / 100 * (t > 0 ? t : 1))}));
    }
    // pbrt-v4's pixelbounds as the v3 cropwindow: fractions f with ceil(resolution * f) the
    // bound (film.cpp in both), chosen so that float rounding cannot move a bound.
    if (Param* pb = e.get("pixelbounds"); pb && pb->ints.size() == 4) {
      const int res[2] = {e.params().get_int("xresolution").value_or(1280), e.params().get_int("yresolution").value_or(720)};
      std::vector<float> crop;
      for (int i = 0; i < 4; ++i) {
        const int px = pb->ints[i], n = res[i / 2];
        const float f = float(px) / float(n);
        crop.push_back(std::ceil(float(n) * f) == float(px) ? f : (float(px) - 0.5f) / float(n));
      }
      const SourceLoc at = pb->loc;
      e.params().erase("pixelbounds");
      e.params().add(ParamList::make_float("cropwindow", std::move(crop), at));
    }
    for (auto n : {"sensor", "whitebalance", "savefp16", "exposuretime"})
      if (Param* p = e.get(n)) e.unsupported(p->loc, n, fmt::format("pbrt-v3 film has no \"{}\": dropped", n)), e.params().erase(n);
  }
  if (!r.filter) r.filter = Plugin{"gaussian", {}, {}};
  {
    PluginEdit e(*r.filter, d, kV3);
    e.rename("xradius", "xwidth");
    e.rename("yradius", "ywidth");
    float def = r.filter->type == "gaussian" ? 1.5f : r.filter->type == "box" ? 0.5f : r.filter->type == "sinc" ? 4.f : 2.f;
    if (!e.get("xwidth")) e.params().add(ParamList::make_float("xwidth", {def}));
    if (!e.get("ywidth")) e.params().add(ParamList::make_float("ywidth", {def}));
    if (r.filter->type == "gaussian") {
      float sigma = e.params().float_or("sigma", 0.5f);
      e.params().erase("sigma");
      e.params().add(ParamList::make_float("alpha", {1 / (2 * sigma * sigma)}));
    }
  }
  if (r.sampler) {
    auto& t = r.sampler->type;
    if (t == "paddedsobol") t = "02sequence";
    else if (t == "pmj02bn") t = "maxmindist";
    else if (t == "independent") t = "random";
    else if (t == "zsobol") t = "halton";
    r.sampler->params.erase("randomization");
    r.sampler->params.erase("seed");
  }
  if (!r.integrator) r.integrator = Plugin{"volpath", {}, {}};
  {
    auto& t = r.integrator->type;
    if (t == "simplepath" || t == "randomwalk") t = "path";
    else if (t == "simplevolpath") t = "volpath";
    else if (t == "lightpath") {
      d.warning(Group::Approximated, r.integrator->loc, t, "pbrt-v3 has no lightpath integrator: bdpt is used");
      t = "bdpt";
    }
    r.integrator->params.erase("regularize");
  }
  if (r.camera && r.camera->type == "spherical") {
    auto mapping = r.camera->params.get_string("mapping").value_or("equalarea");
    if (mapping != "equirectangular")
      d.warning(Group::Approximated, r.camera->loc, "spherical", "pbrt-v3's environment camera is equirectangular only");
    r.camera->type = "environment";
    r.camera->params.erase("mapping");
  }
  if (r.color_space && *r.color_space != "srgb")
    d.warning(Group::Unsupported, r.color_space_loc, "ColorSpace",
              fmt::format("pbrt-v3 renders in sRGB only: ColorSpace \"{}\" dropped", *r.color_space));
  r.color_space.reset();
  for (auto& o : r.options.items())
    d.warning(Group::Unsupported, o.loc, o.name, fmt::format("pbrt-v3 has no Option \"{}\": dropped", o.name));
  r.options = ParamList();
}

void downgrade_light(Plugin& l, DiagnosticEngine& d) {
  PluginEdit e(l, d, kV3);
  // pbrt-v4 normalizes light spectra to luminance 1; pbrt-v3 takes them as they are
  // (photometry.hpp): a blackbody gets 1/luminance as its pbrt-v3 scale, a sampled
  // spectrum is divided by its luminance.
  for (auto name : {"L", "I"}) {
    Param* p = e.get(name);
    if (!p) continue;
    if (p->type == ParamType::Blackbody && p->floats.size() == 1) {
      double y = normalized_blackbody_luminance(p->floats[0]);
      p->floats.push_back(y > 0 ? float(1 / y) : 1.f);
    } else if (p->type == ParamType::Spectrum && !p->floats.empty()) {
      double y = sampled_spectrum_luminance(p->floats);
      if (y > 0)
        for (size_t i = 1; i < p->floats.size(); i += 2) p->floats[i] = float(p->floats[i] / y);
    } else if (p->type == ParamType::Spectrum) {
      e.approximated(p->loc, name, fmt::format("pbrt-v4 normalizes \"{}\" to luminance 1 and pbrt-v3 does not; the "
                                               "luminance of this spectrum is not known here", name));
    }
  }
  // pbrt-v4's light scale is a float, pbrt-v3's a spectrum.
  if (Param* sc = e.get("scale"); sc && sc->type == ParamType::Float && sc->floats.size() == 1) {
    sc->type = ParamType::Rgb;
    sc->floats = {sc->floats[0], sc->floats[0], sc->floats[0]};
  }
  // pbrt-v3 reads environment maps as equirect images: the asset plan resamples pbrt-v4's
  // equal-area one (passes/plan_assets).
  if (Param* f = e.get("filename")) f->name = "mapname";
  // pbrt-v4's "power" of a point or spot light multiplies its scale (photometry.hpp), on top
  // of the normalization above: pbrt-v3 gets that scale.
  if (auto power = pbrt_v4_power_factor(l)) {
    const double k = *power;
    Param* pw = e.get("power");
    Param* sc = e.get("scale");
    if (sc) for (float& v : sc->floats) v = float(v * k);
    else e.params().add(ParamList::make_typed(ParamType::Rgb, "scale", {float(k), float(k), float(k)}, pw->loc));
    e.params().erase("power");
  }
  for (auto n : {"power", "illuminance"})
    if (Param* p = e.get(n))
      e.unsupported(p->loc, n, fmt::format("pbrt-v3 lights have no \"{}\" normalization: dropped", n)), e.params().erase(n);
  if (l.type == "spot" && l.params.float_or("conedeltaangle", 5) > 0)
    e.approximated({}, "spot", "spot falloff: pbrt-v4's is a smoothstep in cosine, pbrt-v3's the fourth power of the cosine ramp");
  if (l.type == "diffuse" && e.get("filename")) e.unsupported({}, "filename", "pbrt-v3 area lights take no image");
}

void downgrade_texture(Texture& t, DiagnosticEngine& d) {
  PluginEdit e(t, d, kV3);
  if (t.type == "imagemap") {
    if (auto enc = e.params().get_string("encoding")) {
      e.params().erase("encoding");
      if (*enc == "sRGB") e.params().add(ParamList::make_bool("gamma", true));
      else if (*enc == "linear") e.params().add(ParamList::make_bool("gamma", false));
      else e.approximated({}, "encoding", fmt::format("pbrt-v3 has no \"{}\" encoding: read as sRGB", *enc)),
           e.params().add(ParamList::make_bool("gamma", true));
    }
    if (auto f = e.params().get_string("filter")) {
      e.params().erase("filter");
      e.params().add(ParamList::make_bool("trilinear", *f == "trilinear"));
    }
  } else if (t.type == "scale") {
    e.rename("tex", "tex1");
    if (Param* s = e.get("scale")) {
      s->name = "tex2";
      if (t.cls == Texture::Class::Spectrum && s->type == ParamType::Float) {
        float v = s->floats[0];
        s->type = ParamType::Rgb;
        s->floats = {v, v, v};
      }
    }
  } else if (t.type == "directionmix") {
    e.unsupported({}, t.type, "pbrt-v3 has no directionmix texture: replaced by its first operand as a constant 0.5");
    t.type = "constant";
    t.params = ParamList();
  }
}

}  // namespace

void pbrt_downgrade(PassContext& ctx) {
  Scene& s = ctx.scene;
  DiagnosticEngine& d = ctx.diags;
  if (s.dialect != Dialect::PbrtV4) return;
  downgrade_options(s, d);
  for (auto& m : s.materials) downgrade_material(m, d);
  // pbrt-v3 makes no named material without a type ("No parameter string "type" found in
  // MakeNamedMaterial"): its interface material is `Material ""`, written at each shape.
  for (auto& m : s.materials)
    if (m.type.empty()) m.name.clear();
  for (auto& t : s.textures) downgrade_texture(t, d);
  for (uint32_t i = 0; i < s.materials.size(); ++i)
    if (s.materials[i].type == "mix") spectrum_mix_amount(s, i);
  for (auto& l : s.lights) downgrade_light(l, d);
  for (auto& a : s.area_lights) {
    downgrade_light(a, d);
    a.type = "diffuse";
  }
  for (auto& m : s.media) {
    // pbrt-v4's defaults (1 and 1) are not pbrt-v3's: write them out.
    if (!m.params.has("preset") && (m.type == "homogeneous" || m.type == "uniformgrid")) {
      if (!m.params.has("sigma_a")) m.params.add(ParamList::make_typed(ParamType::Rgb, "sigma_a", {1, 1, 1}, m.loc));
      if (!m.params.has("sigma_s")) m.params.add(ParamList::make_typed(ParamType::Rgb, "sigma_s", {1, 1, 1}, m.loc));
    }
    if (m.type == "uniformgrid") m.type = "heterogeneous";
    else if (m.type != "homogeneous")
      d.warning(Group::Unsupported, m.loc, m.type, fmt::format("pbrt-v3 has no \"{}\" medium: kept as it is, pbrt-v3 will reject it", m.type));
  }
  auto shapes = [&](auto& v) {
    for (auto& sh : v) {
      if (sh.type == "bilinearmesh") bilinear_to_triangles(sh, d, "pbrt-v3");
      if (Param* a = sh.params.find("alpha"); a && a->type == ParamType::Float && a->floats[0] != 0 && a->floats[0] != 1)
        d.warning(Group::Approximated, a->loc, "alpha", "pbrt-v3 reads a constant alpha as 0 (cut out) or not");
    }
  };
  shapes(s.shapes);
  for (auto& o : s.objects) shapes(o.shapes);
  s.dialect = Dialect::PbrtV3;
}

}  // namespace scenec
