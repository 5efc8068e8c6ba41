// Where Mitsuba's sun and sunsky emitters put the sun for a place and a time: the PSA
// algorithm of Blanco-Muriel et al., "Computing the solar vector", Solar Energy 70(5), 2001
// (the one both Mitsuba 0.6 and Mitsuba 3 use, with the same constants), and each
// version's local frame for the result.
#pragma once
#include <Eigen/Core>

namespace scenec {

struct SunTime {
  // Mitsuba's defaults: Tokyo, 2010-07-10 15:00 local time.
  double latitude = 35.6894, longitude = 139.6917, timezone = 9;  // degrees; hours east of UTC
  int year = 2010, month = 7, day = 10;
  double hour = 15, minute = 0, second = 0;  // local time (no daylight saving)
};

struct SunAngles {
  double zenith;   // radians from straight up (parallax-corrected)
  double azimuth;  // radians from north towards east, in [0, 2pi)
};

SunAngles sun_angles(const SunTime& t);

// The direction towards the sun in the emitter's own frame, before its to_world:
// Mitsuba 0.6: +y up, north -z, east +x (sunmodel.h toSphere);
// Mitsuba 3: +z up, the azimuth shifted by -pi: north -x, east -y (sunsky.h sph_to_dir).
Eigen::Vector3d sun_direction_local(const SunAngles& a, bool mitsuba3);

}  // namespace scenec
