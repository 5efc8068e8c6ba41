#include "passes/envmap_resample.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

namespace scenec {

namespace {

constexpr double kPi = std::numbers::pi;

struct Pt {
  double u, v;
};

// (φ, z) to the square, for φ in quadrant q (φ ∈ [qπ/2, (q+1)π/2]) of the upper (z ≥ 0) or
// lower hemisphere: the same map as equal_area_sphere_to_square, written per octant so that
// each piece of a texel maps to a straight-edged polygon.
Pt octant_to_square(double phi, double z, int q, bool upper) {
  const double psi = q == 0 ? phi : q == 1 ? kPi - phi : q == 2 ? phi - kPi : 2 * kPi - phi;  // angle of (|x|, |y|)
  const double r = std::sqrt(std::max(0.0, 1 - std::abs(z)));
  double bp = std::clamp(psi * 2 / kPi, 0.0, 1.0) * r, ap = r - bp;
  if (!upper) std::tie(ap, bp) = std::pair(1 - bp, 1 - ap);
  const double a = (q == 0 || q == 3) ? ap : -ap, b = q < 2 ? bp : -bp;
  return {(a + 1) / 2, (b + 1) / 2};
}

// A convex polygon of at most 4 + 4 vertices (a quadrilateral clipped by a pixel's four
// sides), on the stack: the resampler clips millions of them.
struct Poly {
  std::array<Pt, 12> p;
  int n = 0;
};

double polygon_area(const Poly& poly) {
  double a = 0;
  for (int i = 0; i < poly.n; ++i) {
    const Pt &s = poly.p[size_t(i)], &e = poly.p[size_t((i + 1) % poly.n)];
    a += s.u * e.v - e.u * s.v;
  }
  return std::abs(a) / 2;
}

// Sutherland–Hodgman against one axis-aligned half-plane: keep coord(axis) ≥ c (sign > 0)
// or ≤ c (sign < 0).
void clip(const Poly& in, Poly& out, int axis, double c, double sign) {
  out.n = 0;
  auto coord = [&](const Pt& p) { return axis == 0 ? p.u : p.v; };
  for (int i = 0; i < in.n; ++i) {
    const Pt &s = in.p[size_t(i)], &e = in.p[size_t((i + 1) % in.n)];
    const double ds = sign * (coord(s) - c), de = sign * (coord(e) - c);
    if (ds >= 0) out.p[size_t(out.n++)] = s;
    if ((ds >= 0) != (de >= 0)) {
      const double t = ds / (ds - de);
      out.p[size_t(out.n++)] = {s.u + t * (e.u - s.u), s.v + t * (e.v - s.v)};
    }
  }
}

// Calls f(x, y, w) for every pixel of an n×n grid over [0,1]² that the cell φ ∈ [φ0, φ1],
// z ∈ [z1, z0] overlaps, w being the overlap's area in [0,1]² units (the areas sum to
// (φ1 − φ0)(z0 − z1) / 4π: the map is equal-area).
template <class F>
void for_each_overlap(double phi0, double phi1, double z0, double z1, int n, F&& f) {
  Poly poly, a, b;
  const double to_unit = 1.0 / (double(n) * n);
  for (int q = 0; q < 4; ++q) {
    const double pa = std::max(phi0, q * kPi / 2), pb = std::min(phi1, (q + 1) * kPi / 2);
    if (pb <= pa) continue;
    for (int hemi = 0; hemi < 2; ++hemi) {
      const bool upper = hemi == 0;
      const double za = upper ? std::min(z0, 1.0) : std::min(z0, 0.0), zb = upper ? std::max(z1, 0.0) : std::max(z1, -1.0);
      if (za <= zb) continue;
      poly.n = 4;
      poly.p[0] = octant_to_square(pa, za, q, upper);
      poly.p[1] = octant_to_square(pb, za, q, upper);
      poly.p[2] = octant_to_square(pb, zb, q, upper);
      poly.p[3] = octant_to_square(pa, zb, q, upper);
      double umin = n, umax = 0, vmin = n, vmax = 0;  // in pixels
      for (int i = 0; i < 4; ++i) {
        Pt& p = poly.p[size_t(i)];
        p.u *= n, p.v *= n;
        umin = std::min(umin, p.u), umax = std::max(umax, p.u), vmin = std::min(vmin, p.v), vmax = std::max(vmax, p.v);
      }
      const int x0 = std::clamp(int(std::floor(umin)), 0, n - 1), x1 = std::clamp(int(std::ceil(umax)) - 1, x0, n - 1);
      const int y0 = std::clamp(int(std::floor(vmin)), 0, n - 1), y1 = std::clamp(int(std::ceil(vmax)) - 1, y0, n - 1);
      if (x0 == x1 && y0 == y1) {
        f(x0, y0, polygon_area(poly) * to_unit);
        continue;
      }
      for (int y = y0; y <= y1; ++y) {
        // The row's strip first, then each pixel of it.
        clip(poly, a, 1, y, 1);
        clip(a, b, 1, y + 1, -1);
        if (b.n < 3) continue;
        for (int x = x0; x <= x1; ++x) {
          clip(b, a, 0, x, 1);
          Poly c;
          clip(a, c, 0, x + 1, -1);
          if (c.n >= 3)
            if (const double w = polygon_area(c) * to_unit; w > 0) f(x, y, w);
        }
      }
    }
  }
}

Image like(const Image& src, int w, int h) {
  Image out;
  out.width = w;
  out.height = h;
  out.channels = src.channels;
  out.encoding = Image::Encoding::Linear;
  out.precision = src.precision == Image::Precision::Float ? Image::Precision::Float : Image::Precision::Half;
  out.pixels.assign(size_t(w) * size_t(h) * size_t(src.channels), 0.f);
  return out;
}

// The equirect cell of texel (x, y) of a w×h map.
struct Cell {
  double phi0, phi1, z0, z1;
};
Cell cell(int x, int y, int w, int h) {
  return {2 * kPi * x / w, 2 * kPi * (x + 1) / w, std::cos(kPi * y / h), std::cos(kPi * (y + 1) / h)};
}

}  // namespace

Vec3 equal_area_square_to_sphere(double u, double v) {
  const double a = 2 * u - 1, b = 2 * v - 1;
  const double ap = std::abs(a), bp = std::abs(b);
  const double signed_distance = 1 - (ap + bp);  // > 0 on the inner diamond (upper hemisphere)
  const double r = 1 - std::abs(signed_distance);
  const double phi = (r == 0 ? 1 : (bp - ap) / r + 1) * kPi / 4;
  const double z = std::copysign(1 - r * r, signed_distance);
  const double s = r * std::sqrt(std::max(0.0, 2 - r * r));
  return {std::copysign(std::cos(phi), a) * s, std::copysign(std::sin(phi), b) * s, z};
}

std::array<double, 2> equal_area_sphere_to_square(const Vec3& d) {
  const double x = std::abs(d.x()), y = std::abs(d.y()), z = std::abs(d.z());
  const double r = std::sqrt(std::max(0.0, 1 - z));
  const double a = std::max(x, y), b = a == 0 ? 0 : std::min(x, y) / a;
  double phi = std::atan(b) * 2 / kPi;
  if (x < y) phi = 1 - phi;
  double v = phi * r, u = r - v;
  if (d.z() < 0) {  // the lower hemisphere folds out onto the corners
    std::swap(u, v);
    u = 1 - u;
    v = 1 - v;
  }
  u = std::copysign(u, d.x());
  v = std::copysign(v, d.y());
  return {(u + 1) / 2, (v + 1) / 2};
}

Vec3 equirect_to_sphere(double u, double v) {
  const double phi = 2 * kPi * u, theta = kPi * v;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

std::array<double, 2> sphere_to_equirect(const Vec3& d) {
  double phi = std::atan2(d.y(), d.x());
  if (phi < 0) phi += 2 * kPi;
  return {phi / (2 * kPi), std::acos(std::clamp(d.z(), -1.0, 1.0)) / kPi};
}

Image equirect_to_equal_area(const Image& in, int n) {
  if (n <= 0) n = in.width;
  Image out = like(in, n, n);
  std::vector<double> acc(out.pixels.size(), 0.0);
  const size_t ch = size_t(in.channels);
  const double pixel_area = 1.0 / (double(n) * n);
  // Each input texel spreads its radiance over the pixels it overlaps, by overlap / pixel area.
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const Cell c = cell(x, y, in.width, in.height);
      for_each_overlap(c.phi0, c.phi1, c.z0, c.z1, n, [&](int px, int py, double w) {
        const size_t o = (size_t(py) * size_t(n) + size_t(px)) * ch;
        for (size_t k = 0; k < ch; ++k) acc[o + k] += in.at(x, y, int(k)) * (w / pixel_area);
      });
    }
  for (size_t i = 0; i < acc.size(); ++i) out.pixels[i] = float(acc[i]);
  return out;
}

Image equal_area_to_equirect(const Image& in, int w) {
  if (w <= 0) w = in.width;
  const int h = std::max(1, w / 2);
  Image out = like(in, w, h);
  const size_t ch = size_t(in.channels);
  std::vector<double> sum(ch);
  // Each output texel is the area-weighted mean of the square's pixels it overlaps.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Cell c = cell(x, y, w, h);
      std::fill(sum.begin(), sum.end(), 0.0);
      double total = 0;
      for_each_overlap(c.phi0, c.phi1, c.z0, c.z1, in.width, [&](int px, int py, double wt) {
        for (size_t k = 0; k < ch; ++k) sum[k] += in.at(px, py, int(k)) * wt;
        total += wt;
      });
      if (total > 0)
        for (size_t k = 0; k < ch; ++k) out.at(x, y, int(k)) = float(sum[k] / total);
    }
  return out;
}

