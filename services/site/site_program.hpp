#pragma once
// radreg-site: runs beside a radar. Announces its SiteDescriptor on radreg/sites and publishes
// its plots on radreg/plots (or in batches on radreg/plot_batches), paced in (scaled) event
// time, then waits until a registrar has acknowledged them.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "dds/participant.hpp"
#include "plot_source.hpp"
#include "radreg.h"
#include "radreg/app/program.hpp"
#include "site_config.hpp"

namespace radreg::site {

class SiteProgram : public app::Program {
 public:
  // Opens the site's input (open_site_input) and creates the participant and the writers;
  // throws config::ConfigError, std::runtime_error, dds::DdsError.
  explicit SiteProgram(SiteConfig config);
  int run() override;

 private:
  // Sleeps until `when`, waking every 50 ms to notice stop(). False if stopped.
  template <typename TimePoint>
  bool sleep_until(TimePoint when) const;
  int deliver(std::uint64_t written, std::uint64_t failed);
  void log_asterix() const;
  // Writes one plot (max_plots 1) or one batch; counts them in written_ or failed_.
  void publish(const core::Plot& plot);
  void publish(const std::vector<core::Plot>& batch);
  // Warns once when part-full batches keep the history below history_depth plots.
  void track_history(std::size_t batch_plots);

  SiteConfig config_;
  SiteInput input_;
  std::unique_ptr<dds::Participant> participant_;
  dds::Writer<radreg::SiteDescriptor> sites_;
  dds::Writer<radreg::Plot> plots_;         // max_plots 1: radreg/plots
  dds::Writer<radreg::PlotBatch> batches_;  // else: radreg/plot_batches
  std::uint64_t written_ = 0, failed_ = 0;  // plots
  std::deque<std::size_t> history_;         // plots of the batches the history keeps
  std::size_t history_plots_ = 0;
  bool history_warned_ = false;
};

// radreg-site --print-plots: the site's input as plots.csv rows on stdout, and for ASTERIX
// input what it saw on stderr; no DDS.
std::unique_ptr<app::Program> make_plot_printer(SiteConfig config);
// radreg-site --print-sources FILE: what an ASTERIX recording (data blocks, or a pcap/pcapng
// capture, told apart by its first octets) holds, on stdout; no config, no DDS.
std::unique_ptr<app::Program> make_source_printer(std::string recording);

}  // namespace radreg::site
