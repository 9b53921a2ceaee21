// radreg-test-publisher: publishes every site's plots of one Monte Carlo run of a scenario, as
// radreg-site would, with bad plots mixed in (NaN, inf, negative range, angles out of range,
// an unknown site, duplicate and stale sequences, a jump in time). Writes what it sent, reason
// by reason, as JSON, for the test to compare with the registrar's status.
// With --forge-bias N it plays a stranger instead: N made-up estimates on radreg/bias.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "dds/convert.hpp"
#include "dds/dds_config.hpp"
#include "dds/participant.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/core/plot_check.hpp"
#include "radreg/sim/plot_generator.hpp"
#include "radreg/sim/scenario_file.hpp"

namespace {

// What a forger would publish: a large range bias for every site of the scenario.
int forge_bias(radreg::dds::Participant& participant, const radreg::sim::Scenario& sc, int n) {
  namespace rdds = radreg::dds;
  auto* bias = participant.writer(participant.bias_topic(), rdds::bias_writer_qos());
  radreg::BiasEstimate b;
  b.registrar_id("forger");
  b.estimator("forged");
  std::vector<radreg::SiteBias> sites;
  for (const auto& s : sc.sites) {
    radreg::SiteBias sb;
    sb.site_id(s.descriptor.site_id);
    sb.range_m(5000.0);
    sites.push_back(sb);
  }
  b.sites(sites);
  for (int i = 1; i <= n; ++i) {
    b.epoch_index(static_cast<std::uint32_t>(i));
    b.publication(static_cast<std::uint64_t>(i));
    if (!bias->write(&b)) throw std::runtime_error("write failed");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  fmt::print("forged {} estimates on radreg/bias\n", n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  namespace core = radreg::core;
  namespace rdds = radreg::dds;
  CLI::App cli{"radreg-test-publisher: a run's plots with bad plots mixed in (for tests)"};
  int domain = 0, run = 0, every = 50;
  std::string scenario_file, out_file;
  cli.add_option("--domain", domain)->required();
  cli.add_option("--scenario", scenario_file)->required()->check(CLI::ExistingFile);
  cli.add_option("--run", run);
  cli.add_option("--every", every, "one batch of bad plots after every N good ones");
  std::string config_file;
  int forge = 0;
  cli.add_option("--out", out_file, "JSON file of what was sent");
  cli.add_option("--config", config_file, "YAML with a dds: section (e.g. dds.security)")
      ->check(CLI::ExistingFile);
  cli.add_option("--forge-bias", forge, "publish this many made-up estimates on radreg/bias");
  CLI11_PARSE(cli, argc, argv);

  const radreg::sim::Scenario sc = radreg::sim::load_scenario(scenario_file);
  rdds::DdsSettings settings = rdds::parse_dds_settings(
      config_file.empty() ? radreg::config::YamlField::from_string("{}", "<defaults>")
                          : radreg::config::YamlField::load_file(config_file));
  settings.domain = domain;
  rdds::Participant participant(settings, "radreg-test-publisher");
  if (forge > 0) return forge_bias(participant, sc, forge);
  if (out_file.empty()) throw std::runtime_error("--out is required unless --forge-bias");
  auto* sites = participant.writer(participant.sites_topic(), rdds::sites_writer_qos());
  auto* plots = participant.writer(participant.plots_topic(), rdds::plots_writer_qos(100000));
  for (const auto& s : sc.sites) {
    radreg::SiteDescriptor d = rdds::to_wire(s.descriptor);
    sites->write(&d);
  }
  std::vector<radreg::sim::PlotGenerator> gens;
  for (std::size_t i = 0; i < sc.sites.size(); ++i)
    gens.emplace_back(sc, sc.seed, run, static_cast<int>(i));

  std::map<std::string, std::uint64_t> sent;
  std::uint64_t good = 0;
  auto write = [&](const core::Plot& p) {
    radreg::Plot w = rdds::to_wire(p);
    if (!plots->write(&w)) throw std::runtime_error("write failed");
  };
  auto bad = [&](core::Plot p, core::RejectReason r) {
    write(p);
    ++sent[std::string(core::to_string(r))];
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= sc.steps; ++k) {
    for (auto& g : gens) {
      for (const core::Plot& p : g.step(k)) {
        write(p);
        ++good;
        if (good % static_cast<std::uint64_t>(every) != 0) continue;
        core::Plot b = p;
        b.range_m = nan;
        bad(b, core::RejectReason::not_finite);
        b = p;
        b.azimuth_rad = inf;
        bad(b, core::RejectReason::not_finite);
        b = p;
        b.range_m = -10.0;
        bad(b, core::RejectReason::range_not_positive);
        b = p;
        b.azimuth_rad = 7.0;
        bad(b, core::RejectReason::azimuth_out_of_range);
        b = p;
        b.elevation_rad = -1.7;
        bad(b, core::RejectReason::elevation_out_of_range);
        b = p;
        b.site_id = "Z";
        bad(b, core::RejectReason::unknown_site);
        bad(p, core::RejectReason::duplicate_sequence);
        if (p.sequence > 1) {
          b = p;
          b.sequence = p.sequence - 1;
          bad(b, core::RejectReason::stale_sequence);
        }
        b = p;
        b.stamp_ns += 7200LL * 1'000'000'000;
        b.sequence = p.sequence + 1'000'000;
        bad(b, core::RejectReason::time_jump);
      }
    }
  }
  std::uint64_t bad_total = 0;
  for (const auto& [r, n] : sent) bad_total += n;
  nlohmann::json j = {{"good", good}, {"bad", bad_total}, {"rejected", sent}};
  std::ofstream(out_file) << j.dump() << "\n";
  // Deliver before leaving: wait for the registrar and its acknowledgements.
  rdds::wait_for_reader(plots, 30.0, nullptr);
  rdds::wait_for_reader(sites, 30.0, nullptr);
  plots->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(30, 0));
  sites->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(30, 0));
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "radreg-test-publisher: {}\n", e.what());
  return 1;
}
