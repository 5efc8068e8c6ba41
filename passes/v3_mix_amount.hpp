// pbrt-v3's mix material reads "amount" as a spectrum texture (mixmat.cpp,
// GetSpectrumTexture); LuxRender's and pbrt-v4's amounts are float textures, which pbrt-v3
// does not find under that name ("Couldn't find spectrum texture named ...", and it mixes
// by 0.5). Such an amount becomes a spectrum texture of the same value in every channel: a
// mix of black and white by the float texture, which is exact.
#pragma once
#include "ir/scene.hpp"

namespace scenec {

// `m` is scene.materials[material]; its "amount", when it names a float texture, is pointed
// at the spectrum wrapper (made once per float texture, declared before the material).
void spectrum_mix_amount(Scene& scene, uint32_t material);

}  // namespace scenec
