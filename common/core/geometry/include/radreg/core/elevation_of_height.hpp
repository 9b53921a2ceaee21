#pragma once
// A 2D radar's plot (slant range, azimuth) with the target's height from its own altitude
// report (atmosphere.hpp) fixes the target's position: the elevation at which the point at that
// slant range and azimuth has that WGS-84 height (docs/design.md §4.5). With it a 2D plot is a
// point of eq. 3 like a 3D radar's, its elevation derived, not measured.

#include <optional>

#include "radreg/core/geodesy.hpp"

namespace radreg::core {

// The elevation (rad) at which a target at `range_m` and `azimuth_rad` from the site of
// `frame` is at `height_m` above the ellipsoid; nothing when no elevation in [-pi/2, pi/2]
// reaches that height at that range (a range shorter than the height difference, a target
// below the horizon's reach). Exact to 1e-9 rad for ranges up to 500 km.
std::optional<double> elevation_of_height(const SiteFrame& frame, double range_m,
                                          double azimuth_rad, double height_m);

// d(elevation)/d(height) and d(elevation)/d(range) there: how a height error (an altimeter's
// offset, the flight level's quantisation) and a range error move the derived elevation.
struct ElevationSensitivity {
  double per_height = 0.0;  // rad/m
  double per_range = 0.0;   // rad/m
};
ElevationSensitivity elevation_sensitivity(const SiteFrame& frame, double range_m,
                                           double azimuth_rad, double elevation_rad);

}  // namespace radreg::core
