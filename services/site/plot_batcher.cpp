#include "plot_batcher.hpp"

#include <utility>

namespace radreg::site {

PlotBatcher::PlotBatcher(const BatchSettings& settings) : settings_(settings) {
  open_.reserve(static_cast<std::size_t>(settings_.max_plots));
}

bool PlotBatcher::follows(const core::Plot& plot) const {
  const core::Plot& last = open_.back();
  return plot.site_id == last.site_id && plot.incarnation == last.incarnation &&
         plot.sequence == last.sequence + 1;
}

void PlotBatcher::add(const core::Plot& plot, Clock::time_point now,
                      std::vector<std::vector<core::Plot>>& ready) {
  if (!open_.empty() && !follows(plot)) ready.push_back(take());
  if (open_.empty()) opened_ = now;
  open_.push_back(plot);
  if (open_.size() >= static_cast<std::size_t>(settings_.max_plots)) ready.push_back(take());
}

std::optional<PlotBatcher::Clock::time_point> PlotBatcher::deadline() const {
  if (open_.empty()) return std::nullopt;
  return opened_ + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double, std::milli>(settings_.max_delay_ms));
}

std::vector<core::Plot> PlotBatcher::take() {
  std::vector<core::Plot> batch;
  batch.reserve(static_cast<std::size_t>(settings_.max_plots));
  batch.swap(open_);
  return batch;
}

int history_batches(int history_depth_plots, const BatchSettings& settings) {
  return (history_depth_plots + settings.max_plots - 1) / settings.max_plots;
}

}  // namespace radreg::site
