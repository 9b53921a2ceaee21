#pragma once
// Engine-wide value types. SI units and radians; the unit is part of every field name.

#include <cstdint>
#include <string>

namespace radreg::core {

using SiteId = std::string;
// Cooperative target identity, e.g. a Mode S address.
using TargetId = std::uint64_t;

// One radar detection of one target: the measured polar coordinates in the site's ENU frame.
// Azimuth is clockwise from north, elevation above the local tangent plane (docs/design.md §3).
struct Plot {
  SiteId site_id;
  TargetId target_id = 0;
  std::int64_t stamp_ns = 0;   // measurement time, ns since the UTC epoch
  std::uint64_t sequence = 0;  // per site and incarnation, strictly increasing
  double range_m = 0.0;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
  // The site process's incarnation (SiteDescriptor::incarnation); 0: not given.
  std::uint64_t incarnation = 0;
};

// A radar site as it announces itself: where it stands and how noisy it is.
struct SiteDescriptor {
  SiteId site_id;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;  // above the WGS-84 ellipsoid
  double sigma_range_m = 1.0;
  double sigma_azimuth_rad = 1e-3;
  double sigma_elevation_rad = 1e-3;
  // The radar's scan (rotation) period; 0: not declared. The fastest scanning site that sees
  // a target is the one the other sites' plots are aligned to (alignment.hpp).
  double scan_period_s = 0.0;
  // New at each start of the site's process (its start time in ns): a restarted site numbers
  // its plots from 1 again. 0: not given. Not part of the site's model.
  std::uint64_t incarnation = 0;
};

// The three systematic errors of one site: measured = true + bias + noise.
struct SiteBias {
  double range_m = 0.0;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
};

inline constexpr int kBiasPerSite = 3;
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kMetresPerNauticalMile = 1852.0;

}  // namespace radreg::core
