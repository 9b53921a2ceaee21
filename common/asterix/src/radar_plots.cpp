#include "radreg/asterix/radar_plots.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "radreg/core/adsb_accuracy.hpp"

namespace radreg::asterix {
namespace {

constexpr std::int64_t kDayNs = 86'400'000'000'000;
constexpr std::array<std::string_view, kIgnoredCount> kIgnoredNames = {
    "other_source",       "no_detection",        "test_or_simulated",  "no_address", "no_time",
    "no_position",        "no_height",           "height_unreachable", "psr_only",   "no_altitude",
    "altitude_not_valid", "no_geometric_height", "accuracy_unknown"};

}  // namespace

std::string_view to_string(EarthModel m) {
  return m == EarthModel::four_thirds ? "four_thirds" : "spherical";
}

std::optional<EarthModel> parse_earth_model(std::string_view name) {
  if (name == "four_thirds") return EarthModel::four_thirds;
  if (name == "spherical") return EarthModel::spherical;
  return std::nullopt;
}

double earth_radius_m(EarthModel m) {
  return m == EarthModel::four_thirds ? 6'371'000.0 * 4.0 / 3.0 : 6'371'000.0;
}

double height_from_elevation(double range_m, double elevation_rad, double site_height_m,
                             EarthModel m) {
  const double re = earth_radius_m(m);
  return site_height_m +
         std::sqrt(range_m * range_m + re * re + 2.0 * range_m * re * std::sin(elevation_rad)) - re;
}

std::optional<double> elevation_from_height(double range_m, double height_m, double site_height_m,
                                            EarthModel m) {
  if (!(range_m > 0.0)) return std::nullopt;
  const double re = earth_radius_m(m);
  const double d = re + height_m - site_height_m;
  const double s = (d * d - range_m * range_m - re * re) / (2.0 * range_m * re);
  if (!(s >= -1.0 && s <= 1.0)) return std::nullopt;
  return std::asin(s);
}

core::SiteBias quantisation_sd(double reference_range_m) {
  const double k = 1.0 / std::sqrt(12.0);
  return {kRangeLsbM * k, kAzimuthLsbRad * k, kHeightLsbM * k / reference_range_m};
}

std::string_view to_string(Ignored reason) {
  return kIgnoredNames[static_cast<std::size_t>(reason)];
}

std::int64_t utc_day_ns(std::int64_t stamp_ns) {
  std::int64_t q = stamp_ns / kDayNs;
  if (stamp_ns % kDayNs < 0) --q;
  return q * kDayNs;
}

std::variant<core::Plot, Ignored> PlotReader::plot_of(const Cat048Report& r) {
  if (r.sac != source_.sac || r.sic != source_.sic) return Ignored::other_source;
  if (r.detection_type == 0) return Ignored::no_detection;
  if (r.test || r.simulated) return Ignored::test_or_simulated;
  if (!r.aircraft_address) return Ignored::no_address;
  if (!r.time_of_day_s) return Ignored::no_time;
  if (!r.range_m || !r.azimuth_rad) return Ignored::no_position;
  std::optional<double> elevation;
  if (source_.kind == core::SiteKind::radar_2d) {
    if (!r.pressure_altitude_m)
      return r.detection_type == 1 ? Ignored::psr_only : Ignored::no_altitude;
    if (r.altitude_not_validated || r.altitude_garbled) return Ignored::altitude_not_valid;
    elevation = 0.0;  // a 2d radar measures none: the engine derives it from the altitude
  } else {
    if (!r.height_m) return Ignored::no_height;
    elevation =
        elevation_from_height(*r.range_m, *r.height_m, source_.site_height_m, source_.earth_model);
    if (!elevation) return Ignored::height_unreachable;
  }
  core::Plot p;
  p.site_id = source_.site_id;
  p.target_id = *r.aircraft_address;
  p.stamp_ns = stamp_of(*r.time_of_day_s);
  p.range_m = *r.range_m;
  // CAT048 counts azimuth in [0, 2 pi); radreg's plots are in (-pi, pi] as the simulator's.
  p.azimuth_rad =
      *r.azimuth_rad > 3.141592653589793 ? *r.azimuth_rad - 6.283185307179586 : *r.azimuth_rad;
  p.elevation_rad = *elevation;
  if (source_.kind == core::SiteKind::radar_2d) p.pressure_altitude_m = *r.pressure_altitude_m;
  return p;
}

std::int64_t PlotReader::stamp_of(double tod) {
  if (last_time_of_day_s_) {
    if (tod < *last_time_of_day_s_ - 43'200.0) day_ns_ += kDayNs;
    if (tod > *last_time_of_day_s_ + 43'200.0) day_ns_ -= kDayNs;
  }
  last_time_of_day_s_ = tod;
  return day_ns_ + std::llround(tod * 1e9);
}

std::variant<core::Plot, Ignored> PlotReader::plot_of(const Cat021Report& r) {
  if (r.sac != source_.sac || r.sic != source_.sic) return Ignored::other_source;
  if (r.test || r.simulated) return Ignored::test_or_simulated;
  if (!r.aircraft_address) return Ignored::no_address;
  const std::optional<double> tod = r.position_time_s();
  if (!tod) return Ignored::no_time;
  if (!r.lat_deg || !r.lon_deg) return Ignored::no_position;
  if (!r.geometric_height_m) return Ignored::no_geometric_height;
  std::optional<double> sd;
  if (r.nacp) {
    sd = core::nacp_horizontal_sd_m(*r.nacp);
    if (!sd) return Ignored::accuracy_unknown;
  }
  // An edition 0.2x report's NUCp: 0 is unknown; otherwise the station's configured sd.
  if (r.nucp && *r.nucp == 0) return Ignored::accuracy_unknown;
  core::Plot p;
  p.site_id = source_.site_id;
  p.target_id = *r.aircraft_address;
  p.stamp_ns = stamp_of(*tod);
  p.lat_deg = *r.lat_deg;
  p.lon_deg = *r.lon_deg;
  p.height_m = *r.geometric_height_m;
  p.horizontal_sd_m = sd.value_or(0.0);  // 0: the station's configured sd
  return p;
}

namespace {

// A plot's target id as a 24-bit aircraft address; refused beyond it.
std::uint32_t address_of(const core::Plot& plot) {
  if (plot.target_id > 0xffffff)
    throw std::out_of_range("target " + std::to_string(plot.target_id) +
                            " has no 24-bit aircraft address");
  return static_cast<std::uint32_t>(plot.target_id);
}

double time_of_day_s(const core::Plot& plot) {
  return static_cast<double>(plot.stamp_ns - utc_day_ns(plot.stamp_ns)) * 1e-9;
}

}  // namespace

core::SiteDescriptor with_quantisation(core::SiteDescriptor d) {
  const core::SiteBias q = quantisation_sd(100'000.0);
  d.sigma_range_m = std::hypot(d.sigma_range_m, q.range_m);
  d.sigma_azimuth_rad = std::hypot(d.sigma_azimuth_rad, q.azimuth_rad);
  d.sigma_elevation_rad = std::hypot(d.sigma_elevation_rad, q.elevation_rad);
  return d;
}

Cat021Report adsb_report_of(const core::Plot& plot, const RadarSource& source,
                            std::optional<int> nacp) {
  Cat021Report r;
  r.aircraft_address = address_of(plot);
  r.sac = source.sac;
  r.sic = source.sic;
  r.time_of_applicability_s = time_of_day_s(plot);
  r.time_of_reception_s = r.time_of_applicability_s;
  r.lat_deg = plot.lat_deg;
  r.lon_deg = plot.lon_deg;
  r.geometric_height_m = plot.height_m;
  r.nacp = nacp;
  return r;
}

Cat048Report report_of(const core::Plot& plot, const RadarSource& source) {
  Cat048Report r;
  r.aircraft_address = address_of(plot);
  r.sac = source.sac;
  r.sic = source.sic;
  r.time_of_day_s = time_of_day_s(plot);
  // A plot of an aircraft by its Mode S address is a Mode S detection (TYP 4-7), not TYP 2's
  // single SSR (Mode A/C); an interrogated, addressed reply is a Roll-Call.
  r.detection_type = kTypeModeSRollCall;
  r.range_m = plot.range_m;
  r.azimuth_rad = plot.azimuth_rad;
  if (source.kind == core::SiteKind::radar_2d) {
    r.pressure_altitude_m = plot.pressure_altitude_m;
  } else {
    r.height_m = height_from_elevation(plot.range_m, plot.elevation_rad, source.site_height_m,
                                       source.earth_model);
  }
  return r;
}

}  // namespace radreg::asterix
