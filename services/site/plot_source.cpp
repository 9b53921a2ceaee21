#include "plot_source.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "radreg/yaml_reader.hpp"

namespace radreg::site {
namespace {

class ScenarioSource : public PlotSource {
 public:
  ScenarioSource(core::Scenario scenario, std::uint64_t seed, int run, int site_index)
      : scenario_(std::move(scenario)), generator_(scenario_, seed, run, site_index) {}
  std::optional<std::vector<core::Plot>> next() override {
    while (k_ < scenario_.steps) {
      auto plots = generator_.step(++k_);
      if (!plots.empty()) return plots;
    }
    return std::nullopt;
  }
  std::size_t size_hint() const override {
    return static_cast<std::size_t>(scenario_.steps) * scenario_.targets.size();
  }

 private:
  core::Scenario scenario_;
  core::PlotGenerator generator_;
  int k_ = 0;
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

[[noreturn]] void csv_fail(const std::string& path, std::size_t line, const std::string& column,
                           const std::string& value, const std::string& why) {
  throw core::ConfigError(path + ":" + std::to_string(line) + ": column " + column + ": value \"" +
                          value + "\" " + why);
}

}  // namespace

std::vector<core::Plot> read_plots_csv(const std::string& path, const core::SiteId& site, int run) {
  std::ifstream in(path);
  if (!in) throw core::ConfigError(path + ": cannot open file: " + std::strerror(errno));
  std::string line;
  std::getline(in, line);
  const std::string header = "run,site,target,k,stamp_ns,range_m,azimuth_rad,elevation_rad";
  if (line != header) {
    throw core::ConfigError(path + ":1: expected the header \"" + header + "\", got \"" + line +
                            "\"");
  }
  const char* names[] = {"run",      "site",    "target",      "k",
                         "stamp_ns", "range_m", "azimuth_rad", "elevation_rad"};
  std::vector<core::Plot> plots;
  std::size_t number = 1;
  std::uint64_t sequence = 0;
  std::int64_t last_stamp = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != 8) {
      throw core::ConfigError(path + ":" + std::to_string(number) + ": expected 8 columns, got " +
                              std::to_string(cells.size()));
    }
    auto integer = [&](int c) {
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(cells[c].c_str(), &end, 10);
      if (cells[c].empty() || *end != '\0' || errno == ERANGE) {
        csv_fail(path, number, names[c], cells[c], "is not an integer");
      }
      return v;
    };
    auto real = [&](int c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0')
        csv_fail(path, number, names[c], cells[c], "is not a number");
      return v;
    };
    if (integer(0) != run || cells[1] != site) continue;
    core::Plot p;
    p.site_id = site;
    p.target_id = static_cast<core::TargetId>(integer(2));
    p.stamp_ns = integer(4);
    if (!plots.empty() && p.stamp_ns < last_stamp) {
      csv_fail(path, number, "stamp_ns", cells[4],
               "is earlier than the previous row's of this site");
    }
    last_stamp = p.stamp_ns;
    p.sequence = ++sequence;
    // Values are passed on as they are: checking them is the registrar's job, and replaying
    // bad plots is how that is tested.
    p.range_m = real(5);
    p.azimuth_rad = real(6);
    p.elevation_rad = real(7);
    plots.push_back(std::move(p));
  }
  return plots;
}

std::unique_ptr<PlotSource> make_source(const SiteConfig& c, core::SiteDescriptor& descriptor) {
  std::optional<core::Scenario> scenario;
  if (!c.scenario.empty()) scenario = core::load_scenario(c.scenario);
  int site_index = -1;
  if (scenario) {
    site_index = scenario->site_index(c.id);
    if (site_index < 0) {
      throw core::ConfigError(c.scenario + ": has no site \"" + c.id + "\" (the site's id)");
    }
    descriptor = scenario->sites[static_cast<std::size_t>(site_index)].descriptor;
  }
  if (c.descriptor) descriptor = *c.descriptor;
  if (c.source == SiteConfig::Source::scenario) {
    const std::uint64_t seed = c.seed.value_or(scenario->seed);
    return std::make_unique<ScenarioSource>(std::move(*scenario), seed, c.run, site_index);
  }
  auto plots = read_plots_csv(c.csv, c.id, c.run);
  if (plots.empty()) {
    throw core::ConfigError(c.csv + ": no rows for site \"" + c.id + "\" and run " +
                            std::to_string(c.run));
  }
  return std::make_unique<ReplaySource>(std::move(plots));
}

}  // namespace radreg::site
