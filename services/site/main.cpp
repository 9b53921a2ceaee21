// radreg-site: runs beside a radar. Announces its SiteDescriptor on radreg/sites and publishes
// its plots on radreg/plots, from a scenario run or a CSV replay, paced in (scaled) real time.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <optional>
#include <thread>

#include "dds/convert.hpp"
#include "dds/participant.hpp"
#include "plot_source.hpp"
#include "radreg/app.hpp"
#include "radreg/yaml_reader.hpp"
#include "site_config.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace app = radreg::app;
namespace core = radreg::core;
namespace rdds = radreg::dds;

// Sleeps until `when`, waking every 50 ms to notice a stop request. False if stopped.
bool sleep_until(Clock::time_point when) {
  while (Clock::now() < when) {
    if (app::stop_requested()) return false;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(when - Clock::now(), std::chrono::milliseconds(50)));
  }
  return !app::stop_requested();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "radreg-site: announces a radar site and publishes its plots on DDS "
      "(topics radreg/sites and radreg/plots)."};
  std::string config_file;
  std::optional<int> domain;
  std::string speed_text;
  std::optional<int> run;
  std::string log_level = "info";
  cli.add_option("--config", config_file, "site configuration YAML (see deploy/config/site-a.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cli.add_option("--domain", domain, "DDS domain id, overrides dds.domain")
      ->check(CLI::Range(0, 232));
  cli.add_option("--speed", speed_text, "times real time, or \"max\"; overrides site.speed");
  cli.add_option("--run", run, "Monte Carlo run to publish; overrides site.run")
      ->check(CLI::Range(0, 10000000));
  app::add_common_options(cli, log_level);
  if (auto done = app::parse_command_line(cli, argc, argv, log_level)) return *done;

  radreg::site::SiteConfig config;
  core::SiteDescriptor descriptor;
  std::unique_ptr<radreg::site::PlotSource> source;
  try {
    config = radreg::site::load_site_config(config_file);
    if (domain) config.dds.domain = *domain;
    if (run) config.run = *run;
    if (!speed_text.empty()) config.speed = radreg::site::parse_speed(speed_text);
    source = radreg::site::make_source(config, descriptor);
  } catch (const core::ConfigError& e) {
    spdlog::error("{}", e.what());
    return app::kConfigError;
  } catch (const std::invalid_argument& e) {
    spdlog::error("--speed: {}", e.what());
    return app::kUsageError;
  }

  try {
    rdds::Participant participant(config.dds, "radreg-site " + config.id);
    auto* sites = participant.writer(participant.sites_topic(), rdds::sites_writer_qos());
    auto* plots =
        participant.writer(participant.plots_topic(), rdds::plots_writer_qos(config.history_depth));
    radreg::SiteDescriptor wire_site = rdds::to_wire(descriptor);
    if (!sites->write(&wire_site)) throw rdds::DdsError("cannot write the SiteDescriptor");
    spdlog::info(
        "site {} on domain {}: {:.5f} deg, {:.5f} deg, {:.1f} m; publishing up to {} plots at {}",
        config.id, config.dds.domain, descriptor.lat_deg, descriptor.lon_deg, descriptor.height_m,
        source->size_hint(),
        config.speed > 0 ? fmt::format("{}x real time", config.speed) : "max speed");

    std::uint64_t written = 0, failed = 0;
    std::optional<std::int64_t> first_stamp;
    Clock::time_point start = Clock::now(), last_report = start;
    while (auto group = source->next()) {
      const std::int64_t stamp = group->front().stamp_ns;
      if (!first_stamp) first_stamp = stamp;
      if (config.speed > 0) {
        const auto offset = std::chrono::nanoseconds(
            static_cast<std::int64_t>(static_cast<double>(stamp - *first_stamp) / config.speed));
        if (!sleep_until(start + offset)) break;
      } else if (app::stop_requested()) {
        break;
      }
      for (const core::Plot& p : *group) {
        radreg::Plot wire = rdds::to_wire(p);
        if (plots->write(&wire)) {
          ++written;
        } else {
          ++failed;
        }
      }
      if (Clock::now() - last_report > std::chrono::seconds(5)) {
        last_report = Clock::now();
        spdlog::info("site {}: {} plots published", config.id, written);
      }
    }
    if (app::stop_requested()) {
      spdlog::info("site {}: stopped after {} plots", config.id, written);
      return app::kOk;
    }
    spdlog::info(
        "site {}: source ended, {} plots published ({} failed); waiting up to {} s for delivery",
        config.id, written, failed, config.linger_s);
    // Deliver what was written: wait for a registrar, then for its acknowledgements.
    if (!rdds::wait_for_reader(plots, config.linger_s, &app::stop_flag()) ||
        !rdds::wait_for_reader(sites, config.linger_s, &app::stop_flag())) {
      if (app::stop_requested()) return app::kOk;
      spdlog::error("site {}: no registrar subscribed within {} s; {} plots undelivered", config.id,
                    config.linger_s, written);
      return app::kRuntimeError;
    }
    const auto deadline = Clock::now() + std::chrono::duration<double>(config.linger_s);
    // The descriptor too: a registrar that joined late has no use for plots of an unknown site.
    for (auto* writer : {plots, sites}) {
      while (writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 200'000'000)) !=
             ReturnCode_t::RETCODE_OK) {
        if (app::stop_requested()) return app::kOk;
        if (Clock::now() > deadline) {
          spdlog::error("site {}: {} not acknowledged within {} s", config.id,
                        writer == plots ? "plots" : "SiteDescriptor", config.linger_s);
          return app::kRuntimeError;
        }
      }
    }
    spdlog::info("site {}: all {} plots delivered", config.id, written);
    return failed == 0 ? app::kOk : app::kRuntimeError;
  } catch (const rdds::DdsError& e) {
    spdlog::error("{}", e.what());
    return app::kRuntimeError;
  }
}
