#include "radreg/core/elevation_of_height.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace radreg::core {
namespace {

constexpr double kSemiMajor = 6378137.0;

// Height above the ellipsoid of the point at (range, azimuth, elevation) from the site.
double height_at(const SiteFrame& frame, double range_m, double azimuth_rad, double elevation_rad) {
  const Eigen::Vector3d enu = polar_to_enu({range_m, azimuth_rad, elevation_rad});
  return ecef_to_geodetic(frame.enu_to_ecef(enu)).height_m;
}

// Its gradient in (range, elevation): the up direction of the target's own ellipsoid normal
// projected on the ray and on its elevation derivative.
Eigen::Vector2d height_gradient(const SiteFrame& frame, double range_m, double azimuth_rad,
                                double elevation_rad) {
  const Eigen::Vector3d enu = polar_to_enu({range_m, azimuth_rad, elevation_rad});
  const Geodetic at = ecef_to_geodetic(frame.enu_to_ecef(enu));
  const Eigen::Vector3d up = enu_to_ecef_rotation(at).col(2);
  const double ce = std::cos(elevation_rad), se = std::sin(elevation_rad);
  const double sa = std::sin(azimuth_rad), ca = std::cos(azimuth_rad);
  // d enu / d range and d enu / d elevation (eq. 3: east = r cos e sin a, north = r cos e cos a).
  const Eigen::Vector3d d_range(ce * sa, ce * ca, se);
  const Eigen::Vector3d d_elevation(-range_m * se * sa, -range_m * se * ca, range_m * ce);
  const Eigen::Matrix3d& t = frame.rotation();
  return {up.dot(t * d_range), up.dot(t * d_elevation)};
}

}  // namespace

std::optional<double> elevation_of_height(const SiteFrame& frame, double range_m,
                                          double azimuth_rad, double height_m) {
  if (!(range_m > 0.0) || !std::isfinite(azimuth_rad) || !std::isfinite(height_m))
    return std::nullopt;
  // A sphere of the ellipsoid's radius gives the start: the law of cosines in the plane of the
  // site, the target and the Earth's centre.
  const double rs = kSemiMajor + frame.origin().height_m;
  const double rt = kSemiMajor + height_m;
  double s = (rt * rt - rs * rs - range_m * range_m) / (2.0 * rs * range_m);
  s = std::clamp(s, -1.0, 1.0);
  double e = std::asin(s);
  constexpr double kHalfPi = std::numbers::pi / 2;
  // Newton on the exact height, kept inside [-pi/2, pi/2].
  for (int i = 0; i < 20; ++i) {
    const double miss = height_at(frame, range_m, azimuth_rad, e) - height_m;
    const double slope = height_gradient(frame, range_m, azimuth_rad, e)[1];
    if (!(std::abs(slope) > 1e-9)) break;
    const double step = miss / slope;
    e = std::clamp(e - step, -kHalfPi, kHalfPi);
    if (std::abs(step) < 1e-12) break;
  }
  if (std::abs(height_at(frame, range_m, azimuth_rad, e) - height_m) > 1e-3) return std::nullopt;
  return e;
}

ElevationSensitivity elevation_sensitivity(const SiteFrame& frame, double range_m,
                                           double azimuth_rad, double elevation_rad) {
  // h(range, elevation) = height held fixed: d elevation = (d h - dh/drange d range) / dh/de.
  const Eigen::Vector2d g = height_gradient(frame, range_m, azimuth_rad, elevation_rad);
  return {1.0 / g[1], -g[0] / g[1]};
}

}  // namespace radreg::core
