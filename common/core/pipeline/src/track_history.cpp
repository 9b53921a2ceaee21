#include "radreg/core/track_history.hpp"

#include <algorithm>

namespace radreg::core {

void TrackHistory::add(int plot_slot, std::int64_t stamp_ns, const Eigen::Vector3d& reading) {
  if (count > 0 && plot_slot != slot) {
    // Another site's plot: followed only once this site's track has gone stale.
    if (stamp_ns - points[static_cast<std::size_t>(count - 1)].stamp_ns <= kMaxSpanNs) return;
    count = 0;
  }
  slot = plot_slot;
  if (count > 0 && stamp_ns - points[static_cast<std::size_t>(count - 1)].stamp_ns < kMinSpacingNs)
    return;
  const auto drop_oldest = [this] {
    std::move(points.begin() + 1, points.begin() + count, points.begin());
    --count;
  };
  if (count == kPoints) drop_oldest();
  points[static_cast<std::size_t>(count++)] = {stamp_ns, reading};
  while (count > 1 && stamp_ns - points[0].stamp_ns > kMaxSpanNs) drop_oldest();
}

}  // namespace radreg::core
