#include "passes/sun_position.hpp"

#include <cmath>
#include <numbers>

namespace scenec {

SunAngles sun_angles(const SunTime& t) {
  constexpr double kPi = std::numbers::pi, kRad = kPi / 180;
  constexpr double kEarthMeanRadius = 6371.01, kAstronomicalUnit = 149597890;  // km
  // Universal time in hours, and days since the J2000.0 epoch (integer arithmetic in the
  // Julian day, as the paper's code).
  const double ut = t.hour - t.timezone + (t.minute + t.second / 60) / 60;
  const long a1 = (t.month - 14) / 12;
  const long a2 = (1461 * (t.year + 4800 + a1)) / 4 + (367 * (t.month - 2 - 12 * a1)) / 12 -
                  (3 * ((t.year + 4900 + a1) / 100)) / 4 + t.day - 32075;
  const double n = double(a2) - 0.5 + ut / 24 - 2451545.0;
  // Ecliptic coordinates of the sun.
  const double omega = 2.1429 - 0.0010394594 * n;
  const double mean_longitude = 4.8950630 + 0.017202791698 * n;
  const double mean_anomaly = 6.2400600 + 0.0172019699 * n;
  const double lambda = mean_longitude + 0.03341607 * std::sin(mean_anomaly) + 0.00034894 * std::sin(2 * mean_anomaly) -
                        0.0001134 - 0.0000203 * std::sin(omega);
  const double epsilon = 0.4090928 - 6.2140e-9 * n + 0.0000396 * std::cos(omega);
  // Celestial coordinates.
  double ra = std::atan2(std::cos(epsilon) * std::sin(lambda), std::cos(lambda));
  if (ra < 0) ra += 2 * kPi;
  const double declination = std::asin(std::sin(epsilon) * std::sin(lambda));
  // Local coordinates.
  const double gmst = 6.6974243242 + 0.0657098283 * n + ut;
  const double hour_angle = (gmst * 15 + t.longitude) * kRad - ra;
  const double lat = t.latitude * kRad;
  double zenith = std::acos(std::cos(lat) * std::cos(hour_angle) * std::cos(declination) + std::sin(declination) * std::sin(lat));
  double azimuth = std::atan2(-std::sin(hour_angle), std::tan(declination) * std::cos(lat) - std::sin(lat) * std::cos(hour_angle));
  if (azimuth < 0) azimuth += 2 * kPi;
  zenith += kEarthMeanRadius / kAstronomicalUnit * std::sin(zenith);  // parallax
  return {zenith, azimuth};
}

Eigen::Vector3d sun_direction_local(const SunAngles& a, bool mitsuba3) {
  const double st = std::sin(a.zenith), ct = std::cos(a.zenith);
  if (!mitsuba3) return {std::sin(a.azimuth) * st, ct, -std::cos(a.azimuth) * st};
  const double phi = a.azimuth - std::numbers::pi;
  return {std::cos(phi) * st, std::sin(phi) * st, ct};
}

}  // namespace scenec
