#include "passes/photometry.hpp"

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

double normalized_blackbody_luminance(double kelvin) {
  if (!(kelvin > 0)) return 0;
  const double peak_nm = 2.8977721e-3 / kelvin * 1e9;  // Wien's displacement law, as pbrt-v3
  const double peak = planck(peak_nm, kelvin);
  return luminance([&](double nm) { return planck(nm, kelvin) / peak; });
}

double sampled_spectrum_luminance(const std::vector<float>& pairs) {
  if (pairs.size() < 2) return 0;
  return luminance([&](double nm) {
    if (nm <= pairs[0]) return double(pairs[1]);
    for (size_t i = 2; i + 1 < pairs.size(); i += 2)
      if (nm <= pairs[i]) {
        double t = (nm - pairs[i - 2]) / (pairs[i] - pairs[i - 2]);
        return (1 - t) * pairs[i - 1] + t * pairs[i + 1];
      }
    return double(pairs[pairs.size() - 1]);
  });
}

double camera_exposure_time(const RenderOptions& r) {
  if (!r.camera) return 1;
  return r.camera->params.float_or("shutterclose", 1.f) - r.camera->params.float_or("shutteropen", 0.f);
}

}  // namespace scenec
