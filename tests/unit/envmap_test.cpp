// Environment-map resampling: the equal-area map is pbrt-v4's, the resampling
// conserves power, and the brightest texel's direction survives a round trip.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "passes/envmap_resample.hpp"

using namespace scenec;

namespace {

constexpr double kPi = std::numbers::pi;

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / kPi;
}

Image equirect(int w, int h) {
  Image im;
  im.width = w;
  im.height = h;
  im.channels = 3;
  im.pixels.assign(size_t(w * h * 3), 0.f);
  return im;
}

// A sky: a gradient in θ, a colour ramp in φ, and one sun texel 10⁴ times brighter.
Image sky(int w, int h, int sun_x, int sun_y) {
  Image im = equirect(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float t = float(y + 0.5f) / float(h);
      im.at(x, y, 0) = 0.2f + 0.8f * (1 - t);
      im.at(x, y, 1) = 0.5f + 0.5f * float(x) / float(w);
      im.at(x, y, 2) = 1.0f;
    }
  for (int c = 0; c < 3; ++c) im.at(sun_x, sun_y, c) = 1e4f;
  return im;
}

double relative(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  double m = 0;
  for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(a[size_t(c)] - b[size_t(c)]) / std::abs(b[size_t(c)]));
  return m;
}

}  // namespace

TEST_CASE("the equal-area map is pbrt-v4's: fixed points, inverse, equal areas") {
  auto near = [](const Vec3& a, const Vec3& b) { return (a - b).norm() < 1e-12; };
  CHECK(near(equal_area_square_to_sphere(0.5, 0.5), Vec3(0, 0, 1)));   // centre: +z
  CHECK(near(equal_area_square_to_sphere(0, 0), Vec3(0, 0, -1)));      // corners: −z
  CHECK(near(equal_area_square_to_sphere(1, 1), Vec3(0, 0, -1)));
  CHECK(near(equal_area_square_to_sphere(1, 0.5), Vec3(1, 0, 0)));     // right edge: +x
  CHECK(near(equal_area_square_to_sphere(0.5, 1), Vec3(0, 1, 0)));     // bottom edge: +y
  CHECK(near(equal_area_square_to_sphere(0, 0.5), Vec3(-1, 0, 0)));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  int upper = 0, band = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = U(rng), v = U(rng);
    const Vec3 d = equal_area_square_to_sphere(u, v);
    REQUIRE(d.norm() == doctest::Approx(1).epsilon(1e-12));
    const auto [u2, v2] = equal_area_sphere_to_square(d);
    CHECK(std::abs(u2 - u) < 1e-9);
    CHECK(std::abs(v2 - v) < 1e-9);
    upper += d.z() > 0;
    band += std::abs(d.z()) < 0.25;
  }
  // Uniform points in the square are uniform on the sphere: z is uniform in [−1, 1].
  CHECK(double(upper) / n == doctest::Approx(0.5).epsilon(0.03));
  CHECK(double(band) / n == doctest::Approx(0.25).epsilon(0.05));
}

TEST_CASE("the equirect frame is pbrt-v3's: u = φ/2π from +x toward +y, v = θ/π from +z") {
  CHECK((equirect_to_sphere(0, 0.5) - Vec3(1, 0, 0)).norm() < 1e-12);
  CHECK((equirect_to_sphere(0.25, 0.5) - Vec3(0, 1, 0)).norm() < 1e-12);
  CHECK((equirect_to_sphere(0.3, 0) - Vec3(0, 0, 1)).norm() < 1e-12);
  const auto [u, v] = sphere_to_equirect(Vec3(0, -1, 0));
  CHECK(u == doctest::Approx(0.75));
  CHECK(v == doctest::Approx(0.5));
}

TEST_CASE("a uniform map stays uniform and keeps 4π") {
  Image in = equirect(64, 32);
  std::fill(in.pixels.begin(), in.pixels.end(), 1.f);
  const Image sq = equirect_to_equal_area(in);
  CHECK(sq.width == 64);
  CHECK(sq.height == 64);
  for (float v : sq.pixels) REQUIRE(v == doctest::Approx(1).epsilon(1e-9));
  const Image back = equal_area_to_equirect(sq);
  CHECK(back.width == 64);
  CHECK(back.height == 32);
  for (float v : back.pixels) REQUIRE(v == doctest::Approx(1).epsilon(1e-9));
  CHECK(envmap_power(sq, EnvMapping::EqualArea)[0] == doctest::Approx(4 * kPi).epsilon(1e-12));
}

TEST_CASE("resampling conserves power and keeps the sun's direction, both ways") {
  // Odd sizes and suns at awkward places: near the pole, on an octant seam, below the horizon.
  struct Case {
    int w, h, sx, sy;
  } cases[] = {{128, 64, 40, 20}, {100, 50, 25, 3}, {96, 48, 0, 30}, {64, 32, 63, 31}, {200, 100, 149, 70}};
  for (const Case& c : cases) {
    CAPTURE(c.w);
    CAPTURE(c.sx);
    CAPTURE(c.sy);
    const Image in = sky(c.w, c.h, c.sx, c.sy);
    const auto p_in = envmap_power(in, EnvMapping::Equirect);
    const Vec3 sun = envmap_brightest_direction(in, EnvMapping::Equirect);

    const Image sq = equirect_to_equal_area(in);
    CHECK(relative(envmap_power(sq, EnvMapping::EqualArea), p_in) < 1e-6);
    // Within the larger of the two texels' angular sizes.
    const double tol = std::max(360.0 / c.w, 180.0 / c.h) * 1.5;
    CHECK(angle_deg(envmap_brightest_direction(sq, EnvMapping::EqualArea), sun) < tol);

    const Image back = equal_area_to_equirect(sq);
    CHECK(back.width == c.w);
    CHECK(relative(envmap_power(back, EnvMapping::Equirect), p_in) < 1e-6);
    CHECK(angle_deg(envmap_brightest_direction(back, EnvMapping::Equirect), sun) < tol);

    // The other way first: a square map's power survives too.
    const Image sq2 = equirect_to_equal_area(back, 50);
    CHECK(relative(envmap_power(sq2, EnvMapping::EqualArea), p_in) < 1e-6);
  }
}

TEST_CASE("a texel's radiance lands where the lookup direction says") {
  // One bright equirect texel: every square pixel that received some of it maps (at its
  // centre) to a direction within a texel or two of the bright texel's direction.
  Image in = equirect(72, 36);
  in.at(10, 8, 0) = in.at(10, 8, 1) = in.at(10, 8, 2) = 1;
  const Vec3 d = envmap_texel_direction(in, EnvMapping::Equirect, 10, 8);
  const Image sq = equirect_to_equal_area(in, 72);
  int lit = 0;
  for (int y = 0; y < sq.height; ++y)
    for (int x = 0; x < sq.width; ++x)
      if (sq.at(x, y, 0) > 0) {
        ++lit;
        CHECK(angle_deg(envmap_texel_direction(sq, EnvMapping::EqualArea, x, y), d) < 12);
      }
  CHECK(lit > 0);
}
