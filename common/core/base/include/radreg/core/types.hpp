#pragma once
// Engine-wide value types. SI units and radians; the unit is part of every field name.

#include <cstdint>
#include <string>
#include <string_view>

namespace radreg::core {

using SiteId = std::string;
// Cooperative target identity, e.g. a Mode S address.
using TargetId = std::uint64_t;

// What a site measures (docs/design.md §4.6).
enum class SiteKind : std::uint8_t {
  radar_3d,  // "3d": slant range, azimuth, elevation
  radar_2d,  // "2d": slant range and azimuth; the height from the target's own altitude report
  adsb,      // "adsb": an ADS-B ground station: the targets' own WGS-84 positions, unbiased
};

// One detection of one target. A radar's (3d) are the measured polar coordinates in the
// site's ENU frame: azimuth clockwise from north, elevation above the local tangent plane
// (docs/design.md §3). An ADS-B station's are the position the target reports.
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
  // adsb: the reported position (I021/130 or /131, and the geometric height I021/140 above the
  // WGS-84 ellipsoid) and the sd of each horizontal axis (from NACp, adsb_accuracy.hpp; 0: the
  // site's sigma_horizontal_m). Ignored for a radar.
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;
  double horizontal_sd_m = 0.0;
  // 2d: the target's own altitude report (I048/090 flight level x 100 ft, in metres of
  // pressure altitude); the engine turns it into a height with the site's atmosphere. Ignored
  // for the other kinds (a 3d radar measures elevation_rad; a 2d radar none).
  double pressure_altitude_m = 0.0;
};

// The parameters of one site's bias in beta's order (docs/design.md §4.8): a radar reports
// range (1 + range_gain) rho + range_m, azimuth theta + azimuth_rad, elevation eta +
// elevation_rad, and a report stamped t + time_s is of the target's position at t.
inline constexpr int kRangeParameter = 0;
inline constexpr int kAzimuthParameter = 1;
inline constexpr int kElevationParameter = 2;
inline constexpr int kRangeGainParameter = 3;
inline constexpr int kTimeParameter = 4;
inline constexpr int kBiasPerSite = 5;
// The field name of beta's parameter c within a site (0 ... 4), as the outputs and the wire
// name it: "range_m", "azimuth_rad", "elevation_rad", "range_gain", "time_s".
inline std::string_view bias_field_name(int c) {
  static constexpr std::string_view names[kBiasPerSite] = {"range_m", "azimuth_rad",
                                                           "elevation_rad", "range_gain", "time_s"};
  return names[c];
}
// The parameters that are polar coordinates' offsets, first in beta's order.
inline constexpr int kPolarParameters = 3;

// Which of a site's bias parameters the engine estimates: bit p for parameter p. The others
// are fixed at zero.
struct BiasModel {
  std::uint8_t estimated = 0b00111;  // range, azimuth, elevation
  bool estimates(int parameter) const { return ((estimated >> parameter) & 1u) != 0; }
  // Exactly the polar offsets (range, azimuth, elevation): the paper's model.
  bool polar_only() const { return estimated == 0b00111u; }
  friend bool operator==(const BiasModel&, const BiasModel&) = default;
};

// The day's atmosphere at a site: what turns a pressure altitude into a height
// (atmosphere.hpp, docs/design.md §4.6).
struct Atmosphere {
  double qnh_hpa = 1013.25;           // sea-level pressure of the day
  double temperature_offset_c = 0.0;  // dT: the day's temperature minus ISA's, at every height
  double geoid_undulation_m = 0.0;    // N: the geoid's height above the WGS-84 ellipsoid
  friend bool operator==(const Atmosphere&, const Atmosphere&) = default;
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
  SiteKind kind = SiteKind::radar_3d;
  BiasModel bias_model;  // must fit the kind (site_kind.hpp); the kind's default if not given
  // adsb: the sd of each horizontal axis when a report gives none, and of the height.
  double sigma_horizontal_m = 30.0;
  double sigma_vertical_m = 15.0;
  // 2d: the day's atmosphere where the site stands; the sd of an aircraft's altimeter offset
  // (one constant per aircraft, a nuisance of each target: docs/design.md §4.6); the altitude
  // reports' resolution (25 ft for Mode S, 100 ft for Mode C), uniform quantisation noise.
  Atmosphere atmosphere;
  double sigma_baro_m = 30.0;
  double altitude_resolution_m = 7.62;
};

// The systematic errors of one site, in the conventions above.
struct SiteBias {
  double range_m = 0.0;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
  double range_gain = 0.0;
  double time_s = 0.0;
};

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kMetresPerNauticalMile = 1852.0;

}  // namespace radreg::core
