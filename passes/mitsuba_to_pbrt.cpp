#include "passes/mitsuba_to_pbrt.hpp"


#include "passes/param_reader.hpp"
#include "passes/photometry.hpp"
#include "passes/plugin_walk.hpp"
#include "passes/sun_position.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "ir/name_index.hpp"
#include "ir/number_format.hpp"
#include "passes/plugin_edit.hpp"

namespace scenec {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Mitsuba's named indices of refraction (mitsuba 0.6 ior.h / mitsuba3 ior.h).
std::optional<double> named_ior(std::string_view n) {
  static const std::pair<std::string_view, double> kTable[] = {
      {"vacuum", 1.0}, {"helium", 1.000036}, {"hydrogen", 1.000132}, {"air", 1.000277},
      {"carbon dioxide", 1.00045}, {"water", 1.3330}, {"acetone", 1.36}, {"ethanol", 1.361},
      {"carbon tetrachloride", 1.461}, {"glycerol", 1.4729}, {"benzene", 1.501}, {"silicone oil", 1.52045},
      {"bromine", 1.661}, {"water ice", 1.31}, {"fused quartz", 1.458}, {"pyrex", 1.470},
      {"acrylic glass", 1.49}, {"polypropylene", 1.49}, {"bk7", 1.5046}, {"sodium chloride", 1.544},
      {"amber", 1.55}, {"pet", 1.5750}, {"diamond", 2.419}};
  for (auto& [name, v] : kTable)
    if (name == n) return v;
  return std::nullopt;
}

// Reads Mitsuba parameters under either spelling (camelCase 0.6, snake_case 3).
struct In : ParamReader {
  std::optional<double> ior(std::initializer_list<std::string_view> names, double def, DiagnosticEngine& d, SourceLoc at) const {
    const Param* q = get(names);
    if (!q) return def;
    if (!q->floats.empty()) return q->floats[0];
    if (!q->strings.empty()) {
      if (auto v = named_ior(q->strings[0])) return v;
      d.warning(Group::Invalid, q->loc, q->strings[0], fmt::format("unknown index of refraction \"{}\"", q->strings[0]));
    }
    return def;
  }
};

// A spectrum-valued Mitsuba parameter (rgb, spectrum, texture) as a pbrt-v4 one.
std::optional<Param> spectrum(const Param* q, std::string name) {
  if (!q) return std::nullopt;
  Param p = *q;
  p.name = std::move(name);
  if (q->type == ParamType::String && q->spelled_type == "ref") p.type = ParamType::Texture;  // <ref> to a texture
  p.spelled_type = {};
  if (q->type == ParamType::Float) {  // a gray value
    p.type = ParamType::Rgb;
    p.floats = {q->floats[0], q->floats[0], q->floats[0]};
  }
  if (q->type == ParamType::Spectrum && q->floats.size() == 1) {
    p.type = ParamType::Rgb;
    p.floats = {q->floats[0], q->floats[0], q->floats[0]};
  }
  return p;
}

void report_unused(const Plugin& p, DiagnosticEngine& d, std::string_view what) {
  report_unused_params(p, d, what, "pbrt");
}

// A light's spectrum as pbrt's, into `out`. pbrt-v4 divides a light's spectrum by its
// luminance (lights.cpp, scale /= SpectrumToPhotometric); Mitsuba's radiance is as given:
// a sampled spectrum gets its luminance as the scale (a spectral area emitter came out about
// 12 times too dark in pbrt-v4 without it). RGB is normalized alike in both.
//
// A single <spectrum value="v"> is an equal-energy spectrum of v: Mitsuba 3 renders it so in
// both its RGB and spectral variants (a white emitter of 5000 comes out pink against sRGB's
// D65 white, R:G:B about 1.2:0.95:0.91), so it is written as a flat sampled spectrum over
// Mitsuba's range, not as rgb (v, v, v), which pbrt reads as D65.
void light_spectrum(const Param* q, std::string name, ParamList& out) {
  std::optional<Param> p;
  if (q && q->type == ParamType::Spectrum && q->floats.size() == 1 && q->strings.empty()) {
    p = *q;
    p->name = std::move(name);
    p->spelled_type = {};
    const float v = q->floats[0];
    p->floats = {360.f, v, 830.f, v};
  } else {
    p = spectrum(q, std::move(name));
  }
  if (!p) return;
  if (p->type == ParamType::Spectrum && p->floats.size() >= 4 && p->strings.empty()) {
    const double y = sampled_spectrum_luminance(p->floats);
    if (y > 0) out.add(ParamList::make_float("scale", {float(y)}, p->loc));
  }
  out.add(std::move(*p));
}

Mat4 translate(const Vec3& t) {
  Mat4 m = Mat4::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

class Converter {
 public:
  Converter(Scene& s, DiagnosticEngine& d) : s_(s), d_(d) {}
  void run();

 private:
  void camera();
  void shutter(Camera& c, In& in, ParamList& out);
  void film();
  void filter();
  void sampler();
  void integrator();
  float delta_light_factor_ = 1;  // Mitsuba 3's direct integrator: see integrator()
  void material(uint32_t index);
  // A new material printed just before `before` (a part of a mix or coat).
  uint32_t add_material(Material m, uint32_t before) {
    s_.materials.push_back(std::move(m));
    const uint32_t i = uint32_t(s_.materials.size() - 1);
    inserted_before_.push_back({before, i});
    return i;
  }
  std::vector<std::pair<uint32_t, uint32_t>> inserted_before_;  // (existing, new)
  // pbrt reads bump maps and alpha from float textures, Mitsuba from any: the name of a
  // float copy of texture `name` (made once, printed right after it); "" if there is none.
  std::string float_texture(const std::string& name) {
    const uint32_t ti = textures_.find(name);
    if (ti == kNone) return {};
    if (s_.textures[ti].cls == Texture::Class::Float) return name;
    const std::string copy = name + "_float";
    if (textures_.find(copy) == kNone) {
      Texture f = s_.textures[ti];
      f.cls = Texture::Class::Float;
      f.name = copy;
      s_.textures.push_back(std::move(f));
      auto it = std::find_if(s_.order.begin(), s_.order.end(),
                             [&](const EntityRef& e) { return e.kind == EntityRef::Kind::Texture && e.index == ti; });
      s_.order.insert(it == s_.order.end() ? it : it + 1, {EntityRef::Kind::Texture, uint32_t(s_.textures.size() - 1)});
    }
    return copy;
  }
  // Shapes using a mask BSDF get its opacity as pbrt's alpha.
  std::vector<std::pair<uint32_t, Param>> mask_alpha_;
  void shape(Shape& sh);
  // A point or vector parameter (a sphere's center, a cylinder's ends, a direction): its
  // three values, or `fallback` when it is missing. Given with another count (a <float>, which
  // Mitsuba refuses), it is an error and `fallback` stands in (fuzzing read past a float).
  Vec3 three_values(const Param* p, const Vec3& fallback) {
    if (!p) return fallback;
    if (p->floats.size() == 3) return Vec3(p->floats[0], p->floats[1], p->floats[2]);
    d_.error(Group::Invalid, p->loc, p->name,
             fmt::format("\"{}\" needs a point or vector (three values), not {} value{}", p->name, p->floats.size(), p->floats.size() == 1 ? "" : "s"));
    return fallback;
  }
  void light(Light& l);
  void area_light(AreaLight& a);
  void texture(Texture& t);
  void medium(Medium& m);
  int width_ = 768, height_ = 576;  // Mitsuba's film defaults
  Scene& s_;
  // Materials and textures by name: the conversion looks names up per material, mix operand
  // and shape, and only appends until the twosided wrappers hand their names over at the
  // end of run() (which searches the renamed scene itself).
  NameIndex<Material> materials_{s_.materials};
  NameIndex<Texture> textures_{s_.textures};
  DiagnosticEngine& d_;
};

void Converter::camera() {
  if (!s_.render.camera) return;
  Camera& c = *s_.render.camera;
  In in{c.params};
  ParamList out;
  shutter(c, in, out);
  const double a = double(width_) / height_;
  if (c.type == "perspective" || c.type == "thinlens") {
    double fov = 0;
    std::string axis = in.str({"fovAxis", "fov_axis"}).value_or("x");
    if (auto f = in.num({"fov"})) fov = *f;
    else if (auto fl = in.str({"focalLength", "focal_length"})) {
      // "50mm": the diagonal fov of a 36 x 24 mm film.
      double mm = std::atof(fl->c_str());
      fov = 2 * std::atan(std::sqrt(36.0 * 36 + 24 * 24) / (2 * mm)) / kDeg;
      axis = "diagonal";
    } else {
      fov = 2 * std::atan(std::sqrt(36.0 * 36 + 24 * 24) / (2 * 50)) / kDeg;
      axis = "diagonal";
    }
    // The half-extent, in tangent units, of the axis the fov is given for.
    double t = std::tan(fov * kDeg / 2), half_w, half_h;
    if (axis == "x") half_w = t, half_h = t / a;
    else if (axis == "y") half_h = t, half_w = t * a;
    else if (axis == "diagonal") half_w = t * a / std::sqrt(1 + a * a), half_h = t / std::sqrt(1 + a * a);
    else if (axis == "smaller") (a >= 1 ? (half_h = t, half_w = t * a) : (half_w = t, half_h = t / a));
    else if (axis == "larger") (a >= 1 ? (half_w = t, half_h = t / a) : (half_h = t, half_w = t * a));
    else {
      d_.warning(Group::Invalid, c.loc, axis, fmt::format("unknown fov_axis \"{}\": read as x", axis));
      half_w = t, half_h = t / a;
    }
    // pbrt's fov spans the shorter image axis.
    double shorter = std::min(half_w, half_h);
    out.add(ParamList::make_float("fov", {float(2 * std::atan(shorter) / kDeg)}, c.loc));
    // Mitsuba 3's principal point offset is added to the position sample, in units of the
    // (cropped) image, y downward: pbrt's screen window moves by it (in units of the
    // shorter half-axis, y upward).
    const double ox = in.num({"principal_point_offset_x"}).value_or(0), oy = in.num({"principal_point_offset_y"}).value_or(0);
    if (ox != 0 || oy != 0) {
      double rx = 1, ry = 1;
      if (const Param* pb = s_.render.film ? s_.render.film->params.find("pixelbounds") : nullptr; pb && pb->ints.size() == 4)
        rx = (pb->ints[1] - pb->ints[0]) / double(width_), ry = (pb->ints[3] - pb->ints[2]) / double(height_);
      const double x1 = a >= 1 ? a : 1, y1 = a >= 1 ? 1 : 1 / a;
      const double dx = 2 * x1 * ox * rx, dy = -2 * y1 * oy * ry;
      out.add(ParamList::make_float("screenwindow", {float(-x1 + dx), float(x1 + dx), float(-y1 + dy), float(y1 + dy)}, c.loc));
    }
    if (c.type == "thinlens") {
      if (auto r = in.num({"apertureRadius", "aperture_radius"})) out.add(ParamList::make_float("lensradius", {float(*r)}));
      if (auto f = in.num({"focusDistance", "focus_distance"})) out.add(ParamList::make_float("focaldistance", {float(*f)}));
    }
    c.type = "perspective";
  } else if (c.type == "orthographic") {
    // Mitsuba's orthographic camera sees [-1,1]^2 scaled by to_world (scale must stay in the
    // camera: pbrt takes it as the screen window, with x on the image's right).
    Mat4& m = c.camera_to_world.start;
    double sx = m.block<3, 1>(0, 0).norm(), sy = m.block<3, 1>(0, 1).norm();
    m.block<3, 1>(0, 0) /= sx;
    m.block<3, 1>(0, 1) /= sy;
    m.block<3, 1>(0, 2).normalize();
    c.camera_to_world.set(m, m);
    double hw = sx, hh = sy * 1.0 / a;
    out.add(ParamList::make_float("screenwindow", {float(-hw), float(hw), float(-hh), float(hh)}, c.loc));
  } else {
    d_.warning(Group::Unsupported, c.loc, c.type, fmt::format("sensor \"{}\" has no pbrt camera: a perspective camera is used", c.type));
    c.type = "perspective";
  }
  // pbrt has no clipping planes (harmless when default); a focus distance without a lens
  // changes nothing.
  in.consume({"nearClip", "near_clip", "farClip", "far_clip", "focusDistance", "focus_distance"});
  report_unused(c, d_, "sensor");
  c.params = std::move(out);
}

// Mitsuba samples time in [shutterOpen, shutterClose] (Mitsuba 3: shutter_open,
// shutter_close), by default a zero-length interval at 0: no motion blur.
// pbrt's default is [0, 1], so animated transforms would blur there: without a Mitsuba
// shutter interval they are fixed at the shutter time instead.
void Converter::shutter(Camera& c, In& in, ParamList& out) {
  const double open = in.num({"shutterOpen", "shutter_open"}).value_or(0);
  const double length = in.num({"shutterClose", "shutter_close"}).value_or(open) - open;
  if (length > 0) {
    out.add(ParamList::make_float("shutteropen", {float(open)}, c.loc));
    out.add(ParamList::make_float("shutterclose", {float(open + length)}, c.loc));
    // pbrt-v4 scales the image by the exposure time (photometry.hpp), Mitsuba does not.
    if (length != 1 && s_.render.film)
      s_.render.film->params.set(ParamList::make_float("iso", {float(100 / length)}, c.loc));
    return;
  }
  const RenderOptions& r = s_.render;
  for_each_transform(s_, [&](const Plugin& holder, AnimatedTransform& t) {
    if (!t.animated()) return;
    const double u = (open - r.shutter_open) / (r.shutter_close - r.shutter_open);
    if (u <= 0) t.set_static(t.start);
    else if (u >= 1) t.set_static(t.end());
    else {
      t.set_static((1 - u) * t.start + u * t.end());
      d_.warning(Group::Approximated, holder.loc, "animation",
                 fmt::format("the shutter opens at time {}, between two keyframes: the transform there is "
                             "interpolated per matrix entry, not as Mitsuba's rotation and scale", open));
    }
  });
}

void Converter::film() {
  if (!s_.render.film) s_.render.film = Plugin{"hdrfilm", {}, {}};
  Plugin& f = *s_.render.film;
  In in{f.params};
  if (auto w = in.num({"width"})) width_ = int(*w);
  if (auto h = in.num({"height"})) height_ = int(*h);
  ParamList out;
  out.add(ParamList::make_int("xresolution", {width_}, f.loc));
  out.add(ParamList::make_int("yresolution", {height_}, f.loc));
  // The crop window in pixels: pbrt-v4's pixelbounds (the downgrade makes it a cropwindow).
  if (auto cw = in.num({"cropWidth", "crop_width"}), ch = in.num({"cropHeight", "crop_height"}); cw || ch) {
    const int x0 = int(in.num({"cropOffsetX", "crop_offset_x"}).value_or(0));
    const int y0 = int(in.num({"cropOffsetY", "crop_offset_y"}).value_or(0));
    const int w = int(cw.value_or(width_ - x0)), h = int(ch.value_or(height_ - y0));
    out.add(ParamList::make_int("pixelbounds", {x0, x0 + w, y0, y0 + h}, f.loc));
  } else {
    in.consume({"cropOffsetX", "crop_offset_x", "cropOffsetY", "crop_offset_y"});  // without a size they crop nothing
  }
  std::string ext = f.type == "ldrfilm" ? "png" : "exr";
  if (auto ff = in.str({"fileFormat", "file_format"})) ext = *ff == "openexr" ? "exr" : *ff;
  out.add(ParamList::make_string("filename", {"scene." + ext}, f.loc));
  if (f.type == "ldrfilm")
    d_.warning(Group::Approximated, f.loc, "ldrfilm", "ldrfilm -> rgb film: pbrt writes an LDR image when the file name says so; tonemapping is sRGB");
  in.consume({"pixelFormat", "pixel_format", "banner", "highQualityEdges", "rfilter"});
  report_unused(f, d_, "film");
  f.type = "rgb";
  f.params = std::move(out);
}

void Converter::filter() {
  if (!s_.render.filter) {  // Mitsuba's default filter
    s_.render.filter = Plugin{s_.dialect == Dialect::Mitsuba3 ? "gaussian" : "gaussian", {}, {}};
  }
  Plugin& f = *s_.render.filter;
  In in{f.params};
  ParamList out;
  std::string t = f.type;
  if (t == "box") {
    out.add(ParamList::make_float("xradius", {0.5f}));
    out.add(ParamList::make_float("yradius", {0.5f}));
  } else if (t == "tent") {
    float r = float(in.num({"radius"}).value_or(1));
    t = "triangle";
    out.add(ParamList::make_float("xradius", {r}));
    out.add(ParamList::make_float("yradius", {r}));
  } else if (t == "gaussian") {
    float sd = float(in.num({"stddev"}).value_or(0.5));
    out.add(ParamList::make_float("sigma", {sd}));
    out.add(ParamList::make_float("xradius", {4 * sd}));
    out.add(ParamList::make_float("yradius", {4 * sd}));
  } else if (t == "mitchell" || t == "catmullrom") {
    float b = float(in.num({"B"}).value_or(t == "mitchell" ? 1.0 / 3 : 0)), c = float(in.num({"C"}).value_or(t == "mitchell" ? 1.0 / 3 : 0.5));
    t = "mitchell";
    out.add(ParamList::make_float("B", {b}));
    out.add(ParamList::make_float("C", {c}));
  } else if (t == "lanczos") {
    float lobes = float(in.num({"lobes"}).value_or(3));
    t = "sinc";
    out.add(ParamList::make_float("tau", {lobes}));
    out.add(ParamList::make_float("xradius", {lobes}));
    out.add(ParamList::make_float("yradius", {lobes}));
  } else {
    d_.warning(Group::Unsupported, f.loc, t, fmt::format("filter \"{}\" has no pbrt equivalent: gaussian is used", t));
    t = "gaussian";
  }
  report_unused(f, d_, "rfilter");
  f.type = t;
  f.params = std::move(out);
}

void Converter::sampler() {
  if (!s_.render.sampler) return;
  Plugin& sp = *s_.render.sampler;
  In in{sp.params};
  ParamList out;
  if (auto n = in.num({"sampleCount", "sample_count"})) out.add(ParamList::make_int("pixelsamples", {int32_t(*n)}));
  std::string t = sp.type;
  if (t == "independent") t = "independent";
  else if (t == "stratified") t = "stratified";
  else if (t == "ldsampler") t = "paddedsobol";
  else if (t == "multijitter" || t == "orthogonal") t = "pmj02bn";
  else if (t == "halton" || t == "hammersley") t = "halton";
  else if (t == "sobol") t = "sobol";
  else {
    d_.warning(Group::Unsupported, sp.loc, t, fmt::format("sampler \"{}\" has no pbrt equivalent: zsobol is used", t));
    t = "zsobol";
  }
  in.consume({"scramble", "seed", "jitter", "dimension"});  // randomization details: the sample count is what matters
  report_unused(sp, d_, "sampler");
  sp.type = t;
  sp.params = std::move(out);
}

void Converter::integrator() {
  unwrap_inner_integrator(s_.render, d_, "pbrt");
  if (!s_.render.integrator) return;
  Plugin& it = *s_.render.integrator;
  In in{it.params};
  ParamList out;
  // Mitsuba counts the emitter vertex: pbrt maxdepth = maxDepth - 1; -1 = unbounded.
  if (auto md = in.num({"maxDepth", "max_depth"})) {
    int v = int(*md);
    if (v < 0) {
      d_.warning(Group::Approximated, it.loc, "maxDepth", "unbounded depth (-1): pbrt needs a number, 1000 is written");
      v = 1001;
    }
    out.add(ParamList::make_int("maxdepth", {std::max(0, v - 1)}, it.loc));
  }
  std::string t = it.type;
  if (t == "path" || t == "volpath" || t == "bdpt") {
  } else if (t == "volpath_simple") {
    t = "volpath";
  } else if (t == "direct") {
    t = "path";
    out.set(ParamList::make_int("maxdepth", {1}));
    // Mitsuba 3's direct integrator weighs each emitter sample of a delta light (point,
    // spot, directional) by 1, not 1/emitter_samples (integrators/direct.cpp: mis is 1 when
    // ds.delta): with n emitter samples such lights render n times as bright (rendered:
    // 4.0x at 4). Mitsuba 0.6's averages them.
    if (s_.dialect == Dialect::Mitsuba3) {
      const double n = in.num({"emitter_samples"}).value_or(in.num({"shading_samples"}).value_or(1));
      if (n > 1) delta_light_factor_ = float(n);
    }
  } else {
    d_.warning(Group::Unsupported, it.loc, t, fmt::format("integrator \"{}\" has no pbrt equivalent: volpath is used", t));
    t = "volpath";
  }
  in.consume({"rrDepth", "rr_depth", "strictNormals", "hide_emitters", "hideEmitters"});
  if (auto he = it.params.get_bool("hide_emitters")) if (*he) d_.warning(Group::Unsupported, it.loc, "hide_emitters", "pbrt cannot hide emitters from the camera");
  report_unused(it, d_, "integrator");
  it.type = t;
  it.params = std::move(out);
}

void Converter::material(uint32_t index) {
  SubjectScope about(Subject::Material);  // --materials=exact
  Material& m = s_.materials[index];
  In in{m.params};
  ParamList out;
  std::string t = m.type;
  auto roughness = [&](bool rough) {
    if (!rough) {
      out.add(ParamList::make_float("roughness", {0}));
      return;
    }
    std::string dist = in.str({"distribution"}).value_or("beckmann");
    if (dist != "ggx")
      d_.warning(Group::Approximated, m.loc, "distribution",
                 fmt::format("pbrt has only the GGX (Trowbridge-Reitz) distribution: {} alpha used as GGX alpha", dist));
    float au = float(in.num({"alphaU", "alpha_u", "alpha"}).value_or(0.1)), av = float(in.num({"alphaV", "alpha_v", "alpha"}).value_or(au));
    out.add(ParamList::make_float("uroughness", {au}));
    out.add(ParamList::make_float("vroughness", {av}));
    out.add(ParamList::make_bool("remaproughness", false));
  };
  auto eta = [&](double int_def) {
    double i = *in.ior({"intIOR", "int_ior"}, int_def, d_, m.loc), e = *in.ior({"extIOR", "ext_ior"}, 1.000277, d_, m.loc);
    return i / e;
  };
  if (t == "diffuse" || t == "roughdiffuse") {
    if (t == "roughdiffuse") d_.warning(Group::Approximated, m.loc, t, "roughdiffuse (Oren-Nayar) -> diffuse");
    in.consume({"alpha"});
    if (auto r = spectrum(in.get({"reflectance"}), "reflectance")) out.add(*r);
    t = "diffuse";
  } else if (t == "dielectric" || t == "roughdielectric" || t == "thindielectric") {
    out.add(ParamList::make_float("eta", {float(eta(1.5046))}, m.loc));
    if (t == "roughdielectric") roughness(true);
    in.consume({"specularReflectance", "specular_reflectance", "specularTransmittance", "specular_transmittance"});
    t = t == "thindielectric" ? "thindielectric" : "dielectric";
  } else if (t == "conductor" || t == "roughconductor") {
    // Mitsuba 0.6's conductor defaults to copper; Mitsuba 3's to material "none": eta 0,
    // k 1, a perfect mirror (conductor.cpp in each). Given eta and k replace the preset's.
    // In 0.6 a given eta or k replaces the preset's one; in 3 it means material "none".
    const bool v3 = s_.dialect == Dialect::Mitsuba3;
    const Param* e = in.get({"eta"});
    const Param* k = in.get({"k"});
    std::string preset = in.str({"material"}).value_or(v3 ? "none" : "Cu");
    if (preset == "none" && !e && !k) {
      out.add(ParamList::make_typed(ParamType::Rgb, "reflectance", {1, 1, 1}, m.loc));  // a perfect mirror
    } else if (preset == "none" || (e && k)) {
      out.add(e ? *spectrum(e, "eta") : ParamList::make_typed(ParamType::Rgb, "eta", {0, 0, 0}, m.loc));
      out.add(k ? *spectrum(k, "k") : ParamList::make_typed(ParamType::Rgb, "k", {1, 1, 1}, m.loc));
    } else {
      static const std::string_view kNamed[] = {"Ag", "Al", "Au", "Cu", "CuZn", "MgO", "TiO2"};
      bool known = std::find(std::begin(kNamed), std::end(kNamed), preset) != std::end(kNamed);
      if (!known) {
        d_.warning(Group::Approximated, m.loc, preset, fmt::format("conductor \"{}\" is not among pbrt-v4's named metals: copper is used", preset));
        preset = "Cu";
      }
      Param pe = ParamList::make_string("eta", {fmt::format("metal-{}-eta", preset)}, m.loc);
      pe.type = ParamType::Spectrum;
      Param pk = ParamList::make_string("k", {fmt::format("metal-{}-k", preset)}, m.loc);
      pk.type = ParamType::Spectrum;
      out.add(e ? *spectrum(e, "eta") : pe);  // 0.6: one given, the other from the preset
      out.add(k ? *spectrum(k, "k") : pk);
    }
    roughness(t == "roughconductor");
    in.consume({"extEta", "ext_eta"});
    t = "conductor";
    // specularReflectance s scales the reflection. pbrt's conductor has no such factor, but
    // mix(black diffuse, conductor) choosing the conductor with probability s is the same
    // in expectation (DESIGN.md §3; without it Bitterli's veach-mis is 32 % darker).
    if (const Param* sr = in.get({"specularReflectance", "specular_reflectance"})) {
      std::optional<float> s;
      const auto& f = sr->floats;
      if (sr->strings.empty() && sr->type != ParamType::Texture && !f.empty()) {
        if (f.size() == 3) s = (f[0] + f[1] + f[2]) / 3;
        else if (f.size() == 1) s = f[0];
        if (f.size() == 3 && !(f[0] == f[1] && f[1] == f[2]))
          d_.warning(Group::Approximated, sr->loc, sr->name, "a colored specular reflectance is applied as its mean (pbrt's mix weight is a number)");
      }
      if (!s) {
        d_.warning(Group::Approximated, sr->loc, sr->name, "a textured specular reflectance is not converted: dropped");
      } else if (*s != 1) {
        Material cond;
        cond.type = "conductor";
        cond.name = m.name + "_conductor";
        cond.loc = m.loc;
        cond.params = std::move(out);
        Material black;
        black.type = "diffuse";
        black.name = m.name + "_black";
        black.loc = m.loc;
        black.params.add(ParamList::make_typed(ParamType::Rgb, "reflectance", {0, 0, 0}, m.loc));
        report_unused(m, d_, "bsdf");
        const std::string cond_name = cond.name, black_name = black.name;
        const float amount = *s;
        add_material(std::move(black), index);
        add_material(std::move(cond), index);
        Material& mm = s_.materials[index];  // the vector may have moved
        mm.type = "mix";
        mm.params = ParamList();
        mm.params.add(ParamList::make_string("materials", {black_name, cond_name}, mm.loc));
        mm.params.add(ParamList::make_float("amount", {amount}, mm.loc));
        return;
      }
    }
  } else if (t == "plastic" || t == "roughplastic") {
    if (auto r = spectrum(in.get({"diffuseReflectance", "diffuse_reflectance"}), "reflectance")) out.add(*r);
    else out.add(ParamList::make_typed(ParamType::Rgb, "reflectance", {0.5f, 0.5f, 0.5f}, m.loc));
    out.add(ParamList::make_float("eta", {float(eta(1.49))}, m.loc));
    roughness(t == "roughplastic");
    in.consume({"nonlinear"});
    if (in.get({"specularReflectance", "specular_reflectance"}))
      d_.warning(Group::Approximated, m.loc, "specularReflectance", "pbrt's coateddiffuse has no specular reflectance factor: dropped");
    d_.warning(Group::Approximated, m.loc, t, fmt::format("{} -> coateddiffuse (diffuse base under a dielectric coat)", t));
    t = "coateddiffuse";
  } else if (t == "twosided") {
    // pbrt materials are two-sided: the wrapped BSDF replaces this one (resolved in run()).
    in.consume({"bsdf"});
    return;
  } else if (t == "null") {
    t = "interface";
  } else if (t == "phong" || t == "ward") {
    // A glossy lobe over a diffuse one: coateddiffuse is pbrt-v4's nearest. Phong's
    // exponent as a Beckmann alpha sqrt(2 / (n + 2)) (Walter et al. 2007), used as GGX alpha.
    double alpha;
    if (t == "phong") {
      alpha = std::sqrt(2 / (in.num({"exponent"}).value_or(30) + 2));
    } else {
      const double au = in.num({"alphaU", "alpha_u"}).value_or(0.1);
      alpha = std::sqrt(au * in.num({"alphaV", "alpha_v"}).value_or(au));
    }
    if (auto r = spectrum(in.get({"diffuseReflectance", "diffuse_reflectance"}), "reflectance")) out.add(*r);
    else out.add(ParamList::make_typed(ParamType::Rgb, "reflectance", {0.5f, 0.5f, 0.5f}, m.loc));
    out.add(ParamList::make_float("roughness", {float(alpha)}, m.loc));
    out.add(ParamList::make_bool("remaproughness", false, m.loc));
    in.consume({"specularReflectance", "specular_reflectance", "variant"});
    d_.warning(Group::Approximated, m.loc, t,
               fmt::format("{} -> coateddiffuse with alpha {:.4g}: a dielectric coat instead of the {} lobe (its specular "
                           "reflectance is dropped)",
                           t, alpha, t));
    t = "coateddiffuse";
  } else if (t == "mixturebsdf" || t == "blendbsdf") {
    // pbrt-v4's mix picks its second material with probability `amount`.
    std::vector<std::string> kids;
    for (auto& q : m.params.items())
      if (q.type == ParamType::String && q.spelled_type == "ref") {
        q.looked_up = true;
        kids.push_back(q.strings[0]);
      }
    float amount = 0.5f;
    bool ok = kids.size() == 2;
    if (t == "blendbsdf") {
      const Param* w = in.get({"weight"});
      if (w && !w->floats.empty()) amount = w->floats[0];
      else if (w) d_.warning(Group::Approximated, w->loc, "weight", "a textured blend weight is not converted: 0.5 is used");
    } else if (auto ws = in.str({"weights"})) {
      const std::vector<double> v = parse_number_list(*ws, ",;").value_or(std::vector<double>{});
      ok = ok && v.size() == 2 && v[0] + v[1] > 0;
      if (ok) amount = v[1] / (v[0] + v[1]);
      if (ok && v[0] + v[1] < 0.999f)
        d_.warning(Group::Approximated, m.loc, "weights", "weights summing to less than 1: pbrt's mix always sums to 1 (absorption lost)");
    }
    if (!ok) {
      d_.warning(Group::Unsupported, m.loc, t, fmt::format("{} of other than two BSDFs has no pbrt form yet: diffuse 0.5 is used", t));
      m.params = ParamList();
      m.type = "diffuse";
      return;
    }
    out.add(ParamList::make_string("materials", kids, m.loc));
    out.add(ParamList::make_float("amount", {amount}, m.loc));
    t = "mix";
  } else if (t == "coating" || t == "roughcoating") {
    // A dielectric coat: coateddiffuse over a diffuse base, coatedconductor over a conductor.
    auto inner_name = in.str({"bsdf"});
    uint32_t inner = inner_name ? materials_.find(*inner_name) : kNone;
    for (int guard = 0; inner != kNone && s_.materials[inner].type == "twosided" && guard < 8; ++guard) {
      auto n = s_.materials[inner].params.get_string("bsdf");
      inner = n ? materials_.find(*n) : kNone;
    }
    const std::string base = inner == kNone ? "" : s_.materials[inner].type;
    const float coat_eta = float(eta(1.5046));
    const std::string from = t;
    if (base == "diffuse") {
      if (auto r = spectrum(s_.materials[inner].params.find("reflectance"), "reflectance")) out.add(*r);
      out.add(ParamList::make_float("eta", {coat_eta}, m.loc));
      roughness(t == "roughcoating");
      t = "coateddiffuse";
    } else if (base == "conductor") {
      // The base is converted already (it comes first): its pbrt-v4 parameters, renamed
      // for coatedconductor (conductor.eta, k, reflectance, conductor.u/vroughness).
      for (const Param& q : s_.materials[inner].params.items()) {
        Param c = q;
        if (q.name == "eta") c.name = "conductor.eta";
        else if (q.name == "uroughness") c.name = "conductor.uroughness";
        else if (q.name == "vroughness") c.name = "conductor.vroughness";
        else if (q.name == "remaproughness") continue;
        out.add(std::move(c));
      }
      out.add(ParamList::make_float("interface.eta", {coat_eta}, m.loc));
      const double ia = t == "roughcoating" ? in.num({"alpha"}).value_or(0.1) : 0;
      out.add(ParamList::make_float("interface.roughness", {float(ia)}, m.loc));
      out.add(ParamList::make_bool("remaproughness", false, m.loc));
      t = "coatedconductor";
    } else {
      d_.warning(Group::Unsupported, m.loc, t,
                 fmt::format("a coat over \"{}\" has no pbrt form: diffuse 0.5 is used", base.empty() ? "nothing" : base));
      m.params = ParamList();
      m.type = "diffuse";
      return;
    }
    in.consume({"distribution", "alpha"});
    if (in.num({"thickness"}).value_or(1) != 1 || in.get({"sigmaA", "sigma_a"}))
      d_.warning(Group::Approximated, m.loc, "thickness", "the coat's absorption (sigmaA, thickness) is dropped");
    in.consume({"thickness", "sigmaA", "sigma_a"});
    d_.warning(Group::Approximated, m.loc, from,
               fmt::format("{} -> {}: the same layers; pbrt-v4 simulates them stochastically, Mitsuba with a closed form",
                           from, t));
  } else if (t == "mask") {
    // pbrt cuts out with the shape's alpha: the shapes using this material get it.
    auto inner_name = in.str({"bsdf"});
    const Param* op = in.get({"opacity"});
    std::optional<Param> alpha;
    if (op && !op->floats.empty() && op->strings.empty()) {
      const auto& f = op->floats;
      alpha = ParamList::make_float("alpha", {f.size() == 3 ? (f[0] + f[1] + f[2]) / 3 : f[0]}, op->loc);
    } else if (op && op->type == ParamType::Texture && !op->strings.empty()) {
      // pbrt's alpha reads a float texture: a float copy of the (spectrum) texture, made in run().
      alpha = ParamList::make_texture("alpha", op->strings[0], op->loc);
    } else if (op) {
      d_.warning(Group::Approximated, op->loc, "opacity", "this opacity is not converted: the mask is dropped");
    } else {
      alpha = ParamList::make_float("alpha", {0.5f}, m.loc);  // Mitsuba's default opacity
    }
    if (alpha) mask_alpha_.push_back({index, *alpha});
    // The material passes through to its inner BSDF, as twosided does (resolved in run()).
    m.type = "twosided";
    m.params = ParamList();
    if (inner_name) m.params.add(ParamList::make_string("bsdf", {*inner_name}, m.loc));
    return;
  } else if (t == "bumpmap" || t == "normalmap") {
    // pbrt puts a bump map (a float "displacement" texture) or a normal map (an image file)
    // on the material itself: a copy of the wrapped material gets it, and this one passes
    // through to the copy (as twosided does).
    std::string inner_name, tex;
    for (auto& q : m.params.items()) {
      q.looked_up = true;
      if (q.type == ParamType::String && q.spelled_type == "ref" && inner_name.empty()) inner_name = q.strings[0];
      if (q.type == ParamType::Texture && !q.strings.empty()) tex = q.strings[0];
    }
    uint32_t inner = inner_name.empty() ? kNone : materials_.find(inner_name);
    for (int guard = 0; inner != kNone && s_.materials[inner].type == "twosided" && guard < 8; ++guard) {
      auto n = s_.materials[inner].params.get_string("bsdf");
      inner = n ? materials_.find(*n) : kNone;
    }
    const uint32_t ti = tex.empty() ? kNone : textures_.find(tex);
    if (inner == kNone || ti == kNone) {
      d_.warning(Group::Unsupported, m.loc, t, fmt::format("{} without a texture and a BSDF: dropped", t));
      m.type = "twosided";
      m.params = ParamList();
      if (!inner_name.empty()) m.params.add(ParamList::make_string("bsdf", {inner_name}, m.loc));
      return;
    }
    Material copy = s_.materials[inner];
    copy.name = m.name + "_" + (t == "bumpmap" ? "bumped" : "normalmapped");
    if (t == "bumpmap") {
      const std::string ft = float_texture(tex);
      copy.params.set(ParamList::make_texture("displacement", ft, m.loc));
      d_.warning(Group::Approximated, m.loc, "bumpmap",
                 "bumpmap -> displacement: Mitsuba and pbrt scale bump heights differently; check the strength");
    } else {
      auto file = s_.textures[ti].params.get_string("filename");
      if (!file || s_.textures[ti].type != "imagemap") {
        d_.warning(Group::Unsupported, m.loc, "normalmap", "a normal map that is not an image file has no pbrt form: dropped");
      } else {
        copy.params.set(ParamList::make_string("normalmap", {*file}, m.loc));
        // pbrt-v4 reads a normal map at (u, 1 - v) with no uv transform: the same texels as
        // Mitsuba only when the bitmap's uv transform was that flip (its imagemap has none).
        const ParamList& tp = s_.textures[ti].params;
        if (tp.has("uscale") || tp.has("vscale") || tp.has("udelta") || tp.has("vdelta"))
          d_.warning(Group::Approximated, m.loc, "normalmap",
                     "pbrt-v4 reads normal maps at (u, 1 - v) without a uv transform; Mitsuba reads this one through its "
                     "to_uv (at (u, v) when none): the map lands elsewhere (flipped vertically when Mitsuba has no to_uv)");
      }
    }
    const std::string copy_name = copy.name;
    add_material(std::move(copy), index);
    Material& mm = s_.materials[index];
    mm.type = "twosided";
    mm.params = ParamList();
    mm.params.add(ParamList::make_string("bsdf", {copy_name}, mm.loc));
    return;
  } else if (t == "principled") {
    // No principled BSDF in pbrt-v4: its two ends, a conductor for metallic 1 and a coated
    // diffuse otherwise.
    const double metallic = in.num({"metallic"}).value_or(0);
    const double rough = in.num({"roughness"}).value_or(0.5);
    if (auto r = spectrum(in.get({"base_color", "baseColor"}), "reflectance")) out.add(*r);
    else out.add(ParamList::make_typed(ParamType::Rgb, "reflectance", {0.5f, 0.5f, 0.5f}, m.loc));
    if (metallic >= 0.5) {
      t = "conductor";
    } else {
      out.add(ParamList::make_float("eta", {float(in.num({"eta"}).value_or(1.5))}, m.loc));
      t = "coateddiffuse";
    }
    // The principled roughness is perceptual: alpha = roughness^2 (Burley 2012).
    out.add(ParamList::make_float("roughness", {float(rough * rough)}, m.loc));
    out.add(ParamList::make_bool("remaproughness", false, m.loc));
    in.consume({"specular", "spec_tint", "specTint", "anisotropic", "sheen", "sheen_tint", "clearcoat", "clearcoat_gloss",
                "spec_trans", "specTrans"});
    d_.warning(Group::Approximated, m.loc, "principled",
               fmt::format("principled -> {} (metallic {}): pbrt-v4 has no principled BSDF; sheen, clearcoat, "
                           "transmission and anisotropy are dropped",
                           t, metallic));
  } else {
    d_.warning(Group::Unsupported, m.loc, t, fmt::format("bsdf \"{}\" has no pbrt equivalent yet: diffuse 0.5 is used", t));
    m.params = ParamList();
    m.type = "diffuse";
    return;
  }
  report_unused(m, d_, "bsdf");
  m.type = t;
  m.params = std::move(out);
}

void Converter::shape(Shape& sh) {
  In in{sh.params};
  ParamList out;
  const bool flip = sh.params.get_bool("flipNormals").value_or(sh.params.get_bool("flip_normals").value_or(false));
  // An animated shape keeps its transform; a static one is baked into world space.
  const bool animated = sh.object_to_world.animated();
  const Mat4 m = animated ? Mat4::Identity() : sh.object_to_world.start;
  // The shape's own frame, under its (possibly animated) transform.
  auto frame = [&](const Mat4& local) {
    sh.object_to_world = AnimatedTransform(sh.object_to_world.start * local, sh.object_to_world.end() * local);
  };
  auto mesh = [&](std::vector<Vec3> pts, std::vector<int32_t> idx, std::vector<Vec3> n, std::vector<float> uv) {
    // Vertices in world space, as Bitterli's converter writes them; unit normals from
    // M^-T (DESIGN.md §3). A flipped Mitsuba shape reverses winding and normals.
    Eigen::Matrix3d nm = m.block<3, 3>(0, 0).inverse().transpose();
    std::vector<float> P, N;
    for (auto& p : pts) {
      Vec3 w = m.block<3, 3>(0, 0) * p + m.block<3, 1>(0, 3);
      P.insert(P.end(), {float(w.x()), float(w.y()), float(w.z())});
    }
    for (auto& v : n) {
      Vec3 w = (nm * v).normalized() * (flip ? -1.0 : 1.0);
      N.insert(N.end(), {float(w.x()), float(w.y()), float(w.z())});
    }
    if (flip)
      for (size_t i = 0; i + 2 < idx.size(); i += 3) std::swap(idx[i + 1], idx[i + 2]);
    out.add(ParamList::make_int("indices", std::move(idx), sh.loc));
    out.add(ParamList::make_typed(ParamType::Point3, "P", std::move(P), sh.loc));
    out.add(ParamList::make_typed(ParamType::Normal3, "N", std::move(N), sh.loc));
    out.add(ParamList::make_typed(ParamType::Point2, "uv", std::move(uv), sh.loc));
    if (!animated) sh.object_to_world = AnimatedTransform{};
    sh.type = "trianglemesh";
  };
  in.consume({"flipNormals", "flip_normals"});
  if (sh.type == "rectangle" || sh.type == "cube") in.consume({"faceNormals", "face_normals"});  // flat faces already
  if (sh.type == "rectangle") {
    mesh({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {0, 1, 2, 0, 2, 3}, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
         {0, 0, 1, 0, 1, 1, 0, 1});
  } else if (sh.type == "cube") {
    std::vector<Vec3> pts, nrm;
    std::vector<int32_t> idx;
    std::vector<float> uv;
    for (int axis = 0; axis < 3; ++axis)
      for (int sign : {-1, 1}) {
        Vec3 n = Vec3::Zero();
        n[axis] = sign;
        Vec3 u = Vec3::Zero(), v = Vec3::Zero();
        u[(axis + 1) % 3] = 1;
        v[(axis + 2) % 3] = 1;
        if (sign < 0) std::swap(u, v);  // keep (u, v, n) right-handed: outward winding
        int32_t base = int32_t(pts.size());
        for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
          pts.push_back(n + a * u + b * v);
          nrm.push_back(n);
          uv.insert(uv.end(), {float(a > 0), float(b > 0)});
        }
        idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      }
    mesh(pts, idx, nrm, uv);
  } else if (sh.type == "sphere") {
    const Param* c = in.get({"center"});
    Vec3 center = three_values(c, Vec3::Zero());
    out.add(ParamList::make_float("radius", {float(in.num({"radius"}).value_or(1))}, sh.loc));
    // Mitsuba's sphere has v = 0 at +z, pbrt's at -z: a mirror in z gives the same uv at
    // the same point. pbrt's normal then follows the mirrored frame inward unless reversed
    // (reverseOrientation ^ transformSwapsHandedness). Mitsuba 0.6's points out unless
    // flipNormals; Mitsuba 3's also turns in under a to_world that swaps handedness (its
    // decomposition of to_world; checked by rendering).
    const bool source_swaps = sh.object_to_world.start.block<3, 3>(0, 0).determinant() < 0;
    const bool inward = flip != (s_.dialect == Dialect::Mitsuba3 && source_swaps);
    // pbrt samples a sphere light with its normal flipped by ReverseOrientation only, not
    // by a transform that swaps handedness (Sphere::Sample), while intersections flip for
    // both: a sphere light under a mirroring transform gets no direct light to anything. A
    // sphere light's transform is kept proper, then (a sphere is symmetric), at the cost of
    // v = 1 - v for a textured one. Other textured spheres take the mirror; untextured ones
    // take it only to make a mirroring transform proper (as pbrt -> Mitsuba does).
    const bool textured = material_uses_textures(s_, sh.material);
    bool mirrored = textured || source_swaps;
    if (sh.area_light != kNone) {
      mirrored = source_swaps;  // the mirror makes the transform proper exactly when it was not
      if (textured && !mirrored)
        d_.warning(Group::Approximated, sh.loc, "sphere",
                   "a textured sphere light under a mirroring transform: pbrt's sphere lights need a proper one; the texture's v is 1 - v");
    }
    Mat4 mirror = Mat4::Identity();
    if (mirrored) mirror(2, 2) = -1;
    frame(translate(center) * mirror);
    const bool swaps = sh.object_to_world.start.block<3, 3>(0, 0).determinant() < 0;
    sh.reverse_orientation = inward != swaps;
  } else if (sh.type == "disk") {
    out.add(ParamList::make_float("radius", {1}, sh.loc));
    if (material_uses_textures(s_, sh.material))
      d_.warning(Group::Approximated, sh.loc, "disk",
                 "a textured disk: Mitsuba's disk uv is (radius, angle), pbrt's (angle, 1 - radius): the texture lands elsewhere");
    sh.reverse_orientation = flip;
  } else if (sh.type == "cylinder") {
    const Param* a = in.get({"p0"});
    const Param* b = in.get({"p1"});
    Vec3 p0 = three_values(a, Vec3(0, 0, 0));
    Vec3 p1 = three_values(b, Vec3(0, 0, 1));
    double len = (p1 - p0).norm();
    // A frame with z along p1 - p0; pbrt's cylinder spans z in [0, len].
    Vec3 z = (p1 - p0) / len, x = std::abs(z.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    x = (x - z * z.dot(x)).normalized();
    frame(frame_matrix(x, z.cross(x), z, p0));
    out.add(ParamList::make_float("radius", {float(in.num({"radius"}).value_or(1))}, sh.loc));
    out.add(ParamList::make_float("zmin", {0}, sh.loc));
    out.add(ParamList::make_float("zmax", {float(len)}, sh.loc));
    sh.reverse_orientation = flip;
  } else if (sh.type == "ply") {
    if (auto f = in.str({"filename"})) out.add(ParamList::make_string("filename", {*f}, sh.loc));
    // Left for passes/plan_mitsuba_meshes too, which keeps the file or, where Mitsuba's
    // normals differ from the file's (face_normals, or none in the file), writes it anew.
    if (in.flag({"faceNormals", "face_normals"}).value_or(false)) out.add(ParamList::make_bool("face_normals", true, sh.loc));
    in.consume({"faceNormals", "face_normals"});
    // Mitsuba takes a mesh's face normal from its world-space winding; pbrt flips that when
    // the transform swaps handedness (reverseOrientation ^ transformSwapsHandedness).
    sh.reverse_orientation = flip != (sh.object_to_world.start.block<3, 3>(0, 0).determinant() < 0);
  } else if (sh.type == "obj" || sh.type == "serialized") {
    // Left for passes/plan_mitsuba_meshes, which reads the file and writes it as PLY.
    in.consume({"filename", "faceNormals", "face_normals", "flipTexCoords", "flip_tex_coords", "shapeIndex", "shape_index",
                "maxSmoothAngle", "max_smooth_angle"});
    sh.reverse_orientation = flip != (sh.object_to_world.start.block<3, 3>(0, 0).determinant() < 0);  // as for "ply"
    report_unused(sh, d_, "shape");
    return;
  } else {
    d_.warning(Group::Unsupported, sh.loc, sh.type,
               fmt::format("shape \"{}\" has no pbrt equivalent yet: dropped", sh.type));
    sh.type.clear();
    return;
  }
  report_unused(sh, d_, "shape");
  sh.params = std::move(out);
}

void Converter::area_light(AreaLight& a) {
  In in{a.params};
  ParamList out;
  light_spectrum(in.get({"radiance"}), "L", out);
  if (a.type != "area") d_.warning(Group::Unsupported, a.loc, a.type, fmt::format("emitter \"{}\" on a shape: read as area", a.type));
  report_unused(a, d_, "emitter");
  a.type = "diffuse";
  a.params = std::move(out);
}

void Converter::light(Light& l) {
  In in{l.params};
  ParamList out;
  std::string t = l.type;
  if (t == "point") {
    light_spectrum(in.get({"intensity"}), "I", out);
    if (const Param* p = in.get({"position"})) out.add(ParamList::make_typed(ParamType::Point3, "from", p->floats, l.loc));
  } else if (t == "spot") {
    light_spectrum(in.get({"intensity"}), "I", out);
    double cutoff = in.num({"cutoffAngle", "cutoff_angle"}).value_or(20);
    double beam = in.num({"beamWidth", "beam_width"}).value_or(cutoff * 3 / 4);
    out.add(ParamList::make_float("coneangle", {float(cutoff)}));
    out.add(ParamList::make_float("conedeltaangle", {float(cutoff - beam)}));
    // Mitsuba's spot shines along +z of to_world, as pbrt's does from (0,0,0) to (0,0,1).
    if (in.get({"cutoffAngle", "cutoff_angle"}))
      d_.warning(Group::Approximated, l.loc, "spot", "spot falloff: Mitsuba interpolates linearly in angle, pbrt smoothly in cosine");
  } else if (t == "directional") {
    light_spectrum(in.get({"irradiance"}), "L", out);
    Vec3 dir(0, 0, 1);
    dir = three_values(in.get({"direction"}), dir);
    out.add(ParamList::make_typed(ParamType::Point3, "from", {0, 0, 0}));
    out.add(ParamList::make_typed(ParamType::Point3, "to", {float(dir.x()), float(dir.y()), float(dir.z())}));
    t = "distant";
  } else if (t == "sun" || t == "sunsky" || t == "sky") {
    // The sun as a distant light from sunDirection with L = sunScale (what Bitterli's
    // converter writes; the sun's radiance from the sky model is not computed). The sky
    // needs an environment map rendered from the model: not made here.
    if (t != "sky") {
      // Towards the sun, in world space: sunDirection as given, else from the place and
      // time (Mitsuba's defaults: Tokyo, 2010-07-10 15:00) in the emitter's frame.
      Vec3 dir;
      if (const Param* p = in.get({"sunDirection", "sun_direction"}); p && p->floats.size() == 3) {
        dir = Vec3(p->floats[0], p->floats[1], p->floats[2]);
      } else {
        SunTime when;
        when.latitude = in.num({"latitude"}).value_or(when.latitude);
        when.longitude = in.num({"longitude"}).value_or(when.longitude);
        when.timezone = in.num({"timezone"}).value_or(when.timezone);
        when.year = int(in.num({"year"}).value_or(when.year));
        when.month = int(in.num({"month"}).value_or(when.month));
        when.day = int(in.num({"day"}).value_or(when.day));
        when.hour = in.num({"hour"}).value_or(when.hour);
        when.minute = in.num({"minute"}).value_or(when.minute);
        when.second = in.num({"second"}).value_or(when.second);
        const Vec3 local = sun_direction_local(sun_angles(when), s_.dialect == Dialect::Mitsuba3);
        dir = (l.light_to_world.start.block<3, 3>(0, 0) * local).normalized();
        if (local.dot(s_.dialect == Dialect::Mitsuba3 ? Vec3(0, 0, 1) : Vec3(0, 1, 0)) < 0)
          d_.warning(Group::Approximated, l.loc, "hour", "the sun is below the horizon at this place and time: its light comes from below");
      }
      l.light_to_world = AnimatedTransform();  // `dir` is in world space
      in.consume({"latitude", "longitude", "timezone", "year", "month", "day", "hour", "minute", "second"});
      const float s = float(in.num({"sunScale", "sun_scale"}).value_or(1));
      out.add(ParamList::make_typed(ParamType::Point3, "from", {float(dir.x()), float(dir.y()), float(dir.z())}, l.loc));
      out.add(ParamList::make_typed(ParamType::Point3, "to", {0, 0, 0}, l.loc));
      out.add(ParamList::make_typed(ParamType::Rgb, "L", {s, s, s}, l.loc));
      d_.warning(Group::Approximated, l.loc, "sun",
                 "the sun -> a distant light with L = sunScale: its color and radiance from the sky model are not computed");
    }
    if (t != "sun")
      d_.warning(Group::Unsupported, l.loc, "sky",
                 "the sky of a sunsky needs an environment map rendered from the sky model: dropped");
    in.consume({"turbidity", "skyScale", "sky_scale", "sunRadiusScale", "sun_radius_scale", "albedo", "stretch", "resolution",
                "extend", "sun_aperture"});
    if (t == "sky") {
      l.type.clear();
      return;
    }
    t = "distant";
  } else if (t == "constant") {
    light_spectrum(in.get({"radiance"}), "L", out);
    t = "infinite";
  } else if (t == "envmap") {
    if (auto f = in.str({"filename"})) out.add(ParamList::make_string("filename", {*f}, l.loc));
    if (auto sc = in.num({"scale"})) out.add(ParamList::make_float("scale", {float(*sc)}));
    // DESIGN.md §3: pbrt's equirect frame = Mitsuba's with P(x,y,z) = (y, z, -x); no translation.
    Mat4 p = Mat4::Zero();
    p(0, 1) = 1;
    p(1, 2) = 1;
    p(2, 0) = -1;
    p(3, 3) = 1;
    Mat4 mrot = l.light_to_world.start;
    mrot.block<3, 1>(0, 3).setZero();
    Mat4 w = mrot * p;
    l.light_to_world = AnimatedTransform(w, w);
    t = "infinite";
  } else {
    d_.warning(Group::Unsupported, l.loc, t, fmt::format("emitter \"{}\" has no pbrt equivalent yet: dropped", t));
    l.type.clear();
    return;
  }
  if (delta_light_factor_ != 1 && (t == "point" || t == "spot" || t == "distant")) {
    if (Param* sc = out.find("scale"); sc && sc->type == ParamType::Float && !sc->floats.empty()) sc->floats[0] *= delta_light_factor_;
    else out.add(ParamList::make_float("scale", {delta_light_factor_}, l.loc));
    d_.warning(Group::Approximated, l.loc, t,
               fmt::format("Mitsuba 3's direct integrator counts a delta light once per emitter sample: this light is {:g} times "
                           "as bright in the output, as Mitsuba 3 renders it",
                           delta_light_factor_));
  }
  report_unused(l, d_, "emitter");
  l.type = t;
  l.params = std::move(out);
}

// Mitsuba's homogeneous medium (sigma_a and sigma_s in 0.6, or sigma_t and albedo; a
// scale) with a phase function as pbrt's homogeneous medium (sigma_a, sigma_s, scale, g).
void Converter::medium(Medium& m) {
  In in{m.params};
  ParamList out;
  if (m.type != "homogeneous") {
    d_.warning(Group::Unsupported, m.loc, m.type, fmt::format("medium \"{}\" has no pbrt equivalent yet: kept as it is", m.type));
    return;
  }
  auto rgb3 = [&](const Param* p, float def) -> std::optional<std::array<float, 3>> {
    if (!p) return std::array<float, 3>{def, def, def};
    if (p->type == ParamType::Texture || (p->type == ParamType::String && p->spelled_type == "ref")) return std::nullopt;
    if (p->floats.size() >= 3 && p->type == ParamType::Rgb) return std::array<float, 3>{p->floats[0], p->floats[1], p->floats[2]};
    if (p->floats.size() == 1) return std::array<float, 3>{p->floats[0], p->floats[0], p->floats[0]};
    return std::nullopt;
  };
  const Param* sa = in.get({"sigmaA", "sigma_a"});
  const Param* ss = in.get({"sigmaS", "sigma_s"});
  const Param* st = in.get({"sigmaT", "sigma_t"});
  const Param* al = in.get({"albedo"});
  std::optional<std::array<float, 3>> a, s;
  if (st || al) {
    auto t = rgb3(st, 1), b = rgb3(al, 0.75f);
    if (t && b) {
      s = std::array<float, 3>{(*t)[0] * (*b)[0], (*t)[1] * (*b)[1], (*t)[2] * (*b)[2]};
      a = std::array<float, 3>{(*t)[0] - (*s)[0], (*t)[1] - (*s)[1], (*t)[2] - (*s)[2]};
    }
  } else {
    // Without coefficients Mitsuba 0.6 takes a measured preset (its `material`, "skin1" by
    // default): not converted; 1 is used where a coefficient is missing, and said.
    if (!sa || !ss)
      d_.warning(Group::Approximated, m.loc, "sigma",
                 "a missing sigma_a or sigma_s (Mitsuba 0.6: from its material preset) is taken as 1");
    a = rgb3(sa, 1);
    s = rgb3(ss, 1);
  }
  if (!a || !s) {
    d_.warning(Group::Unsupported, m.loc, "sigma", "a textured or spectral medium coefficient is not converted: kept");
    return;
  }
  out.add(ParamList::make_typed(ParamType::Rgb, "sigma_a", {(*a)[0], (*a)[1], (*a)[2]}, m.loc));
  out.add(ParamList::make_typed(ParamType::Rgb, "sigma_s", {(*s)[0], (*s)[1], (*s)[2]}, m.loc));
  if (auto sc = in.num({"scale", "density"})) out.add(ParamList::make_float("scale", {float(*sc)}, m.loc));
  if (m.phase) {
    In ph{m.phase->params};
    if (m.phase->type == "hg") out.add(ParamList::make_float("g", {float(ph.num({"g"}).value_or(0.8))}, m.loc));
    else if (m.phase->type != "isotropic")
      d_.warning(Group::Approximated, m.phase->loc, m.phase->type,
                 fmt::format("pbrt's media scatter with Henyey-Greenstein only: phase \"{}\" as isotropic", m.phase->type));
    m.phase.reset();
  }
  report_unused(m, d_, "medium");
  m.params = std::move(out);
}

void Converter::texture(Texture& t) {
  In in{t.params};
  ParamList out;
  // The uv transform: 0.6's u' = u·uscale + uoffset, or Mitsuba 3's to_uv (scale and
  // translation; a rotation or shear has no pbrt form), as pbrt's uscale/udelta (s = su·u + du),
  // times `k` checks per unit. Images: Mitsuba looks up (u, v) with v = 0 at the image's
  // top row, pbrt with v = 0 at its bottom (pbrt-v3 flips images at load, pbrt-v4 reads at
  // 1 - t): `flip_v` makes pbrt's t = 1 - v' so that both read the same texel at the same uv.
  auto uv = [&](double k, bool flip_v = false) {
    double su = in.num({"uscale"}).value_or(1), sv = in.num({"vscale"}).value_or(1);
    double du = in.num({"uoffset"}).value_or(0), dv = in.num({"voffset"}).value_or(0);
    if (const Param* m = in.get({"to_uv", "toUV"}); m && m->floats.size() == 16) {
      const auto& f = m->floats;  // row-major
      su = f[0], sv = f[5], du = f[3], dv = f[7];
      if (f[1] != 0 || f[4] != 0)
        d_.warning(Group::Unsupported, m->loc, m->name, "a rotated or sheared uv transform has no pbrt form: its scale and offset are kept");
    }
    if (flip_v) sv = -sv, dv = 1 - dv;
    if (su * k != 1 || sv * k != 1 || du != 0 || dv != 0) {
      out.add(ParamList::make_float("uscale", {float(k * su)}, t.loc));
      out.add(ParamList::make_float("vscale", {float(k * sv)}, t.loc));
      out.add(ParamList::make_float("udelta", {float(k * du)}, t.loc));
      out.add(ParamList::make_float("vdelta", {float(k * dv)}, t.loc));
    }
  };
  if (t.type == "bitmap") {
    if (auto f = in.str({"filename"})) out.add(ParamList::make_string("filename", {*f}, t.loc));
    uv(1, /*flip_v=*/true);
    if (auto ft = in.str({"filterType", "filter_type"})) {
      const std::string f = *ft == "nearest" ? "point" : *ft;  // ewa, trilinear, bilinear as they are
      out.add(ParamList::make_string("filter", {f}, t.loc));
    }
    if (auto wm = in.str({"wrapMode", "wrap_mode", "wrapModeU", "wrap_mode_u"})) {
      std::string w = *wm == "zero" ? "black" : *wm == "clamp" ? "clamp" : "repeat";
      if (*wm == "mirror" || *wm == "one")
        d_.warning(Group::Approximated, t.loc, "wrap_mode", fmt::format("wrap mode \"{}\" -> repeat (pbrt has repeat, black, clamp)", *wm));
      out.add(ParamList::make_string("wrap", {w}, t.loc));
    }
    // Encoding: Mitsuba 3 decodes the file as it says unless raw; 0.6 by gamma.
    if (in.get({"raw"}) && in.get({"raw"})->ints.size() && in.get({"raw"})->ints[0]) out.add(ParamList::make_string("encoding", {"linear"}, t.loc));
    if (auto g = in.num({"gamma"})) {
      if (*g == 1) out.add(ParamList::make_string("encoding", {"linear"}, t.loc));
      else if (*g > 0) out.add(ParamList::make_string("encoding", {fmt::format("gamma {}", *g)}, t.loc));
    }
    in.consume({"cache", "maxAnisotropy", "max_anisotropy"});
    t.type = "imagemap";
  } else if (t.type == "checkerboard") {
    // DESIGN.md: Mitsuba has 2 checks per unit uv and color0 in cell (0,0); pbrt 1 and tex1.
    if (auto c0 = spectrum(in.get({"color0"}), "tex1")) out.add(*c0);
    else out.add(ParamList::make_typed(ParamType::Rgb, "tex1", {0.4f, 0.4f, 0.4f}, t.loc));  // Mitsuba's defaults
    if (auto c1 = spectrum(in.get({"color1"}), "tex2")) out.add(*c1);
    else out.add(ParamList::make_typed(ParamType::Rgb, "tex2", {0.2f, 0.2f, 0.2f}, t.loc));
    uv(2);
    // Mitsuba point-samples its checkerboard: pbrt-v3's aamode "none" (pbrt-v4 has no such
    // choice and filters; legalize-pbrt reports it there).
    out.add(ParamList::make_string("aamode", {"none"}, t.loc));
  } else {
    d_.warning(Group::Unsupported, t.loc, t.type, fmt::format("texture \"{}\" has no pbrt equivalent yet: constant 0.5", t.type));
    t.type = "constant";
    t.params = ParamList();
    t.params.add(ParamList::make_typed(ParamType::Rgb, "value", {0.5f, 0.5f, 0.5f}));
    return;
  }
  report_unused(t, d_, "texture");
  t.params = std::move(out);
}

void Converter::run() {
  film();  // first: the camera's fov needs the film's aspect
  camera();
  filter();
  sampler();
  integrator();
  for (auto& t : s_.textures) texture(t);
  const size_t n_materials = s_.materials.size();  // the conversion may add some
  for (uint32_t i = 0; i < n_materials; ++i) material(i);
  for (auto& m : s_.media) medium(m);
  // twosided: shapes use the wrapped material; a shape with a one-sided BSDF is black from
  // behind in Mitsuba and not in pbrt.
  // (A mask is a pass-through too; its opacity goes to the shapes as alpha.)
  // Resolved once per material (shapes share materials; name lookups are linear).
  std::vector<const Param*> mask_of(s_.materials.size(), nullptr);
  for (auto& [mask, a] : mask_alpha_) mask_of[mask] = &a;
  constexpr uint32_t kUnresolved = kNone - 1;
  std::vector<std::pair<uint32_t, const Param*>> resolved(s_.materials.size(), {kUnresolved, nullptr});
  auto resolve_alpha = [&](uint32_t start, const Param** alpha) {
    if (start == kNone) return kNone;
    auto& r = resolved[start];
    if (r.first == kUnresolved) {
      uint32_t i = start;
      const Param* a = nullptr;
      for (int guard = 0; i != kNone && s_.materials[i].type == "twosided" && guard < 8; ++guard) {
        if (mask_of[i]) a = mask_of[i];
        auto inner = s_.materials[i].params.get_string("bsdf");
        i = inner ? materials_.find(*inner) : kNone;
      }
      r = {i, a};
    }
    if (alpha && r.second) *alpha = r.second;
    return r.first;
  };
  auto resolve = [&](uint32_t i) { return resolve_alpha(i, nullptr); };
  // Converts the shape with its material resolved, and a mask's opacity as its alpha.
  auto convert_shape = [&](Shape& sh) {
    const Param* alpha = nullptr;
    sh.material = resolve_alpha(sh.material, &alpha);
    shape(sh);
    if (alpha && !sh.type.empty()) sh.params.set(*alpha);
  };
  // Textured mask opacities: pbrt's alpha is a float texture, Mitsuba's opacity any texture.
  for (auto& [mask, a] : mask_alpha_) {
    if (a.type != ParamType::Texture) continue;
    if (std::string name = float_texture(a.strings[0]); !name.empty()) a.strings = {name};
  }
  // Mix operands name materials that may be wrappers: point them at what they wrap. Which
  // one is kept as an index, and named below, once names settle.
  struct MixOperand { uint32_t mix; size_t operand; uint32_t material; };
  std::vector<MixOperand> mix_operands;
  for (uint32_t k = 0; k < s_.materials.size(); ++k)
    if (s_.materials[k].type == "mix")
      if (Param* ops = s_.materials[k].params.find("materials"))
        for (size_t j = 0; j < ops->strings.size(); ++j)
          if (uint32_t i = resolve(materials_.find(ops->strings[j])); i != kNone) mix_operands.push_back({k, j, i});
  // A one-sided BSDF differs from pbrt's two-sided materials only where its back shows:
  // never on a closed sphere or cube, and not for a black diffuse (black from both sides,
  // as on most emitters).
  auto back_shows = [&](const Shape& sh) {
    if (sh.type == "sphere" || sh.type == "cube") return false;
    const Material& m = s_.materials[sh.material];
    if (m.type != "diffuse") return true;
    const Param* r = m.params.find("reflectance");
    const bool constant = r && (r->type == ParamType::Rgb || r->type == ParamType::Float ||
                                (r->type == ParamType::Spectrum && r->floats.size() == 1 && r->strings.empty()));
    return !constant || std::any_of(r->floats.begin(), r->floats.end(), [](float v) { return v != 0; });
  };
  for (auto& sh : s_.shapes) {
    bool two = sh.material != kNone && s_.materials[sh.material].type == "twosided";
    if (sh.material != kNone && !two && s_.materials[sh.material].type != "interface" && back_shows(sh))
      d_.warning(Group::Approximated, sh.loc, "one-sided",
                 "a Mitsuba BSDF not wrapped in twosided is black from behind; pbrt materials are two-sided");
    convert_shape(sh);
  }
  // Shapegroups become pbrt objects: the same conversion, in the group's space.
  for (auto& od : s_.objects)
    for (auto& sh : od.shapes) convert_shape(sh);
  for (auto& a : s_.area_lights) area_light(a);
  for (auto& l : s_.lights) light(l);
  // Materials the conversion made (a mix's parts, a bumped copy) go just before the one that
  // uses them (before the wrappers leave the order).
  for (auto& [existing, fresh] : inserted_before_) {
    auto it = std::find_if(s_.order.begin(), s_.order.end(), [&, existing = existing](const EntityRef& e) {
      return e.kind == EntityRef::Kind::Material && e.index == existing;
    });
    s_.order.insert(it, {EntityRef::Kind::Material, fresh});
  }
  // Drop what could not be converted, keeping `order` consistent; twosided wrappers go too.
  s_.drop_untyped_shapes();
  std::erase_if(s_.order, [&](EntityRef& e) {
    if (e.kind == EntityRef::Kind::Light && s_.lights[e.index].type.empty()) return true;
    if (e.kind == EntityRef::Kind::Material && s_.materials[e.index].type == "twosided") return true;
    return false;
  });
  // The wrapped BSDF takes its wrapper's name (what the file called the material); the
  // wrapper itself is gone from the scene.
  for (auto& m : s_.materials) {
    if (m.type != "twosided") continue;
    auto inner = m.params.get_string("bsdf");
    uint32_t i = inner ? s_.find_material(*inner) : kNone;
    if (i != kNone && s_.materials[i].name.rfind(m.name + "_", 0) == 0) {  // a derived name
      std::string name = m.name;
      m.name = name + "_twosided";
      s_.materials[i].name = name;
    }
    m.type.clear();  // no longer a material (legalization and printing skip it)
    m.params = ParamList();
  }
  for (const MixOperand& o : mix_operands)
    s_.materials[o.mix].params.find("materials")->strings[o.operand] = s_.materials[o.material].name;
  s_.dialect = Dialect::PbrtV4;
}

}  // namespace

void mitsuba_to_pbrt(PassContext& ctx) {
  if (ctx.scene.dialect != Dialect::Mitsuba06 && ctx.scene.dialect != Dialect::Mitsuba3) return;
  decode_srgb_params(ctx.scene);  // pbrt's rgb is linear
  Converter c(ctx.scene, ctx.diags);
  c.run();
}

}  // namespace scenec
