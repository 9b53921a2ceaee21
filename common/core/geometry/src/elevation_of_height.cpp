#include "radreg/core/elevation_of_height.hpp"

#include <Eigen/Core>
#include <GeographicLib/Constants.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace radreg::core {
namespace {

// WGS-84, as geodesy.cpp's GeographicLib::Geocentric::WGS84() has it.
const double kSemiMajor = GeographicLib::Constants::WGS84_a();
const double kEccentricity2 =
    GeographicLib::Constants::WGS84_f() * (2.0 - GeographicLib::Constants::WGS84_f());

// The point at (range, azimuth, elevation) from the site: its height above the ellipsoid and
// the gradient of that height in (range, elevation), from one geodetic conversion (the up
// direction of the point's own ellipsoid normal on d enu / d range, elevation and azimuth).
struct HeightAt {
  double height_m = 0.0;
  double per_range = 0.0;
  double per_elevation = 0.0;
  double per_azimuth = 0.0;
};

HeightAt height_at(const SiteFrame& frame, double range_m, double azimuth_rad,
                   double elevation_rad) {
  const double ce = std::cos(elevation_rad), se = std::sin(elevation_rad);
  const double sa = std::sin(azimuth_rad), ca = std::cos(azimuth_rad);
  // Eq. 3: east = r cos e sin a, north = r cos e cos a, up = r sin e.
  const Eigen::Vector3d d_range(ce * sa, ce * ca, se);
  const Eigen::Vector3d d_elevation(-range_m * se * sa, -range_m * se * ca, range_m * ce);
  const Eigen::Vector3d d_azimuth(range_m * ce * ca, -range_m * ce * sa, 0.0);
  const Eigen::Matrix3d& t = frame.rotation();
  const Geodetic at = ecef_to_geodetic(frame.origin_ecef() + t * (range_m * d_range));
  const double cl = std::cos(at.lat_rad);
  const Eigen::Vector3d up(cl * std::cos(at.lon_rad), cl * std::sin(at.lon_rad),
                           std::sin(at.lat_rad));
  return {at.height_m, up.dot(t * d_range), up.dot(t * d_elevation), up.dot(t * d_azimuth)};
}

// The Earth's radius of curvature at the site in the azimuth's direction (Euler's formula):
// the sphere that starts Newton closest to the ellipsoid.
double radius_towards(const Geodetic& site, double azimuth_rad) {
  const double sl = std::sin(site.lat_rad);
  const double w2 = 1.0 - kEccentricity2 * sl * sl;
  const double prime_vertical = kSemiMajor / std::sqrt(w2);
  const double meridian = kSemiMajor * (1.0 - kEccentricity2) / (w2 * std::sqrt(w2));
  const double ca = std::cos(azimuth_rad), sa = std::sin(azimuth_rad);
  return 1.0 / (ca * ca / meridian + sa * sa / prime_vertical);
}

}  // namespace

std::optional<double> elevation_of_height(const SiteFrame& frame, double range_m,
                                          double azimuth_rad, double height_m) {
  if (!(range_m > 0.0) || !std::isfinite(azimuth_rad) || !std::isfinite(height_m))
    return std::nullopt;
  // The sphere of the site's curvature gives the start: the law of cosines in the plane of the
  // site, the target and the sphere's centre.
  const double radius = radius_towards(frame.origin(), azimuth_rad);
  const double rs = radius + frame.origin().height_m;
  const double rt = radius + height_m;
  const double s = (rt * rt - rs * rs - range_m * range_m) / (2.0 * rs * range_m);
  if (s < -1.01 || s > 1.01) return std::nullopt;  // far out of reach, even on the ellipsoid
  double e = std::asin(std::clamp(s, -1.0, 1.0));
  constexpr double kHalfPi = std::numbers::pi / 2;
  // Newton on the exact height (a micrometre is 3e-12 rad at 400 km), inside [-pi/2, pi/2].
  for (int i = 0; i < 20; ++i) {
    const HeightAt h = height_at(frame, range_m, azimuth_rad, e);
    const double miss = h.height_m - height_m;
    if (std::abs(miss) < 1e-6) return e;
    if (!(std::abs(h.per_elevation) > 1e-9)) break;
    e = std::clamp(e - miss / h.per_elevation, -kHalfPi, kHalfPi);
  }
  return std::nullopt;
}

ElevationSensitivity elevation_sensitivity(const SiteFrame& frame, double range_m,
                                           double azimuth_rad, double elevation_rad) {
  // h(range, elevation) = height held fixed: d elevation = (d h - dh/drange d range) / dh/de.
  const HeightAt h = height_at(frame, range_m, azimuth_rad, elevation_rad);
  return {1.0 / h.per_elevation, -h.per_range / h.per_elevation, -h.per_azimuth / h.per_elevation};
}

}  // namespace radreg::core
