#include "passes/diff/observables.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

namespace scenec {

namespace {

constexpr double kPi = std::numbers::pi;

double luminance(const std::vector<float>& rgb) {
  if (rgb.size() == 1) return rgb[0];
  if (rgb.size() < 3) return 0;
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

double num(const ParamList& p, std::string_view name, double def) {
  const Param* q = p.peek(name);
  if (q && !q->floats.empty()) return q->floats[0];
  if (q && !q->ints.empty()) return q->ints[0];
  return def;
}
// An rgb/spectrum value as a luminance (a blackbody or named spectrum counts as unknown: 0).
std::optional<double> colour(const ParamList& p, std::string_view name) {
  const Param* q = p.peek(name);
  if (!q) return std::nullopt;
  if (q->type == ParamType::Rgb || q->type == ParamType::Float) return luminance(q->floats);
  return 0.0;
}

Vec3 apply(const Mat4& m, const Vec3& p) { return (m * p.homogeneous()).hnormalized(); }

// A triangle soup in object space, wound so that cross(b − a, c − a) is pbrt's
// cross(dp/du, dp/dv) (its geometric normal before any flip).
struct Soup {
  std::vector<Vec3> p;
  std::vector<Vec3> n;  // per vertex, optional (face-forwarding, as pbrt does with N)
  std::vector<int32_t> tri;
  bool exact = true;
};

void grid(Soup& s, int nu, int nv, const std::function<Vec3(double, double)>& at) {
  const int base = int(s.p.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) s.p.push_back(at(double(i) / nu, double(j) / nv));
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = base + j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
      s.tri.insert(s.tri.end(), {a, b, d, a, d, c});
    }
  s.exact = false;
}

bool soup_of(const Shape& sh, const Scene& scene, const std::string& folder, const MeshLoader& load, Soup& s, std::string& why) {
  const ParamList& q = sh.params;
  const std::string& t = sh.type;
  auto floats = [&](std::string_view n) -> const std::vector<float>* {
    const Param* x = q.peek(n);
    return x ? &x->floats : nullptr;
  };
  auto ints = [&](std::string_view n) -> const std::vector<int32_t>* {
    const Param* x = q.peek(n);
    return x ? &x->ints : nullptr;
  };
  auto mesh = [&](const std::vector<float>& P, const std::vector<int32_t>* idx, const std::vector<float>* N, int per_face) {
    for (size_t i = 0; i + 2 < P.size(); i += 3) s.p.emplace_back(P[i], P[i + 1], P[i + 2]);
    if (N && N->size() == P.size())
      for (size_t i = 0; i + 2 < N->size(); i += 3) s.n.emplace_back((*N)[i], (*N)[i + 1], (*N)[i + 2]);
    const int32_t nv = int32_t(s.p.size());
    std::vector<int32_t> all;
    if (!idx) {
      for (int32_t i = 0; i < nv; ++i) all.push_back(i);
      idx = &all;
    }
    for (size_t i = 0; i + size_t(per_face) <= idx->size(); i += size_t(per_face)) {
      const int32_t* f = idx->data() + i;
      for (int k = 0; k < per_face; ++k)
        if (f[k] < 0 || f[k] >= nv) return (why = "a mesh index is out of range", false);
      if (per_face == 3) s.tri.insert(s.tri.end(), {f[0], f[1], f[2]});
      else s.tri.insert(s.tri.end(), {f[0], f[1], f[3], f[0], f[3], f[2]}), s.exact = false;  // bilinear patch: two halves
    }
    return true;
  };
  if (t == "trianglemesh" || t == "loopsubdiv") {
    if (!floats("P")) return (why = "no P", false);
    if (t == "loopsubdiv") s.exact = false;  // its control mesh
    return mesh(*floats("P"), ints("indices"), floats("N"), 3);
  }
  if (t == "bilinearmesh") {
    if (!floats("P")) return (why = "no P", false);
    return mesh(*floats("P"), ints("indices"), nullptr, 4);
  }
  if (t == "plymesh") {
    const Param* f = q.peek("filename");
    if (!f || f->strings.empty()) return (why = "no filename", false);
    for (const MeshAsset& m : scene.mesh_assets)
      if (m.path == f->strings[0]) return mesh(m.P, &m.indices, &m.N, 3);
    std::filesystem::path p(f->strings[0]);
    if (p.is_relative()) p = std::filesystem::path(folder) / p;
    std::vector<float> P, N;
    std::vector<int32_t> idx;
    if (!load || !load(p.string(), P, idx, N, why)) return false;
    return mesh(P, &idx, &N, 3);
  }
  if (t == "sphere") {
    const double r = num(q, "radius", 1), zmin = std::clamp(num(q, "zmin", -r), -r, r), zmax = std::clamp(num(q, "zmax", r), -r, r);
    const double phimax = num(q, "phimax", 360) * kPi / 180;
    const double t0 = std::acos(std::clamp(zmin / r, -1.0, 1.0)), t1 = std::acos(std::clamp(zmax / r, -1.0, 1.0));
    grid(s, 96, 48, [&](double u, double v) {
      const double phi = u * phimax, th = t0 + v * (t1 - t0);
      return Vec3(r * std::sin(th) * std::cos(phi), r * std::sin(th) * std::sin(phi), r * std::cos(th));
    });
    return true;
  }
  if (t == "disk") {
    const double h = num(q, "height", 0), r = num(q, "radius", 1), ri = num(q, "innerradius", 0), phimax = num(q, "phimax", 360) * kPi / 180;
    grid(s, 96, 8, [&](double u, double v) {
      const double phi = u * phimax, rho = r + v * (ri - r);
      return Vec3(rho * std::cos(phi), rho * std::sin(phi), h);
    });
    return true;
  }
  if (t == "cylinder") {
    const double r = num(q, "radius", 1), z0 = num(q, "zmin", -1), z1 = num(q, "zmax", 1), phimax = num(q, "phimax", 360) * kPi / 180;
    grid(s, 96, 1, [&](double u, double v) { return Vec3(r * std::cos(u * phimax), r * std::sin(u * phimax), z0 + v * (z1 - z0)); });
    return true;
  }
  why = fmt::format("a \"{}\" shape is not measured", t);
  return false;
}

MaterialObservables observe_material(const Scene& s, uint32_t index) {
  MaterialObservables m;
  if (index == kNone || index >= s.materials.size()) return m;
  const Material& mat = s.materials[index];
  m.type = mat.type;
  const bool remap = [&] {
    const Param* q = mat.params.peek("remaproughness");
    return !(q && !q->ints.empty() && q->ints[0] == 0);
  }();
  for (const Param& q : mat.params.items()) {
    if (q.floats.empty() || q.type == ParamType::Texture || q.type == ParamType::String) continue;
    std::vector<double> v(q.floats.begin(), q.floats.end());
    // pbrt-v4's roughness → microfacet alpha (RoughnessToAlpha: √r) unless remapping is off.
    if (remap && (q.name == "roughness" || q.name == "uroughness" || q.name == "vroughness"))
      for (double& x : v) x = std::sqrt(std::max(0.0, x));
    m.values.emplace_back(q.name, std::move(v));
  }
  // pbrt-v4 reads uroughness and vroughness before roughness: compare what it reads.
  auto find = [&](std::string_view n) {
    return std::find_if(m.values.begin(), m.values.end(), [&](const auto& x) { return x.first == n; });
  };
  if (auto r = find("roughness"); r != m.values.end()) {
    std::vector<double> v = r->second;
    m.values.erase(r);
    if (find("uroughness") == m.values.end()) m.values.emplace_back("uroughness", v);
    if (find("vroughness") == m.values.end()) m.values.emplace_back("vroughness", v);
  }
  return m;
}

void observe_shape(const Scene& scene, const Shape& sh, const Mat4& to_world, const std::string& folder, const MeshLoader& load,
                   SceneObservables& out, const std::optional<Mat4>& to_world_end = std::nullopt) {
  Soup soup;
  std::string why;
  if (!soup_of(sh, scene, folder, load, soup, why)) {
    out.skipped.push_back(fmt::format("{} \"{}\": {}", "shape", sh.type, why));
    return;
  }
  ShapeObservables o;
  o.type = sh.type;
  o.loc = sh.loc;
  o.exact = soup.exact;
  const bool flip = sh.reverse_orientation != (to_world.block<3, 3>(0, 0).determinant() < 0);
  const Eigen::Matrix3d normal_to_world = to_world.block<3, 3>(0, 0).inverse().transpose();
  std::vector<Vec3> w(soup.p.size());
  for (size_t i = 0; i < w.size(); ++i) w[i] = apply(to_world, soup.p[i]);
  o.lo = Vec3::Constant(INFINITY);
  o.hi = Vec3::Constant(-INFINITY);
  Vec3 weighted = Vec3::Zero(), normal = Vec3::Zero();
  for (size_t i = 0; i + 2 < soup.tri.size(); i += 3) {
    const Vec3 &a = w[size_t(soup.tri[i])], &b = w[size_t(soup.tri[i + 1])], &c = w[size_t(soup.tri[i + 2])];
    Vec3 n = (b - a).cross(c - a);
    const double area = n.norm() / 2;
    if (flip) n = -n;
    if (!soup.n.empty()) {  // pbrt face-forwards the geometric normal to the shading normal
      const Vec3 ns = normal_to_world * (soup.n[size_t(soup.tri[i])] + soup.n[size_t(soup.tri[i + 1])] + soup.n[size_t(soup.tri[i + 2])]);
      if (n.dot(ns) < 0) n = -n;
    }
    o.area += area;
    weighted += area * (a + b + c) / 3;
    normal += n / 2;
  }
  if (to_world_end) {  // the same surface under the end transform
    Vec3 sum = Vec3::Zero();
    double total = 0;
    for (size_t i = 0; i + 2 < soup.tri.size(); i += 3) {
      const Vec3 a = apply(*to_world_end, soup.p[size_t(soup.tri[i])]), b = apply(*to_world_end, soup.p[size_t(soup.tri[i + 1])]),
                 c = apply(*to_world_end, soup.p[size_t(soup.tri[i + 2])]);
      const double ar = (b - a).cross(c - a).norm() / 2;
      sum += ar * (a + b + c) / 3, total += ar;
    }
    if (total > 0) o.centroid_end = sum / total;
  }
  for (const Vec3& p : w) o.lo = o.lo.cwiseMin(p), o.hi = o.hi.cwiseMax(p);
  const bool mesh = sh.type == "trianglemesh" || sh.type == "plymesh" || sh.type == "bilinearmesh" || sh.type == "loopsubdiv";
  if (mesh && w.size() <= 200000) o.vertices = std::move(w);
  if (o.area > 0) o.centroid = weighted / o.area;
  o.material = observe_material(scene, sh.material);
  if (sh.area_light != kNone && sh.area_light < scene.area_lights.size()) {
    const AreaLight& al = scene.area_lights[sh.area_light];
    const Param* two = al.params.peek("twosided");
    const bool twosided = two && !two->ints.empty() && two->ints[0] != 0;
    o.emits = true;
    o.emit_normal = twosided || o.area == 0 ? Vec3::Zero() : Vec3(normal / o.area);
    o.radiance = colour(al.params, "L").value_or(1.0) * num(al.params, "scale", 1);
    o.power = o.radiance * o.area * kPi * (twosided ? 2 : 1);
  }
  out.shapes.push_back(std::move(o));
}

std::optional<CameraObservables> observe_camera(const Scene& s) {
  if (!s.render.camera) return std::nullopt;
  const Camera& cam = *s.render.camera;
  CameraObservables c;
  c.type = cam.type;
  const Mat4& m = cam.camera_to_world.start;
  c.position = m.block<3, 1>(0, 3);
  if (cam.camera_to_world.animated()) c.position_end = cam.camera_to_world.end().block<3, 1>(0, 3);
  c.width = s.render.film ? int(num(s.render.film->params, "xresolution", 1280)) : 1280;
  c.height = s.render.film ? int(num(s.render.film->params, "yresolution", 720)) : 720;
  const double a = double(c.width) / std::max(1, c.height);
  double x0 = a > 1 ? -a : -1, x1 = -x0, y0 = a > 1 ? -1 : -1 / a, y1 = -y0;
  if (const Param* sw = cam.params.peek("screenwindow"); sw && sw->floats.size() == 4)
    x0 = sw->floats[0], x1 = sw->floats[1], y0 = sw->floats[2], y1 = sw->floats[3];
  const bool ortho = cam.type == "orthographic";
  const double t = std::tan(num(cam.params, "fov", 90) * kPi / 360);
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 9; ++i) {
      const double sx = x0 + (i + 0.5) / 9 * (x1 - x0), sy = y1 - (j + 0.5) / 9 * (y1 - y0);
      if (ortho) c.rays.push_back(apply(m, Vec3(sx, sy, 0)));
      else c.rays.push_back((m.block<3, 3>(0, 0) * Vec3(sx * t, sy * t, 1)).normalized());
    }
  return c;
}

LightObservables observe_light(const Light& l) {
  LightObservables o;
  o.loc = l.loc;
  const Mat4& m = l.light_to_world.start;
  const ParamList& q = l.params;
  auto point = [&](std::string_view n, const Vec3& def) {
    const Param* x = q.peek(n);
    return x && x->floats.size() == 3 ? Vec3(x->floats[0], x->floats[1], x->floats[2]) : def;
  };
  const double scale = num(q, "scale", 1);
  o.kind = l.type;
  if (l.type == "point" || l.type == "goniometric" || l.type == "projection" || l.type == "spot") {
    o.position = apply(m, point("from", Vec3::Zero()));
    o.strength = colour(q, "I").value_or(1.0) * scale;
    if (l.type == "spot") o.direction = (apply(m, point("to", Vec3(0, 0, 1))) - o.position).normalized();
    if (l.type != "point" && l.type != "spot") o.direction = (m.block<3, 3>(0, 0) * Vec3(0, 0, 1)).normalized();
  } else if (l.type == "distant") {
    o.direction = (m.block<3, 3>(0, 0) * (point("to", Vec3::Zero()) - point("from", Vec3(0, 0, 1)))).normalized();
    o.strength = colour(q, "L").value_or(1.0) * scale;
  } else if (l.type == "infinite") {
    const bool map = q.peek("filename") != nullptr;
    o.kind = map ? "infinite-map" : "infinite";
    o.strength = map ? scale : colour(q, "L").value_or(1.0) * scale;
    for (int k = 0; k < 3; ++k) o.axes[size_t(k)] = (m.block<3, 3>(0, 0) * Vec3::Unit(k)).normalized();
  }
  return o;
}

}  // namespace

SceneObservables observe(const Scene& scene, const std::string& folder, const MeshLoader& load_mesh) {
  SceneObservables out;
  out.camera = observe_camera(scene);
  for (const Shape& sh : scene.shapes)
    observe_shape(scene, sh, sh.object_to_world.start, folder, load_mesh, out,
                  sh.object_to_world.animated() ? std::optional<Mat4>(sh.object_to_world.end()) : std::nullopt);
  size_t expanded = 0;
  for (const Instance& in : scene.instances) {
    if (in.object >= scene.objects.size()) continue;
    for (const Shape& sh : scene.objects[in.object].shapes) {
      if (++expanded > 200000) break;
      observe_shape(scene, sh, in.instance_to_world.start * sh.object_to_world.start, folder, load_mesh, out);
    }
  }
  if (expanded > 200000) out.skipped.push_back(fmt::format("{} instanced shapes beyond the first 200000", expanded - 200000));
  for (const Light& l : scene.lights)
    if (!l.type.empty()) out.lights.push_back(observe_light(l));
  return out;
}

}  // namespace scenec
