#include "passes/pbrt_to_lux.hpp"
#include "passes/gray_spectrum_textures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "ir/image.hpp"
#include "passes/lux_distant.hpp"
#include "passes/lux_image_v.hpp"
#include "passes/param_reader.hpp"
#include "passes/photometry.hpp"
#include "passes/plugin_edit.hpp"
#include "passes/plugin_walk.hpp"
#include "passes/tessellate.hpp"

namespace scenec {
namespace {

using In = ParamReader;

void report_unused(const Plugin& p, DiagnosticEngine& d, std::string_view what) {
  report_unused_params(p, d, what, "LuxRender");
}

// pbrt-v3's scale is a spectrum, LuxRender's gain a float: a grey scale is the gain, a
// coloured one goes into the colour it scales.
struct Scale {
  float gain = 1;
  std::array<float, 3> tint{1, 1, 1};
  bool coloured = false;
};
Scale scale_of(const Param* s) {
  Scale r;
  if (!s || s->floats.empty()) return r;
  if (s->floats.size() >= 3 && !(s->floats[0] == s->floats[1] && s->floats[1] == s->floats[2])) {
    r.coloured = true;
    r.tint = {s->floats[0], s->floats[1], s->floats[2]};
  } else {
    r.gain = s->floats[0];
  }
  return r;
}

// The smallest microfacet roughness given to LuxRender (its lobes degenerate at 0).
constexpr double kLuxMinRoughness = 1e-3;

class Converter {
 public:
  Converter(Scene& s, DiagnosticEngine& d) : s_(s), d_(d) {}
  void run();

 private:
  void options();
  void texture(Texture& t);
  void material(Material& m);
  void medium(Medium& m);
  void light(Light& l);
  void area_light(AreaLight& a);
  void shape(Shape& sh);
  void enclose_camera_medium();
  // A colour in `p` times the coloured part of a scale (a texture stays as it is).
  // A light's colour as LuxRender takes it (a colour or a texture).
  Param lux_colour(Param p) {
    if (p.type == ParamType::Blackbody && !p.floats.empty()) {
      // pbrt-v3's blackbody, BlackbodyNormalized (peak 1) times its scale, as its sRGB colour
      // at the same luminance.
      const double T = p.floats[0], k = (p.floats.size() > 1 ? p.floats[1] : 1) * normalized_blackbody_luminance(T);
      const auto c = blackbody_rgb(T);
      d_.warning(Group::Approximated, p.loc, p.name, fmt::format("blackbody {} K -> its sRGB colour at the same luminance", T));
      p = ParamList::make_typed(ParamType::Rgb, p.name, {float(c[0] * k), float(c[1] * k), float(c[2] * k)}, p.loc);
    }
    return p;
  }

  // LuxRender has no spectrum parameter type (it refuses "spectrum Kd"); its colour
  // parameters take textures, and its irregulardata texture is a sampled spectrum: each
  // sampled spectrum of `p` becomes one, printed before `before`. Exact: LuxRender renders
  // spectrally, as pbrt-v4 does; pbrt-v3 reduces the spectrum to RGB first. Named spectra
  // (pbrt-v4's) and files left unread have no LuxRender form. `colour_only`: the plugin's
  // parameters take no texture; the spectrum becomes its colour. `illuminant`: a light's
  // spectrum, which LuxRender reads in watts and renders in lumens, unnormalized: its
  // luminance is 683 lm/W times the integral of the spectrum against CIE y-bar, where an RGB
  // illuminant's (and pbrt's) is that integral over y-bar's own (106.856895). Rendered here,
  // an irregulardata light of constant 1 came out 72,918 times as bright as colour (1, 1, 1)
  // (683 x 106.856895 = 72,983): the values are divided by that. Reflectances are ratios and
  // render alike either way. Returns the factor the light's gain needs (a blackbody's).
  float spectra_to_textures(Plugin& p, EntityRef before, bool colour_only = false, bool illuminant = false) {
    std::vector<std::string> dropped;
    float gain = 1;
    for (Param& q : p.params.items()) {
      if (q.type == ParamType::Blackbody && illuminant && !colour_only && !q.floats.empty() && q.floats[0] > 0) {
        // LuxRender's blackbody texture, whose luminance as a light differs from pbrt-v3's
        // normalized blackbody (photometry.hpp): the light's gain makes up the difference.
        const double T = q.floats[0], s = q.floats.size() > 1 ? q.floats[1] : 1;
        Texture t = texture_for(p, q, before, "blackbody", "blackbody");
        t.params.add(ParamList::make_float("temperature", {float(T)}, q.loc));
        gain *= float(s * normalized_blackbody_luminance(T) / lux_blackbody_luminance(T));
        q = ParamList::make_texture(q.name, t.name, q.loc);
        if (!p.carried) made_.push_back({std::move(t), before});
        continue;
      }
      if (q.type != ParamType::Spectrum) continue;
      if (q.floats.size() < 2 || q.floats.size() % 2 != 0 || !q.strings.empty()) {
        d_.warning(Group::Unsupported, q.loc, q.name,
                   fmt::format("spectrum \"{}\" ({}) has no LuxRender form: dropped", q.name,
                               q.strings.empty() ? std::string("no values") : "\"" + q.strings[0] + "\""));
        dropped.push_back(q.name);
        continue;
      }
      if (colour_only) {
        // LuxRender's infinite light reads a colour, not a texture (lights/infinite.cpp).
        const auto c = sampled_spectrum_rgb(q.floats);
        d_.warning(Group::Approximated, q.loc, q.name,
                   fmt::format("a sampled spectrum -> its sRGB colour at the same luminance ({:.4g}, {:.4g}, {:.4g}): "
                               "LuxRender's infinite light takes a colour only",
                               c[0], c[1], c[2]));
        q = ParamList::make_typed(ParamType::Rgb, q.name, {float(c[0]), float(c[1]), float(c[2])}, q.loc);
        continue;
      }
      Texture t = texture_for(p, q, before, "irregulardata", "spectrum");
      std::vector<float> wl, v;
      for (size_t i = 0; i + 1 < q.floats.size(); i += 2) {
        wl.push_back(q.floats[i]);
        v.push_back(illuminant ? float(q.floats[i + 1] / kLuxIlluminantScale) : q.floats[i + 1]);
      }
      t.params.add(ParamList::make_float("wavelengths", std::move(wl), q.loc));
      t.params.add(ParamList::make_float("data", std::move(v), q.loc));
      q = ParamList::make_texture(q.name, t.name, q.loc);
      if (!p.carried) made_.push_back({std::move(t), before});
    }
    for (const std::string& n : dropped) p.params.erase(n);
    return gain;
  }
  // pbrt's 2D checkerboard is box-filtered over the pixel's footprint (pbrt-v3's aamode
  // "closedform", the default; pbrt-v4 always); LuxRender's is point-sampled (its code
  // ignores aamode): at a few pixels per check the edges differ (rendered: 2x the noise).
  void filtered_checks(const Texture& t, const In& in) {
    if (s_.read_from != Dialect::PbrtV3 && s_.read_from != Dialect::PbrtV4) return;  // point-sampled in the source too
    if (in.num({"dimension"}).value_or(2) != 2 || in.str({"aamode"}).value_or("closedform") == "none") return;
    d_.warning(Group::Approximated, t.loc, "aamode",
               "checkerboard: pbrt filters it over each pixel (aamode closedform), LuxRender point-samples it (the edges alias)");
  }
  std::string integrator_read_ = "path";  // pbrt's integrator, as the scene names it
  bool integrator_sees_media_ = true;     // it renders participating media
  // The texture of type `type` that parameter `q` of `p` (the entity `owner` names) becomes.
  // Named after a named owner (a material or texture), or the parameter's place in the file:
  // streamed, an entity has another index in each window. An entity carried into a later
  // window was written, with its texture, in an earlier one: the same name (the caller makes
  // no second texture).
  Texture texture_for(const Plugin& p, const Param& q, EntityRef owner, const char* type, const char* suffix) {
    Texture t;
    t.type = type;
    t.cls = Texture::Class::Spectrum;
    t.loc = q.loc;
    const std::string named = owner.kind == EntityRef::Kind::Material  ? s_.materials[owner.index].name
                              : owner.kind == EntityRef::Kind::Texture ? s_.textures[owner.index].name
                                                                       : std::string();
    const std::string who = !named.empty()   ? named
                            : q.loc.valid()  ? fmt::format("{}_{}", q.loc.file, q.loc.offset)
                                             : fmt::format("{}", owner.index);
    const std::string base = fmt::format("{}-{}-{}", who, q.name, suffix);
    t.name = p.carried ? base : unique_texture_name(base);
    return t;
  }
  std::string unique_texture_name(const std::string& base) {
    std::string n = base;
    for (int i = 2; std::any_of(s_.textures.begin(), s_.textures.end(), [&](const Texture& t) { return t.name == n; }) ||
                    std::any_of(made_.begin(), made_.end(), [&](const Made& m) { return m.texture.name == n; });
         ++i)
      n = fmt::format("{}-{}", base, i);
    return n;
  }

