#include "tests/render/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace render {

using scenec::Image;

Image as_rgb(const Image& im, long& nonfinite) {
  Image out;
  out.width = im.width;
  out.height = im.height;
  out.channels = 3;
  out.pixels.resize(size_t(im.width) * size_t(im.height) * 3);
  const Image lin = scenec::linearized(im);
  const int cc = lin.colour_channels();
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float v = lin.at(x, y, cc >= 3 ? c : 0);
        if (!std::isfinite(v)) {
          ++nonfinite;
          v = 0;
        }
        out.at(x, y, c) = v;
      }
  return out;
}

Image mirrored_x(const Image& im) {
  Image out = im;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < im.channels; ++c) out.at(x, y, c) = im.at(im.width - 1 - x, y, c);
  return out;
}

Image average(const Image& a, const Image& b) {
  Image out = a;
  for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = 0.5f * (a.pixels[i] + b.pixels[i]);
  return out;
}

namespace {

double luminance(const Image& im, std::array<double, 3>* means = nullptr) {
  std::array<double, 3> m{};
  const size_t n = size_t(im.width) * size_t(im.height);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) m[size_t(c)] += im.pixels[i * 3 + size_t(c)];
  for (double& v : m) v /= double(std::max<size_t>(n, 1));
  if (means) *means = m;
  // Rec. 709 / sRGB luminance weights.
  return 0.2126 * m[0] + 0.7152 * m[1] + 0.0722 * m[2];
}

double rel_mse(const Image& a, const Image& b, const Image& ref, double eps) {
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const double d = double(a.pixels[i]) - double(b.pixels[i]), r = ref.pixels[i];
    sum += d * d / (r * r + eps);
  }
  return sum / double(std::max<size_t>(a.pixels.size(), 1));
}

double spread(double a, double b) { return a + b > 0 ? std::fabs(a - b) / (a + b) : 0; }

}  // namespace

bool compare(const Image& s1, const Image& s2, const Image& t1, const Image& t2, const Image* const* baseline,
             Comparison& out, std::string& err) {
  std::vector<const Image*> all = {&s2, &t1, &t2};
  if (baseline) all.insert(all.end(), baseline, baseline + 4);
  for (const Image* im : all)
    if (im->width != s1.width || im->height != s1.height) {
      err = "image sizes differ: " + std::to_string(s1.width) + "x" + std::to_string(s1.height) + " and " +
            std::to_string(im->width) + "x" + std::to_string(im->height);
      return false;
    }
  out = {};
  out.width = s1.width;
  out.height = s1.height;
  const Image s = average(s1, s2), t = average(t1, t2), ref = average(s, t);
  const double m = luminance(ref);
  const double eps = std::max(0.01 * m * m, 1e-12);
  out.error = rel_mse(s, t, ref, eps);
  out.floor = (rel_mse(s1, s2, ref, eps) + rel_mse(t1, t2, ref, eps)) / 4;
  if (baseline) {
    const Image& b1 = *baseline[0];
    const Image& b2 = *baseline[1];
    const Image& c1 = *baseline[2];
    const Image& c2 = *baseline[3];
    const Image b = average(b1, b2), c = average(c1, c2);
    const double between = rel_mse(b, c, ref, eps);
    const double noise = (rel_mse(b1, b2, ref, eps) + rel_mse(c1, c2, ref, eps)) / 4;
    out.baseline = std::max(0.0, between - noise);
    const double lb = luminance(b);
    out.lum_baseline = lb > 0 ? luminance(c) / lb : 1;
  }
  // Noise-free renders (direct light from a delta light, no random choice left) have no
  // floor; two renderers' arithmetic still differs in the third digit: a floor of 1e-6
  // (a relative RMS difference of 0.1 %) at least.
  constexpr double kArithmeticFloor = 1e-6;
  out.ratio_raw = out.error / std::max(out.floor, kArithmeticFloor);
  out.ratio = out.error / std::max(out.floor + out.baseline, kArithmeticFloor);
  out.lum_source = luminance(s, &out.mean_source);
  out.lum_target = luminance(t, &out.mean_target);
  out.lum_ratio = out.lum_source > 0 ? out.lum_target / out.lum_source : (out.lum_target > 0 ? INFINITY : 1);
  out.lum_noise_source = spread(luminance(s1), luminance(s2));
  out.lum_noise_target = spread(luminance(t1), luminance(t2));
  return true;
}

Image side_by_side(const Image& s, const Image& t) {
  const double m = luminance(s);
  const double exposure = m > 0 ? 0.18 / m : 1;
  // Pixels repeated so that a small render is big enough to look at.
  const int k = std::max(1, 192 / std::max(1, std::min(s.width, s.height)));
  Image out;
  out.width = s.width * 3;
  out.height = s.height;
  out.channels = 3;
  out.encoding = Image::Encoding::Srgb;
  out.precision = Image::Precision::U8;
  out.pixels.resize(size_t(out.width) * size_t(out.height) * 3);
  auto encode = [](double v) { return float(std::round(scenec::linear_to_srgb(float(std::clamp(v, 0.0, 1.0))) * 255) / 255); };
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      double ds = 0, dt = 0;
      for (int c = 0; c < 3; ++c) {
        out.at(x, y, c) = encode(s.at(x, y, c) * exposure);
        out.at(x + s.width, y, c) = encode(t.at(x, y, c) * exposure);
        ds += s.at(x, y, c);
        dt += t.at(x, y, c);
      }
      const double d = 4 * exposure * (dt - ds) / 3;
      out.at(x + 2 * s.width, y, 0) = encode(std::max(d, 0.0));
      out.at(x + 2 * s.width, y, 1) = encode(0);
      out.at(x + 2 * s.width, y, 2) = encode(std::max(-d, 0.0));
    }
  if (k == 1) return out;
  Image big = out;
  big.width = out.width * k;
  big.height = out.height * k;
  big.pixels.resize(size_t(big.width) * size_t(big.height) * 3);
  for (int y = 0; y < big.height; ++y)
    for (int x = 0; x < big.width; ++x)
      for (int c = 0; c < 3; ++c) big.at(x, y, c) = out.at(x / k, y / k, c);
  return big;
}

}  // namespace render
