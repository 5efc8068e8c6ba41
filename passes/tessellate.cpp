#include "passes/tessellate.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include <fmt/format.h>

#include "ir/transform.hpp"

namespace scenec {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<float> floats_or(const ParamList& p, std::string_view name, std::vector<float> def) {
  const Param* q = p.find(name);
  return q && q->floats.size() == def.size() ? q->floats : def;
}

// A (nu x nv)-quad grid over (u, v) in [0,1]^2 of a parametric surface with analytic
// partial derivatives. Shading normals N = normalize(dp/du x dp/dv), as pbrt's quadrics.
Tessellation grid(int nu, int nv, const std::function<Vec3(double, double)>& point,
                  const std::function<std::pair<Vec3, Vec3>(double, double)>& partials, SourceLoc loc) {
  Tessellation t;
  std::vector<float> P, N, uv;
  std::vector<int32_t> idx;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      double u = double(i) / nu, v = double(j) / nv;
      Vec3 p = point(u, v);
      auto [du, dv] = partials(u, v);
      Vec3 n = du.cross(dv);
      if (n.norm() < 1e-12) {  // a pole (the cone's apex): take the normal a little inside
        auto [du2, dv2] = partials(u, v + (v > 0.5 ? -1e-4 : 1e-4));
        n = du2.cross(dv2);
      }
      n.normalize();
      P.insert(P.end(), {float(p.x()), float(p.y()), float(p.z())});
      N.insert(N.end(), {float(n.x()), float(n.y()), float(n.z())});
      uv.insert(uv.end(), {float(u), float(v)});
    }
  auto at = [&](int i, int j) { return int32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)  // (a, b, c): pbrt's triangle normal is then along du x dv
      idx.insert(idx.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  t.params.add(ParamList::make_int("indices", std::move(idx), loc));
  t.params.add(ParamList::make_typed(ParamType::Point3, "P", std::move(P), loc));
  t.params.add(ParamList::make_typed(ParamType::Normal3, "N", std::move(N), loc));
  t.params.add(ParamList::make_typed(ParamType::Point2, "uv", std::move(uv), loc));
  t.how = fmt::format("{} x {} quads", nu, nv);
  return t;
}

int segments_around(double phimax) { return std::max(4, int(std::ceil(64 * phimax / (2 * kPi)))); }

}  // namespace

// pbrt-v4's bilinear patches (shapes.h BilinearPatch: p(u, v) = lerp(v, lerp(u, p00, p10),
// lerp(u, p01, p11)), the four vertices of patch i at indices[4i .. 4i+3], uv (0,0) (1,0)
// (0,1) (1,1) unless given). A parallelogram is its two triangles exactly; any other patch
// an 8 x 8 grid, with the bilinear uv (and N) at its vertices.
static std::optional<Tessellation> tessellate_bilinear(const ParamList& p, SourceLoc loc, bool& exact) {
  const Param* Pp = p.find("P");
  if (!Pp || Pp->floats.size() < 12) return std::nullopt;
  const size_t nverts = Pp->floats.size() / 3;
  std::vector<int32_t> quads;
  if (const Param* q = p.find("indices"); q && !q->ints.empty()) quads = q->ints;
  else if (nverts == 4) quads = {0, 1, 2, 3};
  if (quads.size() % 4 != 0) return std::nullopt;
  for (int32_t i : quads)
    if (i < 0 || size_t(i) >= nverts) return std::nullopt;
  const Param* uvp = p.find("uv");
  const Param* Np = p.find("N");
  const bool has_uv = uvp && uvp->floats.size() == nverts * 2, has_n = Np && Np->floats.size() == nverts * 3;
  auto vert = [&](const std::vector<float>& f, int32_t i, int n) {
    Eigen::VectorXd v(n);
    for (int k = 0; k < n; ++k) v[k] = f[size_t(i) * size_t(n) + size_t(k)];
    return v;
  };
  Tessellation t;
  std::vector<float> P, N, uv;
  std::vector<int32_t> idx;
  exact = true;
  for (size_t q = 0; q < quads.size(); q += 4) {
    const int32_t c[4] = {quads[q], quads[q + 1], quads[q + 2], quads[q + 3]};
    Eigen::VectorXd p3[4], t2[4], n3[4];
    for (int k = 0; k < 4; ++k) {
      p3[k] = vert(Pp->floats, c[k], 3);
      if (has_uv) t2[k] = vert(uvp->floats, c[k], 2);
      else t2[k] = Eigen::Vector2d(k & 1, k >> 1);
      if (has_n) n3[k] = vert(Np->floats, c[k], 3);
    }
    const double size = (p3[1] - p3[0]).norm() + (p3[2] - p3[0]).norm();
    const bool flat = (p3[3] - p3[1] - p3[2] + p3[0]).norm() <= 1e-6 * size &&
                      (t2[3] - t2[1] - t2[2] + t2[0]).norm() <= 1e-6;
    const int n = flat ? 1 : 8;
    exact = exact && flat && !has_n;
    const int32_t base = int32_t(P.size() / 3);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double u = double(i) / n, v = double(j) / n;
        auto lerp2 = [&](const Eigen::VectorXd* a) { return ((1 - u) * a[0] + u * a[1]) * (1 - v) + ((1 - u) * a[2] + u * a[3]) * v; };
        const Eigen::VectorXd pp = lerp2(p3), tt = lerp2(t2);
        P.insert(P.end(), {float(pp[0]), float(pp[1]), float(pp[2])});
        uv.insert(uv.end(), {float(tt[0]), float(tt[1])});
        if (has_n) {
          Eigen::Vector3d nn = lerp2(n3);
          nn.normalize();
          N.insert(N.end(), {float(nn[0]), float(nn[1]), float(nn[2])});
        }
      }
    auto at = [&](int i, int j) { return base + int32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)  // the triangles' normal along dp/du x dp/dv, as the patch's
        idx.insert(idx.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  }
  t.params.add(ParamList::make_int("indices", std::move(idx), loc));
  t.params.add(ParamList::make_typed(ParamType::Point3, "P", std::move(P), loc));
  if (has_n) t.params.add(ParamList::make_typed(ParamType::Normal3, "N", std::move(N), loc));
  t.params.add(ParamList::make_typed(ParamType::Point2, "uv", std::move(uv), loc));
  t.how = exact ? "two triangles per patch, exact" : "an 8 x 8 grid per curved patch";
  return t;
}

