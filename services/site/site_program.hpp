#pragma once
// radreg-site: runs beside a radar. Announces its SiteDescriptor on radreg/sites and publishes
// its plots on radreg/plots, paced in (scaled) event time, then waits until a registrar has
// acknowledged them.

#include <cstdint>
#include <memory>

#include "dds/participant.hpp"
#include "plot_source.hpp"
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

  SiteConfig config_;
  SiteInput input_;
  std::unique_ptr<dds::Participant> participant_;
  dds::fdds::DataWriter* sites_ = nullptr;
  dds::fdds::DataWriter* plots_ = nullptr;
};

// radreg-site --print-plots: the site's input as plots.csv rows on stdout, and for ASTERIX
// input what it saw on stderr; no DDS.
std::unique_ptr<app::Program> make_plot_printer(SiteConfig config);

}  // namespace radreg::site
