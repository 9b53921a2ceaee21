#pragma once
// Where a site's plots come from: one Monte Carlo run of a scenario, or a CSV replay of
// radreg-sim's plots.csv. Either way, plots come in groups of one stamp, in time order.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radreg/scenario.hpp"
#include "site_config.hpp"

namespace radreg::site {

class PlotSource {
 public:
  virtual ~PlotSource() = default;
  // The next group of plots sharing one stamp; nothing when the source is exhausted.
  virtual std::optional<std::vector<core::Plot>> next() = 0;
  virtual std::size_t size_hint() const = 0;
};

// Throws core::ConfigError for a bad scenario or CSV file (file, line, column, value).
std::unique_ptr<PlotSource> make_source(const SiteConfig& config, core::SiteDescriptor& descriptor);

// Reads the rows of one site and run of a plots.csv (exposed for tests).
std::vector<core::Plot> read_plots_csv(const std::string& path, const core::SiteId& site, int run);

}  // namespace radreg::site
