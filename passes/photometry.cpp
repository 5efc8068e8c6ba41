#include "passes/photometry.hpp"

#include <algorithm>
#include <cmath>

namespace scenec {
namespace {

double lobe(double x, double mu, double s1, double s2) {
  double t = (x - mu) / (x < mu ? s1 : s2);
  return std::exp(-0.5 * t * t);
}

// Planck's law in wavelength (nm), up to a constant factor that normalization removes.
double planck(double nm, double kelvin) {
  const double c = 299792458.0, h = 6.62606957e-34, kb = 1.3806488e-23;
  double l = nm * 1e-9;
  return (2 * h * c * c) / (std::pow(l, 5) * (std::exp((h * c) / (l * kb * kelvin)) - 1));
}

template <class F>
double luminance(F&& spectrum) {
  double num = 0, den = 0;
  for (int nm = 360; nm <= 830; ++nm) {
    double y = cie_y_bar(nm);
    num += spectrum(double(nm)) * y;
    den += y;
  }
  return num / den;
}

}  // namespace

double cie_y_bar(double nm) { return 0.821 * lobe(nm, 568.8, 46.9, 40.5) + 0.286 * lobe(nm, 530.9, 16.3, 31.1); }

namespace {

// CIE XYZ of a spectrum (the analytic fits above), normalized as luminance() is: Y is the
// luminance, relative to a spectrum of constant 1.
template <class F>
std::array<double, 3> spectrum_xyz(F&& spectrum) {
  double X = 0, Y = 0, Z = 0, den = 0;
  for (int nm = 360; nm <= 830; ++nm) {
    const double b = spectrum(double(nm)), y = cie_y_bar(nm);
    X += b * (1.056 * lobe(nm, 599.8, 37.9, 31.0) + 0.362 * lobe(nm, 442.0, 16.0, 26.7) - 0.065 * lobe(nm, 501.1, 20.4, 26.2));
    Y += b * y;
    Z += b * (1.217 * lobe(nm, 437.0, 11.8, 36.0) + 0.681 * lobe(nm, 459.0, 26.0, 13.8));
    den += y;
  }
  return {X / den, Y / den, Z / den};
}

std::array<double, 3> xyz_to_linear_srgb(const std::array<double, 3>& c) {
  const double X = c[0], Y = c[1], Z = c[2];
  return {3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z, -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z,
          0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z};
}

// A sampled spectrum's value at `nm`: linear between samples, the end values beyond them
// (as pbrt-v3's AverageSpectrumSamples and pbrt-v4's PiecewiseLinearSpectrum).
double sampled_value(const std::vector<float>& pairs, double nm) {
  if (nm <= pairs[0]) return double(pairs[1]);
  for (size_t i = 2; i + 1 < pairs.size(); i += 2)
    if (nm <= pairs[i]) {
      double t = (nm - pairs[i - 2]) / (pairs[i] - pairs[i - 2]);
      return (1 - t) * pairs[i - 1] + t * pairs[i + 1];
    }
  return double(pairs[pairs.size() - 1]);
}

}  // namespace

std::array<double, 3> blackbody_rgb(double kelvin) {
  if (!(kelvin > 0)) return {0, 0, 0};
  auto xyz = spectrum_xyz([&](double nm) { return planck(nm, kelvin); });
  if (!(xyz[1] > 0)) return {0, 0, 0};
  return xyz_to_linear_srgb({xyz[0] / xyz[1], 1, xyz[2] / xyz[1]});
}

std::array<double, 3> sampled_spectrum_rgb(const std::vector<float>& pairs) {
  if (pairs.size() < 2) return {0, 0, 0};
  return xyz_to_linear_srgb(spectrum_xyz([&](double nm) { return sampled_value(pairs, nm); }));
}

double normalized_blackbody_luminance(double kelvin) {
  if (!(kelvin > 0)) return 0;
  const double peak_nm = 2.8977721e-3 / kelvin * 1e9;  // Wien's displacement law, as pbrt-v3
  const double peak = planck(peak_nm, kelvin);
  return luminance([&](double nm) { return planck(nm, kelvin) / peak; });
}

double lux_blackbody_luminance(double kelvin) {
  if (!(kelvin > 0)) return 0;
  // LuxRender's BlackbodySPD spans 380-720 nm, normalized to its largest value there: at the
  // Wien peak when it falls inside, else at the nearer end.
  const double peak_nm = std::clamp(2.8977721e-3 / kelvin * 1e9, 380.0, 720.0);
  const double peak = planck(peak_nm, kelvin);
  double num = 0, den = 0;
  for (int nm = 360; nm <= 830; ++nm) {
    const double y = cie_y_bar(nm);
    if (nm >= 380 && nm <= 720) num += planck(nm, kelvin) / peak * y;
    den += y;
  }
  return kLuxIlluminantScale * num / den;
}

double sampled_spectrum_luminance(const std::vector<float>& pairs) {
  if (pairs.size() < 2) return 0;
  return luminance([&](double nm) { return sampled_value(pairs, nm); });
}

std::optional<double> pbrt_v4_power_factor(const Plugin& l) {
  const Param* pw = l.params.find("power");
  if (!pw || pw->floats.empty() || !(pw->floats[0] > 0) || (l.type != "point" && l.type != "spot")) return std::nullopt;
  constexpr double kPi = 3.14159265358979323846, kDeg = kPi / 180;
  double k_e = 4 * kPi;
  if (l.type == "spot") {
    const double cone = l.params.float_or("coneangle", 30), delta = l.params.float_or("conedeltaangle", 5);
    const double end = std::cos(cone * kDeg), start = std::cos((cone - delta) * kDeg);
    k_e = 2 * kPi * ((1 - start) + (start - end) / 2);
  }
  return pw->floats[0] / k_e;
}

double camera_exposure_time(const RenderOptions& r) {
  if (!r.camera) return 1;
  return r.camera->params.float_or("shutterclose", 1.f) - r.camera->params.float_or("shutteropen", 0.f);
}

}  // namespace scenec
