// pbrt-v3's spectrum fbm, windy and wrinkled textures are gray: the float pattern in every
// channel (textures/fbm.h, windy.h, wrinkled.h). pbrt-v4 and LuxRender have these patterns
// as float textures only ("spectrum texture type unknown"; LuxRender: "Static loading of
// color texture failed"). Each becomes a float texture of the pattern, printed just before
// it, and the spectrum texture a function of it that is the same gray (exact).
#pragma once
#include "ir/scene.hpp"

namespace scenec {

enum class GrayAs : uint8_t {
  Scale,  // pbrt-v4: a scale of white by the pattern
  Mix,    // LuxRender (whose scale multiplies textures of one kind): a mix of black and white by it
};

void split_gray_spectrum_textures(Scene& s, GrayAs as);

}  // namespace scenec
