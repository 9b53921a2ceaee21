#pragma once
// A 2D radar's plot (slant range, azimuth) with the target's height from its own altitude
// report (atmosphere.hpp) fixes the target's position: the elevation at which the point at that
// slant range and azimuth has that WGS-84 height (docs/design.md §4.5). With it a 2D plot is a
// point of eq. 3 like a 3D radar's, its elevation derived, not measured.

#include <optional>

#include "radreg/core/geodesy.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

// A 2d radar's plot more than this far above the site's horizon (its cone of silence) is not
// used: a height error moves it sideways by tan(elevation) times itself, and near the zenith
// the derived elevation's sensitivity to height has no bound.
inline constexpr double kMax2dElevationRad = 60.0 * kDegToRad;

// The elevation (rad) at which a target at `range_m` and `azimuth_rad` from the site of
// `frame` is at `height_m` above the ellipsoid; nothing when no elevation in [-pi/2, pi/2]
// reaches that height at that range (a range shorter than the height difference, a target
// below the horizon's reach). Exact to 1e-9 rad for ranges up to 500 km.
std::optional<double> elevation_of_height(const SiteFrame& frame, double range_m,
                                          double azimuth_rad, double height_m);

// d(elevation)/d(height), d(elevation)/d(range) and d(elevation)/d(azimuth) there: how a
// height error (an altimeter's offset, the flight level's quantisation), a range error and an
// azimuth error move the derived elevation (the last is the ellipsoid's: 0 on a sphere).
struct ElevationSensitivity {
  double per_height = 0.0;   // rad/m
  double per_range = 0.0;    // rad/m
  double per_azimuth = 0.0;  // rad/rad
};
ElevationSensitivity elevation_sensitivity(const SiteFrame& frame, double range_m,
                                           double azimuth_rad, double elevation_rad);

}  // namespace radreg::core
