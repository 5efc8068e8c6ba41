// Compares renders of a source scene with renders of its conversion (tests/render/).
//
// Each side is rendered twice with independent noise (another seed, or pbrt-v3's mirrored
// camera). With S̄ and T̄ the means of each side's pair and r = (S̄ + T̄)/2 the per-pixel
// reference, relMSE(a, b) = mean over pixels and channels of (a - b)² / (r² + ε), where
// ε = 0.01·m² and m the mean of r (pbrt's imgtool uses 0.01 for images of mean about 1;
// scaling it with the mean makes the figure independent of exposure).
//   error = relMSE(S̄, T̄)                       E = (σ_S² + σ_T²)/2 + bias²
//   floor = (relMSE(S1, S2) + relMSE(T1, T2))/4  E = (σ_S² + σ_T²)/2
// so error/floor is about 1 when the conversion is exact, and grows with the bias.
//
// Between an RGB renderer (pbrt-v3) and a spectral one (pbrt-v4, LuxRender), inter-reflected
// colour differs even for the same scene. Then a baseline pair is given: the same scene
// rendered by Mitsuba 3 in scalar_rgb (B1, B2) and in scalar_spectral (C1, C2). What of their
// difference is not noise, relMSE(B̄, C̄) - floor(B, C), is what the colour models explain;
// it is added to the floor, and the ratio without it is reported as ratio_raw.
#pragma once
#include <array>
#include <string>

#include "ir/image.hpp"

namespace render {

struct Comparison {
  int width = 0, height = 0;
  double error = 0, floor = 0, ratio = 0;
  double baseline = 0, ratio_raw = 0;  // the colour models' share (0 without a baseline)
  double lum_baseline = 1;             // the baseline's luminance ratio, spectral / RGB
  double lum_source = 0, lum_target = 0, lum_ratio = 0;
  // The seed-to-seed spread of each side's mean luminance, |a - b| / (a + b): how far the
  // luminance ratio can move by noise alone.
  double lum_noise_source = 0, lum_noise_target = 0;
  std::array<double, 3> mean_source{}, mean_target{};
  long nonfinite = 0;  // NaN or infinite values, counted and taken as 0
};

// An image's colour as linear RGB (Y replicated, alpha dropped), non-finite values zeroed
// and counted.
scenec::Image as_rgb(const scenec::Image& im, long& nonfinite);
scenec::Image mirrored_x(const scenec::Image& im);

// `baseline`: null, or B1, B2, C1, C2 as above.
bool compare(const scenec::Image& s1, const scenec::Image& s2, const scenec::Image& t1, const scenec::Image& t2,
             const scenec::Image* const* baseline, Comparison& out, std::string& err);

// Source | target | difference, side by side, in sRGB: both exposed alike (the source's
// mean to 0.18), the difference red where the target is brighter, blue where darker, at 4x;
// pixels repeated so that the shorter side is about 192.
scenec::Image side_by_side(const scenec::Image& s, const scenec::Image& t);
scenec::Image average(const scenec::Image& a, const scenec::Image& b);

}  // namespace render
