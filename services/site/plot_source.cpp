#include "plot_source.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "asterix_source.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/csv_formats.hpp"
#include "radreg/sim/plot_generator.hpp"
#include "radreg/sim/scenario_file.hpp"

namespace radreg::site {
namespace {

class ScenarioSource : public PlotSource {
 public:
  ScenarioSource(sim::Scenario scenario, std::uint64_t seed, int run, int site_index)
      : scenario_(std::move(scenario)), generator_(scenario_, seed, run, site_index) {}
  std::optional<std::vector<core::Plot>> next() override {
    // A step holds the site's scans in it; each plot goes out at its own stamp.
    while (at_ >= step_.size()) {
      if (k_ >= scenario_.steps) return std::nullopt;
      step_ = generator_.step(++k_);
      at_ = 0;
    }
    std::vector<core::Plot> group;
    const std::int64_t stamp = step_[at_].stamp_ns;
    while (at_ < step_.size() && step_[at_].stamp_ns == stamp) group.push_back(step_[at_++]);
    return group;
  }
  std::optional<std::int64_t> time_origin_ns() const override { return scenario_.start_stamp_ns; }
  std::size_t size_hint() const override {
    return static_cast<std::size_t>(scenario_.steps) * scenario_.targets.size();
  }

 private:
  sim::Scenario scenario_;
  sim::PlotGenerator generator_;
  int k_ = 0;
  std::vector<core::Plot> step_;
  std::size_t at_ = 0;
};

class ReplaySource : public PlotSource {
 public:
  explicit ReplaySource(std::vector<core::Plot> plots) : plots_(std::move(plots)) {}
  std::optional<std::vector<core::Plot>> next() override {
    if (at_ >= plots_.size()) return std::nullopt;
    std::vector<core::Plot> group;
    const std::int64_t stamp = plots_[at_].stamp_ns;
    while (at_ < plots_.size() && plots_[at_].stamp_ns == stamp) group.push_back(plots_[at_++]);
    return group;
  }
  std::size_t size_hint() const override { return plots_.size(); }

 private:
  std::vector<core::Plot> plots_;
  std::size_t at_ = 0;
};

}  // namespace

SiteInput open_site_input(const SiteConfig& c, const std::atomic<bool>* stop) {
  SiteInput input;
  std::optional<sim::Scenario> scenario;
  if (!c.scenario.empty()) scenario = sim::load_scenario(c.scenario);
  int site_index = -1;
  if (scenario) {
    site_index = scenario->site_index(c.id);
    if (site_index < 0) {
      throw config::ConfigError(c.scenario + ": has no site \"" + c.id + "\" (the site's id)");
    }
    input.descriptor = scenario->sites[static_cast<std::size_t>(site_index)].descriptor;
  }
  if (c.descriptor) input.descriptor = *c.descriptor;
  if (c.source == SiteConfig::Source::asterix) {
    // The format's resolution is noise the radar's own does not include.
    input.descriptor = asterix::with_quantisation(input.descriptor);
    input.asterix = std::make_shared<AsterixCounts>();
    input.source = open_asterix_source(c.asterix, input.descriptor, stop, input.asterix);
    return input;
  }
  if (c.source == SiteConfig::Source::scenario) {
    const std::uint64_t seed = c.seed.value_or(scenario->seed);
    input.source = std::make_unique<ScenarioSource>(std::move(*scenario), seed, c.run, site_index);
    return input;
  }
  auto plots = sim::read_plots_csv(c.csv, c.id, c.run);
  if (plots.empty()) {
    throw config::ConfigError(c.csv + ": no rows for site \"" + c.id + "\" and run " +
                              std::to_string(c.run));
  }
  input.source = std::make_unique<ReplaySource>(std::move(plots));
  return input;
}

}  // namespace radreg::site
