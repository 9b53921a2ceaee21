#pragma once
// Where a site's plots come from: one Monte Carlo run of a scenario, or a CSV replay of
// radreg-sim's plots.csv. Either way, plots come in groups of one stamp, in the order the radar
// measured them.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "radreg/core/types.hpp"
#include "site_config.hpp"

namespace radreg::site {

class PlotSource {
 public:
  virtual ~PlotSource() = default;
  // The next group of plots sharing one stamp; nothing when the source is exhausted. A live
  // source returns an empty group when no plot came within its wake period.
  virtual std::optional<std::vector<core::Plot>> next() = 0;
  // Live sources: how long next() may wait for data before it returns an empty group, so that
  // the caller can send a batch whose delay has run out (default 100 ms).
  virtual void set_wake_period(std::chrono::milliseconds /*period*/) {}
  virtual std::size_t size_hint() const = 0;
  // The instant the source's stamps count from, when it has one (a scenario's start): sites
  // paced from it publish at their own scan times relative to each other. Else the first stamp.
  virtual std::optional<std::int64_t> time_origin_ns() const { return std::nullopt; }
  // Live input (a radar's UDP feed): published as it comes, not paced by its stamps.
  virtual bool live() const { return false; }
};

}  // namespace radreg::site
namespace radreg::asterix {
struct FeedCounts;
}  // namespace radreg::asterix
namespace radreg::site {
using AsterixCounts = asterix::FeedCounts;

// The site's descriptor (from the config, else from the scenario) and its plot source.
// Throws config::ConfigError for a bad scenario or CSV file (file, line, column, value).
// For ASTERIX input the descriptor's sds include the format's quantisation, and `asterix` counts
// what the input saw. `stop` ends a live source's wait for data.
struct SiteInput {
  core::SiteDescriptor descriptor;
  std::unique_ptr<PlotSource> source;
  std::shared_ptr<AsterixCounts> asterix;
};
SiteInput open_site_input(const SiteConfig& config, const std::atomic<bool>* stop = nullptr);

}  // namespace radreg::site
