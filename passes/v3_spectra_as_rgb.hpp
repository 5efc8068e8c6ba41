// pbrt-v3 renders in RGB: every sampled spectrum it reads, reflectance or light, becomes at
// load time the linear sRGB colour of its CIE XYZ (RGBSpectrum::FromSampled; no white-point
// adaptation, so a flat spectrum of 1 is a pinkish (1.20, 0.95, 0.91)). A target that
// renders spectra as spectra (pbrt-v4, Mitsuba, LuxRender) would render another colour
// (pbrt-v4 takes that flat reflectance for white): the colour pbrt-v3 renders is written
// instead, which is what the source looks like. Each spectrum so written is noted.
#pragma once
#include "ir/diagnostics.hpp"
#include "ir/scene.hpp"

namespace scenec {

// Every sampled spectrum parameter (wavelength-value pairs, after spectrum files were
// inlined) of every plugin becomes an rgb parameter of the same name. Spectrum files not
// inlined and named spectra stay as they are.
void v3_spectra_as_rgb(Scene& s, DiagnosticEngine& d);

}  // namespace scenec
