#include "passes/pbrt_upgrade.hpp"
#include "passes/gray_spectrum_textures.hpp"

#include <algorithm>
#include <cmath>

#include "passes/photometry.hpp"
#include "passes/plugin_edit.hpp"
#include "passes/roughness.hpp"
#include "passes/tessellate.hpp"

namespace scenec {
namespace {

constexpr std::string_view kV4 = "pbrt-v4";

// v3 roughness (remapped unless remaproughness false) -> v4 alpha with remaproughness false.
// `defaults` are the v3 defaults of the material for parameters the file left out,
// which differ from v4's (v4 materials default to roughness 0).
void upgrade_roughness(PluginEdit& e, std::initializer_list<std::pair<std::string_view, float>> defaults) {
  bool remap = e.params().get_bool("remaproughness").value_or(true);
  bool any = false;
  for (auto [name, def] : defaults) {
    Param* p = e.get(name);
    if (!p) {
      // A v3 default that v4 would read differently: write it out (not "roughness" when
      // uroughness or vroughness, which both versions read instead, is given).
      if (def == 0) continue;
      if (name == "roughness" && (e.params().has("uroughness") || e.params().has("vroughness"))) continue;
      e.params().add(ParamList::make_float(std::string(name), {float(remap ? pbrt_v3_roughness_to_alpha(def) : def)}, e.plugin().loc));
      any = true;
      continue;
    }
    if (p->type == ParamType::Texture) {
      if (remap)
        e.approximated(p->loc, std::string(name),
                       fmt::format("\"{}\" is a texture: pbrt-v3 and pbrt-v4 remap roughness textures differently "
                                   "(v3: polynomial in log r; v4: sqrt r); the texture is kept as it is",
                                   name));
      continue;
    }
    if (remap)
      for (float& v : p->floats) v = float(pbrt_v3_roughness_to_alpha(v));
    any = true;
  }
  if (any && remap) e.params().set(ParamList::make_bool("remaproughness", false, e.plugin().loc));
}

void upgrade_material(Material& m, Scene& s, DiagnosticEngine& d) {
  SubjectScope about(Subject::Material);  // --materials=exact
  PluginEdit e(m, d, kV4);
  auto to_reflectance = [&] { e.rename("Kd", "reflectance"); };
  auto index_to_eta = [&] {
    if (e.get("index") && !e.get("eta")) e.rename("index", "eta");
  };
  e.rename("bumpmap", "displacement");
  const std::string t = m.type;
  if (t == "matte") {
    e.retype("diffuse");
    to_reflectance();
    if (Param* sg = e.get("sigma")) {
      if (!(e.constant("sigma") && *e.constant("sigma") == 0))
        e.approximated(sg->loc, "sigma", "pbrt-v4 diffuse is Lambertian: the Oren-Nayar \"sigma\" of matte is dropped");
      e.params().erase("sigma");
    }
  } else if (t == "plastic") {
    // pbrt-v3 plastic is a Lambertian base plus a Fresnel-weighted microfacet lobe; v4
    // models the same look as a diffuse base under a dielectric coat.
    e.retype("coateddiffuse");
    to_reflectance();
    upgrade_roughness(e, {{"roughness", 0.1f}});
    e.approximated({}, "plastic", "plastic -> coateddiffuse: a layered model of the same look; \"Ks\" is dropped "
                                  "(the coating's reflectance follows from its eta 1.5)");
    e.params().erase("Ks");
  } else if (t == "uber") {
    auto ks = e.constant("Ks");
    bool no_spec = ks && *ks == 0;
    e.retype(no_spec ? "diffuse" : "coateddiffuse");
    to_reflectance();
    index_to_eta();
    if (no_spec) {
      e.params().erase("roughness");
      e.params().erase("uroughness");
      e.params().erase("vroughness");
      e.params().erase("eta");
      e.params().erase("remaproughness");
    } else {
      upgrade_roughness(e, {{"roughness", 0.1f}, {"uroughness", 0}, {"vroughness", 0}});
      e.approximated({}, "uber", "uber -> coateddiffuse: \"Ks\" is dropped (the coating's reflectance follows from eta)");
    }
    e.params().erase("Ks");
    e.drop("Kr", 0.f, "pbrt-v4 coateddiffuse has no separate specular reflection");
    e.drop("Kt", 0.f, "pbrt-v4 coateddiffuse has no transmission");
    e.drop("opacity", 1.f, "pbrt-v4 materials have no opacity (use the shape's \"alpha\")");
  } else if (t == "substrate") {
    // Rendered, a default substrate sphere comes out darker in pbrt-v4: the models differ.
    e.approximated({}, "substrate", "substrate -> coateddiffuse: pbrt-v3's is Ashikhmin and Shirley's Fresnel blend, "
                                    "pbrt-v4's a simulated dielectric coat over a diffuse base (the same look, other values)");
    e.retype("coateddiffuse");
    to_reflectance();
    upgrade_roughness(e, {{"uroughness", 0.1f}, {"vroughness", 0.1f}});
    // pbrt-v3's Ks is the coat's reflectance at normal incidence: a uniform Ks is the coat of
    // eta = (1 + √Ks) / (1 − √Ks), the inverse of the downgrade's Ks = ((eta − 1)/(eta + 1))².
    const auto ks = e.constant("Ks");
    if (!e.get("eta") && ks && *ks > 0 && *ks < 1) {
      const float r = std::sqrt(*ks);
      e.params().erase("Ks");
      e.params().add(ParamList::make_float("eta", {(1 + r) / (1 - r)}, m.loc));
    }
    e.drop("Ks", 1.f, "the coating's reflectance follows from its eta in pbrt-v4");
    if (!e.get("eta")) e.params().add(ParamList::make_float("eta", {1.5f}, m.loc));
  } else if (t == "glass") {
    e.retype("dielectric");
    index_to_eta();
    upgrade_roughness(e, {{"uroughness", 0}, {"vroughness", 0}});
    e.drop("Kr", 1.f, "pbrt-v4 dielectric has no reflection scale");
    e.drop("Kt", 1.f, "pbrt-v4 dielectric has no transmission scale");
  } else if (t == "metal") {
    e.retype("conductor");
    upgrade_roughness(e, {{"roughness", 0.01f}, {"uroughness", 0}, {"vroughness", 0}});
    e.drop("Kr", 1.f);
  } else if (t == "mirror") {
    // A perfect specular reflector with reflectance Kr (default 0.9). pbrt-v4's conductor
    // given "reflectance" reflects exactly that at normal incidence (and more at grazing).
    e.retype("conductor");
    Param* kr = e.get("Kr");
    if (kr) kr->name = "reflectance";
    else e.params().add(ParamList::make_typed(ParamType::Rgb, "reflectance", {0.9f, 0.9f, 0.9f}, m.loc));
    e.params().add(ParamList::make_float("roughness", {0.f}, m.loc));
    e.approximated({}, "mirror", "mirror -> conductor with \"reflectance\" Kr: the same at normal incidence, "
                                 "brighter towards grazing angles");
  } else if (t == "translucent") {
    e.retype("diffusetransmission");
    auto kd = e.get("Kd");
    auto refl = e.constant("reflect").value_or(0.5f), trans = e.constant("transmit").value_or(0.5f);
    // v3: diffuse reflection Kd*reflect and transmission Kd*transmit (plus a glossy lobe).
    if (!kd || kd->type != ParamType::Texture) {
      std::vector<float> base = kd ? kd->floats : std::vector<float>{0.25f, 0.25f, 0.25f};
      if (base.size() == 1) base = {base[0], base[0], base[0]};
      auto scaled = [&](float f) {
        std::vector<float> v = base;
        for (auto& x : v) x *= f;
        return v;
      };
      e.params().erase("Kd");
      e.params().add(ParamList::make_typed(ParamType::Rgb, "reflectance", scaled(refl), m.loc));
      e.params().add(ParamList::make_typed(ParamType::Rgb, "transmittance", scaled(trans), m.loc));
    } else {
      e.rename("Kd", "transmittance");
    }
    e.params().erase("reflect");
    e.params().erase("transmit");
    e.params().erase("Ks");
    e.approximated({}, "translucent", "translucent -> diffusetransmission: reflectance Kd*reflect and transmittance "
                                      "Kd*transmit; the glossy lobe (Ks) is dropped");
    e.params().erase("roughness");
    e.params().erase("remaproughness");
  } else if (t == "subsurface") {
    e.approximated({}, "subsurface", "subsurface: pbrt-v3's and pbrt-v4's read the same parameters but differ in their "
                                     "BSSRDF (a default sphere renders a few percent apart)");
  } else if (t == "kdsubsurface") {
    e.approximated({}, "kdsubsurface", "kdsubsurface -> subsurface by reflectance: pbrt-v4 inverts the diffuse reflectance "
                                       "with its own BSSRDF tables (the same look, other values)");
    e.retype("subsurface");
    to_reflectance();
  } else if (t == "fourier") {
    e.unsupported({}, "fourier", "pbrt-v4 has no fourier material (its \"measured\" material reads other data); "
                                 "replaced by diffuse 0.5");
    m.type = "diffuse";
    m.params = ParamList();
  } else if (t == "disney") {
    e.retype("diffuse");
    e.rename("color", "reflectance");
    for (auto n : {"metallic", "eta", "roughness", "speculartint", "anisotropic", "sheen", "sheentint", "clearcoat",
                   "clearcoatgloss", "spectrans", "scatterdistance", "thin", "flatness", "difftrans"})
      e.params().erase(n);
    e.approximated({}, "disney", "pbrt-v4 has no disney material: replaced by diffuse with its base color");
  } else if (t == "hair") {
    e.rename("color", "reflectance");
  } else if (t == "mix") {
    if (Param* a = e.get("amount"); a && a->type == ParamType::Rgb) {
      float mean = *e.mean("amount");
      if (!e.constant("amount")) e.approximated(a->loc, "amount", "colored mix amount averaged: pbrt-v4 mixes by a float");
      a->type = ParamType::Float;
      a->floats = {mean};
    } else if (a && a->type == ParamType::Texture && !a->strings.empty()) {
      // pbrt-v4 mixes by a float texture. A spectrum mix of black and white by a float
      // texture (how a float amount is written for pbrt-v3: v3_mix_amount.hpp) is that float
      // texture; another spectrum texture has no float form.
      const uint32_t ti = s.find_texture(a->strings[0]);
      if (ti != kNone && s.textures[ti].cls != Texture::Class::Float) {
        const Texture& w = s.textures[ti];
        const Param *wa = w.params.find("amount"), *t1 = w.params.find("tex1"), *t2 = w.params.find("tex2");
        auto is = [](const Param* q, float v) {
          return q && q->type == ParamType::Rgb && q->floats == std::vector<float>{v, v, v};
        };
        const uint32_t fi = wa && wa->type == ParamType::Texture && !wa->strings.empty() ? s.find_texture(wa->strings[0]) : kNone;
        if (w.type == "mix" && is(t1, 0) && is(t2, 1) && fi != kNone && s.textures[fi].cls == Texture::Class::Float) {
          a->strings[0] = wa->strings[0];
        } else {
          e.unsupported(a->loc, "amount", fmt::format("spectrum texture \"{}\" as a mix amount: pbrt-v4 mixes by a float texture; "
                                                       "dropped (0.5)", a->strings[0]));
          e.params().erase("amount");
        }
      }
    }
    auto m1 = e.params().get_string("namedmaterial1"), m2 = e.params().get_string("namedmaterial2");
    if (m1 && m2) {
      // v3 weights namedmaterial1 by amount; v4 picks materials[1] with probability amount.
      e.params().erase("namedmaterial1");
      e.params().erase("namedmaterial2");
      e.params().add(ParamList::make_string("materials", {*m2, *m1}, m.loc));
    }
  } else if (t.empty() || t == "none") {
    e.retype("interface");
  }
  (void)s;
}

void upgrade_texture(Texture& t, DiagnosticEngine& d) {
  PluginEdit e(t, d, kV4);
  if (t.type == "imagemap") {
    if (Param* g = e.get("gamma")) {
      std::string enc;
      if (g->type == ParamType::Bool) enc = g->ints[0] ? "sRGB" : "linear";
      else if (!g->floats.empty()) enc = fmt::format("gamma {}", g->floats[0]);
      e.params().erase("gamma");
      if (!enc.empty()) e.params().add(ParamList::make_string("encoding", {enc}, t.loc));
    }
    if (auto tri = e.params().get_bool("trilinear")) {
      e.params().erase("trilinear");
      e.params().add(ParamList::make_string("filter", {*tri ? "trilinear" : "bilinear"}, t.loc));
    }
  } else if (t.type == "scale") {
    Param* a = e.get("tex1");
    Param* b = e.get("tex2");
    if (t.cls == Texture::Class::Float) {
      e.rename("tex1", "tex");
      e.rename("tex2", "scale");
    } else if (a && b) {
      // v4's spectrum scale texture is `tex` times a float `scale`.
      Param* color = a->type == ParamType::Texture ? b : a;
      Param* other = color == a ? b : a;
      auto c = e.constant(color->name);
      if (color->type != ParamType::Texture && color->floats.size() == 3 && !c)
        e.approximated(color->loc, color->name, "colored scale factor averaged: pbrt-v4 scales spectrum textures by a float");
      if (color->type == ParamType::Texture && other->type == ParamType::Texture) {
        e.unsupported({}, "scale", "pbrt-v4 cannot multiply two spectrum textures; the second factor is dropped");
        e.rename(a->name, "tex");
        e.params().erase("tex2");
      } else {
        float f = c ? *c : *e.mean(color->name);
        std::string other_name = other->name;
        e.params().erase(color->name);
        e.rename(other_name, "tex");
        e.params().add(ParamList::make_float("scale", {f}, t.loc));
      }
    }
  } else if (t.type == "uv") {
    e.unsupported({}, "uv", "pbrt-v4 has no uv texture; replaced by a constant 0.5");
    t.type = "constant";
    t.params = ParamList();
    t.params.add(t.cls == Texture::Class::Float ? ParamList::make_float("value", {0.5f})
                                                : ParamList::make_typed(ParamType::Rgb, "value", {0.5f, 0.5f, 0.5f}));
  } else if (t.type == "checkerboard") {
    // pbrt-v4 box-filters a 2D checkerboard over each pixel, as pbrt-v3's default "closedform".
    // "none" (point-sampled, as LuxRender and Mitsuba sample theirs) is kept for the
    // targets that point-sample; legalize-pbrt reports it for a pbrt-v4 output.
    if (const Param* aa = e.get("aamode"); !aa || aa->strings.empty() || aa->strings[0] != "none") e.params().erase("aamode");
  }
}

// Folds `scale` given as a color and a v3 blackbody's second value into one float scale.
void upgrade_light_scale(PluginEdit& e, std::initializer_list<std::string_view> spectra) {
  float total = 1;
  if (Param* s = e.get("scale"); s && s->type != ParamType::Float) {
    auto c = e.constant("scale");
    auto m = e.mean("scale");
    if (!c && m) e.approximated(s->loc, "scale", "colored light scale averaged: pbrt-v4 scales lights by a float");
    if (!m) e.unsupported(s->loc, "scale", "spectral light scale dropped: pbrt-v4 scales lights by a float");
    total *= m.value_or(1.f);
    e.params().erase("scale");
  }
  for (auto name : spectra) {
    Param* p = e.get(name);
    if (!p) continue;
    if (p->type == ParamType::Blackbody && p->floats.size() == 2) {
      total *= p->floats[1];
      p->floats.resize(1);
    }
    // pbrt-v4 normalizes a light's spectrum to luminance 1; pbrt-v3 does not (photometry.hpp).
    double y = 0;
    if (p->type == ParamType::Blackbody && !p->floats.empty()) y = normalized_blackbody_luminance(p->floats[0]);
    else if (p->type == ParamType::Spectrum && !p->floats.empty()) y = sampled_spectrum_luminance(p->floats);
    else if (p->type == ParamType::Spectrum)
      e.approximated(p->loc, std::string(name),
                     fmt::format("pbrt-v4 normalizes \"{}\" to luminance 1 and pbrt-v3 does not; the luminance of "
                                 "\"{}\" is not known here, so the brightness may differ",
                                 name, p->strings.empty() ? "" : p->strings[0]));
    if (y > 0) {
      total *= float(y);
      e.approximated(p->loc, std::string(name),
                     fmt::format("pbrt-v4 normalizes \"{}\" to luminance 1, pbrt-v3 does not: scale multiplied by {:.4g}, "
                                 "its pbrt-v3 luminance (CIE y from the Wyman et al. 2013 fit, ~1%)",
                                 name, y));
    }
  }
  if (total != 1) {
    float existing = e.params().float_or("scale", 1);
    e.params().set(ParamList::make_float("scale", {existing * total}, e.plugin().loc));
  }
}

void upgrade_light(Light& l, DiagnosticEngine& d) {
  PluginEdit e(l, d, kV4);
  e.params().erase("samples");
  e.params().erase("nsamples");
  if (l.type == "exinfinite") l.type = "infinite";
  if (l.type == "spot" && l.params.float_or("conedeltaangle", 5) > 0)
    e.approximated({}, "spot", "spot falloff: pbrt-v3's is the fourth power of the cosine ramp, pbrt-v4's a smoothstep in cosine");
  upgrade_light_scale(e, {"L", "I"});
  if (Param* mp = e.get("mapname")) {
    // With an image, v4 takes no L: fold a uniform one into the scale.
    std::string lname = l.type == "projection" ? "I" : "L";
    if (Param* L = e.get(lname)) {
      auto c = e.constant(lname);
      if (!c) e.approximated(L->loc, lname, fmt::format("\"{}\" with an image must be uniform in pbrt-v4: averaged", lname));
      float f = c ? *c : e.mean(lname).value_or(1.f);
      e.params().erase(lname);
      e.params().set(ParamList::make_float("scale", {e.params().float_or("scale", 1) * f}, l.loc));
    }
    mp = e.get("mapname");
    mp->name = "filename";
    // pbrt-v4 reads environment maps as square equal-area images: the asset plan resamples
    // the equirect one (passes/plan_assets), as pbrt-v4's `imgtool makeequiarea` would.
  }
}

void upgrade_shape(Shape& sh, DiagnosticEngine& d) {
  PluginEdit e(sh, d, kV4);
  e.rename("Kd", "reflectance");
  if (sh.type == "trianglemesh" || sh.type == "plymesh") {
    e.params().erase("discarddegenerateUVs");
    if (Param* st = e.get("st"); st && st->type == ParamType::Point2) st->name = "uv";
    for (auto name : {"st", "uv"})
      if (Param* p = e.get(name); p && p->type == ParamType::Float) {
        p->type = ParamType::Point2;
        p->name = "uv";
      }
  } else if (sh.type == "loopsubdiv") {
    e.rename("nlevels", "levels");
  } else if (sh.type == "cone" || sh.type == "paraboloid" || sh.type == "hyperboloid" || sh.type == "heightfield") {
    if (auto t = tessellate(sh.type, sh.params, sh.loc)) {
      // What the shape carried besides its own geometry (alpha, ...) stays.
      for (auto n : {"radius", "height", "phimax", "zmin", "zmax", "p1", "p2", "nu", "nv", "Pz"}) sh.params.erase(n);
      for (auto& q : t->params.items()) sh.params.add(std::move(q));
      if (sh.type == "heightfield")
        d.warning(Group::Deprecated, sh.loc, sh.type, "pbrt-v4 has no heightfield: written as its own triangles");
      else
        e.approximated({}, sh.type, fmt::format("pbrt-v4 has no \"{}\" shape: tessellated to a trianglemesh ({}, "
                                                "smooth normals)", sh.type, t->how));
      sh.type = "trianglemesh";
    } else {
      e.unsupported({}, sh.type, fmt::format("pbrt-v4 has no \"{}\" shape, and this one describes no surface: dropped", sh.type));
      sh.type.clear();  // removed below
    }
  } else if (sh.type == "nurbs") {
    e.unsupported({}, sh.type, "pbrt-v4 has no \"nurbs\" shape: dropped (tessellate it to a trianglemesh in the source to keep it)");
    sh.type.clear();  // removed below
  }
}

void upgrade_options(Scene& s, DiagnosticEngine& d) {
  RenderOptions& r = s.render;
  // Film: v3 defaults to 640x480, v4 to 1280x720.
  if (!r.film) r.film = Plugin{"image", {}, {}};
  {
    PluginEdit e(*r.film, d, kV4);
    if (r.film->type == "image") r.film->type = "rgb";
    if (!e.get("xresolution")) e.params().add(ParamList::make_int("xresolution", {640}));
    if (!e.get("yresolution")) e.params().add(ParamList::make_int("yresolution", {480}));
    e.rename("maxsampleluminance", "maxcomponentvalue");
    if (Param* sc = e.get("scale")) {
      float v = sc->floats.empty() ? 1 : sc->floats[0];
      e.params().erase("scale");
      e.params().add(ParamList::make_float("iso", {100 * v}, sc ? r.film->loc : SourceLoc{}));
    }
    // pbrt-v4 multiplies the image by the exposure time, shutterclose - shutteropen; v3
    // does not: a shutter other than [0, 1] is balanced by the film's iso.
    if (const double t = camera_exposure_time(r); t > 0 && t != 1) {
      const float iso = e.params().float_or("iso", 100.f);
      e.params().set(ParamList::make_float("iso", {float(iso / t)}, r.film->loc));
    }
  }
  // Pixel filter: v3 defaults to box 0.5, v4 to gaussian.
  if (!r.filter) r.filter = Plugin{"box", {}, {}};
  {
    PluginEdit e(*r.filter, d, kV4);
    e.rename("xwidth", "xradius");
    e.rename("ywidth", "yradius");
    float def = r.filter->type == "box" ? 0.5f : r.filter->type == "sinc" ? 4.f : 2.f;
    if (!e.get("xradius")) e.params().add(ParamList::make_float("xradius", {def}));
    if (!e.get("yradius")) e.params().add(ParamList::make_float("yradius", {def}));
    if (r.filter->type == "gaussian") {
      float alpha = e.params().float_or("alpha", 2.f);
      e.params().erase("alpha");
      e.params().add(ParamList::make_float("sigma", {float(1 / std::sqrt(2 * double(alpha)))}));
    }
  }
  if (r.sampler) {
    auto& t = r.sampler->type;
    if (t == "lowdiscrepancy" || t == "02sequence") t = "paddedsobol";
    else if (t == "maxmindist") t = "pmj02bn";
    else if (t == "random") t = "independent";
    r.sampler->params.erase("dimensions");
  }
  if (!r.integrator) r.integrator = Plugin{"path", {}, {}};  // v3's default; v4's is volpath
  {
    PluginEdit e(*r.integrator, d, kV4);
    e.params().erase("rrthreshold");
    auto& t = r.integrator->type;
    if (Param* ls = e.get("lightsamplestrategy"); ls && !ls->strings.empty() && ls->strings[0] == "spatial")
      ls->strings[0] = "bvh";
    if (t == "directlighting") {
      t = "path";
      e.params().erase("strategy");
      e.params().set(ParamList::make_int("maxdepth", {1}));
      e.approximated(r.integrator->loc, "directlighting", "directlighting -> path with maxdepth 1 (direct light only)");
    } else if (t == "whitted") {
      t = "path";
      e.approximated(r.integrator->loc, "whitted",
                     "pbrt-v4 has no whitted integrator: path traces the same light paths and more");
    } else if (t == "sppm") {
      e.params().erase("imagewritefrequency");
      if (e.get("numiterations"))
        e.approximated(r.integrator->loc, "numiterations",
                       "SPPM iterations are the sampler's pixel samples in pbrt-v4: \"numiterations\" dropped");
      e.params().erase("numiterations");
    } else if (t == "ambientocclusion" || t == "ao") {
      t = "ambientocclusion";
    }
  }
  if (r.camera) {
    if (r.camera->type == "environment") {
      r.camera->type = "spherical";
      r.camera->params.set(ParamList::make_string("mapping", {"equirectangular"}));
    } else if (r.camera->type == "realistic") {
      r.camera->params.erase("simpleweighting");
    }
  }
}

}  // namespace

void pbrt_upgrade(PassContext& ctx) {
  Scene& s = ctx.scene;
  DiagnosticEngine& d = ctx.diags;
  if (s.dialect != Dialect::PbrtV3) return;
  upgrade_options(s, d);
  for (auto& m : s.materials) upgrade_material(m, s, d);
  for (auto& t : s.textures) upgrade_texture(t, d);
  split_gray_spectrum_textures(s, GrayAs::Scale);
  for (auto& l : s.lights) upgrade_light(l, d);
  for (auto& a : s.area_lights) {
    PluginEdit e(a, d, kV4);
    if (a.type == "area") a.type = "diffuse";
    e.params().erase("nsamples");
    e.params().erase("samples");
    upgrade_light_scale(e, {"L"});
  }
  for (auto& m : s.media) {
    if (m.type == "heterogeneous") m.type = "uniformgrid";
    // Without sigma_a/sigma_s (and no preset) pbrt-v3 uses (.0011, .0024, .014) and
    // (2.55, 3.21, 3.77) (api.cpp MakeMedium), pbrt-v4 1 and 1: write v3's out.
    if (!m.params.has("preset")) {
      if (!m.params.has("sigma_a")) m.params.add(ParamList::make_typed(ParamType::Rgb, "sigma_a", {.0011f, .0024f, .014f}, m.loc));
      if (!m.params.has("sigma_s")) m.params.add(ParamList::make_typed(ParamType::Rgb, "sigma_s", {2.55f, 3.21f, 3.77f}, m.loc));
    }
  }
  for (auto& sh : s.shapes) upgrade_shape(sh, d);
  for (auto& o : s.objects)
    for (auto& sh : o.shapes) upgrade_shape(sh, d);
  s.drop_untyped_shapes();  // what the upgrade could not express
  s.dialect = Dialect::PbrtV4;
}

}  // namespace scenec