  Param tinted(Param p, const Scale& s) {
    p = lux_colour(std::move(p));
    if (s.coloured && p.type == ParamType::Rgb && p.floats.size() == 3)
      for (int i = 0; i < 3; ++i) p.floats[size_t(i)] *= s.tint[size_t(i)];
    else if (s.coloured)
      d_.warning(Group::Approximated, p.loc, "scale", "a coloured scale on a spectrum that is not RGB: its mean is the gain");
    return p;
  }

  // LuxRender has `t`'s pattern as a float texture only: a float copy of it, 1 where `one`
  // is and 0 where `zero` is (made, printed before `t`), and `t` a colour mix from `zero`'s
  // value to `one`'s by it.
  void float_pattern_mix(Texture& t, std::optional<Param> one_value, std::optional<Param> zero_value, const char* one,
                         const char* zero, const char* suffix) {
    Texture c;
    c.type = t.type;
    c.cls = Texture::Class::Float;
    c.name = t.name + suffix;
    c.loc = t.loc;
    c.object_to_world = t.object_to_world;
    c.params.add(ParamList::make_float(one, {1}, t.loc));
    c.params.add(ParamList::make_float(zero, {0}, t.loc));
    for (const Param& q : t.params.items())
      if (q.name != one && q.name != zero) c.params.add(q);
    ParamList mix;
    mix.add(ParamList::make_texture("amount", c.name, t.loc));
    if (zero_value) zero_value->name = "tex1";
    if (one_value) one_value->name = "tex2";
    mix.add(zero_value.value_or(ParamList::make_typed(ParamType::Rgb, "tex1", {0, 0, 0}, t.loc)));
    mix.add(one_value.value_or(ParamList::make_typed(ParamType::Rgb, "tex2", {1, 1, 1}, t.loc)));
    made_.push_back({std::move(c), {EntityRef::Kind::Texture, current_}});
    t.type = "mix";
    t.params = std::move(mix);
  }

