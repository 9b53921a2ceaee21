#include "radreg/core/track_history.hpp"

#include <algorithm>

namespace radreg::core {

void TrackHistory::add(int plot_slot, std::int64_t stamp_ns, const Eigen::Vector3d& position_ecef) {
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
  points[static_cast<std::size_t>(count++)] = {stamp_ns, position_ecef};
  while (count > 1 && stamp_ns - points[0].stamp_ns > kMaxSpanNs) drop_oldest();
}

std::optional<Eigen::Vector3d> TrackHistory::velocity(std::int64_t before_ns) const {
  int newest = count - 1;
  while (newest >= 0 && points[static_cast<std::size_t>(newest)].stamp_ns >= before_ns) --newest;
  if (newest < 1) return std::nullopt;
  const Point& a = points[0];
  const Point& b = points[static_cast<std::size_t>(newest)];
  return (b.position_ecef - a.position_ecef) /
         (static_cast<double>(b.stamp_ns - a.stamp_ns) * 1e-9);
}

}  // namespace radreg::core
