#pragma once
// A target's recent positions, for the time bias's column (docs/design.md §4.8).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

namespace radreg::core {

// A target's recent plots from one site (its knot site, or the first site that saw it
// without alignment): its velocity, the time bias's column (docs/design.md §4.8). One site's
// only, so that no bias difference between sites reads as motion. Points at least
// kMinSpacingNs apart, up to kPoints: a span of 12 s or more keeps the velocity's noise a few
// per cent of an aircraft's speed. A co-observation takes the velocity of the points older than
// its own plots: one made of its own plots would be correlated with their noise, which biases
// the time bias (measured: +4 sd against ADS-B at 1 s). The points are kept as their site
// reported them and placed with one bias, the newest, when the velocity is taken: a polar bias
// does not cancel in a track (a range bias b scales the motion across the beam by (r + b) / r),
// and points placed with the estimates of different epochs read its changes as motion.
struct TrackHistory {
  static constexpr int kPoints = 6;
  static constexpr std::int64_t kMinSpacingNs = 2'500'000'000;
  static constexpr std::int64_t kMaxSpanNs = 60'000'000'000;
  struct Point {
    std::int64_t stamp_ns = 0;
    Eigen::Vector3d reading = Eigen::Vector3d::Zero();  // the plot's measurement, as reported
  };
  int slot = -1;  // -1: none yet
  int count = 0;
  std::array<Point, kPoints> points{};  // oldest first

  // Adds a plot of `plot_slot` (a plot of another site restarts the history once it is stale).
  void add(int plot_slot, std::int64_t stamp_ns, const Eigen::Vector3d& reading);
  // Over the points stamped before `before_ns`: the newest minus the oldest over their time,
  // each placed by position_of(reading) (ECEF); none with fewer than two.
  template <class PositionOf>
  std::optional<Eigen::Vector3d> velocity(std::int64_t before_ns,
                                          const PositionOf& position_of) const {
    int newest = count - 1;
    while (newest >= 0 && points[static_cast<std::size_t>(newest)].stamp_ns >= before_ns) --newest;
    if (newest < 1) return std::nullopt;
    const Point& a = points[0];
    const Point& b = points[static_cast<std::size_t>(newest)];
    return (position_of(b.reading) - position_of(a.reading)) /
           (static_cast<double>(b.stamp_ns - a.stamp_ns) * 1e-9);
  }
  // The same with readings that are positions already.
  std::optional<Eigen::Vector3d> velocity(std::int64_t before_ns) const {
    return velocity(before_ns, [](const Eigen::Vector3d& p) { return p; });
  }
};

}  // namespace radreg::core
