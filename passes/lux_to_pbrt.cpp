#include "passes/lux_to_pbrt.hpp"
#include "passes/v3_mix_amount.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "passes/lux_distant.hpp"
#include "passes/lux_image_v.hpp"
#include "passes/param_reader.hpp"
#include "passes/photometry.hpp"
#include "passes/plugin_edit.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {
// A Lux material's identity across the windows of a streamed conversion and the scan
// before it: its name, or where an anonymous one was written.
std::string glass2_key(const Material& m) {
  return m.named() ? "n " + m.name : fmt::format("@ {} {}", m.loc.file, m.loc.offset);
}

namespace {
// The index a shape's interior volume gives its glass2 material, if any.
std::optional<double> interior_index(const Scene& s, const Shape& sh, DiagnosticEngine* d) {
  if (sh.material == kNone || s.materials[sh.material].type != "glass2" || sh.inside_medium.empty()) return std::nullopt;
  const Medium* v = s.find_medium(sh.inside_medium);
  if (!v) return std::nullopt;
  const Param* f = v->params.find("fresnel");
  if (d && f && f->type == ParamType::Texture)
    d->warning(Group::Approximated, f->loc, "fresnel", "a volume's fresnel texture (dispersion) -> its index is taken as 1.5");
  return f && f->type != ParamType::Texture && !f->floats.empty() ? f->floats[0] : 1.5;
}

template <typename F>
void for_each_shape(const Scene& s, F&& f) {
  for (const Shape& sh : s.shapes) f(sh);
  for (const ObjectDef& od : s.objects)
    for (const Shape& sh : od.shapes) f(sh);
}
}  // namespace

void find_glass2_indices(const Scene& s, Glass2Indices& into) {
  for_each_shape(s, [&](const Shape& sh) {
    const std::optional<double> n = interior_index(s, sh, nullptr);
    if (!n) return;
    // The first shape in the file decides (by place, so that any visiting order agrees).
    auto [it, added] = into.try_emplace(glass2_key(s.materials[sh.material]), Glass2Index{*n, sh.loc});
    if (!added && sh.loc < it->second.at) it->second = {*n, sh.loc};
  });
}

namespace {

using In = ParamReader;

void report_unused(const Plugin& p, DiagnosticEngine& d, std::string_view what) {
  report_unused_params(p, d, what, "pbrt");
}

// The CIE Y of a linear sRGB colour (Rec. 709 primaries, D65): LuxRender's luminance of L.
double luminance(const Param* p) {
  if (p && p->type == ParamType::Blackbody && p->floats.size() == 2) return p->floats[1] * normalized_blackbody_luminance(p->floats[0]);
  if (!p || p->floats.size() < 3) return 1;
  return 0.212671 * p->floats[0] + 0.715160 * p->floats[1] + 0.072169 * p->floats[2];
}

class Converter {
 public:
  Converter(Scene& s, DiagnosticEngine& d, const Glass2Indices* known) : glass2_(known), s_(s), d_(d) {}
  void run();

 private:
  // A light's L given by a texture (LuxRender allows it; pbrt's lights take spectra): a
  // constant texture's value; a blackbody texture as pbrt-v3's blackbody (normalized to a
  // peak of 1) scaled to LuxRender's luminance of it (photometry.hpp: LuxRender renders it
  // in lumens, its peak taken within 380-720 nm); else nothing (white), reported.
  std::optional<Param> light_spectrum(const Param* L, const Plugin& light) {
    if (!L) return std::nullopt;
    if (L->type != ParamType::Texture || L->strings.empty()) return *L;
    const uint32_t t = s_.find_texture(L->strings[0]);
    if (auto bb = blackbody_.find(L->strings[0]); bb != blackbody_.end()) {
      const double T = bb->second;
      const double v3 = normalized_blackbody_luminance(T);
      if (v3 > 0) {
        Param b = ParamList::make_typed(ParamType::Blackbody, L->name, {float(T), float(lux_blackbody_luminance(T) / v3)}, L->loc);
        return b;
      }
    }
    if (t != kNone && s_.textures[t].type == "constant")
      if (const Param* v = s_.textures[t].params.find("value"); v && !v->floats.empty()) {
        Param c = *v;
        if (c.floats.size() == 1) c.floats = {v->floats[0], v->floats[0], v->floats[0]};
        c.type = ParamType::Rgb;
        return c;
      }
    d_.warning(Group::Approximated, L->loc, "L",
               fmt::format("{} \"L\" emits the texture \"{}\": pbrt's lights take a spectrum; white is used", light.type,
                           L->strings[0]));
    return std::nullopt;
  }
  // glass2's index of refraction is its interior volume's "fresnel": per glass2 material,
  // the one its shapes' interiors give (Glass2Indices: found in this scene, or given by a
  // scan of the whole file when it comes in windows).
  const Glass2Indices* glass2_ = nullptr;
  Glass2Indices own_glass2_;
  // The temperatures of the blackbody textures, by name, as read: lights take them.
  std::map<std::string, double> blackbody_;
  // Whether a material or a texture reads texture `name` (else only lights do, if anything).
  bool read_by_materials(const std::string& name) const {
    auto reads = [&](const Plugin& p) {
      for (const Param& q : p.params.items())
        if (q.type == ParamType::Texture && !q.strings.empty() && q.strings[0] == name) return true;
      return false;
    };
    return std::any_of(s_.materials.begin(), s_.materials.end(), reads) || std::any_of(s_.textures.begin(), s_.textures.end(), reads);
  }
  uint32_t current_ = 0;  // the material being converted
  std::vector<uint32_t> mix_amounts_;  // mix materials, whose float amount pbrt-v3 reads as a spectrum
  // A float parameter's value, given as a number or as a constant float texture.
  std::optional<double> constant_number(const Param* p) const {
    if (!p) return std::nullopt;
    if (p->type != ParamType::Texture) return p->floats.empty() ? std::nullopt : std::optional<double>(p->floats[0]);
    if (p->strings.empty()) return std::nullopt;
    const uint32_t t = s_.find_texture(p->strings[0]);
    if (t == kNone || s_.textures[t].type != "constant" || s_.textures[t].cls != Texture::Class::Float) return std::nullopt;
    const Param* v = s_.textures[t].params.find("value");
    return v && v->type == ParamType::Float && !v->floats.empty() ? std::optional<double>(v->floats[0]) : std::nullopt;
  }
  // A parameter that is 0, or names a constant float texture of 0.
  bool is_zero_constant(const Param& p) const {
    return (p.type == ParamType::Float || p.type == ParamType::Texture) && constant_number(&p) == 0.0;
  }
  // A parameter given and not known to be 0 (a texture that is not constant may be anything).
  bool maybe_nonzero(const Param* p) const { return p && constant_number(p).value_or(1) != 0; }
  int halt_spp_ = 0;      // the film's haltspp: LuxRender's sample count (0: none given)
  void report_glass2_conflicts();
  void camera();
  void film();
  void filter();
  void sampler();
  void integrator();
  void texture(Texture& t);
  void material(Material& m);
  void medium(Medium& m);
  void light(Light& l);
  void area_light(AreaLight& a, const Shape& sh);
  void shape(Shape& sh);
  double area(const Shape& sh) const;  // world-space, 0 when not known
  // LuxRender's area light defaults: 100 W at 17 lm/W.
  static constexpr double kPower = 100, kEfficacy = 17;
  // Whether LuxRender renormalizes the light by its shape's area (power and efficacy on).
  static bool renormalized(const AreaLight& a) {
    return a.params.float_or("power", float(kPower)) > 0 && a.params.float_or("efficacy", float(kEfficacy)) > 0;
  }