  Scene& s_;
  DiagnosticEngine& d_;
  // Textures made for an entity (a float checker for a colour one, a fresnel colour for a
  // metal), printed just before it.
  struct Made {
    Texture texture;
    EntityRef before;
  };
  std::vector<Made> made_;
  uint32_t current_ = 0;  // the index of the texture or material being converted
  float film_gain_ = 1;   // pbrt-v3's film scale, carried by the lights' gains
};

void Converter::options() {
  RenderOptions& r = s_.render;
  // pbrt-v3's defaults where LuxRender's differ: 640 x 480, a 0.5 box filter, halton at 16.
  if (!r.film) {
    r.film = Plugin{"image", {}, {}};
    r.film->params.add(ParamList::make_int("xresolution", {640}));
    r.film->params.add(ParamList::make_int("yresolution", {480}));
  }
  if (!r.filter) {
    r.filter = Plugin{"box", {}, {}};
    r.filter->params.add(ParamList::make_float("xwidth", {0.5f}));
    r.filter->params.add(ParamList::make_float("ywidth", {0.5f}));
  }
  if (!r.sampler) r.sampler = Plugin{"halton", {}, {}};
  // The sample count: pbrt stops there, LuxRender at the film's haltspp (without it, never).
  int spp = 16;
  if (r.sampler) {
    Plugin& p = *r.sampler;
    In in{p.params};
    spp = int(in.num({"pixelsamples"}).value_or(16));
    if (p.type == "stratified")  // pbrt's stratified sampler counts xsamples x ysamples
      spp = int(in.num({"xsamples"}).value_or(4) * in.num({"ysamples"}).value_or(4));
    if (p.type != "lowdiscrepancy" && p.type != "random") {
      d_.warning(Group::Approximated, p.loc, p.type,
                 fmt::format("sampler \"{}\" -> lowdiscrepancy: the same image, other noise", p.type));
      p.type = "lowdiscrepancy";
    }
    in.consume({"dimensions", "jitter", "xsamples", "ysamples"});
    report_unused(p, d_, "sampler");
    p.params = ParamList();
    p.params.add(ParamList::make_int("pixelsamples", {spp}, p.loc));
  }
  if (r.film) {
    Plugin& f = *r.film;
    In in{f.params};
    ParamList out;
    for (const char* n : {"xresolution", "yresolution", "cropwindow"})
      if (const Param* q = in.get({n})) out.add(*q);
    // LuxRender adds the extension; the linear image as OpenEXR, as pbrt writes it.
    std::string name = in.str({"filename"}).value_or("pbrt.exr");
    if (size_t dot = name.rfind('.'); dot != std::string::npos) name.resize(dot);
    out.add(ParamList::make_string("filename", {name}, f.loc));
    out.add(ParamList::make_bool("write_exr", true, f.loc));
    out.add(ParamList::make_int("haltspp", {spp}, f.loc));
    // pbrt's image is in sRGB primaries with a D65 white; LuxRender's default is SMPTE-C.
    out.add(ParamList::make_float("colorspace_red", {0.64f, 0.33f}, f.loc));
    out.add(ParamList::make_float("colorspace_green", {0.3f, 0.6f}, f.loc));
    out.add(ParamList::make_float("colorspace_blue", {0.15f, 0.06f}, f.loc));
    out.add(ParamList::make_float("colorspace_white", {0.3127f, 0.329f}, f.loc));
    // pbrt-v3's film scale multiplies the image; LuxRender's film has no such factor (its
    // tonemapping is not applied to the linear output). The image is linear in the lights:
    // every light's gain carries it, which renders the same image.
    if (auto sc = in.num({"scale"}); sc && *sc != 1) {
      film_gain_ = float(*sc);
      d_.note(Group::Approximated, f.loc, "scale",
              fmt::format("the film's scale {:g} has no LuxRender form: every light's gain is multiplied by it instead", *sc));
    }
    in.consume({"scale", "maxsampleluminance", "diagonal"});
    report_unused(f, d_, "film");
    f.type = "fleximage";
    f.params = std::move(out);
  }
  if (r.filter) {
    In in{r.filter->params};
    in.consume({"xwidth", "ywidth", "alpha", "B", "C", "tau"});  // pbrt-v1's filters, as LuxRender's
    report_unused(*r.filter, d_, "filter");
  }
  if (!r.integrator) r.integrator = Plugin{"path", {}, {}};  // pbrt-v3's default
  {
    Plugin& p = *r.integrator;
    In in{p.params};
    ParamList out;
    std::string t = p.type;
    // pbrt renders media with volpath, bdpt and mlt only; its path integrator (pbrt-v4 warns
    // "doesn't support volume scattering") and the others go through them.
    integrator_read_ = t;
    integrator_sees_media_ = t == "volpath" || t == "bdpt" || t == "mlt";
    const int depth = int(in.num({"maxdepth"}).value_or(5));
    in.consume({"lightsamplestrategy", "rrthreshold", "pixelbounds"});
    if (t == "path" || t == "volpath") {
      out.add(ParamList::make_int("maxdepth", {depth}, p.loc));
      t = "path";
    } else if (t == "bdpt") {
      out.add(ParamList::make_int("eyedepth", {depth}, p.loc));
      out.add(ParamList::make_int("lightdepth", {depth}, p.loc));
      in.consume({"visualizestrategies", "visualizeweights"});
      t = "bidirectional";
    } else if (t == "directlighting") {
      out.add(ParamList::make_int("maxdepth", {depth}, p.loc));
      in.consume({"strategy"});
    } else if (t == "whitted") {
      // Direct light and specular bounces only, as LuxRender's directlighting (a path tracer
      // would add the diffuse interreflections whitted leaves out).
      d_.warning(Group::Approximated, p.loc, t,
                 "whitted -> directlighting: both add the direct light and follow specular bounces; their light sampling "
                 "differs");
      out.add(ParamList::make_int("maxdepth", {depth}, p.loc));
      t = "directlighting";
    } else if (t == "ambientocclusion") {
      d_.warning(Group::Unsupported, p.loc, t, "LuxRender has no ambient occlusion integrator: path renders the lit scene instead");
      in.consume_all();
      out.add(ParamList::make_int("maxdepth", {depth}, p.loc));
      t = "path";
    } else {
      d_.warning(Group::Approximated, p.loc, t, fmt::format("integrator \"{}\" -> path: the same image, other noise", t));
      in.consume_all();
      out.add(ParamList::make_int("maxdepth", {depth}, p.loc));
      t = "path";
    }
    report_unused(p, d_, "integrator");
    p.type = t;
    p.params = std::move(out);
  }
  // Media need LuxRender's volume integrator (where pbrt's integrator sees them; run() drops
  // them otherwise).
  if (!s_.media.empty() && integrator_sees_media_) r.volume_integrator = Plugin{"multi", {}, {}};
  if (r.accelerator) {
    const std::string a = r.accelerator->type;
    r.accelerator = Plugin{a == "kdtree" ? "kdtree" : "qbvh", {}, r.accelerator->loc};
  }
}

void Converter::texture(Texture& t) {
  spectra_to_textures(t, {EntityRef::Kind::Texture, current_});
  In in{t.params};
  in.consume({"mapping", "uscale", "vscale", "udelta", "vdelta", "v1", "v2"});
  if (t.type == "imagemap") {
    // pbrt decodes 8-bit files with the sRGB curve unless told otherwise ("gamma" false in
    // v3, whose default is on for the 8-bit files it reads; JPEG, BMP and the rest come
    // from pbrt-v4 or Mitsuba, which decode them as sRGB too): LuxRender's 2.2. Float files
    // are linear. LuxRender's own default is 1 (the values as stored).
    const ImageFormat f = image_format_from_name(in.str({"filename"}).value_or(""));
    const bool is_float = f == ImageFormat::Exr || f == ImageFormat::Pfm || f == ImageFormat::Hdr;
    const bool srgb = in.flag({"gamma"}).value_or(!is_float);
    t.params.erase("gamma");
    t.params.add(ParamList::make_float("gamma", {srgb ? 2.2f : 1.f}, t.loc));
    t.params.find("gamma");  // written here: not an unused one
    if (srgb)
      d_.warning(Group::Approximated, t.loc, "gamma",
                 "the sRGB curve -> LuxRender's gamma 2.2 (it has no sRGB curve; a code value of 0.1 decodes 0.0063 instead of 0.0100)");
    if (auto sc = in.num({"scale"})) {
      t.params.erase("scale");
      t.params.add(ParamList::make_float("gain", {float(*sc)}, t.loc));
      t.params.find("gain");
    }
    if (auto tri = in.flag({"trilinear"})) {
      t.params.erase("trilinear");
      t.params.add(ParamList::make_string("filtertype", {*tri ? "mipmap_trilinear" : "mipmap_ewa"}, t.loc));
      t.params.find("filtertype");
    }
    if (in.flag({"invert"}).value_or(false)) d_.warning(Group::Unsupported, t.loc, "invert", "imagemap \"invert\": dropped");
    in.consume({"filename", "wrap", "maxanisotropy", "invert"});
    std::erase_if(t.params.items(), [](const Param& q) { return q.name == "invert"; });
    mirror_image_t(t, d_);
  } else if (t.type == "checkerboard" && t.cls == Texture::Class::Spectrum) {
    // LuxRender's checkerboard is float only: a float checker (1 in tex1's cells, 0 in
    // tex2's) driving a colour mix from tex2 to tex1 (DESIGN.md §3).
    auto one = renamed(in.get({"tex1"}), "tex1"), zero = renamed(in.get({"tex2"}), "tex2");
    filtered_checks(t, in);
    in.consume({"dimension", "aamode"});
    report_unused(t, d_, "texture");
    float_pattern_mix(t, one, zero, "tex1", "tex2", "_checks");
    return;
  } else if (t.type == "dots" && t.cls == Texture::Class::Float) {
    in.consume_all();  // pbrt-v1's dots, the same in LuxRender (both hand inside and outside to the pattern swapped)
    return;
  } else if (t.type == "dots") {
    // LuxRender's dots are float only: a float pattern of the same inside 1 and outside 0
    // driving a colour mix from outside to inside.
    auto one = renamed(in.get({"inside"}), "inside"), zero = renamed(in.get({"outside"}), "outside");
    in.consume_all();
    float_pattern_mix(t, one, zero, "inside", "outside", "_dots");
    return;
  } else if (t.type == "checkerboard" || t.type == "constant" || t.type == "scale" || t.type == "mix" || t.type == "bilerp" ||
             t.type == "fbm" || t.type == "wrinkled" || t.type == "windy" || t.type == "marble" || t.type == "uv") {
    if (t.type == "checkerboard") filtered_checks(t, in);
    in.consume_all();  // pbrt-v1's textures, the same in LuxRender
    return;
  } else {
    d_.warning(Group::Unsupported, t.loc, t.type, fmt::format("texture \"{}\" has no LuxRender equivalent: the constant 0.5", t.type));
    t.type = "constant";
    t.params = ParamList();
    t.params.add(t.cls == Texture::Class::Float ? ParamList::make_float("value", {0.5f}, t.loc)
                                                : ParamList::make_typed(ParamType::Rgb, "value", {0.5f, 0.5f, 0.5f}, t.loc));
    return;
  }
  report_unused(t, d_, "texture");
}

// pbrt-v3's roughness as the GGX alpha LuxRender's roughness is (lux_to_pbrt.cpp): remapped
// by pbrt-v3's RoughnessToAlpha unless remaproughness is false.
double alpha(double r, bool remap) {
  if (!remap) return r;
  const double x = std::log(std::max(r, 1e-3));
  return 1.62142 + 0.819955 * x + 0.1734 * x * x + 0.0171201 * x * x * x + 0.000640711 * x * x * x * x;
}

void Converter::material(Material& m) {
  SubjectScope about(Subject::Material);  // --materials=exact
  spectra_to_textures(m, {EntityRef::Kind::Material, current_});
  In in{m.params};
  ParamList out;
  std::string t = m.type;
  if (auto b = renamed(in.get({"bumpmap"}), "bumpmap")) out.add(*b);
  const bool remap = in.flag({"remaproughness"}).value_or(true);
  in.consume({"remaproughness"});
  // Roughness as LuxRender's u/v roughness; `def` is pbrt-v3's default for the material.
  auto roughness = [&](double def) {
    const Param* u = in.get({"uroughness"});
    const Param* v = in.get({"vroughness"});
    const Param* r = in.get({"roughness"});
    for (auto [q, name] : {std::pair{u ? u : r, "uroughness"}, std::pair{v ? v : r, "vroughness"}}) {
      if (q && q->type == ParamType::Texture) {
        d_.warning(Group::Approximated, q->loc, q->name, "a textured roughness is passed as it is (LuxRender's is the alpha itself)");
        out.add(*renamed(q, name));
        continue;
      }
      const double value = q && !q->floats.empty() ? q->floats[0] : def;
      // LuxRender's microfacet lobes degenerate at 0 (a smooth metal rendered at 0.61 of
      // pbrt-v4's): the smallest roughness it renders well, a mirror-like lobe.
      out.add(ParamList::make_float(name, {float(std::max(alpha(value, remap), kLuxMinRoughness))}, m.loc));
    }
  };
  auto keep = [&](const char* from, const char* to, std::initializer_list<float> def) {
    if (auto q = renamed(in.get({from}), to)) out.add(*q);
    else if (def.size() == 1) out.add(ParamList::make_float(to, def, m.loc));
    else out.add(ParamList::make_typed(ParamType::Rgb, to, def, m.loc));
  };
  if (t == "matte") {
    keep("Kd", "Kd", {0.5f, 0.5f, 0.5f});  // pbrt-v3's default, LuxRender's is 0.9
    if (auto q = renamed(in.get({"sigma"}), "sigma")) out.add(*q);
    t = "matte";
  } else if (t == "plastic" || t == "substrate" || t == "uber") {
    // LuxRender's glossy Ks, like pbrt-v3 substrate's, is Schlick's reflectance at normal
    // incidence. pbrt-v3's plastic and uber instead scale a dielectric Fresnel term by Ks
    // (plastic: index 1.5; uber: its "index"; plastic.cpp, uber.cpp): their Ks becomes
    // Ks x ((n-1)/(n+1))^2, the same reflectance at normal incidence. A specular part of
    // 0 leaves only the diffuse base: LuxRender's matte, exactly.
    const bool scaled = t != "substrate";
    const double n = t == "uber" ? in.num({"index", "eta"}).value_or(1.5) : 1.5;
    const double r0 = std::pow((n - 1) / (n + 1), 2);
    const float def = t == "substrate" ? 0.5f : 0.25f;  // pbrt-v3's Kd and Ks defaults
    const Param* ks = in.get({"Ks"});
    std::optional<std::array<float, 3>> ks_rgb;
    if (!ks) ks_rgb = std::array<float, 3>{def, def, def};
    else if (ks->type == ParamType::Rgb && ks->floats.size() == 3) ks_rgb = std::array<float, 3>{ks->floats[0], ks->floats[1], ks->floats[2]};
    else if (ks->type == ParamType::Float && ks->floats.size() == 1) ks_rgb = std::array<float, 3>{ks->floats[0], ks->floats[0], ks->floats[0]};
    auto zero = [&](const char* name) {
      const Param* q = in.get({name});
      if (!q) return true;  // uber's Kr and Kt default to 0
      if (q->type == ParamType::Texture || q->floats.empty()) return false;
      for (float v : q->floats) if (v != 0) return false;
      return true;
    };
    if (t == "uber") {
      for (const char* layer : {"Kr", "Kt"})
        if (!zero(layer))
          d_.warning(Group::Unsupported, in.get({layer})->loc, layer,
                     fmt::format("uber's \"{}\" (a perfectly specular {} layer) has no LuxRender glossy part: dropped", layer,
                                 std::string_view(layer) == "Kr" ? "reflection" : "transmission"));
      const Param* o = in.get({"opacity"});
      bool opaque = !o || o->type != ParamType::Texture;
      if (o) for (float v : o->floats) opaque = opaque && v == 1;
      if (!opaque)
        d_.warning(Group::Unsupported, o->loc, "opacity", "uber's \"opacity\" is not converted: the material is opaque");
      in.consume({"Kr", "Kt", "index", "eta", "opacity"});
    }
    if (ks_rgb && (*ks_rgb)[0] == 0 && (*ks_rgb)[1] == 0 && (*ks_rgb)[2] == 0) {
      keep("Kd", "Kd", {def, def, def});
      in.consume({"Ks", "roughness", "uroughness", "vroughness"});
      t = "matte";
    } else {
      keep("Kd", "Kd", {def, def, def});
      if (ks_rgb && scaled) {
        out.add(ParamList::make_typed(ParamType::Rgb, "Ks",
                                      {float((*ks_rgb)[0] * r0), float((*ks_rgb)[1] * r0), float((*ks_rgb)[2] * r0)}, m.loc));
        in.consume({"Ks"});
      } else {
        if (ks && scaled)
          d_.warning(Group::Approximated, ks->loc, "Ks",
                     fmt::format("{}'s Ks scales a Fresnel term, LuxRender's is the reflectance itself: a textured or "
                                 "spectral Ks is passed as it is",
                                 t));
        keep("Ks", "Ks", {def, def, def});
      }
      roughness(0.1);
      d_.warning(Group::Approximated, m.loc, t,
                 fmt::format("{} -> glossy: a microfacet coat over a diffuse base (LuxRender's Schlick coating)", t));
      t = "glossy";
    }
  } else if (t == "glass") {
    keep("Kr", "Kr", {1, 1, 1});
    keep("Kt", "Kt", {1, 1, 1});
    // pbrt-v3 reads eta (or its old name index): LuxRender's index.
    if (auto q = renamed(in.get({"eta", "index"}), "index")) out.add(*q);
    else out.add(ParamList::make_float("index", {1.5f}, m.loc));
    in.consume({"eta", "index"});
    if (in.get({"uroughness"}) || in.get({"vroughness"}) || in.get({"roughness"})) {
      roughness(0);
      t = "roughglass";
    }
  } else if (t == "metal") {
    // LuxRender's metals are presets or n/k files; given eta and k, metal2 with a fresnel
    // colour of the same normal-incidence reflectance is the nearest.
    const Param* e = in.get({"eta"});
    const Param* k = in.get({"k"});
    roughness(0.01);
    const bool rgb = e && k && e->type == ParamType::Rgb && k->type == ParamType::Rgb && e->floats.size() == 3 && k->floats.size() == 3;
    if (!e && !k) {
      out.add(ParamList::make_string("name", {"copper"}, m.loc));  // pbrt-v3's default metal, LuxRender's copper preset
    } else if (rgb) {
      // metal2 with a fresnel colour: the normal-incidence reflectance of each channel's
      // eta and k, ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2); the angular falloff is LuxRender's.
      std::vector<float> r0(3);
      for (size_t i = 0; i < 3; ++i) {
        const double n = e->floats[i], kk = k->floats[i];
        r0[i] = float(((n - 1) * (n - 1) + kk * kk) / ((n + 1) * (n + 1) + kk * kk));
      }
      Texture f;
      f.type = "fresnelcolor";
      f.cls = Texture::Class::Fresnel;
      // An anonymous metal's is named after its place in the file: streamed, the same
      // material has another index in each window.
      f.name = !m.name.empty()  ? m.name + "_fresnel"
               : m.loc.valid() ? fmt::format("metal_{}_{}_fresnel", m.loc.file, m.loc.offset)
                               : fmt::format("metal_{}_fresnel", current_);
      f.loc = m.loc;
      f.params.add(ParamList::make_typed(ParamType::Rgb, "Kr", r0, m.loc));
      out.add(ParamList::make_texture("fresnel", f.name, m.loc));
      made_.push_back({std::move(f), {EntityRef::Kind::Material, current_}});
      d_.warning(Group::Approximated, m.loc, "eta", "metal eta/k -> metal2 with a fresnel colour of the same reflectance at normal incidence");
      t = "metal2";
    } else {
      d_.warning(Group::Approximated, m.loc, "eta", "metal with spectral eta/k -> LuxRender's copper preset");
      out.add(ParamList::make_string("name", {"copper"}, m.loc));
    }
  } else if (t == "mirror") {
    keep("Kr", "Kr", {0.9f, 0.9f, 0.9f});
  } else if (t == "mix") {
    // pbrt-v3 weighs namedmaterial1 by amount, LuxRender namedmaterial2.
    if (auto a = in.str({"namedmaterial1"})) out.add(ParamList::make_string("namedmaterial2", {*a}, m.loc));
    if (auto b = in.str({"namedmaterial2"})) out.add(ParamList::make_string("namedmaterial1", {*b}, m.loc));
    const Param* a = in.get({"amount"});
    if (a && a->type == ParamType::Rgb && a->floats.size() == 3) {
      if (a->floats[0] != a->floats[1] || a->floats[1] != a->floats[2])
        d_.warning(Group::Approximated, a->loc, "amount", "a coloured mix amount -> its mean (LuxRender's is a float)");
      out.add(ParamList::make_float("amount", {(a->floats[0] + a->floats[1] + a->floats[2]) / 3}, a->loc));
    } else {
      keep("amount", "amount", {0.5f});
    }
  } else if (t == "translucent") {
    keep("Kd", "Kr", {0.25f, 0.25f, 0.25f});
    keep("transmit", "Kt", {0.5f, 0.5f, 0.5f});
    in.consume({"reflect", "Ks", "roughness"});
    d_.warning(Group::Approximated, m.loc, t, "translucent -> mattetranslucent (the glossy part is dropped)");
    t = "mattetranslucent";
  } else if (t == "" || t == "none" || t == "interface") {
    t = "null";  // pbrt-v3's Material "" (or "none") is no surface at all: only a medium boundary
  } else {
    d_.warning(Group::Unsupported, m.loc, t, fmt::format("material \"{}\" has no LuxRender equivalent yet: matte 0.5", t));
    in.consume_all();
    out = ParamList();
    out.add(ParamList::make_typed(ParamType::Rgb, "Kd", {0.5f, 0.5f, 0.5f}, m.loc));
    t = "matte";
  }
  report_unused(m, d_, "material");
  m.type = t;
  m.params = std::move(out);
}

void Converter::medium(Medium& m) {
  In in{m.params};
  if (m.type != "homogeneous") {
    d_.warning(Group::Unsupported, m.loc, m.type, fmt::format("medium \"{}\" has no LuxRender volume yet: dropped", m.type));
    m.type.clear();
    return;
  }
  const float k = float(in.num({"scale"}).value_or(1));
  ParamList out;
  // pbrt-v3's defaults (api.cpp MakeMedium): sigma_a (.0011, .0024, .014), sigma_s
  // (2.55, 3.21, 3.77); a v4 scene has them written out by the downgrade.
  using Rgb = std::array<float, 3>;
  for (auto [name, def] : {std::pair{"sigma_a", Rgb{.0011f, .0024f, .014f}}, std::pair{"sigma_s", Rgb{2.55f, 3.21f, 3.77f}}}) {
    Param q = renamed(in.get({name}), name).value_or(ParamList::make_typed(ParamType::Rgb, name, {def[0], def[1], def[2]}, m.loc));
    for (float& v : q.floats) v *= k;  // pbrt-v3's scale folded in
    out.add(std::move(q));
  }
  const float g = float(in.num({"g"}).value_or(0));
  out.add(ParamList::make_typed(ParamType::Rgb, "g", {g, g, g}, m.loc));
  if (auto preset = in.str({"preset"}))
    d_.warning(Group::Unsupported, m.loc, *preset, fmt::format("medium preset \"{}\" is not converted: sigma_a and sigma_s (or pbrt-v3's defaults) are used", *preset));
  in.consume({"preset"});
  report_unused(m, d_, "medium");
  m.params = std::move(out);
}

void Converter::light(Light& l) {
  const float spectrum_gain = spectra_to_textures(l, {EntityRef::Kind::Light, uint32_t(&l - s_.lights.data())}, l.type == "infinite", true);
  In in{l.params};
  ParamList out;
  std::string t = l.type;
  const Scale sc = scale_of(in.get({"scale"}));
  float distant_gain = 1;
  auto colour = [&](const char* from, std::initializer_list<float> def) {
    Param p = renamed(in.get({from}), "L").value_or(ParamList::make_typed(ParamType::Rgb, "L", def, l.loc));
    out.add(tinted(std::move(p), sc));
  };
  if (t == "point") {
    colour("I", {1, 1, 1});  // pbrt's I is LuxRender's point L
    if (auto f = renamed(in.get({"from"}), "from")) out.add(*f);
  } else if (t == "spot") {
    colour("I", {1, 1, 1});
    for (const char* n : {"from", "to"})
      if (auto q = renamed(in.get({n}), n)) out.add(*q);
    out.add(ParamList::make_float("coneangle", {float(in.num({"coneangle"}).value_or(30))}, l.loc));
    out.add(ParamList::make_float("conedeltaangle", {float(in.num({"conedeltaangle"}).value_or(5))}, l.loc));
  } else if (t == "distant") {
    colour("L", {1, 1, 1});
    for (const char* n : {"from", "to"})
      if (auto q = renamed(in.get({n}), n)) out.add(*q);
    // LuxRender's irradiance is L gain over its cone (lux_distant.hpp; theta 0 here).
    distant_gain = float(lux_distant_cone(0));
  } else if (t == "infinite") {
    colour("L", {1, 1, 1});
    if (auto m = renamed(in.get({"mapname"}), "mapname")) {
      out.add(*m);
      // The same light, sampled by the map's brightness as pbrt samples it (LuxRender's
      // "infinite" samples directions uniformly: a sun in the map is mostly noise).
      t = "infinitesample";
    }
    in.consume({"samples"});
  } else if (t == "goniometric" || t == "projection") {
    colour("I", {1, 1, 1});
    for (const char* n : {"mapname", "fov"})
      if (auto q = renamed(in.get({n}), n)) out.add(*q);
  } else {
    d_.warning(Group::Unsupported, l.loc, t, fmt::format("light \"{}\" has no LuxRender equivalent: dropped", t));
    l.type.clear();
    return;
  }
  in.consume({"scale"});
  const float gain = sc.gain * distant_gain * film_gain_ * spectrum_gain;
  if (gain != 1) out.add(ParamList::make_float("gain", {gain}, l.loc));
  report_unused(l, d_, "light");
  l.type = t;
  l.params = std::move(out);
}

void Converter::area_light(AreaLight& a) {
  // Its textures go before the first shape that emits with it.
  const uint32_t ai = uint32_t(&a - s_.area_lights.data());
  uint32_t first = 0;
  while (first < s_.shapes.size() && s_.shapes[first].area_light != ai) ++first;
  const float spectrum_gain = spectra_to_textures(a, {EntityRef::Kind::Shape, first}, false, true);
  In in{a.params};
  ParamList out;
  const Scale sc = scale_of(in.get({"scale"}));
  out.add(tinted(renamed(in.get({"L"}), "L").value_or(ParamList::make_typed(ParamType::Rgb, "L", {1, 1, 1}, a.loc)), sc));
  if (const float gain = sc.gain * film_gain_ * spectrum_gain; gain != 1) out.add(ParamList::make_float("gain", {gain}, a.loc));
  // Without it LuxRender renormalizes every area light to 100 W x 17 lm/W (DESIGN.md §3).
  out.add(ParamList::make_float("power", {0}, a.loc));
  if (in.flag({"twosided"}).value_or(false))
    d_.warning(Group::Unsupported, a.loc, "twosided", "a two-sided area light: LuxRender's emit on the front side only");
  in.consume({"scale", "twosided", "samples", "nsamples"});
  report_unused(a, d_, "area light");
  a.type = "area";
  a.params = std::move(out);
}

void Converter::shape(Shape& sh) {
  // LuxRender samples a sphere light inside the cone it subtends and loses light as the
  // sphere gets small against its distance (rendered: -10 % at a radius of 1/100 of the
  // distance, -34 % at 3/1000, none at 3/100); a triangle mesh light it samples by area
  // and renders in full. So an emitting sphere is written as a mesh.
  if (sh.type == "sphere" && sh.area_light != kNone) {
    if (auto t = tessellate(sh.type, sh.params, sh.loc)) {
      d_.warning(Group::Approximated, sh.loc, "sphere",
                 fmt::format("a sphere light -> a triangle mesh ({}): LuxRender's sampling of sphere lights loses light when they are small", t->how));
      sh.type = "trianglemesh";
      sh.params = std::move(t->params);
    }
  }
  In in{sh.params};
  if (sh.type == "trianglemesh") {
    // LuxRender reads triindices (indices is its old name) and uv.
    if (Param* i = sh.params.find("indices")) i->name = "triindices";
    // pbrt-v3 reads "st" where there is no "uv" (trianglemesh.cpp); LuxRender only "uv".
    if (Param* st = sh.params.find("st"); st && !sh.params.find("uv")) st->name = "uv";
    // LuxRender reads uv as a plain float array.
    if (Param* uv = sh.params.find("uv"); uv && uv->type == ParamType::Point2) uv->type = ParamType::Float;
    in.consume({"triindices", "P", "N", "uv", "S", "alpha", "shadowalpha"});
    if (sh.params.find("S")) sh.params.erase("S");
    if (sh.params.find("alpha") || sh.params.find("shadowalpha")) {
      d_.warning(Group::Unsupported, sh.loc, "alpha", "alpha cut-outs have no LuxRender mesh form here: dropped");
      sh.params.erase("alpha");
      sh.params.erase("shadowalpha");
    }
    sh.type = "mesh";
  } else if (sh.type == "plymesh") {
    in.consume({"filename"});
    if (sh.params.find("alpha") || sh.params.find("displacement"))
      d_.warning(Group::Unsupported, sh.loc, "alpha", "alpha and displacement on a PLY mesh are not converted: dropped");
    sh.params.erase("alpha");
    sh.params.erase("displacement");
    in.consume({"alpha", "displacement", "edgelength"});
  } else if (sh.type == "loopsubdiv") {
    // pbrt subdivides 3 times unless told (shapes/loopsubdiv.cpp "levels"); LuxRender's
    // "nsubdivlevels" defaults to 0, no subdivision.
    const int levels = int(in.num({"levels"}).value_or(3));
    sh.params.erase("levels");
    sh.params.add(ParamList::make_int("nsubdivlevels", {levels}, sh.loc));
    in.consume_all();
  } else if (sh.type == "sphere" || sh.type == "disk" || sh.type == "cylinder" || sh.type == "cone" || sh.type == "paraboloid" ||
             sh.type == "hyperboloid" || sh.type == "nurbs" || sh.type == "heightfield") {
    in.consume_all();
  } else {
    d_.warning(Group::Unsupported, sh.loc, sh.type, fmt::format("shape \"{}\" has no LuxRender equivalent: dropped", sh.type));
    sh.type.clear();
    return;
  }
  report_unused(sh, d_, "shape");
}

// LuxRender gives a ray segment the medium of the surface it ends on, and a ray that leaves
// the scene none: a camera in fog sees no fog where nothing is hit (its camera volume, the
// Exterior at WorldEnd, changed nothing when rendered). pbrt's camera medium has no end.
// A black sphere around the camera with the camera's medium inside, so far that the medium
// hides everything beyond it (transmittance e^-40), gives those rays their medium
// (rendered: lajolla's volpath_test4 from luminance 0.71 to 0.98). Nothing lit from outside
// is lost: pbrt's infinite lights reach nothing through an unbounded medium either. Only
// when the medium is the world's: no shape has another medium outside.
void Converter::enclose_camera_medium() {
  if (!s_.render.camera || s_.render.camera->medium.empty() || s_.window != 0) return;  // once, streamed
  const std::string& name = s_.render.camera->medium;
  const Medium* m = nullptr;
  for (const Medium& md : s_.media)
    if (md.name == name && !md.type.empty()) m = &md;
  if (!m) return;
  bool world_medium = true;
  for_each_shape(s_, [&](const Shape& sh) {
    if ((!sh.inside_medium.empty() || !sh.outside_medium.empty()) && sh.outside_medium != name) world_medium = false;
  });
  double sigma_t = std::numeric_limits<double>::infinity();
  const Param* a = m->params.find("sigma_a");
  const Param* sc = m->params.find("sigma_s");
  for (size_t i = 0; i < 3; ++i)
    sigma_t = std::min(sigma_t, double(a && a->floats.size() == 3 ? a->floats[i] : 0) + (sc && sc->floats.size() == 3 ? sc->floats[i] : 0));
  if (!world_medium || !(sigma_t > 0)) {
    d_.warning(Group::Approximated, s_.render.camera->loc, "medium",
               "the camera's medium: LuxRender gives rays that leave the scene no medium, so where nothing is hit it renders no "
               "fog (not bounded here: the medium is not the world's, or it does not absorb or scatter in every channel)");
    return;
  }
  const double radius = 40 / sigma_t;
  const Vec3 at = s_.render.camera->camera_to_world.start.block<3, 1>(0, 3);
  Material black;
  black.type = "matte";
  black.params.add(ParamList::make_typed(ParamType::Rgb, "Kd", {0, 0, 0}));
  s_.materials.push_back(std::move(black));
  Shape sh;
  sh.type = "sphere";
  sh.loc = s_.render.camera->loc;
  sh.params.add(ParamList::make_float("radius", {float(radius)}, sh.loc));
  Mat4 t = Mat4::Identity();
  t.block<3, 1>(0, 3) = at;
  sh.object_to_world = AnimatedTransform(t, t);
  sh.material = uint32_t(s_.materials.size() - 1);
  sh.inside_medium = name;
  s_.shapes.push_back(std::move(sh));
  // Before the first shape after the medium's declaration: a streamed conversion adds it in
  // its first window, which holds the same entities up to there as the whole scene.
  const uint32_t mi = uint32_t(m - s_.media.data());
  auto decl = std::find_if(s_.order.begin(), s_.order.end(), [&](const EntityRef& e) { return e.kind == EntityRef::Kind::Medium && e.index == mi; });
  auto first = std::find_if(decl, s_.order.end(), [](const EntityRef& e) { return e.kind == EntityRef::Kind::Shape; });
  s_.order.insert(first, {EntityRef::Kind::Shape, uint32_t(s_.shapes.size() - 1)});
  d_.note(Group::Approximated, s_.render.camera->loc, "medium",
          fmt::format("the camera's medium \"{}\" bounded by a black sphere of radius {:.4g} around the camera (LuxRender's "
                      "rays that hit nothing have no medium; the medium hides everything beyond it)",
                      name, radius));
}

void Converter::run() {
  options();
  split_gray_spectrum_textures(s_, GrayAs::Mix);
  for (current_ = 0; current_ < s_.textures.size(); ++current_) texture(s_.textures[current_]);
  for (current_ = 0; current_ < s_.materials.size(); ++current_) material(s_.materials[current_]);
  for (Medium& m : s_.media) medium(m);
  if (!integrator_sees_media_ && std::any_of(s_.media.begin(), s_.media.end(), [](const Medium& m) { return !m.type.empty(); })) {
    // The source renders as if there were none; LuxRender's volume integrator would not.
    d_.note(Group::Approximated, s_.render.integrator->loc, "media",
            fmt::format("pbrt's \"{}\" integrator renders no media: the scene's media are left out, as it renders them",
                        integrator_read_));
    for (Medium& m : s_.media) m.type.clear();
  }
  forget_dropped_media(s_);
  for (Light& l : s_.lights) light(l);
  for (AreaLight& a : s_.area_lights) area_light(a);
  for (Shape& sh : s_.shapes) shape(sh);
  for (ObjectDef& od : s_.objects)
    for (Shape& sh : od.shapes) shape(sh);
  // pbrt's default material is a matte of 0.5; LuxRender's matte defaults to 0.9
  // (materials/matte.cpp): shapes without a material get pbrt's, written out.
  uint32_t pbrt_default = kNone;
  auto default_material = [&](Shape& sh) {
    if (sh.material != kNone) return;
    if (pbrt_default == kNone) {
      Material m;
      m.type = "matte";
      m.params.add(ParamList::make_typed(ParamType::Rgb, "Kd", {0.5f, 0.5f, 0.5f}));
      s_.materials.push_back(std::move(m));
      pbrt_default = uint32_t(s_.materials.size() - 1);
    }
    sh.material = pbrt_default;
  };
  for_each_shape(s_, default_material);
  enclose_camera_medium();
  s_.drop_untyped_shapes();
  for (Made& m : made_) {
    // Made for a definition carried from an earlier window (streaming): printed there.
    m.texture.carried = m.before.kind == EntityRef::Kind::Texture    ? s_.textures[m.before.index].carried
                        : m.before.kind == EntityRef::Kind::Material ? s_.materials[m.before.index].carried
                                                                     : false;
    s_.textures.push_back(std::move(m.texture));
    const uint32_t ti = uint32_t(s_.textures.size() - 1);
    if (s_.textures[ti].carried) continue;
    auto it = std::find_if(s_.order.begin(), s_.order.end(),
                           [&](const EntityRef& e) { return e.kind == m.before.kind && e.index == m.before.index; });
    s_.order.insert(it, {EntityRef::Kind::Texture, ti});
  }
  std::erase_if(s_.order, [&](const EntityRef& e) {
    return (e.kind == EntityRef::Kind::Light && s_.lights[e.index].type.empty()) ||
           (e.kind == EntityRef::Kind::Medium && s_.media[e.index].type.empty());
  });
  s_.dialect = Dialect::Lux;
}

}  // namespace

void pbrt_to_lux(PassContext& ctx) {
  if (ctx.scene.dialect != Dialect::PbrtV3) return;
  Converter(ctx.scene, ctx.diags).run();
}

}  // namespace scenec