std::optional<Tessellation> tessellate(const std::string& type, const ParamList& p, SourceLoc loc) {
  if (type == "bilinearmesh") {
    bool exact = false;
    auto t = tessellate_bilinear(p, loc, exact);
    if (t) t->exact = exact;
    return t;
  }
  const double phimax = std::clamp(double(p.float_or("phimax", 360)), 0.0, 360.0) * kPi / 180;
  if (phimax <= 0) return std::nullopt;
  if (type == "sphere") {
    // pbrt shapes.h Sphere: phi = u phimax, theta from acos(zmin / r) to acos(zmax / r) over v.
    const double r = p.float_or("radius", 1);
    const double z0 = std::clamp(std::min(p.float_or("zmin", -r), p.float_or("zmax", r)) / r, -1.0, 1.0);
    const double z1 = std::clamp(std::max(p.float_or("zmin", -r), p.float_or("zmax", r)) / r, -1.0, 1.0);
    const double t0 = std::acos(z0), t1 = std::acos(z1);
    if (r <= 0 || t0 == t1) return std::nullopt;
    return grid(segments_around(phimax), 32,
                [=](double u, double v) {
                  double f = u * phimax, t = t0 + v * (t1 - t0);
                  return Vec3(r * std::sin(t) * std::cos(f), r * std::sin(t) * std::sin(f), r * std::cos(t));
                },
                [=](double u, double v) -> std::pair<Vec3, Vec3> {
                  double f = u * phimax, t = t0 + v * (t1 - t0), z = r * std::cos(t);
                  double x = r * std::sin(t) * std::cos(f), y = r * std::sin(t) * std::sin(f);
                  return {Vec3(-phimax * y, phimax * x, 0), Vec3(z * std::cos(f), z * std::sin(f), -r * std::sin(t)) * (t1 - t0)};
                },
                loc);
  }
  if (type == "cone") {
    // pbrt-v3 shapes/cone.cpp: (x^2 + y^2) / r^2 = ((h - z) / h)^2, u = phi / phimax, v = z / h.
    double r = p.float_or("radius", 1), h = p.float_or("height", 1);
    return grid(segments_around(phimax), 16,
                [=](double u, double v) { double f = u * phimax; return Vec3(r * (1 - v) * std::cos(f), r * (1 - v) * std::sin(f), v * h); },
                [=](double u, double v) -> std::pair<Vec3, Vec3> {
                  double f = u * phimax, x = r * (1 - v) * std::cos(f), y = r * (1 - v) * std::sin(f);
                  return {Vec3(-phimax * y, phimax * x, 0), Vec3(-r * std::cos(f), -r * std::sin(f), h)};
                },
                loc);
  }
  if (type == "paraboloid") {
    // pbrt-v3 shapes/paraboloid.cpp: z = (x^2 + y^2) zmax / r^2 over [zmin, zmax].
    double r = p.float_or("radius", 1), z0 = p.float_or("zmin", 0), z1 = p.float_or("zmax", 1);
    if (z1 <= 0) return std::nullopt;
    auto z_of = [=](double v) { return z0 + v * (z1 - z0); };
    return grid(segments_around(phimax), 16,
                [=](double u, double v) {
                  double f = u * phimax, z = z_of(v), rr = r * std::sqrt(std::max(z, 0.0) / z1);
                  return Vec3(rr * std::cos(f), rr * std::sin(f), z);
                },
                [=](double u, double v) -> std::pair<Vec3, Vec3> {  // explicit: no Eigen temporaries escape
                  double f = u * phimax, z = std::max(z_of(v), 1e-9), rr = r * std::sqrt(z / z1);
                  double x = rr * std::cos(f), y = rr * std::sin(f);
                  return {Vec3(-phimax * y, phimax * x, 0), Vec3(x / (2 * z), y / (2 * z), 1) * (z1 - z0)};
                },
                loc);
  }
  if (type == "hyperboloid") {
    // pbrt-v3 shapes/hyperboloid.cpp: the segment p1-p2 swept about z by phi = u phimax.
    auto a = floats_or(p, "p1", {0, 0, 0}), b = floats_or(p, "p2", {1, 1, 1});
    Vec3 p1(a[0], a[1], a[2]), p2(b[0], b[1], b[2]);
    return grid(segments_around(phimax), 16,
                [=](double u, double v) {
                  double f = u * phimax;
                  Vec3 q = (1 - v) * p1 + v * p2;
                  return Vec3(q.x() * std::cos(f) - q.y() * std::sin(f), q.x() * std::sin(f) + q.y() * std::cos(f), q.z());
                },
                [=](double u, double v) -> std::pair<Vec3, Vec3> {
                  double f = u * phimax, c = std::cos(f), s = std::sin(f);
                  Vec3 q = (1 - v) * p1 + v * p2, d = p2 - p1;
                  Vec3 x(q.x() * c - q.y() * s, q.x() * s + q.y() * c, q.z());
                  return {Vec3(-phimax * x.y(), phimax * x.x(), 0), Vec3(d.x() * c - d.y() * s, d.x() * s + d.y() * c, d.z())};
                },
                loc);
  }
  if (type == "heightfield") {
    // pbrt-v3 shapes/heightfield.cpp: exactly these triangles, so no approximation.
    int nu = p.get_int("nu").value_or(0), nv = p.get_int("nv").value_or(0);
    const Param* pz = p.find("Pz");
    if (nu < 2 || nv < 2 || !pz || pz->floats.size() != size_t(nu) * size_t(nv)) return std::nullopt;
    Tessellation t;
    std::vector<float> P, uv;
    std::vector<int32_t> idx;
    for (int y = 0; y < nv; ++y)
      for (int x = 0; x < nu; ++x) {
        float u = float(x) / float(nu - 1), v = float(y) / float(nv - 1);
        P.insert(P.end(), {u, v, pz->floats[size_t(y) * size_t(nu) + size_t(x)]});
        uv.insert(uv.end(), {u, v});
      }
    auto at = [&](int x, int y) { return int32_t(x + y * nu); };
    for (int y = 0; y < nv - 1; ++y)
      for (int x = 0; x < nu - 1; ++x)
        idx.insert(idx.end(), {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y), at(x + 1, y + 1), at(x, y + 1)});
    t.params.add(ParamList::make_int("indices", std::move(idx), loc));
    t.params.add(ParamList::make_typed(ParamType::Point3, "P", std::move(P), loc));
    t.params.add(ParamList::make_typed(ParamType::Point2, "uv", std::move(uv), loc));
    t.how = "its own triangles (exact)";
    return t;
  }
  return std::nullopt;
}

}  // namespace scenec

namespace scenec {

void bilinear_to_triangles(Shape& sh, DiagnosticEngine& d, std::string_view target) {
  auto t = tessellate("bilinearmesh", sh.params, sh.loc);
  if (!t) {
    d.warning(Group::Unsupported, sh.loc, "bilinearmesh", fmt::format("{} has no bilinearmesh, and this one has no patches: dropped", target));
    sh.type.clear();
    return;
  }
  for (auto n : {"P", "indices", "uv", "N"}) sh.params.erase(n);
  for (auto& q : t->params.items()) sh.params.add(std::move(q));
  sh.type = "trianglemesh";
  if (!t->exact)
    d.warning(Group::Approximated, sh.loc, "bilinearmesh",
              fmt::format("{} has no bilinearmesh: curved patches as triangles ({})", target, t->how));
}

}  // namespace scenec
