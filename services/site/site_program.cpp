#include "site_program.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "asterix_source.hpp"
#include "dds/convert.hpp"
#include "radreg/sim/csv_formats.hpp"

namespace radreg::site {
namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

SiteProgram::SiteProgram(SiteConfig config)
    : config_(std::move(config)), input_(open_site_input(config_, &stop_flag())) {
  participant_ = std::make_unique<dds::Participant>(config_.dds, "radreg-site " + config_.id);
  sites_ = participant_->writer(participant_->sites_topic(), dds::sites_writer_qos());
  plots_ = participant_->writer(participant_->plots_topic(),
                                dds::plots_writer_qos(config_.history_depth));
}

template <typename TimePoint>
bool SiteProgram::sleep_until(TimePoint when) const {
  while (Clock::now() < when) {
    if (stop_requested()) return false;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(when - Clock::now(), std::chrono::milliseconds(50)));
  }
  return !stop_requested();
}

int SiteProgram::run() {
  core::SiteDescriptor& d = input_.descriptor;
  // This start's incarnation: its wall-clock time, larger than any before it on a sane clock.
  // A registrar that has this site's plots of an earlier start then knows that the sequence
  // numbers start again (and that plots of that start still in flight are stale).
  const auto incarnation =
      static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
  d.incarnation = incarnation;
  radreg::SiteDescriptor wire_site = dds::to_wire(d);
  if (!sites_->write(&wire_site)) throw dds::DdsError("cannot write the SiteDescriptor");
  spdlog::info(
      "site {} on domain {}: {:.5f} deg, {:.5f} deg, {:.1f} m; incarnation {}; publishing up to "
      "{} plots at {}",
      config_.id, config_.dds.domain, d.lat_deg, d.lon_deg, d.height_m, incarnation,
      input_.source->size_hint(),
      config_.speed > 0 ? fmt::format("{}x real time", config_.speed) : "max speed");

  std::uint64_t written = 0, failed = 0;
  // Paced from the source's time origin (a scenario's start), so that sites started together
  // publish at their own scan times and phases; a recording from its first stamp.
  std::optional<std::int64_t> first_stamp = input_.source->time_origin_ns();
  std::int64_t latest_stamp = std::numeric_limits<std::int64_t>::min();
  const Clock::time_point start = Clock::now();
  Clock::time_point last_report = start;
  while (auto group = input_.source->next()) {
    // A stamp jittered behind an earlier one goes out at once, never back in time.
    latest_stamp = std::max(latest_stamp, group->front().stamp_ns);
    const std::int64_t stamp = latest_stamp;
    if (!first_stamp) first_stamp = stamp;
    if (config_.speed > 0 && !input_.source->live()) {
      const auto offset = std::chrono::nanoseconds(
          static_cast<std::int64_t>(static_cast<double>(stamp - *first_stamp) / config_.speed));
      if (!sleep_until(start + offset)) break;
    } else if (stop_requested()) {
      break;
    }
    for (core::Plot& p : *group) {
      p.incarnation = incarnation;
      radreg::Plot wire = dds::to_wire(p);
      if (plots_->write(&wire)) {
        ++written;
      } else {
        ++failed;
      }
    }
    if (Clock::now() - last_report > std::chrono::seconds(5)) {
      last_report = Clock::now();
      spdlog::info("site {}: {} plots published", config_.id, written);
      log_asterix();
    }
  }
  log_asterix();
  if (stop_requested()) {
    spdlog::info("site {}: stopped after {} plots", config_.id, written);
    return app::kOk;
  }
  spdlog::info(
      "site {}: source ended, {} plots published ({} failed); waiting up to {} s for delivery",
      config_.id, written, failed, config_.linger_s);
  return deliver(written, failed);
}

void SiteProgram::log_asterix() const {
  if (!input_.asterix) return;
  const AsterixCounts& c = *input_.asterix;
  spdlog::info(
      "site {}: ASTERIX {} datagrams, {} blocks, {} records: {} plots, {} north markers{}; not "
      "used: {}",
      config_.id, c.decode.datagrams, c.decode.blocks, c.decode.records, c.plots, c.north_markers,
      c.scan_period_s ? fmt::format(" (scan period {:.3f} s)", *c.scan_period_s) : "", describe(c));
  if (c.clock_disagreements > 0)
    spdlog::warn(
        "site {}: {} plots lie outside the scan their north marker began: the radar's "
        "clock disagrees with its north markers",
        config_.id, c.clock_disagreements);
}

// Deliver what was written: wait for a registrar, then for its acknowledgements.
int SiteProgram::deliver(std::uint64_t written, std::uint64_t failed) {
  if (!dds::wait_for_reader(plots_, config_.linger_s, &stop_flag()) ||
      !dds::wait_for_reader(sites_, config_.linger_s, &stop_flag())) {
    if (stop_requested()) return app::kOk;
    spdlog::error("site {}: no registrar subscribed within {} s; {} plots undelivered", config_.id,
                  config_.linger_s, written);
    return app::kRuntimeError;
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(config_.linger_s);
  // The descriptor too: a registrar that joined late has no use for plots of an unknown site.
  for (auto* writer : {plots_, sites_}) {
    while (writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 200'000'000)) !=
           ReturnCode_t::RETCODE_OK) {
      if (stop_requested()) return app::kOk;
      if (Clock::now() > deadline) {
        spdlog::error("site {}: {} not acknowledged within {} s", config_.id,
                      writer == plots_ ? "plots" : "SiteDescriptor", config_.linger_s);
        return app::kRuntimeError;
      }
    }
  }
  spdlog::info("site {}: all {} plots delivered", config_.id, written);
  return failed == 0 ? app::kOk : app::kRuntimeError;
}

namespace {

class PlotPrinter : public app::Program {
 public:
  explicit PlotPrinter(SiteConfig config)
      : config_(std::move(config)), input_(open_site_input(config_, &stop_flag())) {}
  int run() override {
    fmt::print("{}\n", sim::kPlotsCsvHeader);
    while (auto group = input_.source->next()) {
      for (const core::Plot& p : *group) {
        fmt::print("{},{},{},{},{},{:.17g},{:.17g},{:.17g}\n", config_.run, p.site_id, p.target_id,
                   p.sequence, p.stamp_ns, p.range_m, p.azimuth_rad, p.elevation_rad);
      }
      std::fflush(stdout);
      if (stop_requested()) break;
    }
    if (input_.asterix) {
      const AsterixCounts& c = *input_.asterix;
      spdlog::info(
          "ASTERIX {} datagrams, {} blocks, {} records: {} plots, {} north markers; not "
          "used: {}",
          c.decode.datagrams, c.decode.blocks, c.decode.records, c.plots, c.north_markers,
          describe(c));
    }
    return app::kOk;
  }

 private:
  SiteConfig config_;
  SiteInput input_;
};

}  // namespace

std::unique_ptr<app::Program> make_plot_printer(SiteConfig config) {
  return std::make_unique<PlotPrinter>(std::move(config));
}

}  // namespace radreg::site
