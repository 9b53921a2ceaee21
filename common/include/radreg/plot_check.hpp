#pragma once
// Why a plot never reaches a filter. Every rejection is counted by one of these reasons.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "radreg/types.hpp"

namespace radreg::core {

enum class RejectReason : std::size_t {
  not_finite,              // NaN or infinite range, angle or stamp
  range_not_positive,      // range_m <= 0
  azimuth_out_of_range,    // outside [-2 pi, 2 pi]
  elevation_out_of_range,  // outside [-pi/2, pi/2]
  unknown_site,            // no SiteDescriptor registered for site_id
  duplicate_sequence,      // sequence equal to the site's last accepted one
  stale_sequence,          // sequence below the site's last accepted one
  time_jump,               // stamp further than max_time_jump from the newest stamp seen
  late,                    // its epoch was already closed (later than the allowed lateness)
  count_
};

inline constexpr std::size_t kRejectReasonCount = static_cast<std::size_t>(RejectReason::count_);
std::string_view to_string(RejectReason reason);

// The checks that need nothing but the plot itself.
std::optional<RejectReason> check_plot_values(const Plot& plot);

using RejectCounts = std::array<std::uint64_t, kRejectReasonCount>;

}  // namespace radreg::core
