// LuxRender 1.6's distant light: its irradiance is L gain / (2 pi (1 - cos theta)), a cone of
// half-angle theta (degrees) read as a pdf; theta 0 is a cone of 1 - cos = 2^-16
// (MachineEpsilon::E(1), its smallest epsilon). Measured in luxconsole: 10,423 times pbrt's
// irradiance for the same L; 2^16 / 2 pi = 10,430. pbrt's distant L is the irradiance.
#pragma once
#include <cmath>
#include <numbers>

namespace scenec {

// 2 pi (1 - cos theta), in float as LuxRender computes it: LuxRender's L gain over this is
// pbrt's L.
inline double lux_distant_cone(double theta_degrees) {
  const double one_minus_cos =
      theta_degrees > 0 ? 1 - std::cos(float(theta_degrees * std::numbers::pi / 180)) : std::ldexp(1.0, -16);
  return 2 * std::numbers::pi * one_minus_cos;
}

}  // namespace scenec
