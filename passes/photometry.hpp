// Luminance of light spectra, for the one place where pbrt-v3 and pbrt-v4 disagree on
// brightness: pbrt-v4 divides every light's spectrum by its luminance (lights.cpp,
// `scale /= SpectrumToPhotometric(L)`), pbrt-v3 uses blackbody and sampled spectra as
// they are (a "blackbody" is normalized to a peak of 1, so its luminance is below 1).
// An RGB L is luminance-normalized in both, so only blackbody and sampled spectra change.
//
// CIE 1931 y-bar comes from the multi-lobe fit of Wyman, Sloan and Shirley, "Simple
// Analytic Approximations to the CIE XYZ Color Matching Functions" (JCGT 2(2), 2013), which
// is within about 1% of the tabulated function; sums run over 360-830 nm in 1 nm steps as
// pbrt-v3's RGBSpectrum::FromSampled does.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "ir/scene.hpp"

namespace scenec {

// pbrt-v4's other brightness rule: the image is multiplied by the camera's exposure time,
// shutterclose - shutteropen (film.cpp: imagingRatio = exposureTime * iso / 100); pbrt-v3
// ignores it. The time from the scene's camera (defaults 0 and 1: exposure 1).
double camera_exposure_time(const RenderOptions& r);

// pbrt-v4's "power" of a point or spot light: the factor its scale is multiplied by,
// power / k_e with k_e = 4 pi (point) or 2 pi ((1 - cos start) + (cos start - cos end) / 2)
// (spot; lights.cpp), on top of the luminance normalization. nullopt for other lights or
// without a power.
std::optional<double> pbrt_v4_power_factor(const Plugin& light);

double cie_y_bar(double nm);
// The linear sRGB colour (Rec. 709 primaries, D65 white) of a blackbody at `kelvin`, scaled to
// luminance 1: what pbrt-v4 makes of a light's "blackbody" (it divides every light spectrum
// by its luminance), for the targets that take RGB. x-bar and z-bar from the same fit;
// XYZ to sRGB by IEC 61966-2-1's matrix.
std::array<double, 3> blackbody_rgb(double kelvin);
// Luminance (relative to an RGB (1,1,1) light) of pbrt-v3's BlackbodyNormalized(T).
double normalized_blackbody_luminance(double kelvin);
// LuxRender renders a light's spectrum in lumens: a spectrum of constant 1 is 683 lm/W
// times the integral of CIE y-bar (106.857) brighter than an RGB light of (1, 1, 1)
// (rendered: 72,918 times).
constexpr double kLuxLumensPerWatt = 683.0;
constexpr double kLuxIlluminantScale = kLuxLumensPerWatt * 106.856895;
// Luminance (relative to an RGB (1,1,1) light) of LuxRender's "blackbody" texture as a
// light's L: its BlackbodySPD (380-720 nm, divided by its largest value there) in lumens.
// Rendered: a 6500 K point light 64,584 times as bright as an RGB (1, 1, 1) one.
double lux_blackbody_luminance(double kelvin);
// Luminance of a sampled spectrum given as wavelength/value pairs (linear in between,
// constant beyond the ends, as pbrt's piecewise-linear spectra).
double sampled_spectrum_luminance(const std::vector<float>& pairs);
// The linear sRGB colour of a sampled spectrum (wavelength/value pairs) at its own luminance:
// what pbrt-v3 renders of it (it reduces every spectrum to RGB through CIE XYZ).
std::array<double, 3> sampled_spectrum_rgb(const std::vector<float>& pairs);

}  // namespace scenec
