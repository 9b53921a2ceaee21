#pragma once
// radreg-site's configuration file (see deploy/config/site-a.yaml for every key).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asterix_settings.hpp"
#include "dds/dds_settings.hpp"
#include "radreg/config/section_table.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/core/types.hpp"

namespace radreg::site {

// site.batch: plots per DDS sample on radreg/plot_batches. max_plots 1 publishes each plot as
// a Plot on radreg/plots, as before batches existed.
struct BatchSettings {
  // 4096 plots are 160 KiB in one sample, which Fast DDS sends in fragments and repairs
  // fragment by fragment; larger samples share no more of the cost per sample.
  static constexpr int kMaxPlots = 4096;
  int max_plots = 1;
  double max_delay_ms = 20.0;  // a batch leaves this long after its first plot at the latest
};

struct SiteConfig {
  dds::DdsSettings dds;
  core::SiteId id;
  enum class Source { scenario, csv, asterix } source = Source::scenario;
  std::string scenario;               // scenario file (source: scenario; or the descriptor for csv)
  int run = 0;                        // Monte Carlo run whose plots this site publishes
  std::optional<std::uint64_t> seed;  // default: the scenario's seed
  std::string csv;                    // plots.csv of radreg-sim --dump (source: csv)
  AsterixSettings asterix;            // source: asterix
  std::optional<core::SiteDescriptor> descriptor;  // overrides the scenario's
  double speed = 1.0;          // x real time; 0 = as fast as the transport allows
  int history_depth = 100000;  // in plots, also with batches (history_batches)
  BatchSettings batch;
  double linger_s = 30.0;  // after the source ends: wait this long for delivery
};

// The keys of the site: section (docs/service.md holds them as a table).
const std::vector<config::SectionKey<SiteConfig>>& site_section_keys();

// Throws config::ConfigError (file, key, line, value, what is allowed).
SiteConfig load_site_config(const std::string& path);
// The same from YAML already read.
SiteConfig parse_site_config(const config::YamlField& root);
// "max" or a positive number; throws std::invalid_argument.
double parse_speed(const std::string& text);

}  // namespace radreg::site
