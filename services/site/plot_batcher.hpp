#pragma once
// Groups a site's plots into batches for radreg/plot_batches: one DDS sample carries many plots,
// so the middleware's cost per sample is shared (radreg-bench e2e --batch). A batch closes when
// it holds max_plots, when max_delay has passed since its first plot, or before a plot that
// does not follow it (another incarnation, a gap in the sequence numbers), so every batch is
// "first sequence number + k" exactly. No DDS here.

#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

#include "radreg/core/types.hpp"
#include "site_config.hpp"

namespace radreg::site {

class PlotBatcher {
 public:
  using Clock = std::chrono::steady_clock;

  explicit PlotBatcher(const BatchSettings& settings);

  // Adds a plot. Batches it closed are moved to `ready`, in order: the open one when the plot
  // does not follow it, and the new one when it is full.
  void add(const core::Plot& plot, Clock::time_point now,
           std::vector<std::vector<core::Plot>>& ready);
  // When the open batch must leave at the latest; none while it is empty.
  std::optional<Clock::time_point> deadline() const;
  // The open batch, closed now (empty when there is none).
  std::vector<core::Plot> take();
  std::size_t open_plots() const { return open_.size(); }

 private:
  bool follows(const core::Plot& plot) const;

  BatchSettings settings_;
  std::vector<core::Plot> open_;
  Clock::time_point opened_;
};

// Plots kept by a batch writer's history of ceil(history_depth / max_plots) batches while they
// leave full; the site warns when part-full batches keep it from holding history_depth plots.
int history_batches(int history_depth_plots, const BatchSettings& settings);

}  // namespace radreg::site
