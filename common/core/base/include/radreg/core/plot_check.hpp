#pragma once
// Why a plot never reaches a filter. Every rejection is counted by one of these reasons.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "radreg/core/types.hpp"

namespace radreg::core {

enum class RejectReason : std::size_t {
  not_finite,              // NaN or infinite range or angle, or a stamp beyond kMaxStampNs
  range_not_positive,      // range_m <= 0
  azimuth_out_of_range,    // outside [-2 pi, 2 pi]
  elevation_out_of_range,  // outside [-pi/2, pi/2]
  unknown_site,            // no SiteDescriptor registered for site_id
  duplicate_sequence,      // sequence equal to the site's last accepted one
  stale_sequence,          // sequence below the site's last accepted one
  time_jump,               // stamp further than max_time_jump from the newest stamp seen
  late,                    // its epoch was already closed (later than the allowed lateness)
  stale_incarnation,       // of an incarnation of its site that a newer one replaced
  position_out_of_range,   // adsb: latitude or longitude outside the globe, height beyond
                           // [-1 km, 100 km], or a negative horizontal sd
  altitude_out_of_range,   // 2d: a pressure altitude beyond [-1 km, 30 km], a height the
                           // plot's slant range cannot reach from its site, or one more than
                           // 60 degrees above it (kMax2dElevationRad, the cone of silence)
  count_
};

// Stamps within +-4e18 ns (+-126 years) of the UTC epoch: every sum and difference the engine
// forms of two such stamps and its durations (at most an hour each) fits in int64. A stamp
// beyond is no time at all, as a NaN is no range.
inline constexpr std::int64_t kMaxStampNs = 4'000'000'000'000'000'000;

inline constexpr std::size_t kRejectReasonCount = static_cast<std::size_t>(RejectReason::count_);
std::string_view to_string(RejectReason reason);

// The checks that need nothing but the plot and what its site measures.
std::optional<RejectReason> check_plot_values(const Plot& plot, SiteKind kind = SiteKind::radar_3d);

using RejectCounts = std::array<std::uint64_t, kRejectReasonCount>;

}  // namespace radreg::core
