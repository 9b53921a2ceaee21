#include "radreg/core/plot_check.hpp"

#include <cmath>

#include "radreg/core/types.hpp"

namespace radreg::core {

std::string_view to_string(RejectReason reason) {
  switch (reason) {
    case RejectReason::not_finite:
      return "not_finite";
    case RejectReason::range_not_positive:
      return "range_not_positive";
    case RejectReason::azimuth_out_of_range:
      return "azimuth_out_of_range";
    case RejectReason::elevation_out_of_range:
      return "elevation_out_of_range";
    case RejectReason::unknown_site:
      return "unknown_site";
    case RejectReason::duplicate_sequence:
      return "duplicate_sequence";
    case RejectReason::stale_sequence:
      return "stale_sequence";
    case RejectReason::time_jump:
      return "time_jump";
    case RejectReason::late:
      return "late";
    case RejectReason::stale_incarnation:
      return "stale_incarnation";
    case RejectReason::position_out_of_range:
      return "position_out_of_range";
    case RejectReason::altitude_out_of_range:
      return "altitude_out_of_range";
    case RejectReason::count_:
      break;
  }
  return "unknown";
}

std::optional<RejectReason> check_plot_values(const Plot& plot, SiteKind kind) {
  if (kind == SiteKind::adsb) {
    if (!std::isfinite(plot.lat_deg) || !std::isfinite(plot.lon_deg) ||
        !std::isfinite(plot.height_m) || !std::isfinite(plot.horizontal_sd_m) ||
        plot.stamp_ns > kMaxStampNs || plot.stamp_ns < -kMaxStampNs)
      return RejectReason::not_finite;
    if (std::abs(plot.lat_deg) > 90.0 || std::abs(plot.lon_deg) > 360.0 ||
        plot.height_m < -1000.0 || plot.height_m > 100000.0 || plot.horizontal_sd_m < 0.0)
      return RejectReason::position_out_of_range;
    return std::nullopt;
  }
  // A 2d radar measures no elevation: its third coordinate is the target's altitude report.
  const double third = kind == SiteKind::radar_2d ? plot.pressure_altitude_m : plot.elevation_rad;
  if (!std::isfinite(plot.range_m) || !std::isfinite(plot.azimuth_rad) || !std::isfinite(third) ||
      plot.stamp_ns > kMaxStampNs || plot.stamp_ns < -kMaxStampNs) {
    return RejectReason::not_finite;
  }
  if (plot.range_m <= 0.0) return RejectReason::range_not_positive;
  if (std::abs(plot.azimuth_rad) > 2.0 * kPi) return RejectReason::azimuth_out_of_range;
  if (kind == SiteKind::radar_2d) {
    if (plot.pressure_altitude_m < -1000.0 || plot.pressure_altitude_m > 30000.0)
      return RejectReason::altitude_out_of_range;
    return std::nullopt;
  }
  if (std::abs(plot.elevation_rad) > 0.5 * kPi) return RejectReason::elevation_out_of_range;
  return std::nullopt;
}

}  // namespace radreg::core
