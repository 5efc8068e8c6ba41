// Environment-map resampling: time and power error for equirect -> equal-area -> equirect
// at a few sizes (bench/run.sh prints it; nothing is asserted here).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "passes/envmap_resample.hpp"

using namespace scenec;

int main(int argc, char** argv) {
  const int max_w = argc > 1 ? std::atoi(argv[1]) : 2048;
  std::printf("%-12s %10s %10s %14s %14s %12s\n", "equirect", "to square", "back", "power err sq", "power err back", "sun drift°");
  for (int w = 256; w <= max_w; w *= 2) {
    Image im;
    im.width = w;
    im.height = w / 2;
    im.channels = 3;
    im.pixels.resize(size_t(w) * size_t(w / 2) * 3);
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) im.at(x, y, c) = 0.1f + 0.9f * float(std::sin(0.01 * x * (c + 1)) * std::sin(0.02 * y) * 0.5 + 0.5);
    const int sx = w / 3, sy = w / 8;
    for (int c = 0; c < 3; ++c) im.at(sx, sy, c) = 1e5f;
    auto t0 = std::chrono::steady_clock::now();
    const Image sq = equirect_to_equal_area(im);
    auto t1 = std::chrono::steady_clock::now();
    const Image back = equal_area_to_equirect(sq);
    auto t2 = std::chrono::steady_clock::now();
    const auto p0 = envmap_power(im, EnvMapping::Equirect), p1 = envmap_power(sq, EnvMapping::EqualArea),
               p2 = envmap_power(back, EnvMapping::Equirect);
    double e1 = 0, e2 = 0;
    for (int c = 0; c < 3; ++c) {
      e1 = std::max(e1, std::abs(p1[size_t(c)] / p0[size_t(c)] - 1));
      e2 = std::max(e2, std::abs(p2[size_t(c)] / p0[size_t(c)] - 1));
    }
    const Vec3 a = envmap_brightest_direction(im, EnvMapping::Equirect), b = envmap_brightest_direction(back, EnvMapping::Equirect);
    const double drift = std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / 3.14159265358979;
    std::printf("%5dx%-6d %9.3fs %9.3fs %14.2e %14.2e %12.3f\n", w, w / 2, std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count(), e1, e2, drift);
  }
}
