#include "passes/pbrt_to_mitsuba.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <Eigen/QR>
#include <fmt/format.h>

#include "passes/mitsuba_sigma_t.hpp"
#include "passes/photometry.hpp"
#include "passes/plugin_walk.hpp"
#include "passes/tessellate.hpp"
#include "ir/matrix_param.hpp"
#include "ir/name_index.hpp"
#include "passes/plugin_edit.hpp"
#include "passes/roughness.hpp"

namespace scenec {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Reads pbrt parameters, marking each as used; what is left is reported.
struct In {
  const ParamList& p;
  const Param* get(std::string_view n) const { return p.find(n); }
  std::optional<double> num(std::string_view n) const {
    const Param* q = get(n);
    if (!q) return std::nullopt;
    if (!q->floats.empty()) return q->floats[0];
    if (!q->ints.empty()) return q->ints[0];
    return std::nullopt;
  }
  std::optional<std::string> str(std::string_view n) const {
    const Param* q = get(n);
    return q && !q->strings.empty() ? std::optional(q->strings[0]) : std::nullopt;
  }
  bool flag(std::string_view n, bool def) const {
    const Param* q = get(n);
    return q && q->type == ParamType::Bool && !q->ints.empty() ? q->ints[0] != 0 : def;
  }
  void consume(std::initializer_list<std::string_view> names) const {
    for (auto n : names) p.find(n);
  }
};

void forget_lookups(Plugin& p) {
  for (auto& q : p.params.items()) q.looked_up = false;
}

void report_unused(const Plugin& p, DiagnosticEngine& d, std::string_view what) {
  report_unused_params(p, d, what, "Mitsuba");
}

Param rgb(std::string name, float r, float g, float b, SourceLoc loc = {}) {
  return ParamList::make_typed(ParamType::Rgb, std::move(name), {r, g, b}, loc);
}


class Converter {
 public:
  Converter(Scene& s, DiagnosticEngine& d, bool from_v3) : s_(s), d_(d), from_v3_(from_v3) {}
  void run();

 private:
  // A spectrum-valued pbrt parameter (rgb, blackbody, texture, named spectrum) as a
  // Mitsuba one, times `scale`; nullopt (reported) when it has no Mitsuba form.
  std::optional<Param> spectrum(const Param* q, std::string name, float scale = 1) {
    if (!q) return std::nullopt;
    Param p = *q;
    p.name = std::move(name);
    p.spelled_type = {};
    p.looked_up = false;
    switch (q->type) {
      case ParamType::Rgb:
        for (float& f : p.floats) f *= scale;
        return p;
      case ParamType::Float:
        if (q->floats.empty()) return std::nullopt;
        return rgb(p.name, q->floats[0] * scale, q->floats[0] * scale, q->floats[0] * scale, q->loc);
      case ParamType::Texture:
        if (scale != 1)
          d_.warning(Group::Approximated, q->loc, p.name, "a scale on a textured value is dropped (Mitsuba 3 has no scale texture)");
        return p;
      case ParamType::Blackbody: {
        // pbrt-v4 normalizes a light's blackbody to luminance 1; Mitsuba 3 has no blackbody
        // element (its blackbody spectrum renders in spectral variants only): its sRGB colour.
        if (q->floats.empty()) return std::nullopt;
        const auto c = blackbody_rgb(q->floats[0]);
        d_.warning(Group::Approximated, q->loc, p.name,
                   fmt::format("blackbody {} K -> its sRGB colour at the same luminance ({:.4g}, {:.4g}, {:.4g})", q->floats[0],
                               c[0], c[1], c[2]));
        return rgb(p.name, float(c[0] * scale), float(c[1] * scale), float(c[2] * scale), q->loc);
      }
      case ParamType::Spectrum:
        if (!q->floats.empty()) {
          p.spelled_type = "wavelengths";
          for (size_t i = 1; i < p.floats.size(); i += 2) p.floats[i] *= scale;
          return p;
        }
        [[fallthrough]];
      default:
        d_.warning(Group::Unsupported, q->loc, p.name,
                   fmt::format("{} \"{}\" has no Mitsuba form yet: dropped", param_type_name(q->type), p.name));
        return std::nullopt;
    }
  }

  // A light's spectrum: pbrt-v4 renders a sampled one divided by its luminance (lights.cpp,
  // `scale /= SpectrumToPhotometric(L)`; an RGB one is divided by its illuminant's, which
  // leaves it as written), Mitsuba as written: the luminance leaves the values.
  std::optional<Param> light_spectrum(const Param* q, std::string name, float scale) {
    if (q && q->type == ParamType::Spectrum && q->floats.size() >= 2 && q->strings.empty()) {
      const double y = sampled_spectrum_luminance(q->floats);
      if (y > 0) scale = float(scale / y);
    }
    return spectrum(q, std::move(name), scale);
  }

  void film();
  void camera();
  void fold_camera_scale(Camera& c, double fov);
  void filter();
  void sampler();
  void integrator();
  void texture(Texture& t);
  void material(uint32_t index);
  void shape(Shape& sh);
  void light(Light& l);
  void area_light(AreaLight& a);
  void medium(Medium& m);
  void unique_medium_ids();

