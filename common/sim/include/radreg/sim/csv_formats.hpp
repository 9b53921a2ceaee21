#pragma once
// The CSV files radreg writes and reads, each defined once here:
//  - plots.csv: run, site, target, k, stamp_ns, range_m, azimuth_rad, elevation_rad (the noisy
//    measurements of a Monte Carlo; radreg-site replays them);
//  - estimates.csv: run, k, estimate, site, component, value, sd;
//  - changes.csv: the bias changes detected (kChangesCsvHeader).
// Numbers are written with 17 significant digits, so a replay reads back the same doubles.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "radreg/core/epoch_estimate.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/types.hpp"

namespace radreg::sim {

// What radreg writes: a 3d radar's polar measurement, a 2d radar's slant range, azimuth and
// the target's altitude report (pressure_altitude_m, the flight level x 100 ft in metres) and an
// ADS-B report's position (lat_deg, lon_deg, height_m above the WGS-84 ellipsoid,
// horizontal_sd_m per axis, 0: the site's); the columns a plot's site kind does not use are 0.
// Older files are read too: the first twelve columns (kPlotsCsvAdsbHeader, what radreg wrote
// before 2d radars) or the first eight (kPlotsCsvRadarHeader, before ADS-B).
inline constexpr std::string_view kPlotsCsvHeader =
    "run,site,target,k,stamp_ns,range_m,azimuth_rad,elevation_rad,lat_deg,lon_deg,height_m,"
    "horizontal_sd_m,pressure_altitude_m";
inline constexpr std::string_view kPlotsCsvAdsbHeader =
    "run,site,target,k,stamp_ns,range_m,azimuth_rad,elevation_rad,lat_deg,lon_deg,height_m,"
    "horizontal_sd_m";
inline constexpr std::string_view kPlotsCsvRadarHeader =
    "run,site,target,k,stamp_ns,range_m,azimuth_rad,elevation_rad";
inline constexpr std::string_view kEstimatesCsvHeader = "run,k,estimate,site,component,value,sd";
// One row per site of each change detected: the epoch it was detected in (and its end), the
// first epoch at the new bias (and its start), the parameters that moved ("range_m+azimuth_rad",
// "none" when no single one is beyond 3 sd), the GLR, and the step's estimate and sd per
// parameter (0 for what the site's model fixes).
inline constexpr std::string_view kChangesCsvHeader =
    "run,detected_epoch,detected_stamp_ns,onset_epoch,onset_stamp_ns,site,components,statistic,"
    "step_range_m,step_azimuth_rad,step_elevation_rad,step_range_gain,step_time_s,sd_range_m,"
    "sd_azimuth_rad,sd_elevation_rad,sd_range_gain,sd_time_s";

// "range_m", "azimuth_rad", "elevation_rad", "range_gain", "time_s" for c = 0 ... 4 (beta's
// order within a site).
std::string_view component_name(int c);

// Appends one plots.csv row (with its newline).
void append_plot_row(std::string& out, int run, int k, const core::Plot& plot);
// Appends the estimates.csv rows of one estimate: 3 per site.
void append_estimate_rows(std::string& out, int run, int k, std::string_view estimate,
                          const std::vector<core::SiteId>& sites, const core::Estimate& e);

// Appends the changes.csv rows of an epoch's detected bias changes (none: nothing).
void append_change_rows(std::string& out, int run, const core::EpochEstimate& epoch);
// "range_m+azimuth_rad" for a change's components; "none" for 0.
std::string components_text(std::uint8_t components);

// The rows of one site and run of a plots.csv, in file order, with sequence numbers 1, 2, ...
// LF and CRLF line endings are accepted, and a UTF-8 byte order mark. Throws
// config::ConfigError naming the file, the line, the column and the value.
std::vector<core::Plot> read_plots_csv(const std::string& path, const core::SiteId& site, int run);

// Every row of a plots.csv, by run, rows in any order: each run's plots sorted by stamp (ties
// in file order) with sequence numbers 1, 2, ... per site in that order. Same errors.
std::map<int, std::vector<core::Plot>> read_all_plots_csv(const std::string& path);

// The text with what a person cannot see made visible: "\r", "\t", "\xEF" ...
std::string visible(std::string_view text);

}  // namespace radreg::sim
