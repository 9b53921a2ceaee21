#pragma once
// Where a site's plots come from: one Monte Carlo run of a scenario, or a CSV replay of
// radreg-sim's plots.csv. Either way, plots come in groups of one stamp, in time order.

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
  // The next group of plots sharing one stamp; nothing when the source is exhausted.
  virtual std::optional<std::vector<core::Plot>> next() = 0;
  virtual std::size_t size_hint() const = 0;
};

// The site's descriptor (from the config, else from the scenario) and its plot source.
// Throws config::ConfigError for a bad scenario or CSV file (file, line, column, value).
struct SiteInput {
  core::SiteDescriptor descriptor;
  std::unique_ptr<PlotSource> source;
};
SiteInput open_site_input(const SiteConfig& config);

}  // namespace radreg::site
