#include "passes/mitsuba_version.hpp"

#include <array>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "ir/matrix_param.hpp"
#include "ir/number_format.hpp"

#include "passes/mitsuba_sigma_t.hpp"
#include "passes/plugin_edit.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {
namespace {

// Names the generic rule gets wrong in the 3 -> 0.6 direction (acronyms).
struct NamePair {
  std::string_view camel, snake;
};
constexpr NamePair kSpecialNames[] = {
    {"intIOR", "int_ior"}, {"extIOR", "ext_ior"}, {"toUV", "to_uv"},
};

}  // namespace

std::string mitsuba_snake_case(std::string_view camel) {
  for (auto& n : kSpecialNames)
    if (n.camel == camel) return std::string(n.snake);
  // Mitsuba 3's rule: an underscore between a lower-case letter or digit and the capital
  // after it, then everything in lower case ("specularReflectance" -> "specular_reflectance").
  std::string out;
  for (size_t i = 0; i < camel.size(); ++i) {
    const char c = camel[i];
    if (i > 0 && std::isupper(static_cast<unsigned char>(c)) &&
        (std::islower(static_cast<unsigned char>(camel[i - 1])) || std::isdigit(static_cast<unsigned char>(camel[i - 1]))))
      out += '_';
    out += char(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

std::string mitsuba_camel_case(std::string_view snake) {
  for (auto& n : kSpecialNames)
    if (n.snake == snake) return std::string(n.camel);
  std::string out;
  bool upper = false;
  for (char c : snake) {
    if (c == '_') {
      upper = !out.empty();
      continue;
    }
    out += upper ? char(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

namespace {

constexpr std::string_view kM3 = "mitsuba-3", kM06 = "mitsuba-0.6";


// A sphere under a to_world that swaps handedness faces in Mitsuba 3 (its decomposition of
// to_world turns the normals in) and out in Mitsuba 0.6 (normals from the center, whatever
// the transform): its flip_normals changes between the two (checked by rendering in 3).
void flip_mirrored_sphere(Shape& sh, const char* name) {
  if (sh.type != "sphere" || sh.object_to_world.start.block<3, 3>(0, 0).determinant() >= 0) return;
  const bool flip = sh.params.get_bool(name).value_or(false);
  if (flip) sh.params.erase(name);
  else sh.params.set(ParamList::make_bool(name, true, sh.loc));
}

// Mitsuba 0.6 -> 3. Runs after the property renaming, so it reads snake_case names.
class Upgrade {
 public:
  Upgrade(Scene& s, DiagnosticEngine& d) : s_(s), d_(d) {}

  void run() {
    RenderOptions& r = s_.render;
    if (r.film) film(*r.film);
    if (r.sampler) sampler(*r.sampler);
    if (r.integrator) integrator(*r.integrator);
    if (r.camera) sensor(*r.camera);
    for (auto& m : s_.materials) bump_scale(m);
    for (auto& t : s_.textures) texture(t);
    for (auto& m : s_.materials) material(m);
    for (auto& m : s_.media) medium(m);
    for (auto& l : s_.lights) emitter(l);
    for (auto& a : s_.area_lights) emitter(a);
    auto shapes = [&](auto& v) {
      for (auto& sh : v) shape(sh);
    };
    shapes(s_.shapes);
    for (auto& o : s_.objects) shapes(o.shapes);
  }

 private:
  void film(Plugin& f) {
    PluginEdit e(f, d_, kM3);
    if (f.type == "ldrfilm") {
      e.retype("hdrfilm");
      e.approximated({}, "ldrfilm",
                     "Mitsuba 3 has no ldrfilm: hdrfilm writes the linear image (OpenEXR); tonemap it afterwards");
      for (const char* p : {"tonemap_method", "gamma", "exposure", "key", "burn"}) e.drop(p, std::nullopt, "hdrfilm does not tonemap");
      if (auto ff = f.params.get_string("file_format")) {
        f.params.erase("file_format");
        if (*ff != "openexr")
          e.approximated({}, "file_format", fmt::format("\"{}\" output becomes OpenEXR (hdrfilm writes no 8-bit images)", *ff));
      }
    }
    // Mitsuba 3 draws no banner: "banner" false converts exactly.
    if (auto b = f.params.get_bool("banner"); b && !*b) f.params.erase("banner");
    e.drop("banner", std::nullopt, "Mitsuba 3 draws no banner into the image");
    e.drop("attach_log", std::nullopt, "Mitsuba 3's films attach no log");
    e.rename("high_quality_edges", "sample_border");
  }

  void sampler(Plugin& p) {
    PluginEdit e(p, d_, kM3);
    if (p.type == "sobol" || p.type == "halton" || p.type == "hammersley") {
      e.approximated({}, p.type, fmt::format("Mitsuba 3 has no {} sampler: ldsampler, also a low-discrepancy sequence, "
                                             "gives the same expected image with other noise",
                                             p.type));
      p.type = "ldsampler";
      e.drop("scramble", std::nullopt, "ldsampler has no scrambling seed");
    }
    if (p.type == "stratified") e.drop("dimension", std::nullopt, "Mitsuba 3's stratified sampler has no dimension");
    if (p.type == "ldsampler") e.drop("dimension", std::nullopt, "Mitsuba 3's ldsampler has no dimension");
  }

  void integrator(Plugin& p) {
    PluginEdit e(p, d_, kM3);
    e.drop("strict_normals", std::nullopt, "Mitsuba 3 has no strict normals (and refuses the property)");
    if (p.type == "volpath_simple") {
      p.type = "volpath";
    } else if (p.type == "direct") {
      e.drop("shading_samples", std::nullopt, "use emitter_samples and bsdf_samples");
    } else if (p.type == "bdpt" || p.type == "pssmlt" || p.type == "mlt" || p.type == "erpt" || p.type == "ppm" ||
               p.type == "sppm" || p.type == "photonmapper" || p.type == "vpl") {
      e.approximated({}, p.type, fmt::format("Mitsuba 3 has no {} integrator: path renders the same image (with other noise, "
                                             "and caustics converge slower)",
                                             p.type));
      const std::string old = p.type;
      p.type = "path";
      std::erase_if(p.params.items(), [&](const Param& q) {
        if (q.name == "max_depth" || q.name == "rr_depth" || q.name == "hide_emitters") return false;
        d_.warning(Group::Unsupported, q.loc, q.name, fmt::format("\"{}\" dropped: a {} setting", q.name, old));
        return true;
      });
    } else if (p.type == "ao") {
      e.unsupported({}, "ao", "Mitsuba 3 has no ambient-occlusion integrator: kept, and Mitsuba 3 will refuse it");
    }
  }

  void sensor(Camera& c) {
    PluginEdit e(c, d_, kM3);
    if (c.type == "perspective_rdist") {
      e.approximated({}, c.type, "Mitsuba 3 has no radial-distortion camera: perspective, without the distortion");
      c.type = "perspective";
      e.drop("kc", std::nullopt, "the distortion is not modelled");
    }
  }

  // 0.6's Texture2D: uv' = (u * uscale + uoffset, v * vscale + voffset). Mitsuba 3's
  // upgrade writes scale(s) . translate(o), which is s * (uv + o): wrong when both are
  // set; this is translate(o) . scale(s).
  void uv_transform(Plugin& t) {
    auto f = [&](const char* n, float def) {
      auto v = t.params.get_float(n);
      t.params.erase(n);
      return v.value_or(def);
    };
    const bool any = t.params.has("uoffset") || t.params.has("voffset") || t.params.has("uscale") || t.params.has("vscale");
    const float uo = f("uoffset", 0), vo = f("voffset", 0), us = f("uscale", 1), vs = f("vscale", 1);
    if (!any || (uo == 0 && vo == 0 && us == 1 && vs == 1)) return;
    Mat4 m = Mat4::Identity();
    m(0, 0) = us;
    m(1, 1) = vs;
    m(0, 3) = uo;
    m(1, 3) = vo;
    t.params.set(make_matrix_param("to_uv", m, t.loc));
  }

  void texture(Texture& t) {
    PluginEdit e(t, d_, kM3);
    uv_transform(t);
    if (t.type == "bitmap") {
      if (auto ft = t.params.get_string("filter_type"); ft && *ft != "nearest" && *ft != "bilinear") {
        e.approximated(t.params.find("filter_type")->loc, "filter_type",
                       fmt::format("filter_type \"{}\" becomes bilinear (Mitsuba 3 has no mipmaps)", *ft));
        t.params.set(ParamList::make_string("filter_type", {"bilinear"}, t.params.find("filter_type")->loc));
      }
      if (auto wm = t.params.get_string("wrap_mode"); wm && (*wm == "zero" || *wm == "one")) {
        e.approximated(t.params.find("wrap_mode")->loc, "wrap_mode",
                       fmt::format("wrap_mode \"{}\" becomes clamp (Mitsuba 3 has repeat, mirror and clamp)", *wm));
        t.params.set(ParamList::make_string("wrap_mode", {"clamp"}, t.params.find("wrap_mode")->loc));
      }
      if (auto g = t.params.get_float("gamma")) {
        // Mitsuba 3 reads the file's own encoding; `raw` keeps the values as stored.
        if (*g == 1) t.params.add(ParamList::make_bool("raw", true, t.loc));
        else if (*g != -1 && std::abs(*g - 2.2f) > 0.01f)
          e.approximated(t.params.find("gamma")->loc, "gamma",
                         fmt::format("gamma {} dropped: Mitsuba 3 decodes the file as it says (sRGB for 8-bit images)", *g));
        t.params.erase("gamma");
      }
      for (const char* p : {"max_anisotropy", "cache", "channel"}) e.drop(p, std::nullopt, "Mitsuba 3's bitmap has no such parameter");
    } else if (t.type == "vertexcolors") {
      t.type = "mesh_attribute";
      t.params.set(ParamList::make_string("name", {"vertex_color"}, t.loc));
    } else if (t.type == "scale") {
      e.approximated({}, "scale", "Mitsuba 3 has no scale texture: the scaled texture is used as it is (the factor is lost)");
    }
  }

  // 0.6 scales a bump map's heights with a `scale` texture around it, which Mitsuba 3 lacks;
  // Mitsuba 3's bumpmap has a `scale` of its own: the factor moves there. The scale texture
  // goes when nothing else uses it.
  void bump_scale(Material& m) {
    if (m.type != "bumpmap") return;
    for (Param& q : m.params.items()) {
      if (q.type != ParamType::Texture || q.strings.empty()) continue;
      const uint32_t ti = s_.find_texture(q.strings[0]);
      if (ti == kNone || s_.textures[ti].type != "scale") continue;
      const Texture& t = s_.textures[ti];
      const auto k = t.params.get_float("scale");
      const Param* inner = nullptr;
      for (const Param& p : t.params.items())
        if (p.type == ParamType::Texture && !p.strings.empty()) inner = &p;
      if (!k || !inner) continue;  // a spectrum factor or a constant: left to the texture pass
      const std::string scaled = t.name, target = inner->strings[0];
      q.strings[0] = target;
      m.params.set(ParamList::make_float("scale", {*k * m.params.float_or("scale", 1.f)}, t.loc));
      if (!texture_used(scaled)) {
        std::erase_if(s_.order, [&](const EntityRef& e) { return e.kind == EntityRef::Kind::Texture && e.index == ti; });
        s_.textures[ti].type.clear();  // gone: no pass looks at it again
      }
      return;
    }
  }
  bool texture_used(const std::string& name) const {
    auto uses = [&](const Plugin& p) {
      for (const Param& q : p.params.items())
        if (q.type == ParamType::Texture && !q.strings.empty() && q.strings[0] == name) return true;
      return false;
    };
    for (const Material& m : s_.materials)
      if (uses(m)) return true;
    for (const Texture& t : s_.textures)
      if (uses(t)) return true;
    for (const Shape& sh : s_.shapes)
      if (uses(sh)) return true;
    return false;
  }

  void material(Material& m) {
    SubjectScope about(Subject::Material);  // --materials=exact
    PluginEdit e(m, d_, kM3);
    auto distribution = [&] {
      auto dist = m.params.get_string("distribution");
      if (!dist || *dist == "beckmann" || *dist == "ggx") return;
      const std::string to = *dist == "phong" ? "beckmann" : "ggx";
      e.approximated(m.params.find("distribution")->loc, "distribution",
                     fmt::format("microfacet distribution \"{}\" becomes {} (Mitsuba 3 has beckmann and ggx)", *dist, to));
      m.params.set(ParamList::make_string("distribution", {to}, m.params.find("distribution")->loc));
    };
    distribution();
    if (m.type == "diffuse") {
      e.rename("diffuse_reflectance", "reflectance");
    } else if (m.type == "normalmap") {
      // 0.6 takes its normal texture under any name, Mitsuba 3 as "normalmap".
      for (Param& q : m.params.items())
        if (q.type == ParamType::Texture) q.name = "normalmap";
    } else if (m.type == "roughdiffuse") {
      e.approximated({}, "roughdiffuse", "Mitsuba 3 has no roughdiffuse (Oren-Nayar): diffuse, without the roughness");
      m.type = "diffuse";
      e.rename("diffuse_reflectance", "reflectance");
      for (const char* p : {"alpha", "use_fast_approx"}) m.params.erase(p);
    } else if ((m.type == "conductor" || m.type == "roughconductor") && m.params.has("ext_eta")) {
      // Mitsuba 3's eta and k are relative to the outside: divide by 0.6's extEta.
      const Param* x = m.params.find("ext_eta");
      if (x->type == ParamType::Float && !x->floats.empty() && !m.params.has("material")) {
        const float ext = x->floats[0];
        for (const char* n : {"eta", "k"})
          if (Param* q = m.params.find(n); q && q->strings.empty() && q->type != ParamType::Texture)
            for (float& f : q->floats) f /= ext;
        m.params.erase("ext_eta");
      } else {
        e.drop("ext_eta", 1.0f, "Mitsuba 3's conductors take eta and k relative to the outside (the preset's are relative to vacuum)");
      }
    } else if (m.type == "phong" || m.type == "ward") {
      // The modified Phong lobe is close to a Beckmann one of alpha = sqrt(2 / (n + 2))
      // (Walter et al. 2007, eq. 29); Ward's alpha is Beckmann's. roughplastic adds a
      // Fresnel-weighted coating that Phong does not have.
      float alpha = 0.2f;
      if (m.type == "phong") {
        float n = m.params.get_float("exponent").value_or(30);
        alpha = std::sqrt(2 / (n + 2));
        m.params.erase("exponent");
      } else {
        float au = m.params.get_float("alpha_u").value_or(0.1f), av = m.params.get_float("alpha_v").value_or(au);
        alpha = std::sqrt(au * av);
        if (au != av) e.approximated({}, "alpha_u", "anisotropic Ward lobe made isotropic (roughplastic is isotropic)");
        for (const char* p : {"alpha_u", "alpha_v", "variant"}) m.params.erase(p);
      }
      e.approximated({}, m.type, fmt::format("Mitsuba 3 has no {} BSDF: roughplastic with a Beckmann alpha of {:.4g}",
                                             m.type, alpha));
      m.type = "roughplastic";
      m.params.set(ParamList::make_string("distribution", {"beckmann"}, m.loc));
      m.params.set(ParamList::make_float("alpha", {alpha}, m.loc));
    } else if (m.type == "mixturebsdf") {
      std::vector<Param*> kids;
      for (auto& q : m.params.items())
        if (q.spelled_type == "ref") kids.push_back(&q);
      auto w = m.params.get_string("weights");
      std::vector<float> weights;
      if (w)
        if (auto v = parse_number_list(*w, ",;"))  // mixturebsdf: commas, semicolons or spaces
          for (double x : *v) weights.push_back(float(x));
      if (kids.size() == 2 && weights.size() == 2 && weights[0] + weights[1] > 0) {
        const float sum = weights[0] + weights[1];
        m.type = "blendbsdf";
        m.params.erase("weights");
        m.params.add(ParamList::make_float("weight", {weights[1] / sum}, m.loc));
        if (sum < 0.999f)
          e.approximated({}, "weights", fmt::format("the weights sum to {}: blendbsdf's always sum to 1 (absorption lost)", sum));
      } else {
        e.unsupported({}, "mixturebsdf", "Mitsuba 3's blendbsdf mixes two BSDFs; this mixture is kept and Mitsuba 3 will refuse it");
      }
    } else if (m.type == "coating" || m.type == "roughcoating") {
      // A dielectric coat on a diffuse base is what (rough)plastic models.
      auto inner_name = m.params.get_string("bsdf");
      uint32_t inner = inner_name ? s_.find_material(*inner_name) : kNone;
      if (inner != kNone && s_.materials[inner].type == "diffuse") {
        const Param* refl = s_.materials[inner].params.find("reflectance");
        m.type = m.type == "coating" ? "plastic" : "roughplastic";
        m.params.erase("bsdf");
        if (refl) {
          Param r = *refl;
          r.name = "diffuse_reflectance";
          m.params.set(std::move(r));
        }
        e.drop("thickness", std::nullopt, "plastic has no coat thickness");
        e.drop("sigma_a", std::nullopt, "plastic's coat does not absorb");
        e.approximated({}, "coating", fmt::format("Mitsuba 3 has no coating: {} models a dielectric coat on a diffuse base", m.type));
      } else {
        e.unsupported({}, m.type, "Mitsuba 3 has no coating BSDF and this base has no coated equivalent: kept, and Mitsuba 3 will refuse it");
      }
    } else if (m.type == "difftrans" || m.type == "hk" || m.type == "irawan" || m.type == "dipole") {
      e.unsupported({}, m.type, fmt::format("Mitsuba 3 has no {} BSDF: replaced by a gray diffuse one", m.type));
      m.type = "diffuse";
      m.params = ParamList();
    }
  }

  void medium(Medium& m) {
    PluginEdit e(m, d_, kM3);
    if (m.type != "homogeneous") return;
    // Mitsuba 3's homogeneous medium takes sigma_t and albedo.
    Param* sa = m.params.find("sigma_a");
    Param* ss = m.params.find("sigma_s");
    if (!sa && !ss) return;
    auto rgb = [](const Param* p) {
      if (!p || p->floats.empty()) return std::array<float, 3>{0, 0, 0};
      if (p->floats.size() >= 3) return std::array<float, 3>{p->floats[0], p->floats[1], p->floats[2]};
      return std::array<float, 3>{p->floats[0], p->floats[0], p->floats[0]};
    };
    if ((sa && sa->type == ParamType::Spectrum) || (ss && ss->type == ParamType::Spectrum)) {
      e.unsupported({}, "sigma_a", "spectral sigma_a/sigma_s are not converted to sigma_t/albedo: kept, Mitsuba 3 will refuse them");
      return;
    }
    auto a = rgb(sa), sc = rgb(ss);
    std::vector<float> t(3), alb(3);
    for (int i = 0; i < 3; ++i) {
      t[size_t(i)] = a[size_t(i)] + sc[size_t(i)];
      alb[size_t(i)] = t[size_t(i)] > 0 ? sc[size_t(i)] / t[size_t(i)] : 0;
    }
    SourceLoc loc = sa ? sa->loc : ss->loc;
    m.params.erase("sigma_a");
    m.params.erase("sigma_s");
    m.params.set(ParamList::make_typed(ParamType::Rgb, "sigma_t", t, loc));
    m.params.set(ParamList::make_typed(ParamType::Rgb, "albedo", alb, loc));
    e.rename("density", "scale");
    fold_sigma_t_peak(m.params, loc);
  }

  void emitter(Plugin& p) {
    PluginEdit e(p, d_, kM3);
    e.drop("sampling_weight", 1.0f, "Mitsuba 3 emitters have no sampling weight");
    if (p.type == "envmap") {
      e.drop("gamma", std::nullopt, "Mitsuba 3 reads the image as stored");
      e.drop("cache", std::nullopt, "no cache in Mitsuba 3");
    } else if (p.type == "sun" || p.type == "sky") {
      e.approximated({}, p.type, fmt::format("Mitsuba 3 has no {} emitter: sunsky (Mitsuba 3.7 or later) with the {} part off",
                                             p.type, p.type == "sun" ? "sky" : "sun"));
      p.params.set(ParamList::make_float(p.type == "sun" ? "sky_scale" : "sun_scale", {0}, p.loc));
      p.type = "sunsky";
    }
    if (p.type == "sunsky") {
      e.approximated({}, "sunsky", "Mitsuba 3's sunsky (3.7 or later) uses a newer sky model than 0.6's Hosek-Wilkie fit");
      e.drop("sun_radius_scale", 1.0f, "Mitsuba 3's sunsky has no sun radius scale");
      e.drop("stretch", 1.0f, "Mitsuba 3's sunsky does not stretch the sky");
      e.drop("resolution", std::nullopt, "Mitsuba 3's sunsky is evaluated, not tabulated");
    }
  }

  void shape(Shape& sh) {
    PluginEdit e(sh, d_, kM3);
    if (sh.type == "hair") {
      e.unsupported({}, "hair", "Mitsuba 3 reads curves as bsplinecurve/linearcurve files, not 0.6 hair files: shape kept, "
                                "Mitsuba 3 will refuse it");
    }
    e.drop("max_smooth_angle", std::nullopt, "Mitsuba 3 does not recompute normals by angle");
    flip_mirrored_sphere(sh, "flip_normals");
  }

  Scene& s_;
  DiagnosticEngine& d_;
};

// Mitsuba 3 -> 0.6. Runs after the renaming, so it reads camelCase names.
class Downgrade {
 public:
  Downgrade(Scene& s, DiagnosticEngine& d) : s_(s), d_(d) {}

  void run() {
    RenderOptions& r = s_.render;
    if (r.sampler) sampler(*r.sampler);
    unwrap_inner_integrator(r, d_, "Mitsuba 0.6");
    if (r.integrator) integrator(*r.integrator);
    // Mitsuba 0.6 takes a reconstruction filter inside a film only: its default film, then.
    if (r.filter && !r.film) r.film = Plugin{"hdrfilm", {}, r.filter->loc};
    if (r.film) {
      PluginEdit e(*r.film, d_, kM06);
      e.rename("sampleBorder", "highQualityEdges");
      if (r.film->type == "specfilm") {
        e.approximated({}, "specfilm", "Mitsuba 0.6 has no specfilm: hdrfilm (RGB)");
        r.film->type = "hdrfilm";
      }
    }
    for (auto& t : s_.textures) texture(t);
    for (uint32_t i = 0; i < s_.materials.size(); ++i) bump_scale(i);
    for (auto& m : s_.materials) material(m);
    for (auto& m : s_.media) medium(m);
    for (auto& l : s_.lights) emitter(l);
    auto shapes = [&](auto& v) {
      for (auto& sh : v) shape(sh);
    };
    shapes(s_.shapes);
    for (auto& o : s_.objects) shapes(o.shapes);
    // What 0.6 has no form of was dropped (its type cleared): out of the scene.
    s_.drop_untyped_shapes();
    std::erase_if(s_.order, [&](const EntityRef& e) { return e.kind == EntityRef::Kind::Light && s_.lights[e.index].type.empty(); });
  }

 private:
  void sampler(Plugin& p) {
    PluginEdit e(p, d_, kM06);
    if (p.type == "multijitter" || p.type == "orthogonal") {
      e.approximated({}, p.type, fmt::format("Mitsuba 0.6 has no {} sampler: stratified", p.type));
      p.type = "stratified";
      e.drop("jitter", std::nullopt, "0.6's stratified sampler always jitters");
    }
  }
  void integrator(Plugin& p) {
    PluginEdit e(p, d_, kM06);
    if (p.type == "volpathmis" || p.type == "prbvolpath") p.type = "volpath";
    else if (p.type == "prb" || p.type == "prb_basic" || p.type == "prb_projective" || p.type == "direct_projective") p.type = "path";
    else if (p.type != "path" && p.type != "direct" && p.type != "volpath" && p.type != "ptracer")
    {
      e.unsupported({}, p.type, fmt::format("Mitsuba 0.6 has no {} integrator: path is used", p.type));
      p.type = "path";
      p.params = ParamList();
    }
  }
  void texture(Texture& t) {
    PluginEdit e(t, d_, kM06);
    if (Param* uv = t.params.find("toUV"); uv && uv->floats.size() == 16) {
      const auto& f = uv->floats;
      // Scale and offset only: 0.6's uscale/vscale/uoffset/voffset.
      if (f[1] == 0 && f[4] == 0) {
        std::vector<Param> add = {ParamList::make_float("uscale", {f[0]}, uv->loc), ParamList::make_float("vscale", {f[5]}, uv->loc),
                                  ParamList::make_float("uoffset", {f[3]}, uv->loc), ParamList::make_float("voffset", {f[7]}, uv->loc)};
        t.params.erase("toUV");
        for (auto& q : add) t.params.set(std::move(q));
      } else {
        e.unsupported(uv->loc, "toUV", "a rotated or sheared uv transform has no Mitsuba 0.6 form: dropped");
        t.params.erase("toUV");
      }
    }
    if (t.type == "bitmap") {
      if (auto raw = t.params.get_bool("raw")) {
        t.params.erase("raw");
        if (*raw) t.params.add(ParamList::make_float("gamma", {1}, t.loc));
      }
      e.drop("format", std::nullopt, "Mitsuba 0.6 chooses the texture's precision itself");
      e.drop("accel", std::nullopt, "no such option in 0.6");
    } else if (t.type == "mesh_attribute") {
      if (t.params.get_string("name") == std::optional<std::string>("vertex_color")) {
        t.type = "vertexcolors";
        t.params.erase("name");
      } else {
        e.unsupported({}, t.type, "Mitsuba 0.6 reads vertex colors only (vertexcolors): kept, and 0.6 will refuse it");
      }
    }
  }
  // Mitsuba 3's bumpmap scales its height texture by `scale`; 0.6's bumpmap reads the
  // texture as it is, so the factor goes into a 0.6 `scale` texture around it.
  void bump_scale(uint32_t mi) {
    Material& m = s_.materials[mi];
    const Param* sc = m.params.find("scale");
    if (m.type != "bumpmap" || !sc) return;
    const float k = sc->floats.empty() ? 1.f : sc->floats[0];
    const SourceLoc at = sc->loc;
    m.params.erase("scale");
    if (k == 1) return;
    for (Param& q : m.params.items()) {
      if (q.type != ParamType::Texture || q.strings.empty()) continue;
      Texture t;
      t.type = "scale";
      t.name = m.name + "_height";
      t.loc = at;
      t.params.add(ParamList::make_float("scale", {k}, at));
      t.params.add(ParamList::make_texture("texture", q.strings[0], at));
      q.strings[0] = t.name;
      s_.textures.push_back(std::move(t));
      auto it = std::find_if(s_.order.begin(), s_.order.end(),
                             [&](const EntityRef& e) { return e.kind == EntityRef::Kind::Material && e.index == mi; });
      s_.order.insert(it, {EntityRef::Kind::Texture, uint32_t(s_.textures.size() - 1)});
      return;
    }
  }

  void material(Material& m) {
    SubjectScope about(Subject::Material);  // --materials=exact
    PluginEdit e(m, d_, kM06);
    if (m.type == "diffuse") return;
    if (m.type == "blendbsdf") {
      float w = m.params.get_float("weight").value_or(0.5f);
      m.params.erase("weight");
      m.type = "mixturebsdf";
      m.params.add(ParamList::make_string("weights", {fmt::format("{}, {}", 1 - w, w)}, m.loc));
      if (m.params.find("weight")) e.unsupported({}, "weight", "a textured blend weight has no 0.6 form");
    } else if (m.type == "principled" || m.type == "principledthin" || m.type == "pplastic" || m.type == "polarizer" ||
               m.type == "retarder" || m.type == "circular" || m.type == "measured_polarized" || m.type == "measured") {
      // A file 0.6 would refuse to load is no conversion: the BSDF becomes 0.6's default.
      // The principled BSDFs' base colour is the nearest diffuse reflectance; the others get 0.6's default.
      std::optional<Param> base;
      if (const Param* b = m.params.find("baseColor"); b) base = *b;
      else if (const Param* b2 = m.params.find("base_color"); b2) base = *b2;
      e.unsupported({}, m.type, fmt::format("Mitsuba 0.6 has no {} BSDF: a diffuse BSDF {} is used", m.type,
                                            base ? "of its base colour" : "of 0.5"));
      m.type = "diffuse";
      m.params = ParamList();
      if (base) {
        base->name = "reflectance";
        m.params.add(*base);
      } else {
        m.params.add(ParamList::make_typed(ParamType::Rgb, "reflectance", {0.5f, 0.5f, 0.5f}, m.loc));
      }
    }
  }
  void medium(Medium& m) {
    (void)m;  // 0.6's homogeneous medium reads sigmaT and albedo as well
  }
  void emitter(Plugin& p) {
    PluginEdit e(p, d_, kM06);
    if (p.type == "projector" || p.type == "directionalarea") {
      e.unsupported({}, p.type, fmt::format("Mitsuba 0.6 has no {} emitter: dropped", p.type));
      p.type.clear();
    }
    if (p.type == "sunsky")
      e.approximated({}, "sunsky", "Mitsuba 0.6's sunsky uses an older sky model than Mitsuba 3's");
  }
  void shape(Shape& sh) {
    PluginEdit e(sh, d_, kM06);
    if (sh.type == "bsplinecurve" || sh.type == "linearcurve" || sh.type == "sdfgrid" || sh.type == "ellipsoids" ||
        sh.type == "ellipsoidsmesh" || sh.type == "merge" || sh.type == "blender")
    {
      e.unsupported({}, sh.type, fmt::format("Mitsuba 0.6 has no {} shape: dropped", sh.type));
      sh.type.clear();
      return;
    }
    flip_mirrored_sphere(sh, "flipNormals");
  }

  Scene& s_;
  DiagnosticEngine& d_;
};

}  // namespace

void convert_mitsuba_version(PassContext& ctx, Dialect target) {
  Scene& s = ctx.scene;
  if (s.dialect == target || (target != Dialect::Mitsuba06 && target != Dialect::Mitsuba3)) return;
  const bool up = target == Dialect::Mitsuba3;
  if (up) decode_srgb_params(s);  // Mitsuba 3 reads no <srgb>
  for_each_plugin(s, [&](PluginCategory, Plugin& p, const Material*) {
    for (Param& q : p.params.items()) q.name = up ? mitsuba_snake_case(q.name) : mitsuba_camel_case(q.name);
    // 0.6 reads a list of n values without wavelengths as its n spectral bins, uniform over
    // 360-830 nm; Mitsuba 3 needs wavelength:value pairs: the bins' centers.
    if (up)
      for (Param& q : p.params.items())
        if (q.type == ParamType::Spectrum && q.spelled_type != "wavelengths" && q.strings.empty() && q.floats.size() > 1) {
          std::vector<float> pairs;
          const size_t n = q.floats.size();
          for (size_t i = 0; i < n; ++i) {
            pairs.push_back(float(360 + 470 * (double(i) + 0.5) / double(n)));
            pairs.push_back(q.floats[i]);
          }
          q.floats = std::move(pairs);
          q.spelled_type = "wavelengths";
          ctx.diags.warning(Group::Approximated, q.loc, q.name,
                            fmt::format("a spectrum of {} values without wavelengths: read as Mitsuba 0.6's {} bins over 360-830 nm",
                                        n, n));
        }
  });
  // Phase functions are not in the plugin walk (they live inside their medium).
  for (auto& m : s.media) {
    if (!m.phase) continue;
    for (Param& q : m.phase->params.items()) q.name = up ? mitsuba_snake_case(q.name) : mitsuba_camel_case(q.name);
    const std::string& t = m.phase->type;
    const bool known = up ? (t == "isotropic" || t == "hg" || t == "rayleigh" || t == "sggx" || t == "blendphase" || t == "tabphase")
                          : (t == "isotropic" || t == "hg" || t == "rayleigh" || t == "microflake" || t == "mixturephase" || t == "kkay");
    if (!known) {
      ctx.diags.warning(Group::Approximated, m.phase->loc, t,
                        fmt::format("{} has no \"{}\" phase function: isotropic scattering is used", dialect_name(target), t));
      m.phase->type = "isotropic";
      m.phase->params = ParamList();
    }
  }
  if (up) Upgrade(s, ctx.diags).run();
  else Downgrade(s, ctx.diags).run();
  s.dialect = target;
}

}  // namespace scenec