double envmap_texel_solid_angle(const Image& im, EnvMapping m, int x, int y) {
  if (m == EnvMapping::EqualArea) return 4 * kPi / (double(im.width) * im.height);
  return 2 * kPi / im.width * (std::cos(kPi * y / im.height) - std::cos(kPi * (y + 1) / im.height));
}

Vec3 envmap_texel_direction(const Image& im, EnvMapping m, int x, int y) {
  const double u = (x + 0.5) / im.width, v = (y + 0.5) / im.height;
  return m == EnvMapping::EqualArea ? equal_area_square_to_sphere(u, v) : equirect_to_sphere(u, v);
}

std::array<double, 3> envmap_power(const Image& im, EnvMapping m) {
  std::array<double, 3> p{0, 0, 0};
  const int colour = std::min(3, im.colour_channels());
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const double omega = envmap_texel_solid_angle(im, m, x, y);
      for (int c = 0; c < 3; ++c) p[size_t(c)] += omega * im.at(x, y, std::min(c, colour - 1));
    }
  return p;
}

Vec3 envmap_brightest_direction(const Image& im, EnvMapping m) {
  double best = -1;
  int bx = 0, by = 0;
  const int colour = im.colour_channels();
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      double s = 0;
      for (int c = 0; c < colour; ++c) s += im.at(x, y, c);
      if (s > best) best = s, bx = x, by = y;
    }
  return envmap_texel_direction(im, m, bx, by);
}

}  // namespace scenec
