#pragma once
// The CSV files radreg writes and reads, each defined once here:
//  - plots.csv: run, site, target, k, stamp_ns, range_m, azimuth_rad, elevation_rad (the noisy
//    measurements of a Monte Carlo; radreg-site replays them);
//  - estimates.csv: run, k, estimate, site, component, value, sd.
// Numbers are written with 17 significant digits, so a replay reads back the same doubles.

#include <map>
#include <string>
#include <string_view>
#include <vector>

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

// "range_m", "azimuth_rad", "elevation_rad", "range_gain", "time_s" for c = 0 ... 4 (beta's
// order within a site).
std::string_view component_name(int c);

// Appends one plots.csv row (with its newline).
void append_plot_row(std::string& out, int run, int k, const core::Plot& plot);
// Appends the estimates.csv rows of one estimate: 3 per site.
void append_estimate_rows(std::string& out, int run, int k, std::string_view estimate,
                          const std::vector<core::SiteId>& sites, const core::Estimate& e);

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
