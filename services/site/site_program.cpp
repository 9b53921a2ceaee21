#include "site_program.hpp"
#include "radreg/app/wall_clock.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "asterix_source.hpp"
#include "dds/convert.hpp"
#include "plot_batcher.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/csv_formats.hpp"
#include "source_survey.hpp"

namespace radreg::site {
namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

SiteProgram::SiteProgram(SiteConfig config)
    : config_(std::move(config)), input_(open_site_input(config_, &stop_flag())) {
  participant_ = std::make_unique<dds::Participant>(config_.dds, "radreg-site " + config_.id);
  sites_ = participant_->open_writer<radreg::SiteDescriptor>(dds::sites_writer_qos());
  if (config_.batch.max_plots > 1) {
    batches_ = participant_->open_writer<radreg::PlotBatch>(
        dds::plot_batches_writer_qos(history_batches(config_.history_depth, config_.batch)));
    input_.source->set_wake_period(std::chrono::milliseconds(
        std::max(1L, std::lround(std::ceil(config_.batch.max_delay_ms)))));
  } else {
    plots_ = participant_->open_writer<radreg::Plot>(dds::plots_writer_qos(config_.history_depth));
  }
}

void SiteProgram::publish(const core::Plot& plot) {
  radreg::Plot wire = dds::to_wire(plot);
  if (plots_.write(wire)) {
    ++written_;
  } else {
    ++failed_;
  }
}

void SiteProgram::publish(const std::vector<core::Plot>& batch) {
  if (batch.empty()) return;
  radreg::PlotBatch wire = dds::to_wire_batch(batch, input_.descriptor.kind);
  if (batches_.write(wire)) {
    written_ += batch.size();
    track_history(batch.size());
  } else {
    failed_ += batch.size();
  }
}

void SiteProgram::track_history(std::size_t batch_plots) {
  const auto kept = static_cast<std::size_t>(history_batches(config_.history_depth, config_.batch));
  history_.push_back(batch_plots);
  history_plots_ += batch_plots;
  if (history_.size() > kept) {
    history_plots_ -= history_.front();
    history_.pop_front();
  }
  // A few part-full batches among full ones are no news: warned below 90 % of the depth.
  if (history_warned_ || history_.size() < kept ||
      10 * history_plots_ >= 9 * static_cast<std::size_t>(config_.history_depth))
    return;
  history_warned_ = true;
  spdlog::warn(
      "site {}: its history of {} batches holds only {} plots, not history_depth {}: batches "
      "leave part-full after max_delay_ms {} (a slow radar). A registrar that restarts gets "
      "fewer plots back; raise history_depth or max_delay_ms, or set max_plots 1",
      config_.id, kept, history_plots_, config_.history_depth, config_.batch.max_delay_ms);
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
  const auto incarnation = static_cast<std::uint64_t>(app::wall_clock_ns());
  d.incarnation = incarnation;
  radreg::SiteDescriptor wire_site = dds::to_wire(d);
  if (!sites_.write(wire_site)) throw dds::DdsError("cannot write the SiteDescriptor");
  spdlog::info(
      "site {} on domain {}: {:.5f} deg, {:.5f} deg, {:.1f} m; incarnation {}; publishing up to "
      "{} plots at {}, {}",
      config_.id, config_.dds.domain, d.lat_deg, d.lon_deg, d.height_m, incarnation,
      input_.source->size_hint(),
      config_.speed > 0 ? fmt::format("{}x real time", config_.speed) : "max speed",
      !batches_
          ? std::string("one per sample on radreg/plots")
          : fmt::format("in batches of up to {} within {} ms on radreg/plot_batches (history {} "
                        "batches)",
                        config_.batch.max_plots, config_.batch.max_delay_ms,
                        history_batches(config_.history_depth, config_.batch)));

  // Paced from the source's time origin (a scenario's start), so that sites started together
  // publish at their own scan times and phases; a recording from its first stamp.
  std::optional<std::int64_t> first_stamp = input_.source->time_origin_ns();
  std::int64_t latest_stamp = std::numeric_limits<std::int64_t>::min();
  const Clock::time_point start = Clock::now();
  Clock::time_point last_report = start;
  PlotBatcher batcher(config_.batch);
  std::vector<std::vector<core::Plot>> full;
  // A batch whose delay ran out leaves now.
  const auto send_due = [&] {
    if (auto due = batcher.deadline(); due && Clock::now() >= *due) publish(batcher.take());
  };
  while (auto group = input_.source->next()) {
    if (group->empty()) {  // a live source with nothing new
      send_due();
      continue;
    }
    // A stamp jittered behind an earlier one goes out at once, never back in time.
    latest_stamp = std::max(latest_stamp, group->front().stamp_ns);
    const std::int64_t stamp = latest_stamp;
    if (!first_stamp) first_stamp = stamp;
    if (config_.speed > 0 && !input_.source->live()) {
      const auto when =
          start + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::nanoseconds(static_cast<std::int64_t>(
                          static_cast<double>(stamp - *first_stamp) / config_.speed)));
      // The open batch may be due before this group's time.
      if (auto due = batcher.deadline(); due && *due < when) {
        if (!sleep_until(*due)) break;
        publish(batcher.take());
      }
      if (!sleep_until(when)) break;
    } else if (stop_requested()) {
      break;
    }
    const Clock::time_point now = Clock::now();
    for (core::Plot& p : *group) {
      p.incarnation = incarnation;
      if (!batches_) {
        publish(p);
      } else {
        batcher.add(p, now, full);
      }
    }
    for (const auto& batch : full) publish(batch);
    full.clear();
    send_due();  // with max_delay_ms 0 at once: each group of one stamp is a batch
    if (Clock::now() - last_report > std::chrono::seconds(5)) {
      last_report = Clock::now();
      spdlog::info("site {}: {} plots published", config_.id, written_);
      log_asterix();
    }
  }
  publish(batcher.take());
  log_asterix();
  if (stop_requested()) {
    spdlog::info("site {}: stopped after {} plots", config_.id, written_);
    return app::kOk;
  }
  spdlog::info(
      "site {}: source ended, {} plots published ({} failed); waiting up to {} s for delivery",
      config_.id, written_, failed_, config_.linger_s);
  return deliver(written_, failed_);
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
  const bool batched = static_cast<bool>(batches_);
  // A registrar, not any reader: radreg-web's map reads the plots best-effort, acknowledges
  // nothing, and would let this process end before a registrar had them.
  const bool matched = batched ? participant_->wait_for_reliable_subscriber(
                                     config_.linger_s, &stop_flag(), batches_, sites_)
                               : participant_->wait_for_reliable_subscriber(
                                     config_.linger_s, &stop_flag(), plots_, sites_);
  if (!matched) {
    if (stop_requested()) return app::kOk;
    spdlog::error("site {}: no registrar subscribed within {} s; {} plots undelivered", config_.id,
                  config_.linger_s, written);
    return app::kRuntimeError;
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(config_.linger_s);
  // 0 acknowledged, 1 stopped, 2 past the deadline.
  const auto acknowledged = [&](const auto& writer) {
    while (!writer.wait_for_acknowledgments(0.2)) {
      if (stop_requested()) return 1;
      if (Clock::now() > deadline) return 2;
    }
    return 0;
  };
  const char* what = "plots";
  int outcome = batched ? acknowledged(batches_) : acknowledged(plots_);
  // The descriptor too: a registrar that joined late has no use for plots of an unknown site.
  if (outcome == 0) {
    what = "SiteDescriptor";
    outcome = acknowledged(sites_);
  }
  if (outcome == 1) return app::kOk;
  if (outcome == 2) {
    spdlog::error("site {}: {} not acknowledged within {} s", config_.id, what, config_.linger_s);
    return app::kRuntimeError;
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
      // Every column of the header: a 2d site's pressure altitude, an ADS-B site's position.
      std::string rows;
      for (const core::Plot& p : *group)
        sim::append_plot_row(rows, config_.run, static_cast<int>(p.sequence), p);
      std::fwrite(rows.data(), 1, rows.size(), stdout);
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

class SourcePrinter : public app::Program {
 public:
  explicit SourcePrinter(std::string recording) : recording_(std::move(recording)) {}
  int run() override {
    SourceSurvey survey;
    std::string kind;
    if (asterix::is_capture_file(recording_)) {
      asterix::CaptureCounts counts;
      try {
        asterix::read_udp_capture(
            recording_, {}, [&](const asterix::UdpDatagram& d) { survey.datagram(d); }, counts);
      } catch (const asterix::CaptureError& e) {
        throw config::ConfigError(e.what());
      }
      kind = fmt::format("a packet capture: {} frames, {} UDP datagrams", counts.frames,
                         counts.datagrams);
    } else {
      std::ifstream in(recording_, std::ios::binary);
      if (!in) throw config::ConfigError(recording_ + ": cannot open the recording");
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                            std::istreambuf_iterator<char>());
      asterix::for_each_block(bytes, [&](asterix::Bytes block) { survey.datagram(block); });
      kind = fmt::format("data blocks: {} octets", bytes.size());
    }
    fmt::print("{}: {}\n{}", recording_, kind, survey.report());
    return app::kOk;
  }

 private:
  std::string recording_;
};

}  // namespace

std::unique_ptr<app::Program> make_plot_printer(SiteConfig config) {
  return std::make_unique<PlotPrinter>(std::move(config));
}

std::unique_ptr<app::Program> make_source_printer(std::string recording) {
  return std::make_unique<SourcePrinter>(std::move(recording));
}

}  // namespace radreg::site