  Scene& s_;
  DiagnosticEngine& d_;
};

void Converter::camera() {
  if (!s_.render.camera) return;
  Camera& c = *s_.render.camera;
  In in{c.params};
  if (c.type == "realistic") {
    d_.warning(Group::Unsupported, c.loc, "realistic",
               "LuxRender's realistic camera (its lens file format) is not converted: a perspective camera with fov 90");
    c.type = "perspective";
    c.params = ParamList();
    return;
  }
  // The clipping planes: pbrt has none (only an object closer than hither shows a difference).
  in.consume({"hither", "yon", "shutterdistribution"});
  if (in.flag({"autofocus"}).value_or(false))
    d_.warning(Group::Approximated, c.loc, "autofocus", "autofocus: pbrt has none; the focal distance as given is used");
  in.consume({"autofocus"});
  // fov, lensradius, focaldistance, screenwindow, frameaspectratio, shutteropen/close: as pbrt-v3.
  in.consume({"fov", "lensradius", "focaldistance", "screenwindow", "frameaspectratio", "shutteropen", "shutterclose"});
  ParamList out;
  for (const char* n : {"fov", "lensradius", "focaldistance", "screenwindow", "frameaspectratio", "shutteropen", "shutterclose"})
    if (const Param* q = c.params.find(n)) out.add(*q);
  report_unused(c, d_, "camera");
  c.params = std::move(out);
}

// Output control of LuxRender's film: what it writes and when, its tonemapped LDR images;
// the linear image pbrt makes is the same without them.
bool film_output_control(std::string_view n) {
  for (std::string_view prefix : {"write_", "reinhard_", "linear_", "contrast_", "cameraresponse", "ldr_", "tonemap"})
    if (n.rfind(prefix, 0) == 0) return true;
  if (n.size() > 8 && n.substr(n.size() - 8) == "interval") return true;
  for (std::string_view k : {"haltspp", "halttime", "haltthreshold", "premultiplyalpha", "restart_resume_flm", "gamma",
                             "debug", "filterquality", "outlierrejection_k", "convergencestep", "filename", "displayinterval"})
    if (n == k) return true;
  return false;
}

void Converter::film() {
  if (!s_.render.film) s_.render.film = Plugin{"fleximage", {}, {}};
  Plugin& f = *s_.render.film;
  In in{f.params};
  ParamList out;
  // LuxRender's defaults are 800 x 600, pbrt-v3's 640 x 480.
  out.add(ParamList::make_int("xresolution", {int32_t(in.num({"xresolution"}).value_or(800))}, f.loc));
  out.add(ParamList::make_int("yresolution", {int32_t(in.num({"yresolution"}).value_or(600))}, f.loc));
  if (const Param* c = in.get({"cropwindow"})) out.add(*c);
  out.add(ParamList::make_string("filename", {in.str({"filename"}).value_or("luxout") + ".exr"}, f.loc));
  if (auto h = in.num({"haltspp"}); h && *h > 0) halt_spp_ = int(*h);
  if (f.type != "fleximage" && f.type != "multiimage")
    d_.warning(Group::Approximated, f.loc, f.type, fmt::format("film \"{}\" -> image", f.type));
  for (const Param& q : f.params.items())
    if (film_output_control(q.name)) f.params.find(q.name);
  report_unused(f, d_, "film");
  f.type = "image";
  f.params = std::move(out);
}

void Converter::filter() {
  if (!s_.render.filter) {
    s_.render.filter = Plugin{"mitchell", {}, {}};  // LuxRender's default pixel filter
    return;
  }
  Plugin& f = *s_.render.filter;
  In in{f.params};
  // box, gaussian, mitchell, sinc, triangle: pbrt-v3's names and parameters.
  if (f.type == "catmullrom") {  // Catmull-Rom is Mitchell-Netravali with B = 0, C = 1/2
    f.type = "mitchell";
    f.params.set(ParamList::make_float("B", {0}, f.loc));
    f.params.set(ParamList::make_float("C", {0.5f}, f.loc));
  } else if (f.type == "blackmanharris") {
    d_.warning(Group::Approximated, f.loc, f.type, "blackmanharris -> gaussian of the same width");
    f.type = "gaussian";
  }
  in.consume({"xwidth", "ywidth", "alpha", "B", "C", "tau", "supersample"});
  std::erase_if(f.params.items(), [](const Param& q) { return q.name == "supersample"; });  // sampling, same filter
  report_unused(f, d_, "filter");
}

void Converter::sampler() {
  // LuxRender samples until the film's haltspp (total samples per pixel) is reached, or for
  // ever; its sampler's pixelsamples is a count per pass.
  if (!s_.render.sampler) {
    if (halt_spp_ > 0) {
      s_.render.sampler = Plugin{"lowdiscrepancy", {}, {}};
      s_.render.sampler->params.add(ParamList::make_int("pixelsamples", {halt_spp_}));
    }
    return;
  }
  Plugin& p = *s_.render.sampler;
  In in{p.params};
  // The pixel sampler orders pixels; the noise, not the image, changes.
  in.consume({"pixelsampler", "noiseaware", "usecooldown"});
  const int per_pass = int(in.num({"pixelsamples"}).value_or(4));
  if (p.type == "lowdiscrepancy" || p.type == "random") {
    p.params = ParamList();
    p.params.add(ParamList::make_int("pixelsamples", {halt_spp_ > 0 ? halt_spp_ : per_pass}, p.loc));
    return;
  }
  // Progressive samplers run until stopped; pbrt needs a sample count.
  const int spp = halt_spp_ > 0 ? halt_spp_ : 64;
  d_.warning(Group::Approximated, p.loc, p.type,
             halt_spp_ > 0 ? fmt::format("sampler \"{}\" -> sobol with the film's haltspp, {} samples per pixel: the same image, other noise", p.type, spp)
                           : fmt::format("sampler \"{}\" -> sobol with 64 samples per pixel (LuxRender samples until it is stopped)", p.type));
  in.consume({"maxconsecrejects", "largemutationprob", "mutationrange", "initsamples", "chainlength"});
  report_unused(p, d_, "sampler");
  p.type = "sobol";
  p.params = ParamList();
  p.params.add(ParamList::make_int("pixelsamples", {spp}, p.loc));
}

void Converter::integrator() {
  RenderOptions& r = s_.render;
  const bool media = !s_.media.empty();
  if (r.renderer) {  // sampler, hybrid and luxcore render the same image
    In in{r.renderer->params};
    in.consume({"configfile", "opencl.platform.index", "opencl.gpu.use", "opencl.cpu.use"});
    r.renderer.reset();
  }
  if (r.volume_integrator) r.volume_integrator.reset();  // single, multi, emission: pbrt's volpath does all
  if (!r.integrator) r.integrator = Plugin{"path", {}, {}};
  Plugin& p = *r.integrator;
  In in{p.params};
  ParamList out;
  std::string t = p.type;
  // Light selection, shadow rays, Russian roulette: the noise changes, not the image.
  in.consume({"lightstrategy", "strategy", "shadowraycount", "rrstrategy", "rrcontinueprob", "directlightsampling"});
  if (t == "path") {
    out.add(ParamList::make_int("maxdepth", {int32_t(in.num({"maxdepth"}).value_or(16))}, p.loc));
    if (!in.flag({"includeenvironment"}).value_or(true))
      d_.warning(Group::Unsupported, p.loc, "includeenvironment",
                 "includeenvironment false (the environment hidden from the camera): pbrt always shows it");
    in.consume({"includeenvironment"});
  } else if (t == "bidirectional") {
    const int eye = int(in.num({"eyedepth"}).value_or(8)), light = int(in.num({"lightdepth"}).value_or(8));
    out.add(ParamList::make_int("maxdepth", {std::max(eye, light)}, p.loc));
    d_.warning(Group::Approximated, p.loc, "bidirectional",
               fmt::format("bidirectional (eye depth {}, light depth {}) -> bdpt with maxdepth {}", eye, light, std::max(eye, light)));
    t = "bdpt";
  } else if (t == "directlighting") {
    out.add(ParamList::make_int("maxdepth", {int32_t(in.num({"maxdepth"}).value_or(5))}, p.loc));
  } else {
    d_.warning(Group::Approximated, p.loc, t, fmt::format("integrator \"{}\" -> path: the same image, other noise", t));
    out.add(ParamList::make_int("maxdepth", {int32_t(in.num({"maxdepth", "maxeyedepth"}).value_or(16))}, p.loc));
    in.consume_all();  // its settings are its own
    t = "path";
  }
  if (t == "path" && media) t = "volpath";  // pbrt's path ignores media, LuxRender's volume integrator does not
  report_unused(p, d_, "integrator");
  p.type = t;
  p.params = std::move(out);
  if (r.accelerator) {  // the acceleration structure changes no pixel
    const std::string a = r.accelerator->type;
    r.accelerator = Plugin{a == "kdtree" || a == "tabreckdtree" || a == "unsafekdtree" ? "kdtree" : "bvh", {}, r.accelerator->loc};
  }
}

void Converter::texture(Texture& t) {
  In in{t.params};
  if (t.cls == Texture::Class::Fresnel) {
    // An index of refraction for glass2 or metal2: the materials read it (below); pbrt has
    // no such texture.
    return;
  }
  // The mapping parameters (uv, spherical, cylindrical, planar; uscale... v1, v2) are pbrt-v3's.
  in.consume({"mapping", "uscale", "vscale", "udelta", "vdelta", "v1", "v2"});
  if (t.type == "imagemap") {
    // LuxRender raises the looked-up value to `gamma` (default 1: the file's values as they
    // are, textures/imagemap.cpp); 2.2 is the sRGB decode pbrt-v3 applies. pbrt-v3's own
    // default depends on the file's extension (on for .png and .tga), so it is always written.
    const double gamma = in.num({"gamma"}).value_or(1.0);
    t.params.erase("gamma");
    t.params.add(ParamList::make_bool("gamma", std::abs(gamma - 1) >= 1e-6, t.loc));
    t.params.find("gamma");  // written here: not an unused one
    if (std::abs(gamma - 1) >= 1e-6)
      d_.warning(Group::Approximated, t.loc, "gamma",
                 fmt::format("image gamma {} -> the sRGB curve (pbrt-v3 has only it or linear; against 2.2, a code value of "
                             "0.1 decodes 0.0100 instead of 0.0063)", gamma));
    if (auto g = in.num({"gain"})) {
      t.params.erase("gain");
      t.params.add(ParamList::make_float("scale", {float(*g)}, t.loc));
    }
    if (auto ft = in.str({"filtertype"})) {
      t.params.erase("filtertype");
      if (*ft == "mipmap_trilinear") t.params.add(ParamList::make_bool("trilinear", true, t.loc));
      else if (*ft != "mipmap_ewa")
        d_.warning(Group::Approximated, t.loc, "filtertype", fmt::format("filtertype \"{}\" -> EWA (pbrt-v3 has EWA and trilinear)", *ft));
    }
    if (auto w = in.str({"wrap"}); w && *w == "white") {
      d_.warning(Group::Approximated, t.loc, "wrap", "wrap \"white\" -> clamp (pbrt-v3 has repeat, black and clamp)");
      t.params.set(ParamList::make_string("wrap", {"clamp"}, t.loc));
    }
    in.consume({"filename", "wrap", "maxanisotropy", "discardmipmaps"});
    std::erase_if(t.params.items(), [](const Param& q) { return q.name == "discardmipmaps"; });
    if (auto ch = in.str({"channel"}); ch && *ch != "mean" && t.cls == Texture::Class::Float)
      d_.warning(Group::Approximated, t.loc, "channel", fmt::format("channel \"{}\" -> the mean of the channels (pbrt-v3's)", *ch));
    in.consume({"channel"});
    std::erase_if(t.params.items(), [](const Param& q) { return q.name == "channel"; });
    mirror_image_t(t, d_);
  } else if (t.type == "checkerboard") {
    if (t.cls != Texture::Class::Float)
      d_.warning(Group::Invalid, t.loc, "checkerboard", "LuxRender's checkerboard is a float texture; read as pbrt's colour one");
    in.consume({"tex1", "tex2", "dimension"});
    // LuxRender point-samples its checkerboard whatever aamode says (its code ignores it):
    // pbrt-v3's aamode "none" (pbrt-v4 has no such choice; the upgrade reports it).
    if (Param* aa = t.params.find("aamode")) aa->strings = {"none"};
    else if (in.num({"dimension"}).value_or(2) == 2) t.params.add(ParamList::make_string("aamode", {"none"}, t.loc));
    in.consume({"aamode"});
  } else if (t.type == "constant" || t.type == "scale" || t.type == "mix" || t.type == "bilerp" || t.type == "dots" ||
             t.type == "fbm" || t.type == "wrinkled" || t.type == "windy" || t.type == "marble" || t.type == "uv") {
    // pbrt-v1's textures, kept by both renderers with the same parameters.
    in.consume_all();
  } else {
    // A blackbody only lights read: they take its spectrum (light_spectrum); the texture
    // itself is left a constant nothing reads.
    if (t.type != "blackbody" || read_by_materials(t.name))
      d_.warning(Group::Unsupported, t.loc, t.type,
                 fmt::format("texture \"{}\" has no pbrt equivalent: the constant 0.5 is used", t.type));
    t.type = "constant";
    t.params = ParamList();
    t.params.add(t.cls == Texture::Class::Float ? ParamList::make_float("value", {0.5f}, t.loc)
                                                : ParamList::make_typed(ParamType::Rgb, "value", {0.5f, 0.5f, 0.5f}, t.loc));
    return;
  }
  report_unused(t, d_, "texture");
}

void Converter::medium(Medium& m) {
  In in{m.params};
  ParamList out;
  if (m.type == "homogeneous" || m.type == "clear") {
    if (m.type == "clear") {  // absorption only
      if (auto a = renamed(in.get({"absorption"}), "sigma_a")) out.add(*a);
      else out.add(ParamList::make_typed(ParamType::Rgb, "sigma_a", {0, 0, 0}, m.loc));
      out.add(ParamList::make_typed(ParamType::Rgb, "sigma_s", {0, 0, 0}, m.loc));
    } else {
      out.add(renamed(in.get({"sigma_a"}), "sigma_a").value_or(ParamList::make_typed(ParamType::Rgb, "sigma_a", {1, 1, 1}, m.loc)));
      out.add(renamed(in.get({"sigma_s"}), "sigma_s").value_or(ParamList::make_typed(ParamType::Rgb, "sigma_s", {0, 0, 0}, m.loc)));
      if (const Param* g = in.get({"g"}); g && !g->floats.empty()) {
        const float mean = g->floats.size() >= 3 ? (g->floats[0] + g->floats[1] + g->floats[2]) / 3 : g->floats[0];
        if (g->floats.size() >= 3 && (g->floats[0] != g->floats[1] || g->floats[1] != g->floats[2]))
          d_.warning(Group::Approximated, g->loc, "g", "a coloured phase asymmetry g -> its mean (pbrt's g is a float)");
        out.add(ParamList::make_float("g", {mean}, g->loc));
      }
    }
    in.consume({"fresnel"});  // the volume's index of refraction: read by glass2 (below)
    report_unused(m, d_, "volume");
    m.params = std::move(out);
    m.type = "homogeneous";
    return;
  }
  d_.warning(Group::Unsupported, m.loc, m.type, fmt::format("volume \"{}\" has no pbrt equivalent yet: dropped", m.type));
  m.type.clear();
}

// The world-space area of a shape LuxRender renormalizes an area light by; 0 when the shape
// is not one whose area is known here (a PLY file is not read for it).
double Converter::area(const Shape& sh) const {
  const Mat4& m = sh.object_to_world.start;
  const Eigen::Matrix3d a = m.block<3, 3>(0, 0);
  const double det = std::abs(a.determinant());
  const double uniform = std::cbrt(det);  // the scale of a similarity transform
  constexpr double kPi = std::numbers::pi;
  const ParamList& p = sh.params;
  if (sh.type == "sphere") {
    const double r = p.float_or("radius", 1);
    return 4 * kPi * r * r * uniform * uniform;
  }
  if (sh.type == "disk") {
    const double r = p.float_or("radius", 1), ri = p.float_or("innerradius", 0);
    return kPi * (r * r - ri * ri) * p.float_or("phimax", 360) / 360 * uniform * uniform;
  }
  if (sh.type == "cylinder") {
    const double r = p.float_or("radius", 1);
    return 2 * kPi * r * (p.float_or("zmax", 1) - p.float_or("zmin", -1)) * p.float_or("phimax", 360) / 360 * uniform * uniform;
  }
  if (sh.type == "trianglemesh" || sh.type == "mesh") {
    const Param* P = p.find("P");
    const Param* idx = p.find("indices") ? p.find("indices") : p.find("triindices");
    if (!P || !idx) return 0;
    double sum = 0;
    auto v = [&](int32_t i) {
      return Vec3((m * Eigen::Vector4d(P->floats[3 * size_t(i)], P->floats[3 * size_t(i) + 1], P->floats[3 * size_t(i) + 2], 1)).head<3>());
    };
    for (size_t t = 0; t + 2 < idx->ints.size(); t += 3) {
      const int32_t i0 = idx->ints[t], i1 = idx->ints[t + 1], i2 = idx->ints[t + 2];
      if (std::max({i0, i1, i2}) * size_t(3) + 2 >= P->floats.size() || std::min({i0, i1, i2}) < 0) return 0;
      sum += (v(i1) - v(i0)).cross(v(i2) - v(i0)).norm() / 2;
    }
    return sum;
  }
  return 0;
}

void Converter::shape(Shape& sh) {
  In in{sh.params};
  in.consume({"name"});  // LuxRender's object name, for its GUI
  std::erase_if(sh.params.items(), [](const Param& q) { return q.name == "name"; });
  if (sh.portal) {
    // A portal only guides LuxRender's sampling of the environment through an opening; it is
    // not a surface.
    d_.note(Group::Unsupported, sh.loc, "PortalShape", "PortalShape: pbrt has no portals (they only guide sampling): dropped");
    sh.type.clear();
    return;
  }
  if (sh.type == "mesh" || sh.type == "trianglemesh" || sh.type == "waldtrianglemesh" || sh.type == "barytrianglemesh") {
    // Triangles and quads (split along 0-2) as pbrt's indices.
    std::vector<int32_t> idx;
    for (const char* n : {"indices", "triindices"})
      if (const Param* q = in.get({n})) idx.insert(idx.end(), q->ints.begin(), q->ints.end());
    if (const Param* q = in.get({"quadindices"}))
      for (size_t i = 0; i + 3 < q->ints.size(); i += 4)
        idx.insert(idx.end(), {q->ints[i], q->ints[i + 1], q->ints[i + 2], q->ints[i], q->ints[i + 2], q->ints[i + 3]});
    ParamList out;
    out.add(ParamList::make_int("indices", std::move(idx), sh.loc));
    for (const char* n : {"P", "N", "uv", "st"})
      if (const Param* q = in.get({n})) {
        Param c = *q;
        if (c.name == "st") c.name = "uv";
        out.add(std::move(c));
      }
    // The triangle and acceleration variants change no pixel.
    in.consume({"tritype", "quadtype", "acceltype", "generatetangents", "indices", "triindices", "quadindices"});
    if (in.num({"nsubdivlevels"}).value_or(0) > 0) {
      d_.warning(Group::Approximated, sh.loc, "nsubdivlevels",
                 "a subdivided LuxRender mesh -> pbrt's loopsubdiv (its scheme and boundary rules may differ)");
      out.add(ParamList::make_int("levels", {int32_t(*in.num({"nsubdivlevels"}))}, sh.loc));
      sh.type = "loopsubdiv";
    } else {
      sh.type = "trianglemesh";
    }
    in.consume({"subdivscheme", "nsubdivlevels", "dmnormalsmooth", "dmnormalsplit", "dmsharpboundary"});
    if (in.get({"displacementmap"}))
      d_.warning(Group::Unsupported, sh.loc, "displacementmap", "mesh displacement is not converted: dropped");
    in.consume({"displacementmap", "dmscale", "dmoffset"});
    report_unused(sh, d_, "shape");
    sh.params = std::move(out);
    return;
  }
  if (sh.type == "plymesh") {
    in.consume({"filename", "smooth"});
    if (in.flag({"smooth"}).value_or(false))
      d_.warning(Group::Approximated, sh.loc, "smooth", "smooth: LuxRender computes vertex normals, pbrt uses the file's");
    std::erase_if(sh.params.items(), [](const Param& q) { return q.name == "smooth"; });
    in.consume({"subdivscheme", "nsubdivlevels", "dmnormalsmooth", "dmnormalsplit", "dmsharpboundary", "generatetangents"});
    report_unused(sh, d_, "shape");
    return;
  }
  if (sh.type == "loopsubdiv") {
    // LuxRender subdivides nsubdivlevels times (nlevels its old name), 0 unless told; pbrt's
    // "levels" defaults to 3, and pbrt moves even an unsubdivided mesh to the limit surface:
    // 0 levels is the mesh as it is.
    const int levels = int(in.num({"nsubdivlevels", "nlevels"}).value_or(0));
    sh.params.erase("nsubdivlevels");
    sh.params.erase("nlevels");
    if (Param* t = sh.params.find("triindices"); t && !sh.params.find("indices")) t->name = "indices";
    if (levels > 0) {
      sh.params.add(ParamList::make_int("levels", {levels}, sh.loc));
    } else {
      sh.type = "trianglemesh";
      if (Param* uv = sh.params.find("uv"); uv && uv->type == ParamType::Float) uv->type = ParamType::Point2;
    }
    in.consume_all();
    return;
  }
  if (sh.type == "sphere" || sh.type == "disk" || sh.type == "cylinder" || sh.type == "cone" || sh.type == "paraboloid" ||
      sh.type == "hyperboloid" || sh.type == "nurbs" || sh.type == "heightfield") {
    in.consume_all();  // pbrt-v1's shapes, the same in pbrt-v3
    return;
  }
  d_.warning(Group::Unsupported, sh.loc, sh.type, fmt::format("shape \"{}\" has no pbrt equivalent: dropped", sh.type));
  sh.type.clear();
}

// LuxRender's metal presets as pbrt-v3 RGB eta and k: its own SOPRA tables (metal.cpp)
// sampled at 650, 550 and 450 nm. Copper is pbrt-v3's default metal (the same table).
struct MetalPreset {
  const char* name;
  float eta[3], k[3];
};
constexpr MetalPreset kMetals[] = {
    {"aluminium", {1.475f, 0.959f, 0.618f}, {7.79f, 6.69f, 5.47f}},
    {"silver", {0.139f, 0.125f, 0.152f}, {4.13f, 3.34f, 2.47f}},
    {"gold", {0.168f, 0.350f, 1.508f}, {3.14f, 2.71f, 1.88f}},
    {"amorphous carbon", {2.43f, 2.357f, 2.185f}, {0.728f, 0.834f, 0.888f}},
};

void Converter::material(Material& m) {
  SubjectScope about(Subject::Material);  // --materials=exact
  In in{m.params};
  ParamList out;
  std::string t = m.type;
  // Compositing flags only change LuxRender's render passes, except hiding the material.
  for (const Param& q : m.params.items())
    if (q.name.rfind("compo_", 0) == 0) m.params.find(q.name);
  if (in.flag({"compo_visible_material"}) == false)
    d_.warning(Group::Unsupported, m.loc, "compo_visible_material", "a material hidden from the camera: pbrt shows it");
  // The bump map is pbrt-v3's; the distance LuxRender differentiates it over is its own.
  // A bump map of the constant 0 displaces nothing; LuxBlend writes one for every material,
  // and pbrt-v3's bump mapping of a flat 0 can stop it ("Check failed: Ld.y() >= 0"): dropped.
  if (auto b = renamed(in.get({"bumpmap"}), "bumpmap"); b && !is_zero_constant(*b)) out.add(*b);
  in.consume({"bumpmapsampledistance"});
  // LuxRender's roughness is the GGX alpha itself (SchlickDistribution: D with alpha^2 = u v).
  auto roughness = [&](double def) {
    const Param* u = in.get({"uroughness"});
    const Param* v = in.get({"vroughness"});
    for (auto [q, name] : {std::pair{u, "uroughness"}, std::pair{v, "vroughness"}})
      out.add(renamed(q, name).value_or(ParamList::make_float(name, {float(def)}, m.loc)));
    out.add(ParamList::make_bool("remaproughness", false, m.loc));
  };
  auto keep = [&](const char* from, const char* to, std::initializer_list<float> def) {
    if (auto q = renamed(in.get({from}), to)) out.add(*q);
    else if (def.size() == 1) out.add(ParamList::make_float(to, def, m.loc));
    else out.add(ParamList::make_typed(ParamType::Rgb, to, def, m.loc));
  };
  if (t == "matte") {
    keep("Kd", "Kd", {0.9f, 0.9f, 0.9f});  // LuxRender's default, pbrt-v3's is 0.5
    if (auto q = renamed(in.get({"sigma"}), "sigma")) out.add(*q);  // Oren-Nayar, degrees, in both
  } else if (t == "glossy" || t == "glossy_lossy" || t == "substrate" || t == "plastic") {
    keep("Kd", "Kd", {1, 1, 1});
    // Ks is the reflectance at normal incidence; an index replaces it by ((n - 1) / (n + 1))^2.
    if (auto n = in.num({"index"}); n && *n > 0) {
      const float r0 = float(std::pow((*n - 1) / (*n + 1), 2));
      out.add(ParamList::make_typed(ParamType::Rgb, "Ks", {r0, r0, r0}, m.loc));
      in.consume({"Ks"});
    } else {
      keep("Ks", "Ks", {1, 1, 1});
    }
    roughness(0.1);
    if (in.num({"d"}).value_or(0) > 0)
      d_.warning(Group::Unsupported, m.loc, "d", "the coating's absorption (Ka over depth d) has no pbrt-v3 substrate form: dropped");
    in.consume({"Ka", "d", "multibounce", "separable", "sigma"});
    d_.warning(Group::Approximated, m.loc, t,
               "glossy -> substrate: both a microfacet coat over a diffuse base with Schlick's Fresnel; LuxRender "
               "shadows with Schlick's G and pbrt-v3 with Smith's, and weighs the base differently");
    t = "substrate";
  } else if (t == "glass" || t == "glass2" || t == "roughglass") {
    keep("Kr", "Kr", {1, 1, 1});
    keep("Kt", "Kt", {1, 1, 1});
    // LuxRender's index, cauchyb and film take float textures: constant ones are their value.
    const Param* ip = in.get({"index"});
    double index = constant_number(ip).value_or(1.5);
    if (ip && !constant_number(ip) && t != "glass2")
      d_.warning(Group::Approximated, ip->loc, "index", "an index of refraction from a texture that is not constant -> 1.5");
    if (t == "glass2") {
      auto it = glass2_->find(glass2_key(m));
      index = it != glass2_->end() ? it->second.index : 1.5;
      if (it == glass2_->end())
        d_.warning(Group::Approximated, m.loc, "glass2",
                   "glass2 takes its index from its shapes' interior volume, and none gives one: 1.5");
    }
    out.add(ParamList::make_float("index", {float(index)}, m.loc));
    if (t == "roughglass") roughness(0.001);
    if (maybe_nonzero(in.get({"cauchyb"})) || in.flag({"dispersion"}).value_or(false))
      d_.warning(Group::Approximated, m.loc, "cauchyb", "dispersion (cauchyb) -> a constant index (pbrt-v3's glass has none)");
    if (in.flag({"architectural"}).value_or(false))
      d_.warning(Group::Approximated, m.loc, "architectural",
                 "architectural (thin) glass -> refracting glass (pbrt-v3 has no thin dielectric; pbrt-v4's thindielectric is one)");
    if (maybe_nonzero(in.get({"film"}))) d_.warning(Group::Unsupported, m.loc, "film", "thin-film interference: dropped");
    in.consume({"cauchyb", "dispersion", "architectural", "film", "filmindex", "index"});
    t = "glass";
  } else if (t == "metal") {
    std::string name = in.str({"name", "filename"}).value_or("aluminium");
    roughness(0.1);
    if (name != "copper") {
      const MetalPreset* p = nullptr;
      for (const MetalPreset& x : kMetals)
        if (name == x.name) p = &x;
      if (!p) {
        d_.warning(Group::Approximated, m.loc, name,
                   fmt::format("metal \"{}\" (a data file) is not read: aluminium, as LuxRender does for unknown names", name));
        p = &kMetals[0];
      }
      out.add(ParamList::make_typed(ParamType::Rgb, "eta", {p->eta[0], p->eta[1], p->eta[2]}, m.loc));
      out.add(ParamList::make_typed(ParamType::Rgb, "k", {p->k[0], p->k[1], p->k[2]}, m.loc));
      d_.note(Group::Approximated, m.loc, "metal", fmt::format("metal \"{}\": its spectral eta and k at 650, 550, 450 nm", p->name));
    }
    in.consume({"name", "filename", "filename_data"});
  } else if (t == "mirror") {
    keep("Kr", "Kr", {1, 1, 1});
    if (maybe_nonzero(in.get({"film"}))) d_.warning(Group::Unsupported, m.loc, "film", "thin-film interference: dropped");
    in.consume({"film", "filmindex"});
  } else if (t == "mix") {
    // LuxRender weighs namedmaterial2 by amount, pbrt-v3 namedmaterial1: swap them.
    if (auto a = in.str({"namedmaterial1"})) out.add(ParamList::make_string("namedmaterial2", {*a}, m.loc));
    if (auto b = in.str({"namedmaterial2"})) out.add(ParamList::make_string("namedmaterial1", {*b}, m.loc));
    keep("amount", "amount", {0.5f, 0.5f, 0.5f});  // pbrt-v3 reads a spectrum (or a texture)
    if (Param* a = out.find("amount"); a && a->type == ParamType::Float && a->floats.size() == 1) {
      a->type = ParamType::Rgb;
      a->floats = {a->floats[0], a->floats[0], a->floats[0]};
    }
    mix_amounts_.push_back(current_);
  } else if (t == "null") {
    t = "none";  // pbrt-v3's "no surface": only bounds media
  } else if (t == "metal2") {
    // metal2's fresnel: a preset metal, or a colour of normal-incidence reflectance R, which
    // eta 1 and k = 2 sqrt(R / (1 - R)) reproduce (((n-1)^2 + k^2) / ((n+1)^2 + k^2) = R).
    roughness(0.1);
    const Param* f = in.get({"fresnel"});
    const uint32_t ti = f && f->type == ParamType::Texture && !f->strings.empty() ? s_.find_texture(f->strings[0]) : kNone;
    const Texture* tex = ti == kNone ? nullptr : &s_.textures[ti];
    const MetalPreset* preset = nullptr;
    if (tex && (tex->type == "preset" || tex->type == "fresnelname"))
      for (const MetalPreset& x : kMetals)
        if (tex->params.get_string("name") == x.name) preset = &x;
    if (preset) {
      out.add(ParamList::make_typed(ParamType::Rgb, "eta", {preset->eta[0], preset->eta[1], preset->eta[2]}, m.loc));
      out.add(ParamList::make_typed(ParamType::Rgb, "k", {preset->k[0], preset->k[1], preset->k[2]}, m.loc));
    } else if (const Param* kr = tex && tex->type == "fresnelcolor" ? tex->params.find("Kr") : nullptr;
               kr && kr->floats.size() == 3) {
      std::vector<float> k(3);
      for (size_t i = 0; i < 3; ++i) {
        const double r = std::clamp(double(kr->floats[i]), 0.0, 0.999);
        k[i] = float(2 * std::sqrt(r / (1 - r)));
      }
      out.add(ParamList::make_typed(ParamType::Rgb, "eta", {1, 1, 1}, m.loc));
      out.add(ParamList::make_typed(ParamType::Rgb, "k", k, m.loc));
      d_.warning(Group::Approximated, m.loc, "fresnel", "metal2 by a fresnel colour -> eta 1 and the k of the same normal-incidence reflectance");
    } else {
      d_.warning(Group::Approximated, m.loc, "fresnel", "metal2's fresnel is not a preset or a colour here: pbrt-v3's copper");
    }
    in.consume({"fresnel"});
    t = "metal";
  } else if (t == "shinymetal" || t == "carpaint" || t == "glossycoating") {
    // Metals given by their look: the nearest pbrt-v3 metal or substrate.
    if (t == "shinymetal") {
      keep("Kr", "Kr", {1, 1, 1});
      roughness(0.1);
      d_.warning(Group::Approximated, m.loc, t, "shinymetal -> a mirror tinted by Kr (its glossy Ks layer is dropped)");
      in.consume({"Ks", "film", "filmindex"});
      t = "mirror";
      std::erase_if(out.items(), [](const Param& q) { return q.name == "uroughness" || q.name == "vroughness" || q.name == "remaproughness"; });
    } else {
      d_.warning(Group::Approximated, m.loc, t, fmt::format("{} -> pbrt-v3 metal (copper's eta and k; its own look is not modelled)", t));
      roughness(0.1);
      in.consume_all();
      t = "metal";
    }
  } else if (t == "mattetranslucent" || t == "glossytranslucent") {
    keep("Kr", "reflect", {1, 1, 1});
    keep("Kt", "transmit", {1, 1, 1});
    out.add(ParamList::make_typed(ParamType::Rgb, "Kd", {1, 1, 1}, m.loc));
    out.add(ParamList::make_typed(ParamType::Rgb, "Ks", {0, 0, 0}, m.loc));
    d_.warning(Group::Approximated, m.loc, t, fmt::format("{} -> translucent (diffuse reflection Kr and transmission Kt)", t));
    in.consume_all();
    t = "translucent";
  } else if (t == "velvet" || t == "cloth" || t == "scatter") {
    // Fabrics and volume-like scattering with no pbrt-v3 counterpart: a diffuse surface of
    // their colour (cloth: the mean of warp and weft).
    if (t == "cloth") {
      const Param* warp = in.get({"warp_Kd"});
      const Param* weft = in.get({"weft_Kd"});
      if (warp && weft && warp->type == ParamType::Rgb && weft->type == ParamType::Rgb && warp->floats.size() == 3 &&
          weft->floats.size() == 3)
        out.add(ParamList::make_typed(ParamType::Rgb, "Kd",
                                      {(warp->floats[0] + weft->floats[0]) / 2, (warp->floats[1] + weft->floats[1]) / 2,
                                       (warp->floats[2] + weft->floats[2]) / 2},
                                      m.loc));
      else
        out.add(ParamList::make_typed(ParamType::Rgb, "Kd", {0.5f, 0.5f, 0.5f}, m.loc));
    } else {
      keep("Kd", "Kd", t == "velvet" ? std::initializer_list<float>{0.3f, 0.3f, 0.3f} : std::initializer_list<float>{0.9f, 0.9f, 0.9f});
    }
    d_.warning(Group::Approximated, m.loc, t,
               fmt::format("{} -> matte of its colour (pbrt-v3 has no {} model)", t, t == "scatter" ? "surface-scattering" : "fabric"));
    in.consume_all();
    t = "matte";
  } else if (t == "doubleside" || t == "layered") {
    const char* first = t == "doubleside" ? "frontnamedmaterial" : "namedmaterial1";
    auto name = in.str({first});
    d_.warning(Group::Approximated, m.loc, t, fmt::format("{} -> its first material only", t));
    in.consume_all();
    if (name) {
      // A named alias of that material: the shapes keep referring to this name.
      const uint32_t i = s_.find_material(*name);
      if (i != kNone) {
        Material copy = s_.materials[i];
        copy.name = m.name;
        copy.loc = m.loc;
        m = std::move(copy);
        return;
      }
    }
    t = "matte";
  } else {
    d_.warning(Group::Unsupported, m.loc, t, fmt::format("material \"{}\" has no pbrt equivalent yet: matte 0.5", t));
    in.consume_all();
    t = "matte";
  }
  report_unused(m, d_, "material");
  m.type = t;
  m.params = std::move(out);
}

void Converter::light(Light& l) {
  In in{l.params};
  ParamList out;
  std::string t = l.type;
  const std::optional<Param> Lv = light_spectrum(in.get({"L"}), l);
  const Param* L = Lv ? &*Lv : nullptr;
  double gain = in.num({"gain"}).value_or(1);
  in.consume({"importance", "nsamples"});  // sampling effort: the noise, not the image
  // power (W) and efficacy (lm/W) renormalize a point or spot light when both are given
  // (defaults 0: off): gain *= power * efficacy / (solid angle * Y(L)).
  auto renormalize = [&](double solid_angle) {
    const double power = in.num({"power"}).value_or(0), efficacy = in.num({"efficacy"}).value_or(0);
    if (power > 0 && efficacy > 0 && solid_angle > 0) gain *= power * efficacy / (solid_angle * luminance(L));
  };
  auto intensity = [&](const char* name) {
    out.add(renamed(L, name).value_or(ParamList::make_typed(ParamType::Rgb, name, {1, 1, 1}, l.loc)));
  };
  constexpr double kPi = std::numbers::pi;
  if (t == "point") {
    renormalize(4 * kPi);
    intensity("I");  // LuxRender's point L is pbrt's I (DESIGN.md §3)
    if (auto f = renamed(in.get({"from"}), "from")) out.add(*f);
    if (in.get({"mapname"}) || in.get({"iesname"}))
      d_.warning(Group::Unsupported, l.loc, "mapname", "a point light's goniometric map is not converted: dropped");
    in.consume({"mapname", "iesname", "flipz"});
  } else if (t == "spot") {
    const double cone = in.num({"coneangle"}).value_or(30), delta = in.num({"conedeltaangle"}).value_or(5);
    constexpr double kDeg = kPi / 180;
    renormalize(2 * kPi * (1 - 0.5 * (std::cos((cone - delta) * kDeg) + std::cos(cone * kDeg))));
    intensity("I");
    for (const char* n : {"from", "to"})
      if (auto q = renamed(in.get({n}), n)) out.add(*q);
    out.add(ParamList::make_float("coneangle", {float(cone)}, l.loc));
    out.add(ParamList::make_float("conedeltaangle", {float(delta)}, l.loc));
  } else if (t == "distant") {
    // LuxRender's irradiance is L gain over its cone (lux_distant.hpp).
    const double theta = in.num({"theta"}).value_or(0);
    gain /= lux_distant_cone(theta);
    if (theta > 0)
      d_.warning(Group::Approximated, l.loc, "theta",
                 fmt::format("a distant light of {:g} degrees: pbrt's is a single direction (the same irradiance, sharper shadows)", theta));
    in.consume({"theta"});
    intensity("L");
    for (const char* n : {"from", "to"})
      if (auto q = renamed(in.get({n}), n)) out.add(*q);
  } else if (t == "infinite" || t == "infinitesample") {
    intensity("L");
    if (auto m = renamed(in.get({"mapname"}), "mapname")) out.add(*m);
    // The mapping and gamma say how LuxRender reads the image (Light::env_mapping and
    // env_gamma, marked before this pass): the asset plan converts it or reports it.
    in.consume({"mapping", "gamma"});
    t = "infinite";
  } else if (t == "sun" || t == "sunsky" || t == "sunsky2" || t == "sky" || t == "sky2") {
    // The sun as a distant light along sundir (in the light's space); its radiance from the
    // sky model is not computed. The sky needs an environment map rendered from its model.
    if (t != "sky" && t != "sky2") {
      const Param* dir = in.get({"sundir"});
      std::vector<float> d = dir && dir->floats.size() == 3 ? dir->floats : std::vector<float>{0, 0, 1};
      out.add(ParamList::make_typed(ParamType::Point3, "from", d, l.loc));
      out.add(ParamList::make_typed(ParamType::Point3, "to", {0, 0, 0}, l.loc));
      out.add(ParamList::make_typed(ParamType::Rgb, "L", {1, 1, 1}, l.loc));
      d_.warning(Group::Approximated, l.loc, "sun",
                 "the sun -> a distant light with L = gain along sundir: its colour and radiance from the sky model are not computed");
    }
    if (t != "sun")
      d_.warning(Group::Unsupported, l.loc, "sky", "the sky needs an environment map rendered from its model: dropped");
    in.consume({"sundir", "turbidity", "relsize", "horizonbrightness", "horizonsize", "sunhalobrightness", "sunhalosize",
                "backscattering", "aconst", "bconst", "cconst", "dconst", "econst"});
    if (t == "sky" || t == "sky2") {
      l.type.clear();
      return;
    }
    t = "distant";
  } else if (t == "goniometric" || t == "projection") {
    intensity("I");
    for (const char* n : {"mapname", "fov"})
      if (auto q = renamed(in.get({n}), n)) out.add(*q);
    if (t == "goniometric") renormalize(4 * kPi);
  } else {
    d_.warning(Group::Unsupported, l.loc, t, fmt::format("light \"{}\" has no pbrt equivalent: dropped", t));
    l.type.clear();
    return;
  }
  in.consume({"power", "efficacy"});
  if (gain != 1) out.add(ParamList::make_typed(ParamType::Rgb, "scale", {float(gain), float(gain), float(gain)}, l.loc));
  if (!l.group.empty()) d_.note(Group::Unsupported, l.loc, "LightGroup", "pbrt has no light groups: the light is kept, its group is not");
  report_unused(l, d_, "light");
  l.type = t;
  l.params = std::move(out);
}

// LuxRender's area light: L times gain, renormalized to power (W) times efficacy (lm/W)
// over the shape's area when both are given, by default 100 W at 17 lm/W (DESIGN.md §3):
// gain *= power * efficacy / (area * pi * Y(L)). "float power" [0] keeps L as it is.
void Converter::area_light(AreaLight& a, const Shape& sh) {
  In in{a.params};
  ParamList out;
  const std::optional<Param> Lv = light_spectrum(in.get({"L"}), a);
  const Param* L = Lv ? &*Lv : nullptr;
  double gain = in.num({"gain"}).value_or(1);
  const double power = in.num({"power"}).value_or(kPower), efficacy = in.num({"efficacy"}).value_or(kEfficacy);
  if (power > 0 && efficacy > 0) {
    const double A = area(sh);
    if (A > 0) gain *= power * efficacy / (A * std::numbers::pi * luminance(L));
    else
      d_.warning(Group::Approximated, a.loc, "power",
                 fmt::format("the area light is renormalized to {} W x {} lm/W over its shape's area, which is not known here "
                             "(a {} shape): L x gain is used",
                             power, efficacy, sh.type));
  }
  in.consume({"power", "efficacy", "importance", "nsamples"});
  if (in.get({"mapname"}) || in.get({"iesname"}))
    d_.warning(Group::Unsupported, a.loc, "mapname", "an area light's goniometric map is not converted: dropped");
  in.consume({"mapname", "iesname", "flipz"});
  out.add(renamed(L, "L").value_or(ParamList::make_typed(ParamType::Rgb, "L", {1, 1, 1}, a.loc)));
  if (gain != 1) out.add(ParamList::make_typed(ParamType::Rgb, "scale", {float(gain), float(gain), float(gain)}, a.loc));
  if (!a.group.empty()) d_.note(Group::Unsupported, a.loc, "LightGroup", "pbrt has no light groups: the light is kept, its group is not");
  report_unused(a, d_, "area light");
  a.type = "diffuse";
  a.params = std::move(out);
}

// LuxRender's checkerboard is float only: a coloured checker is a colour mix driven by it
// (DESIGN.md §3). pbrt's checkerboard takes colours: the pair becomes one, with each cell's
// colour the mix at that cell's value; the float checker stays for whatever else uses it.
void colour_checkers(Scene& s) {
  for (Texture& t : s.textures) {
    if (t.type != "mix" || t.cls != Texture::Class::Spectrum) continue;
    const Param* amount = t.params.find("amount");
    const Param* a = t.params.find("tex1");
    const Param* b = t.params.find("tex2");
    if (!amount || amount->type != ParamType::Texture || amount->strings.empty() || !a || !b || a->type != ParamType::Rgb ||
        b->type != ParamType::Rgb || a->floats.size() != 3 || b->floats.size() != 3)
      continue;
    const uint32_t ci = s.find_texture(amount->strings[0]);
    if (ci == kNone || s.textures[ci].type != "checkerboard") continue;
    const Texture& checker = s.textures[ci];
    const float c1 = checker.params.float_or("tex1", 1), c2 = checker.params.float_or("tex2", 0);
    if (checker.params.find("tex1") && checker.params.find("tex1")->type == ParamType::Texture) continue;
    if (checker.params.find("tex2") && checker.params.find("tex2")->type == ParamType::Texture) continue;
    auto lerp = [&](float c) {
      return std::vector<float>{a->floats[0] + c * (b->floats[0] - a->floats[0]), a->floats[1] + c * (b->floats[1] - a->floats[1]),
                                a->floats[2] + c * (b->floats[2] - a->floats[2])};
    };
    Texture colour;
    colour.type = "checkerboard";
    colour.cls = Texture::Class::Spectrum;
    colour.name = t.name;
    colour.loc = t.loc;
    colour.object_to_world = checker.object_to_world;
    colour.params.add(ParamList::make_typed(ParamType::Rgb, "tex1", lerp(c1), t.loc));
    colour.params.add(ParamList::make_typed(ParamType::Rgb, "tex2", lerp(c2), t.loc));
    for (const Param& q : checker.params.items())
      if (q.name != "tex1" && q.name != "tex2") colour.params.add(q);
    t = std::move(colour);
  }
}

// pbrt's glass has one index: a shape whose interior gives another is told so.
void Converter::report_glass2_conflicts() {
  for_each_shape(s_, [&](const Shape& sh) {
    const std::optional<double> n = interior_index(s_, sh, &d_);
    if (!n) return;
    const Material& m = s_.materials[sh.material];
    auto it = glass2_->find(glass2_key(m));
    if (it != glass2_->end() && std::abs(it->second.index - *n) > 1e-6)
      d_.warning(Group::Approximated, sh.loc, "glass2",
                 fmt::format("glass2 \"{}\" sits in volumes of index {} and {}: pbrt's glass has one, {} is used", m.name,
                             it->second.index, *n, it->second.index));
  });
}

void Converter::run() {
  if (!glass2_) {
    find_glass2_indices(s_, own_glass2_);
    glass2_ = &own_glass2_;
  }
  report_glass2_conflicts();
  film();
  camera();
  filter();
  sampler();
  integrator();
  for (const Texture& t : s_.textures)
    if (t.type == "blackbody") blackbody_[t.name] = t.params.float_or("temperature", 6500);
  for (Texture& t : s_.textures) texture(t);
  colour_checkers(s_);
  for (current_ = 0; current_ < s_.materials.size(); ++current_) material(s_.materials[current_]);
  for (uint32_t m : mix_amounts_) spectrum_mix_amount(s_, m);
  for (Medium& m : s_.media) medium(m);
  forget_dropped_media(s_);
  for (Light& l : s_.lights) light(l);
  // LuxRender renormalizes an area light by the area of each shape it is on (one light per
  // primitive, AreaLight::CreateAreaLight): a light on shapes of other areas is one pbrt
  // area light per area. (Streamed, a window's shapes find the same light for the same area.)
  const size_t lights = s_.area_lights.size();
  std::vector<std::optional<AreaLight>> as_read(lights);
  std::map<std::pair<uint32_t, double>, uint32_t> per_area;  // (light as read, shape area) -> converted light
  auto shapes = [&](auto& v) {
    for (Shape& sh : v) {
      shape(sh);
      if (sh.area_light == kNone || sh.area_light >= lights) continue;
      const uint32_t i = sh.area_light;
      const double key = renormalized(as_read[i] ? *as_read[i] : s_.area_lights[i]) ? area(sh) : 0.0;
      if (!as_read[i]) {
        as_read[i] = s_.area_lights[i];
        area_light(s_.area_lights[i], sh);
        per_area.emplace(std::pair{i, key}, i);
        continue;
      }
      auto [it, added] = per_area.emplace(std::pair{i, key}, uint32_t(s_.area_lights.size()));
      if (added) {
        AreaLight c = *as_read[i];
        c.carried = false;
        area_light(c, sh);
        s_.area_lights.push_back(std::move(c));
      }
      sh.area_light = it->second;
    }
  };
  shapes(s_.shapes);
  for (ObjectDef& od : s_.objects) shapes(od.shapes);
  // Streamed: a light the graphics state carried into this window that no shape here is
  // on; it is never printed, and converting it needs a shape. Emptied, so that no pass
  // reports LuxRender parameters on it.
  for (uint32_t i = 0; i < lights; ++i)
    if (!as_read[i] && s_.area_lights[i].carried) s_.area_lights[i].params = ParamList();
  s_.drop_untyped_shapes();
  // Fresnel textures, dropped lights and volumes: out of the declaration order.
  std::erase_if(s_.order, [&](const EntityRef& e) {
    return (e.kind == EntityRef::Kind::Texture && s_.textures[e.index].cls == Texture::Class::Fresnel) ||
           (e.kind == EntityRef::Kind::Light && s_.lights[e.index].type.empty()) ||
           (e.kind == EntityRef::Kind::Medium && s_.media[e.index].type.empty());
  });
  for (Texture& t : s_.textures)
    if (t.cls == Texture::Class::Fresnel) t.cls = Texture::Class::Spectrum, t.type.clear();
  s_.render.volume_integrator.reset();
  s_.render.renderer.reset();
  for (Light& l : s_.lights) l.group.clear();
  for (AreaLight& a : s_.area_lights) a.group.clear();
  s_.dialect = Dialect::PbrtV3;
}

}  // namespace

void lux_to_pbrt(PassContext& ctx, const Glass2Indices* known) { Converter(ctx.scene, ctx.diags, known).run(); }

}  // namespace scenec
