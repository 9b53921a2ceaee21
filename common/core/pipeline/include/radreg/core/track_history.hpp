#pragma once
// A target's recent positions, for the time bias's column (docs/design.md §4.8).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

namespace radreg::core {

// A target's recent positions from the plots of one site (its knot site, or the first site
// that saw it without alignment): its velocity, the time bias's column (docs/design.md §4.8).
// One site's only, so that no bias difference between sites reads as motion. Points at least
// kMinSpacingNs apart, up to kPoints: a span of 12 s or more keeps the velocity's noise a few
// per cent of an aircraft's speed. A co-observation takes the velocity of the points older than
// its own plots: one made of its own plots would be correlated with their noise, which biases
// the time bias (measured: +4 sd against ADS-B at 1 s).
struct TrackHistory {
  static constexpr int kPoints = 6;
  static constexpr std::int64_t kMinSpacingNs = 2'500'000'000;
  static constexpr std::int64_t kMaxSpanNs = 60'000'000'000;
  struct Point {
    std::int64_t stamp_ns = 0;
    Eigen::Vector3d position_ecef = Eigen::Vector3d::Zero();
  };
  int slot = -1;  // -1: none yet
  int count = 0;
  std::array<Point, kPoints> points{};  // oldest first

  // Adds a plot of `plot_slot` (a plot of another site restarts the history once it is stale).
  void add(int plot_slot, std::int64_t stamp_ns, const Eigen::Vector3d& position_ecef);
  // Over the points stamped before `before_ns`: the newest minus the oldest over their time;
  // none with fewer than two.
  std::optional<Eigen::Vector3d> velocity(std::int64_t before_ns) const;
};

}  // namespace radreg::core