  Scene& s_;
  double exposure_ = 1;  // pbrt-v4's image scale (film()), carried by the emitters
  // Definitions by name: looked up per shape and material. The pass appends (wrappers,
  // masks) and names only unnamed materials ("material_N"), which no lookup asks for.
  NameIndex<Material> materials_{s_.materials};
  NameIndex<Texture> textures_{s_.textures};
  NameIndex<Medium> media_{s_.media};
  const Medium* find_medium(std::string_view name) {
    const uint32_t i = media_.find(name);
    return i == kNone ? nullptr : &s_.media[i];
  }
  DiagnosticEngine& d_;
  bool from_v3_;  // environment maps are equirectangular already
  int width_ = 1280, height_ = 720;  // pbrt-v4's film defaults
  // Materials that got a twosided wrapper: index of the wrapped BSDF, to print first.
  std::vector<uint32_t> inner_of_;
  std::vector<uint32_t> masks_;
  std::vector<uint32_t> bump_of_;     // per material: its bumpmap or normalmap BSDF, printed after the inner one
  std::vector<uint32_t> texture_of_;  // per material: a texture made for it (a normal map), printed before it
  std::map<std::string, Param> constant_of_;  // constant textures, by name: their users take the value
};

void Converter::film() {
  if (!s_.render.film) return;
  Plugin& f = *s_.render.film;
  forget_lookups(f);
  In in{f.params};
  ParamList out;
  width_ = int(in.num("xresolution").value_or(1280));
  height_ = int(in.num("yresolution").value_or(720));
  out.add(ParamList::make_int("width", {width_}, f.loc));
  out.add(ParamList::make_int("height", {height_}, f.loc));
  if (const Param* pb = in.get("pixelbounds"); pb && pb->ints.size() == 4) {
    out.add(ParamList::make_int("crop_offset_x", {pb->ints[0]}, pb->loc));
    out.add(ParamList::make_int("crop_offset_y", {pb->ints[2]}, pb->loc));
    out.add(ParamList::make_int("crop_width", {pb->ints[1] - pb->ints[0]}, pb->loc));
    out.add(ParamList::make_int("crop_height", {pb->ints[3] - pb->ints[2]}, pb->loc));
  } else if (const Param* c = in.get("cropwindow"); c && c->floats.size() == 4) {
    int x0 = int(std::ceil(width_ * c->floats[0])), x1 = int(std::ceil(width_ * c->floats[1]));
    int y0 = int(std::ceil(height_ * c->floats[2])), y1 = int(std::ceil(height_ * c->floats[3]));
    out.add(ParamList::make_int("crop_offset_x", {x0}, c->loc));
    out.add(ParamList::make_int("crop_offset_y", {y0}, c->loc));
    out.add(ParamList::make_int("crop_width", {x1 - x0}, c->loc));
    out.add(ParamList::make_int("crop_height", {y1 - y0}, c->loc));
  }
  // The file name is the renderer's command line's business in Mitsuba.
  in.consume({"filename"});
  // pbrt-v4 scales the image by iso / 100 and the exposure time (photometry.hpp); Mitsuba's
  // films have no such factor.
  // films have no such factor. The image is linear in the lights: every emitter is scaled
  // by it instead, which renders the same image.
  const double exposure = in.num("iso").value_or(100) / 100 * camera_exposure_time(s_.render);
  in.consume({"iso"});
  if (std::abs(exposure - 1) > 1e-6) {
    exposure_ = exposure;
    d_.note(Group::Approximated, f.loc, "iso",
            fmt::format("pbrt-v4 scales this image by {:g} (iso / 100 x exposure time); Mitsuba's film has no such "
                        "factor: every emitter is scaled by it instead",
                        exposure));
  }
  if (f.type != "rgb" && f.type != "gbuffer")
    d_.warning(Group::Approximated, f.loc, f.type, fmt::format("film \"{}\" -> hdrfilm (RGB)", f.type));
  report_unused(f, d_, "film");
  f.type = "hdrfilm";
  f.params = std::move(out);
}

// Mitsuba refuses scale and shear in a perspective camera's to_world (perspective.cpp:
// "Scale factors in the camera-to-world transformation are not allowed!"); pbrt applies
// them to the rays. With the linear part M = Q·R (Q orthonormal, R upper triangular with a
// positive diagonal), the ray through screen point (x, y) runs along
// Q·((r11 x + r12 y) t + r13, r22 y t + r23, r33) for t = tan(fov / 2): R is a screen window
// scaled by r11/r33 and r22/r33 and shifted by r13/(r33 t) and r23/(r33 t), plus a shear r12
// that no window expresses (reported). The camera keeps Q, the window takes the rest.
void Converter::fold_camera_scale(Camera& c, double fov) {
  const Eigen::Matrix3d m = c.camera_to_world.start.block<3, 3>(0, 0);
  // A rotation printed at float precision is orthonormal to about 1e-7: that is not a scale.
  if ((m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-5) return;
  if (c.camera_to_world.animated()) {
    d_.warning(Group::Unsupported, c.loc, "camera",
               "an animated camera transform with scale or shear: Mitsuba refuses them, and they are kept");
    return;
  }
  Eigen::HouseholderQR<Eigen::Matrix3d> qr(m);
  Eigen::Matrix3d q = qr.householderQ(), r = qr.matrixQR().triangularView<Eigen::Upper>();
  for (int i = 0; i < 3; ++i)
    if (r(i, i) < 0) r.row(i) *= -1, q.col(i) *= -1;
  const double t = std::tan(fov * kDeg / 2), a = double(width_) / height_;
  double x0 = a > 1 ? -a : -1, x1 = -x0, y0 = a > 1 ? -1 : -1 / a, y1 = -y0;
  if (const Param* sw = c.params.find("screenwindow"); sw && sw->floats.size() == 4)
    x0 = sw->floats[0], x1 = sw->floats[1], y0 = sw->floats[2], y1 = sw->floats[3];
  if (std::abs(r(0, 1)) > 1e-9 * r(0, 0))
    d_.warning(Group::Unsupported, c.loc, "camera",
               fmt::format("the camera transform shears the image (x += {:.4g} y): no Mitsuba camera does that; the shear is dropped",
                           r(0, 1) / r(0, 0)));
  const double sx = r(0, 0) / r(2, 2), sy = r(1, 1) / r(2, 2), ox = r(0, 2) / (r(2, 2) * t), oy = r(1, 2) / (r(2, 2) * t);
  const std::vector<float> w{float(sx * x0 + ox), float(sx * x1 + ox), float(sy * y0 + oy), float(sy * y1 + oy)};
  c.params.set(ParamList::make_typed(ParamType::Float, "screenwindow", w, c.loc));
  Mat4 n = c.camera_to_world.start;
  n.block<3, 3>(0, 0) = q;
  c.camera_to_world = AnimatedTransform(n, n);
  d_.note(Group::Approximated, c.loc, "camera",
          "the camera transform's scale moves into the screen window (Mitsuba's to_world must be a rotation)");
}

void Converter::camera() {
  if (!s_.render.camera) return;
  Camera& c = *s_.render.camera;
  forget_lookups(c);
  In in{c.params};
  ParamList out;
  // Time: only animated transforms see it (Mitsuba 0.6's <animation>).
  bool animated = false;
  for_each_transform(s_, [&](const Plugin&, AnimatedTransform& t) { animated |= t.animated(); });
  // Written when anything moves, or when the scene says it (converting again keeps it).
  if (animated || in.get("shutteropen") || in.get("shutterclose")) {
    out.add(ParamList::make_float("shutter_open", {float(in.num("shutteropen").value_or(0))}, c.loc));
    out.add(ParamList::make_float("shutter_close", {float(in.num("shutterclose").value_or(1))}, c.loc));
  }
  in.consume({"shutteropen", "shutterclose"});
  if (c.type == "perspective") {
    const double fov = in.num("fov").value_or(90);
    const double lens = in.num("lensradius").value_or(0);
    fold_camera_scale(c, fov);
    if (const Param* sw = in.get("screenwindow"); sw && sw->floats.size() == 4) {
      // The screen window in units of tan(fov / 2) of the shorter axis: its width spans the
      // image, so Mitsuba's fov is along x; its center is Mitsuba 3's principal point offset,
      // in units of the (cropped) image size, y downward (perspective.cpp adds it to the
      // position sample).
      const double x0 = sw->floats[0], x1 = sw->floats[1], y0 = sw->floats[2], y1 = sw->floats[3];
      const double a = double(width_) / height_;
      out.add(ParamList::make_float("fov", {float(2 * std::atan(std::tan(fov * kDeg / 2) * (x1 - x0) / 2) / kDeg)}, c.loc));
      out.add(ParamList::make_string("fov_axis", {"x"}, c.loc));
      if (std::abs((x1 - x0) / (y1 - y0) - a) > 1e-6 * a)
        d_.warning(Group::Approximated, sw->loc, "screenwindow",
                   "the screen window's aspect differs from the film's: Mitsuba keeps square pixels (the width is kept)");
      double rx = 1, ry = 1;  // the crop's share of the image
      if (const Plugin* f = s_.render.film ? &*s_.render.film : nullptr) {
        rx = f->params.get_int("crop_width").value_or(width_) / double(width_);
        ry = f->params.get_int("crop_height").value_or(height_) / double(height_);
      }
      const double ox = (x0 + x1) / 2 / (x1 - x0) / rx, oy = -(y0 + y1) / 2 / (y1 - y0) / ry;
      if (std::abs(ox) > 1e-9 || std::abs(oy) > 1e-9) {
        if (lens > 0)
          d_.warning(Group::Unsupported, sw->loc, "screenwindow",
                     "an off-center screen window with a lens: Mitsuba's thinlens has no principal point offset: centered");
        else {
          out.add(ParamList::make_float("principal_point_offset_x", {float(ox)}, sw->loc));
          out.add(ParamList::make_float("principal_point_offset_y", {float(oy)}, sw->loc));
        }
      }
    } else {
      // pbrt's fov spans the shorter image axis: Mitsuba's fov_axis "smaller" (DESIGN.md §3).
      out.add(ParamList::make_float("fov", {float(fov)}, c.loc));
      out.add(ParamList::make_string("fov_axis", {"smaller"}, c.loc));
    }
    if (lens > 0) {
      c.type = "thinlens";
      out.add(ParamList::make_float("aperture_radius", {float(lens)}, c.loc));
      out.add(ParamList::make_float("focus_distance", {float(in.num("focaldistance").value_or(1e6))}, c.loc));
    } else {
      in.consume({"focaldistance"});
    }
  } else if (c.type == "orthographic") {
    // pbrt sees the screen window (default: [-a, a] x [-1, 1] for a = W/H >= 1, the shorter
    // axis spanning [-1, 1]); Mitsuba sees [-1, 1] x [-1/a, 1/a] scaled by its to_world
    // (the inverse of mitsuba_to_pbrt's rule): the scale goes into the camera's frame.
    const double a = double(width_) / height_;
    double x0 = a >= 1 ? -a : -1, x1 = -x0, y0 = a >= 1 ? -1 : -1 / a, y1 = -y0;
    if (const Param* sw = in.get("screenwindow"); sw && sw->floats.size() == 4)
      x0 = sw->floats[0], x1 = sw->floats[1], y0 = sw->floats[2], y1 = sw->floats[3];
    const double hw = (x1 - x0) / 2, hh = (y1 - y0) / 2;
    if (std::abs(hw / hh - a) > 1e-6 * a)
      d_.warning(Group::Approximated, c.loc, "screenwindow",
                 "the screen window's aspect differs from the film's: Mitsuba's follows the film (the height is kept)");
    Mat4 m = c.camera_to_world.start;
    // An off-center window is a camera moved in its own plane (screen units are camera
    // units in an orthographic view).
    m.block<3, 1>(0, 3) += m.block<3, 1>(0, 0) * ((x0 + x1) / 2) + m.block<3, 1>(0, 1) * ((y0 + y1) / 2);
    m.block<3, 1>(0, 0) *= hh * a;
    m.block<3, 1>(0, 1) *= hh * a;
    c.camera_to_world = AnimatedTransform(m, m);
    in.consume({"lensradius", "focaldistance"});
  } else {
    d_.warning(Group::Unsupported, c.loc, c.type,
               fmt::format("camera \"{}\" has no Mitsuba equivalent yet: perspective with a 90° fov is used", c.type));
    c.params = ParamList();
    c.type = "perspective";
    c.params.add(ParamList::make_float("fov", {90}, c.loc));
    c.params.add(ParamList::make_string("fov_axis", {"smaller"}, c.loc));
    return;
  }
  in.consume({"frameaspectratio"});
  report_unused(c, d_, "camera");
  c.params = std::move(out);

}

void Converter::filter() {
  if (!s_.render.filter) return;
  Plugin& f = *s_.render.filter;
  forget_lookups(f);
  In in{f.params};
  ParamList out;
  std::string t = f.type;
  if (t == "gaussian") {
    out.add(ParamList::make_float("stddev", {float(in.num("sigma").value_or(0.5))}, f.loc));
    in.consume({"xradius", "yradius"});  // Mitsuba's gaussian reaches 4 stddev
  } else if (t == "box") {
    in.consume({"xradius", "yradius"});
  } else if (t == "triangle") {
    t = "tent";
    in.consume({"xradius", "yradius"});
  } else if (t == "mitchell") {
    out.add(ParamList::make_float("B", {float(in.num("B").value_or(1.0 / 3))}, f.loc));
    out.add(ParamList::make_float("C", {float(in.num("C").value_or(1.0 / 3))}, f.loc));
    in.consume({"xradius", "yradius"});
  } else if (t == "sinc") {
    t = "lanczos";
    out.add(ParamList::make_int("lobes", {int(in.num("tau").value_or(3))}, f.loc));
    in.consume({"xradius", "yradius"});
  } else {
    d_.warning(Group::Unsupported, f.loc, t, fmt::format("filter \"{}\" -> gaussian", t));
    t = "gaussian";
  }
  // Mitsuba's box has radius 0.5 and its tent radius 1 (pbrt-v4's defaults: 0.5 and 2).
  if (f.type == "box" || f.type == "triangle") {
    const double want = f.type == "box" ? 0.5 : 1, def = f.type == "box" ? 0.5 : 2;
    const double rx = in.num("xradius").value_or(def), ry = in.num("yradius").value_or(def);
    if (rx != want || ry != want)
      d_.warning(Group::Approximated, f.loc, "xradius",
                 fmt::format("Mitsuba's {} filter has radius {}; this one has {} x {}", t, want, rx, ry));
  }
  report_unused(f, d_, "filter");
  f.type = t;
  f.params = std::move(out);
}

void Converter::sampler() {
  if (!s_.render.sampler) return;
  Plugin& p = *s_.render.sampler;
  forget_lookups(p);
  In in{p.params};
  ParamList out;
  int spp = int(in.num("pixelsamples").value_or(16));
  std::string t = p.type;
  if (t == "stratified") {
    spp = int(in.num("xsamples").value_or(4) * in.num("ysamples").value_or(4));
    in.consume({"jitter"});
  } else if (t != "independent") {
    // halton, sobol, zsobol, paddedsobol, pmj02bn: low-discrepancy sequences.
    d_.warning(Group::Approximated, p.loc, t,
               fmt::format("sampler \"{}\" -> ldsampler: the same expected image, other noise", t));
    t = "ldsampler";
    in.consume({"randomization", "seed"});
  }
  in.consume({"seed"});
  out.add(ParamList::make_int("sample_count", {spp}, p.loc));
  report_unused(p, d_, "sampler");
  p.type = t;
  p.params = std::move(out);
}

void Converter::integrator() {
  // pbrt renders with volpath (maxdepth 5) when a scene names no integrator; Mitsuba's
  // command line refuses such a scene ("No integrator specified"): pbrt's default, written.
  if (!s_.render.integrator) s_.render.integrator = Plugin{"volpath", {}, {}};
  Plugin& p = *s_.render.integrator;
  forget_lookups(p);
  In in{p.params};
  ParamList out;
  std::string t = p.type;
  // DESIGN.md §3: Mitsuba's max_depth counts the emitter vertex: pbrt maxdepth + 1.
  const int depth = int(in.num("maxdepth").value_or(5));
  out.add(ParamList::make_int("max_depth", {depth < 0 ? -1 : depth + 1}, p.loc));
  in.consume({"regularize", "lightsampler"});
  if (t == "volpath") {
  } else if (t == "path" || t == "simplepath") {
    t = "path";
  } else if (t == "bdpt" || t == "mlt" || t == "sppm" || t == "lightpath" || t == "simplevolpath" || t == "randomwalk") {
    d_.warning(Group::Approximated, p.loc, t, fmt::format("integrator \"{}\" -> path: the same image, other noise", t));
    t = t == "simplevolpath" ? "volpath" : "path";
    std::erase_if(p.params.items(), [](const Param& q) { return q.name != "maxdepth"; });
  } else {
    d_.warning(Group::Unsupported, p.loc, t, fmt::format("integrator \"{}\" has no Mitsuba equivalent: path is used", t));
    t = "path";
    p.params = ParamList();
  }
  report_unused(p, d_, "integrator");
  p.type = t;
  p.params = std::move(out);
}

void Converter::texture(Texture& t) {
  if (t.type.empty()) return;  // dropped by an earlier pass
  // pbrt keeps the transform at a texture's definition for its 3D patterns; Mitsuba's
  // textures are 2D and refuse a to_world ("unreferenced property").
  t.object_to_world = AnimatedTransform();
  forget_lookups(t);
  In in{t.params};
  ParamList out;
  // pbrt's (s, t) = (su·u + du, sv·v + dv): Mitsuba's to_uv = translate(d)·scale(s). Images
  // are read with t = 0 at the bottom row in pbrt, v = 0 at the top in Mitsuba: `flip_v`
  // adds v' = 1 - t so that both read the same texel at the same uv.
  auto uv = [&](double k, bool flip_v = false) {
    double su = in.num("uscale").value_or(1), sv = in.num("vscale").value_or(1);
    double du = in.num("udelta").value_or(0), dv = in.num("vdelta").value_or(0);
    if (flip_v) sv = -sv, dv = 1 - dv;
    if (su * k == 1 && sv * k == 1 && du * k == 0 && dv * k == 0) return;
    Mat4 m = Mat4::Identity();
    m(0, 0) = su * k;
    m(1, 1) = sv * k;
    m(0, 3) = du * k;
    m(1, 3) = dv * k;
    out.add(make_matrix_param("to_uv", m, t.loc));
  };
  if (auto mapping = in.str("mapping"); mapping && *mapping != "uv")
    d_.warning(Group::Unsupported, t.loc, *mapping, fmt::format("texture mapping \"{}\": Mitsuba textures use the uv mapping", *mapping));
  if (t.type == "imagemap") {
    if (auto f = in.str("filename")) out.add(ParamList::make_string("filename", {*f}, t.loc));
    if (auto filter = in.str("filter"); filter && *filter == "point")
      out.add(ParamList::make_string("filter_type", {"nearest"}, t.loc));
    if (auto wrap = in.str("wrap")) {
      if (*wrap == "black")
        d_.warning(Group::Approximated, t.loc, "wrap", "wrap \"black\" -> clamp (Mitsuba has repeat, mirror, clamp)");
      out.add(ParamList::make_string("wrap_mode", {*wrap == "repeat" ? "repeat" : "clamp"}, t.loc));
    }
    if (auto enc = in.str("encoding"); enc && *enc == "linear") out.add(ParamList::make_bool("raw", true, t.loc));
    if (auto sc = in.num("scale"); sc && *sc != 1)
      d_.warning(Group::Approximated, t.loc, "scale", "imagemap \"scale\" dropped: Mitsuba 3 has no scale texture");
    if (in.flag("invert", false))
      d_.warning(Group::Unsupported, t.loc, "invert", "imagemap \"invert\" has no Mitsuba form: dropped");
    uv(1, /*flip_v=*/true);
    t.type = "bitmap";
  } else if (t.type == "checkerboard" && in.num("dimension").value_or(2) == 2) {
    // DESIGN.md §3: pbrt has one check per unit and tex1 in the even cell, Mitsuba two and color0.
    if (auto c0 = spectrum(in.get("tex1"), "color0")) out.add(*c0);
    else out.add(rgb("color0", 1, 1, 1, t.loc));
    if (auto c1 = spectrum(in.get("tex2"), "color1")) out.add(*c1);
    else out.add(rgb("color1", 0, 0, 0, t.loc));
    uv(0.5);
    in.consume({"dimension"});
    // pbrt box-filters a 2D checkerboard over each pixel (pbrt-v4 always, pbrt-v3 unless
    // aamode "none"); Mitsuba's is point-sampled: at a few pixels per check the edges
    // differ (rendered: 3.7x the noise at 8 x 8 checks in 64 pixels).
    if ((s_.read_from == Dialect::PbrtV3 || s_.read_from == Dialect::PbrtV4) && in.str("aamode").value_or("closedform") != "none")
      d_.warning(Group::Approximated, t.loc, "checkerboard",
                 "checkerboard: pbrt filters it over each pixel, Mitsuba point-samples it (the edges alias)");
    in.consume({"aamode"});
  } else if (t.type == "constant" && in.get("value") && !in.get("value")->floats.empty() &&
             in.get("value")->type != ParamType::Texture) {
    // A constant: its users take the value itself (below), exactly.
    constant_of_[t.name] = *in.get("value");
    t.type.clear();
    return;
  } else {
    d_.warning(Group::Unsupported, t.loc, t.type,
               fmt::format("texture \"{}\" has no Mitsuba 3 equivalent yet: a 0.5 gray bitmap would be needed; the texture "
                           "is replaced by the constant 0.5 where it is used",
                           t.type));
    t.type.clear();  // the users' references are replaced below
    return;
  }
  report_unused(t, d_, "texture");
  t.params = std::move(out);
}

void Converter::material(uint32_t index) {
  SubjectScope about(Subject::Material);  // --materials=exact
  Material& m = s_.materials[index];
  forget_lookups(m);
  if (m.type == "coatedconductor") {
    // Mitsuba 3 has no coated conductor (0.6's coating is not written either): the metal
    // under the coat, its own parameters, without the clear coat's extra reflection.
    const bool coat_reported = [&] {
      for (const Param& q : m.params.items())
        if (q.name.rfind("interface.", 0) == 0 || q.name == "thickness" || q.name == "albedo" || q.name == "g") return true;
      return false;
    }();
    d_.warning(Group::Approximated, m.loc, "coatedconductor",
               fmt::format("coatedconductor -> the conductor under the coat (Mitsuba has no coated metal): the clear "
                           "coat ({}) is left out", coat_reported ? "its reflection and its parameters" : "its reflection"));
    ParamList metal;
    for (Param& q : m.params.items()) {
      if (q.name.rfind("conductor.", 0) == 0) q.name = q.name.substr(10);
      else if (q.name != "reflectance" && q.name != "remaproughness" && q.name != "normalmap" && q.name != "displacement") continue;
      metal.add(std::move(q));
    }
    m.params = std::move(metal);
    m.type = "conductor";
  }
  In in{m.params};
  ParamList out;
  std::string t = m.type;
  bool wrap = true;  // pbrt materials are two-sided; Mitsuba's reflecting BSDFs are not
  auto tex_or_value = [&](std::string_view from, std::string to, float r, float g, float b) {
    if (auto p = spectrum(in.get(from), to)) out.add(*p);
    else out.add(rgb(to, r, g, b, m.loc));
  };
  auto roughness = [&]() -> std::optional<std::pair<double, double>> {
    const Param* u = in.get("uroughness");
    const Param* v = in.get("vroughness");
    const Param* r = in.get("roughness");
    if (!u && !v && !r) return std::nullopt;
    if ((u && u->type == ParamType::Texture) || (v && v->type == ParamType::Texture) || (r && r->type == ParamType::Texture)) {
      d_.warning(Group::Unsupported, m.loc, "roughness", "textured roughness is not converted yet: smooth is used");
      return std::nullopt;
    }
    const double ru = u ? u->floats[0] : r ? r->floats[0] : 0;
    const double rv = v ? v->floats[0] : r ? r->floats[0] : 0;
    const bool remap = in.flag("remaproughness", true);
    const double au = remap ? pbrt_v4_roughness_to_alpha(ru) : ru, av = remap ? pbrt_v4_roughness_to_alpha(rv) : rv;
    if (au == 0 && av == 0) return std::nullopt;
    return std::pair{au, av};
  };
  auto add_alpha = [&](std::pair<double, double> a) {
    out.add(ParamList::make_string("distribution", {"ggx"}, m.loc));  // pbrt's Trowbridge-Reitz
    if (a.first == a.second) out.add(ParamList::make_float("alpha", {float(a.first)}, m.loc));
    else {
      out.add(ParamList::make_float("alpha_u", {float(a.first)}, m.loc));
      out.add(ParamList::make_float("alpha_v", {float(a.second)}, m.loc));
    }
  };
  auto eta = [&](double def) {
    const Param* e = in.get("eta");
    if (e && e->type == ParamType::Float && !e->floats.empty()) return double(e->floats[0]);
    if (e) d_.warning(Group::Approximated, e->loc, "eta", "a spectral or textured eta is not converted: 1.5 is used");
    return def;
  };
  if (t == "diffuse") {
    tex_or_value("reflectance", "reflectance", 0.5f, 0.5f, 0.5f);
  } else if (t == "dielectric" || t == "thindielectric") {
    wrap = false;  // refraction is two-sided in Mitsuba too
    const double e = eta(1.5);
    auto r = t == "dielectric" ? roughness() : std::nullopt;
    if (t == "dielectric" && r) {
      t = "roughdielectric";
      add_alpha(*r);
    }
    in.consume({"remaproughness"});
    // Mitsuba's ext_ior defaults to air (1.000277); pbrt's outside is vacuum.
    out.add(ParamList::make_float("int_ior", {float(e)}, m.loc));
    out.add(ParamList::make_float("ext_ior", {1}, m.loc));
  } else if (t == "conductor") {
    const Param* e = in.get("eta");
    const Param* k = in.get("k");
    const Param* refl = in.get("reflectance");
    auto r = roughness();
    in.consume({"remaproughness"});
    if (r) add_alpha(*r);
    t = r ? "roughconductor" : "conductor";
    // pbrt-v4's named metal spectra "metal-Au-eta"/"metal-Au-k" are Mitsuba's presets.
    auto preset = [](const Param* p) -> std::optional<std::string> {
      if (!p || p->strings.empty()) return std::nullopt;
      const std::string& s = p->strings[0];
      if (s.rfind("metal-", 0) != 0) return std::nullopt;
      size_t dash = s.find('-', 6);
      return s.substr(6, dash - 6);
    };
    if (refl) {
      d_.warning(Group::Approximated, refl->loc, "reflectance",
                 "a conductor given by its reflectance: Mitsuba needs eta and k; a perfect mirror tinted by "
                 "specular_reflectance is used");
      out.add(ParamList::make_string("material", {"none"}, m.loc));
      if (auto p = spectrum(refl, "specular_reflectance")) out.add(*p);
    } else if (auto pe = preset(e); pe && preset(k) == pe) {
      out.add(ParamList::make_string("material", {*pe}, m.loc));
    } else if (!e && !k) {
      out.add(ParamList::make_string("material", {"Cu"}, m.loc));  // pbrt-v4's default metal is copper
    } else {
      if (auto p = spectrum(e, "eta")) out.add(*p);
      if (auto p = spectrum(k, "k")) out.add(*p);
    }
  } else if (t == "coateddiffuse" && std::abs(eta(1.5) - 1) < 1e-6 && !in.get("albedo")) {
    // A coat of index 1 does not reflect or refract: the diffuse base is all there is
    // (Mitsuba's plastics refuse equal indices).
    t = "diffuse";
    tex_or_value("reflectance", "reflectance", 0.5f, 0.5f, 0.5f);
    in.consume({"roughness", "uroughness", "vroughness", "remaproughness", "thickness", "maxdepth", "nsamples", "g", "eta"});
  } else if (t == "coateddiffuse") {
    auto r = roughness();
    in.consume({"remaproughness"});
    if (r) add_alpha({std::sqrt(r->first * r->second), std::sqrt(r->first * r->second)});
    t = r ? "roughplastic" : "plastic";
    tex_or_value("reflectance", "diffuse_reflectance", 0.5f, 0.5f, 0.5f);
    out.add(ParamList::make_float("int_ior", {float(eta(1.5))}, m.loc));
    out.add(ParamList::make_float("ext_ior", {1}, m.loc));
    in.consume({"thickness", "maxdepth", "nsamples", "g"});
    if (in.get("albedo"))
      d_.warning(Group::Unsupported, m.loc, "albedo", "coateddiffuse's scattering layer has no Mitsuba plastic equivalent: dropped");
    d_.warning(Group::Approximated, m.loc, "coateddiffuse",
               fmt::format("coateddiffuse -> {}: both are a diffuse base under a dielectric coat; pbrt-v4 simulates the "
                           "layers stochastically, Mitsuba uses a closed form",
                           t));
  } else if (t == "mix") {
    wrap = false;  // its operands are wrapped themselves
    const Param* names = in.get("materials");
    if (names && names->strings.size() == 2) {
      out.add(ParamList::make_ref("bsdf", names->strings[0], m.loc));
      out.add(ParamList::make_ref("bsdf", names->strings[1], m.loc));
      // pbrt-v4 picks the second with probability `amount`; blendbsdf weighs the second by `weight`.
      if (const Param* a = in.get("amount"); a && a->type == ParamType::Texture) out.add(*spectrum(a, "weight"));
      else out.add(ParamList::make_float("weight", {float(in.num("amount").value_or(0.5))}, m.loc));
      t = "blendbsdf";
    } else {
      d_.warning(Group::Invalid, m.loc, "mix", "mix needs two materials: a gray diffuse BSDF is used");
      t = "diffuse";
      out = ParamList();
    }
  } else if (t == "interface" || t.empty()) {
    wrap = false;
    t = "null";  // only bounds media
  } else {
    d_.warning(Group::Unsupported, m.loc, t,
               fmt::format("material \"{}\" has no Mitsuba 3 equivalent yet: a gray diffuse BSDF is used", t));
    t = "diffuse";
    m.params = ParamList();
    out = ParamList();
  }
  // A bump map: Mitsuba's bumpmap BSDF around the BSDF (inside the twosided wrapper).
  std::string bump_texture;
  if (const Param* d = in.get("displacement")) {
    const uint32_t t = d->type == ParamType::Texture && !d->strings.empty() ? textures_.find(d->strings[0]) : kNone;
    if (t != kNone && !s_.textures[t].type.empty() && wrap) {
      bump_texture = d->strings[0];
      d_.warning(Group::Approximated, d->loc, "displacement",
                 "displacement -> Mitsuba bumpmap: the two scale bump heights differently; check the strength");
    } else {
      d_.warning(Group::Unsupported, d->loc, "displacement", "this bump map has no Mitsuba form here: dropped");
    }
  }
  // A normal map (pbrt-v4: an image file, read linearly at (u, 1 - v) in the dpdu/n frame):
  // Mitsuba's normalmap BSDF, same frame, around a raw bitmap read at the same texel.
  std::string normal_file;
  if (const Param* n = in.get("normalmap"); n && !n->strings.empty() && !n->strings[0].empty()) {
    if (!wrap) {
      d_.warning(Group::Unsupported, n->loc, "normalmap", "this normal map has no Mitsuba form here: dropped");
    } else {
      normal_file = n->strings[0];
      if (!bump_texture.empty()) {
        d_.warning(Group::Approximated, n->loc, "normalmap", "a normal map and a bump map: pbrt-v4 uses the normal map only, so does the conversion");
        bump_texture.clear();
      }
    }
  }
  report_unused(m, d_, "material");
  if (m.name.empty()) m.name = fmt::format("material_{}", index);
  m.type = t;
  m.params = std::move(out);
  if (!wrap) return;
  // The BSDF becomes the inside of a twosided wrapper that takes the material's name.
  Material inner;
  inner.type = m.type;
  inner.params = std::move(m.params);
  inner.loc = m.loc;
  inner.name = m.name + "_bsdf";
  m.type = "twosided";
  m.params = ParamList();
  // `m` dangles once the vector grows: keep what is needed of it.
  const std::string name = m.name;
  const SourceLoc loc = m.loc;
  std::string wrapped = inner.name;
  s_.materials.push_back(std::move(inner));
  inner_of_[index] = uint32_t(s_.materials.size() - 1);
  // A normal or bump map: a BSDF of that kind around the inner one, printed after it.
  auto perturb = [&](const char* type, const char* suffix, Param map) {
    Material w;
    w.type = type;
    w.name = name + suffix;
    w.loc = loc;
    w.params.add(std::move(map));
    w.params.add(ParamList::make_ref("bsdf", wrapped, loc));
    wrapped = w.name;
    s_.materials.push_back(std::move(w));
    bump_of_.resize(s_.materials.size(), kNone);
    bump_of_[index] = uint32_t(s_.materials.size() - 1);
  };
  if (!normal_file.empty()) {
    Texture map;
    map.type = "bitmap";
    map.name = name + "_normalmap";
    map.loc = loc;
    map.params.add(ParamList::make_string("filename", {normal_file}, loc));
    map.params.add(ParamList::make_bool("raw", true, loc));
    Mat4 flip = Mat4::Identity();  // read at (u, 1 - v), as pbrt-v4 reads normal maps
    flip(1, 1) = -1;
    flip(1, 3) = 1;
    map.params.add(make_matrix_param("to_uv", flip, loc));
    s_.textures.push_back(std::move(map));
    texture_of_.resize(std::max(texture_of_.size(), size_t(index) + 1), kNone);
    texture_of_[index] = uint32_t(s_.textures.size() - 1);
    perturb("normalmap", "_normalmapped", ParamList::make_texture("normalmap", name + "_normalmap", loc));
  }
  if (!bump_texture.empty()) perturb("bumpmap", "_bump", ParamList::make_texture("map", bump_texture, loc));
  s_.materials[index].params.add(ParamList::make_ref("bsdf", wrapped, s_.materials[index].loc));
}

void Converter::shape(Shape& sh) {
  forget_lookups(sh);
  In in{sh.params};
  ParamList out;
  const Mat4 m = sh.object_to_world.start;
  bool sphere_sided = false;  // the sphere sets its flip_normals itself
  // A shape's own frame, under its (possibly animated) transform.
  auto frame = [&](const Mat4& local) {
    sh.object_to_world = AnimatedTransform(sh.object_to_world.start * local, sh.object_to_world.end() * local);
  };
  if (sh.type == "sphere") {
    out.add(ParamList::make_float("radius", {float(in.num("radius").value_or(1))}, sh.loc));
    // pbrt's sphere has v = 0 at -z, Mitsuba's at +z (both u from +x counterclockwise): a
    // mirror in z gives the same uv at the same point, for a textured sphere. An untextured
    // one takes the mirror only to make a mirroring transform proper (a sphere is symmetric),
    // as the way back does, so that converting again changes nothing. The side it faces:
    // pbrt's normal points out unless ReverseOrientation or a transform that swaps
    // handedness turns it in; Mitsuba 3's unless flip_normals or a to_world that swaps
    // handedness does (checked by rendering both).
    Mat4 mirror = Mat4::Identity();
    if (material_uses_textures(s_, sh.material) || m.block<3, 3>(0, 0).determinant() < 0) mirror(2, 2) = -1;
    frame(mirror);
    const bool inward = sh.reverse_orientation != (m.block<3, 3>(0, 0).determinant() < 0);
    const bool mitsuba_swaps = sh.object_to_world.start.block<3, 3>(0, 0).determinant() < 0;
    if (inward != mitsuba_swaps) out.add(ParamList::make_bool("flip_normals", true, sh.loc));
    sphere_sided = true;
    if (in.get("zmin") || in.get("zmax") || in.get("phimax"))
      d_.warning(Group::Unsupported, sh.loc, "zmin", "a partial sphere (zmin, zmax, phimax) is written whole");
  } else if (sh.type == "disk") {
    if (material_uses_textures(s_, sh.material))
      d_.warning(Group::Approximated, sh.loc, "disk",
                 "a textured disk: pbrt's disk uv is (angle, 1 - radius), Mitsuba's (radius, angle): the texture lands elsewhere");
    // Mitsuba's disk is the unit disk in z = 0.
    const double r = in.num("radius").value_or(1), h = in.num("height").value_or(0);
    Mat4 w = Mat4::Identity();
    w(0, 0) = w(1, 1) = r;
    w(2, 3) = h;
    frame(w);
    if (in.num("innerradius").value_or(0) > 0 || in.get("phimax"))
      d_.warning(Group::Unsupported, sh.loc, "innerradius", "an annulus or partial disk is written whole");
  } else if (sh.type == "cylinder") {
    const double r = in.num("radius").value_or(1);
    out.add(ParamList::make_float("radius", {float(r)}, sh.loc));
    out.add(ParamList::make_typed(ParamType::Point3, "p0", {0, 0, float(in.num("zmin").value_or(-1))}, sh.loc));
    out.add(ParamList::make_typed(ParamType::Point3, "p1", {0, 0, float(in.num("zmax").value_or(1))}, sh.loc));
    if (in.get("phimax")) d_.warning(Group::Unsupported, sh.loc, "phimax", "a partial cylinder is written whole");
  } else if (sh.type == "plymesh") {
    if (auto f = in.str("filename")) {
      out.add(ParamList::make_string("filename", {*f}, sh.loc));
      if (f->size() > 3 && f->substr(f->size() - 3) == ".gz")
        d_.warning(Group::Unsupported, sh.loc, *f, "Mitsuba reads no gzipped PLY files: decompress it");
    }
    if (in.get("displacement")) d_.warning(Group::Unsupported, sh.loc, "displacement", "displacement is not converted: dropped");
    in.consume({"displacement", "edgelength"});
    sh.type = "ply";
  } else {
    d_.warning(Group::Unsupported, sh.loc, sh.type,
               fmt::format("shape \"{}\" has no Mitsuba equivalent yet: dropped", sh.type));
    sh.type.clear();
    return;
  }
  // pbrt's alpha cut-out: Mitsuba's mask BSDF around the shape's material, one per
  // (material, alpha) pair.
  if (const Param* a = in.get("alpha"); a && !(a->type == ParamType::Float && !a->floats.empty() && a->floats[0] == 1)) {
    std::string key;
    Param opacity = *a;
    opacity.name = "opacity";
    opacity.looked_up = false;
    if (a->type == ParamType::Float && !a->floats.empty()) key = fmt::format("{}", a->floats[0]);
    else if (a->type == ParamType::Texture && !a->strings.empty()) {
      const uint32_t t = textures_.find(a->strings[0]);
      if (t != kNone && !s_.textures[t].type.empty()) key = a->strings[0];  // else it did not convert (reported)
    }
    if (!key.empty() && sh.material != kNone) {
      const std::string name = fmt::format("{}_mask_{}", s_.materials[sh.material].name, key);
      uint32_t mi = materials_.find(name);
      if (mi == kNone) {
        Material mask;
        mask.type = "mask";
        mask.name = name;
        mask.loc = a->loc;
        mask.params.add(std::move(opacity));
        mask.params.add(ParamList::make_ref("bsdf", s_.materials[sh.material].name, a->loc));
        s_.materials.push_back(std::move(mask));
        mi = uint32_t(s_.materials.size() - 1);
        masks_.push_back(mi);
      }
      sh.material = mi;
    } else {
      d_.warning(Group::Unsupported, a->loc, "alpha", "this alpha has no Mitsuba mask form: dropped");
    }
  }
  // The side a surface faces (and an area light emits to). pbrt: the normal from the
  // winding or the analytic shape, flipped by ReverseOrientation and by a transform that
  // swaps handedness; a mesh with normals N faces its N whatever those say. Mitsuba: the
  // normal from the winding (or outward), in world space, flipped by flip_normals only;
  // emission follows the shading normal, so a mesh with N agrees with pbrt as it is.
  bool has_normals = false;
  if (sh.type == "ply") {
    const std::string file = out.get_string("filename").value_or("");
    bool known = false;
    for (const MeshAsset& a : s_.mesh_assets)
      if (a.path == file) known = true, has_normals = a.has_normals();
    // pbrt renders a mesh without normals flat; Mitsuba would compute smooth vertex normals.
    if (known && !has_normals) out.add(ParamList::make_bool("face_normals", true, sh.loc));
    const bool swaps = m.block<3, 3>(0, 0).determinant() < 0;
    if (!known && (sh.reverse_orientation || swaps))
      d_.warning(Group::Approximated, sh.loc, "orientation",
                 "the PLY file's normals decide which side faces out in pbrt; flip_normals is set as if it had none");
  }
  const bool swaps = m.block<3, 3>(0, 0).determinant() < 0;
  if (!has_normals && !sphere_sided && (sh.reverse_orientation != swaps)) out.add(ParamList::make_bool("flip_normals", true, sh.loc));
  sh.reverse_orientation = false;
  // MediumInterface: Mitsuba's interior and exterior; a medium that did not convert is gone.
  for (std::string* name : {&sh.inside_medium, &sh.outside_medium}) {
    const Medium* md = name->empty() ? nullptr : find_medium(*name);
    if (!name->empty() && (!md || md->type.empty())) name->clear();
  }
  report_unused(sh, d_, "shape");
  sh.params = std::move(out);
}

void Converter::area_light(AreaLight& a) {
  forget_lookups(a);
  In in{a.params};
  ParamList out;
  const float scale = float(in.num("scale").value_or(1) * exposure_);
  if (auto l = light_spectrum(in.get("L"), "radiance", scale)) out.add(*l);
  else out.add(rgb("radiance", scale, scale, scale, a.loc));
  if (in.flag("twosided", false))
    d_.warning(Group::Unsupported, a.loc, "twosided", "a two-sided area light emits on one side in Mitsuba (its normal's)");
  if (in.get("power")) d_.warning(Group::Unsupported, a.loc, "power", "\"power\" is not converted: L is used as given");
  if (a.type != "diffuse") d_.warning(Group::Unsupported, a.loc, a.type, fmt::format("area light \"{}\": read as diffuse", a.type));
  in.consume({"filename"});
  report_unused(a, d_, "area light");
  a.type = "area";
  a.params = std::move(out);
}

void Converter::light(Light& l) {
  forget_lookups(l);
  const std::optional<double> power = pbrt_v4_power_factor(l);  // before the lookups are counted
  In in{l.params};
  ParamList out;
  const float scale = float(in.num("scale").value_or(1) * power.value_or(1) * exposure_);
  if (power) in.consume({"power"});
  const Mat4 m = l.light_to_world.start;
  auto point = [&](std::string_view name, Vec3 def) {
    const Param* p = in.get(name);
    return p && p->floats.size() == 3 ? Vec3(p->floats[0], p->floats[1], p->floats[2]) : def;
  };
  auto world = [&](const Vec3& p) { return Vec3((m * p.homogeneous()).head<3>()); };
  std::string t = l.type;
  if (t == "point") {
    if (auto i = light_spectrum(in.get("I"), "intensity", scale)) out.add(*i);
    Vec3 p = world(point("from", Vec3::Zero()));
    out.add(ParamList::make_typed(ParamType::Point3, "position", {float(p.x()), float(p.y()), float(p.z())}, l.loc));
    l.light_to_world = AnimatedTransform();
  } else if (t == "spot") {
    if (auto i = light_spectrum(in.get("I"), "intensity", scale)) out.add(*i);
    const double cone = in.num("coneangle").value_or(30), delta = in.num("conedeltaangle").value_or(5);
    out.add(ParamList::make_float("cutoff_angle", {float(cone)}, l.loc));
    out.add(ParamList::make_float("beam_width", {float(cone - delta)}, l.loc));
    // Mitsuba's spot shines along +z of its to_world: a frame from `from` towards `to`.
    Vec3 from = point("from", Vec3::Zero()), to = point("to", Vec3(0, 0, 1));
    Vec3 z = (to - from).normalized();
    Vec3 x = std::abs(z.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    x = (x - z * z.dot(x)).normalized();
    Mat4 w = m * frame_matrix(x, z.cross(x), z, from);
    l.light_to_world = AnimatedTransform(w, w);
    d_.warning(Group::Approximated, l.loc, "spot", "spot falloff: pbrt is smooth in cosine, Mitsuba linear in angle");
  } else if (t == "distant") {
    if (auto e = light_spectrum(in.get("L"), "irradiance", scale)) out.add(*e);
    Vec3 d = world(point("to", Vec3::Zero())) - world(point("from", Vec3(0, 0, 1)));
    out.add(ParamList::make_typed(ParamType::Vector3, "direction", {float(d.x()), float(d.y()), float(d.z())}, l.loc));
    l.light_to_world = AnimatedTransform();
    t = "directional";
  } else if (t == "infinite" && !in.get("filename")) {
    if (auto r = light_spectrum(in.get("L"), "radiance", scale)) out.add(*r);
    l.light_to_world = AnimatedTransform();
    t = "constant";
  } else if (t == "infinite") {
    out.add(ParamList::make_string("filename", {*in.str("filename")}, l.loc));
    if (scale != 1) out.add(ParamList::make_float("scale", {scale}, l.loc));
    // DESIGN.md §3: Mitsuba to_world = T·Pᵀ with P(x, y, z) = (y, z, −x), rotation only.
    Mat4 p = Mat4::Zero();
    p(0, 1) = 1;
    p(1, 2) = 1;
    p(2, 0) = -1;
    p(3, 3) = 1;
    Mat4 rot = m;
    rot.block<3, 1>(0, 3).setZero();
    Mat4 w = rot * p.transpose();
    l.light_to_world = AnimatedTransform(w, w);
    // pbrt-v4's equal-area map becomes an equirect one in the asset plan (passes/plan_assets).
    t = "envmap";
  } else {
    d_.warning(Group::Unsupported, l.loc, t, fmt::format("light \"{}\" has no Mitsuba equivalent yet: dropped", t));
    l.type.clear();
    return;
  }
  in.consume({"power", "illuminance"});
  if (in.get("power") || in.get("illuminance"))
    d_.warning(Group::Unsupported, l.loc, "power", "photometric \"power\"/\"illuminance\" is not converted: the radiometric value is used");
  report_unused(l, d_, "light");
  l.type = t;
  l.params = std::move(out);
  l.medium.clear();
}

// pbrt's homogeneous medium (sigma_a, sigma_s, scale, g) as Mitsuba 3's (sigma_t, albedo,
// scale, a Henyey-Greenstein phase function).
void Converter::medium(Medium& m) {
  forget_lookups(m);
  In in{m.params};
  ParamList out;
  if (m.type != "homogeneous") {
    d_.warning(Group::Unsupported, m.loc, m.type, fmt::format("medium \"{}\" has no Mitsuba equivalent yet: dropped", m.type));
    m.type.clear();
    return;
  }
  // A homogeneous medium is the same everywhere: Mitsuba's has no to_world (and refuses one).
  m.medium_to_world = AnimatedTransform();
  auto coeff = [&](std::string_view name, float def) -> std::optional<std::array<float, 3>> {
    const Param* p = in.get(name);
    if (!p) return std::array<float, 3>{def, def, def};
    if (p->type == ParamType::Rgb && p->floats.size() == 3) return std::array<float, 3>{p->floats[0], p->floats[1], p->floats[2]};
    if (p->type == ParamType::Float && !p->floats.empty()) return std::array<float, 3>{p->floats[0], p->floats[0], p->floats[0]};
    return std::nullopt;
  };
  // pbrt-v4's defaults: sigma_a = sigma_s = 1 (media.cpp; a pbrt-v3 scene had its own
  // defaults written out by the upgrade).
  auto a = coeff("sigma_a", 1), sc = coeff("sigma_s", 1);
  if (!a || !sc) {
    d_.warning(Group::Unsupported, m.loc, "sigma_a", "spectral or preset medium coefficients are not converted yet: dropped");
    m.type.clear();
    return;
  }
  std::vector<float> t(3), alb(3);
  for (size_t i = 0; i < 3; ++i) {
    t[i] = (*a)[i] + (*sc)[i];
    alb[i] = t[i] > 0 ? (*sc)[i] / t[i] : 0;
  }
  out.add(ParamList::make_typed(ParamType::Rgb, "sigma_t", t, m.loc));
  out.add(ParamList::make_typed(ParamType::Rgb, "albedo", alb, m.loc));
  if (auto s = in.num("scale"); s && *s != 1) out.add(ParamList::make_float("scale", {float(*s)}, m.loc));
  fold_sigma_t_peak(out, m.loc);
  const double g = in.num("g").value_or(0);
  m.phase = Plugin{};
  m.phase->loc = m.loc;
  if (g != 0) {
    m.phase->type = "hg";
    m.phase->params.add(ParamList::make_float("g", {float(g)}, m.loc));
  } else {
    m.phase->type = "isotropic";
  }
  if (in.get("Le")) d_.warning(Group::Unsupported, m.loc, "Le", "an emitting medium has no Mitsuba 3 homogeneous form: Le dropped");
  in.consume({"Le", "Lescale", "preset"});
  if (auto preset = in.str("preset"))
    d_.warning(Group::Unsupported, m.loc, *preset, fmt::format("medium preset \"{}\" is not converted: sigma_a and sigma_s are used", *preset));
  report_unused(m, d_, "medium");
  m.params = std::move(out);
}

void Converter::run() {
  film();  // first: nothing below needs it, but it keeps the fov rule next to the film size
  camera();
  filter();
  sampler();
  integrator();
  for (auto& t : s_.textures) texture(t);
  // References to textures that have no Mitsuba form become a constant 0.5.
  auto fix_refs = [&](Plugin& p) {
    for (auto& q : p.params.items())
      if (q.type == ParamType::Texture && !q.strings.empty()) {
        uint32_t t = textures_.find(q.strings[0]);
        if (t != kNone && s_.textures[t].type.empty()) {
          auto c = constant_of_.find(q.strings[0]);
          q.strings.clear();
          if (c != constant_of_.end()) {
            q.type = c->second.type;
            q.floats = c->second.floats;
          } else {
            q.type = ParamType::Rgb;
            q.floats = {0.5f, 0.5f, 0.5f};
          }
        }
      }
  };
  for (auto& m : s_.materials) fix_refs(m);
  for (auto& a : s_.area_lights) fix_refs(a);
  for (auto& l : s_.lights) fix_refs(l);
  const size_t n_materials = s_.materials.size();
  inner_of_.assign(n_materials, kNone);
  for (uint32_t i = 0; i < n_materials; ++i) material(i);
  for (auto& m : s_.media) medium(m);
  for (auto& a : s_.area_lights) area_light(a);
  for (auto& l : s_.lights) light(l);
  if (s_.render.camera && !s_.render.camera->medium.empty()) {
    const Medium* md = find_medium(s_.render.camera->medium);
    if (!md || md->type.empty()) s_.render.camera->medium.clear();
  }
  // Mitsuba's path integrator ignores media; pbrt scenes with media use volpath.
  if (!s_.media.empty() && s_.render.integrator && s_.render.integrator->type == "path")
    d_.warning(Group::Approximated, s_.render.integrator->loc, "path",
               "the scene has media, which Mitsuba's path integrator ignores as pbrt's does: kept as path");
  // pbrt's default material is a two-sided gray diffuse one; Mitsuba's default is one-sided.
  uint32_t fallback = kNone;
  auto default_material = [&](Shape& sh) {
    if (sh.material != kNone) return;
    if (fallback == kNone) {
      Material inner;
      inner.type = "diffuse";
      inner.name = "default_bsdf";
      inner.params.add(rgb("reflectance", 0.5f, 0.5f, 0.5f));
      s_.materials.push_back(std::move(inner));
      Material wrap;
      wrap.type = "twosided";
      wrap.name = "default";
      wrap.params.add(ParamList::make_ref("bsdf", "default_bsdf"));
      s_.materials.push_back(std::move(wrap));
      fallback = uint32_t(s_.materials.size() - 1);
      s_.order.insert(s_.order.begin(), {{EntityRef::Kind::Material, fallback - 1}, {EntityRef::Kind::Material, fallback}});
      inner_of_.resize(s_.materials.size(), kNone);
    }
    sh.material = fallback;
  };
  for (auto& sh : s_.shapes) default_material(sh);
  for (auto& od : s_.objects)
    for (auto& sh : od.shapes) default_material(sh);
  for (auto& sh : s_.shapes) shape(sh);
  for (auto& od : s_.objects)
    for (auto& sh : od.shapes) shape(sh);
  s_.drop_untyped_shapes();

  // Rebuild the declaration order: wrapped BSDFs before their wrappers; textures, lights
  // and media that did not convert out.
  std::vector<EntityRef> order;
  for (const EntityRef& e : s_.order) {
    switch (e.kind) {
      case EntityRef::Kind::Material:
        if (e.index < texture_of_.size() && texture_of_[e.index] != kNone) order.push_back({EntityRef::Kind::Texture, texture_of_[e.index]});
        if (e.index < inner_of_.size() && inner_of_[e.index] != kNone) order.push_back({EntityRef::Kind::Material, inner_of_[e.index]});
        if (e.index < bump_of_.size() && bump_of_[e.index] != kNone) order.push_back({EntityRef::Kind::Material, bump_of_[e.index]});
        order.push_back(e);
        break;
      case EntityRef::Kind::Texture:
        if (!s_.textures[e.index].type.empty()) order.push_back(e);
        break;
      case EntityRef::Kind::Light:
        if (!s_.lights[e.index].type.empty()) order.push_back(e);
        break;
      case EntityRef::Kind::Medium:
        if (!s_.media[e.index].type.empty()) order.push_back(e);
        break;
      default: order.push_back(e);
    }
  }
  // A mask made for an alpha goes just before the first shape using it (after the
  // material it wraps).
  if (!masks_.empty()) {
    std::vector<char> pending(s_.materials.size(), 0);  // a mask not placed yet
    for (uint32_t m : masks_) pending[m] = 1;
    std::vector<EntityRef> with_masks;
    auto place = [&](uint32_t m) {
      if (m != kNone && pending[m]) {
        pending[m] = 0;
        with_masks.push_back({EntityRef::Kind::Material, m});
      }
    };
    for (const EntityRef& e : order) {
      if (e.kind == EntityRef::Kind::Shape) place(s_.shapes[e.index].material);
      if (e.kind == EntityRef::Kind::Object)
        for (const Shape& sh : s_.objects[e.index].shapes) place(sh.material);
      with_masks.push_back(e);
    }
    order = std::move(with_masks);
  }
  s_.order = std::move(order);
  unique_medium_ids();
  s_.dialect = Dialect::Mitsuba3;
}

// pbrt names materials, textures and media apart (a LuxRender volume and a material both
// "glass2"); Mitsuba's ids are one namespace, and a shape's <ref name="interior"> to a BSDF's
// id gives it a second BSDF ("Only a single BSDF child object can be specified per shape").
// Media whose name another entity has are renamed, with every reference to them.
void Converter::unique_medium_ids() {
  std::set<std::string> taken;
  for (const Material& m : s_.materials) taken.insert(m.name);
  for (const Texture& t : s_.textures) taken.insert(t.name);
  std::map<std::string, std::string> renamed;
  for (Medium& m : s_.media) {
    if (m.type.empty() || !taken.count(m.name)) {
      taken.insert(m.name);
      continue;
    }
    std::string n = m.name + "_medium";
    for (int i = 2; taken.count(n); ++i) n = m.name + "_medium_" + std::to_string(i);
    taken.insert(n);
    renamed[m.name] = n;
    m.name = n;
  }
  if (renamed.empty()) return;
  auto fix = [&](std::string& ref) {
    if (auto it = renamed.find(ref); it != renamed.end()) ref = it->second;
  };
  if (s_.render.camera) fix(s_.render.camera->medium);
  for (Light& l : s_.lights) fix(l.medium);
  for_each_shape(s_, [&](Shape& sh) { fix(sh.inside_medium), fix(sh.outside_medium); });
}

}  // namespace

void prepare_meshes_for_mitsuba(PassContext& ctx) {
  auto one = [&](Shape& sh) {
    if (sh.type == "bilinearmesh") bilinear_to_triangles(sh, ctx.diags, "Mitsuba");
    if (sh.type != "trianglemesh") return;
    for (const char* n : {"S", "faceIndices"})
      if (const Param* q = sh.params.find(n)) {
        ctx.diags.warning(Group::Unsupported, q->loc, n, fmt::format("\"{}\" dropped: Mitsuba meshes (PLY) have no such data", n));
        sh.params.erase(n);
      }
  };
  for (auto& sh : ctx.scene.shapes) one(sh);
  for (auto& od : ctx.scene.objects)
    for (auto& sh : od.shapes) one(sh);
}

// pbrt keeps materials, textures and media in separate namespaces; Mitsuba's ids are one.
// A texture or medium named like a material (or a medium like a texture) is renamed, with
// every reference to it.
void unique_mitsuba_ids(Scene& s) {
  std::set<std::string> taken;
  for (const Material& m : s.materials) taken.insert(m.name);
  auto fresh = [&](const std::string& name, const char* suffix) {
    std::string n = name + suffix;
    for (int i = 2; taken.count(n); ++i) n = fmt::format("{}{}{}", name, suffix, i);
    return n;
  };
  std::map<std::string, std::string> textures;
  for (Texture& t : s.textures) {
    if (t.type.empty()) continue;
    if (taken.count(t.name)) textures[t.name] = t.name = fresh(t.name, "_texture");
    taken.insert(t.name);
  }
  std::map<std::string, std::string> media;
  for (Medium& m : s.media) {
    if (m.type.empty()) continue;
    if (taken.count(m.name)) media[m.name] = m.name = fresh(m.name, "_medium");
    taken.insert(m.name);
  }
  if (textures.empty() && media.empty()) return;
  auto retexture = [&](Plugin& p) {
    for (Param& q : p.params.items())
      if (q.type == ParamType::Texture && !q.strings.empty())
        if (auto it = textures.find(q.strings[0]); it != textures.end()) q.strings[0] = it->second;
  };
  auto remedium = [&](std::string& name) {
    if (auto it = media.find(name); it != media.end()) name = it->second;
  };
  for_each_plugin(s, [&](PluginCategory, Plugin& p, const Material*) { retexture(p); });
  for (Shape& sh : s.shapes) remedium(sh.inside_medium), remedium(sh.outside_medium);
  for (ObjectDef& od : s.objects)
    for (Shape& sh : od.shapes) remedium(sh.inside_medium), remedium(sh.outside_medium);
  for (Light& l : s.lights) remedium(l.medium);
  if (s.render.camera) remedium(s.render.camera->medium);
}

void pbrt_to_mitsuba(PassContext& ctx, bool from_pbrt_v3) {
  if (ctx.scene.dialect != Dialect::PbrtV4) return;
  Converter c(ctx.scene, ctx.diags, from_pbrt_v3);
  c.run();
  unique_mitsuba_ids(ctx.scene);
}

}  // namespace scenec
