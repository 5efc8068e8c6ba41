#include "passes/v3_spectra_as_rgb.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "passes/photometry.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {
namespace {

// A material's or texture's colour is an albedo for the targets, which refuse one above 1
// (pbrt-v4: "RGB parameter used as an albedo has > 1 component"; Mitsuba's srgb reflectance
// spectrum likewise) and pbrt-v4 clamps at 1 anyway. Indices of refraction, absorption
// and shapes' or textures' scales are not albedos.
bool is_albedo(PluginCategory c, const std::string& name) {
  if (c != PluginCategory::Material && c != PluginCategory::SpectrumTexture && c != PluginCategory::Shape) return false;
  return name != "eta" && name != "k" && name != "index" && name != "sigma_a" && name != "sigma_s" && name != "scale" &&
         name != "mfp";
}

}  // namespace

void v3_spectra_as_rgb(Scene& s, DiagnosticEngine& d) {
  for_each_plugin(s, [&](PluginCategory cat, Plugin& p, const Material*) {
    for (Param& q : p.params.items()) {
      if (q.type != ParamType::Spectrum || !q.strings.empty() || q.floats.size() < 2 || q.floats.size() % 2 != 0) continue;
      const auto c = sampled_spectrum_rgb(q.floats);
      if (is_albedo(cat, q.name) && std::max({c[0], c[1], c[2]}) > 1) {
        // The colour cannot be written: the spectrum is kept, its luminance is the same.
        d.warning(Group::Approximated, q.loc, q.name,
                  fmt::format("pbrt-v3 renders this spectrum as the colour ({:.4g}, {:.4g}, {:.4g}) through CIE XYZ, above 1, "
                              "which the target refuses as a reflectance: the spectrum is kept (same luminance, another colour)",
                              c[0], c[1], c[2]));
        continue;
      }
      d.note(Group::Approximated, q.loc, q.name,
             fmt::format("a sampled spectrum -> the colour pbrt-v3 renders of it, through CIE XYZ ({:.4g}, {:.4g}, {:.4g})", c[0],
                         c[1], c[2]));
      q = ParamList::make_typed(ParamType::Rgb, q.name, {float(c[0]), float(c[1]), float(c[2])}, q.loc);
    }
  });
}

}  // namespace scenec
