#pragma once
// radreg-monitor: subscribes like a C2 display. A live table of the fused bias per site with
// its sd, convergence and the registrar's health (and the error against a scenario's truth
// with --truth); or, with --once, the latest BiasEstimate (or RegistrarStatus) and exit.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "dds/participant.hpp"
#include "radreg.h"
#include "radreg/app/program.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::monitor {

struct MonitorOptions {
  std::string config_file;
  std::optional<int> domain;
  bool once = false;
  bool json = false;
  bool status = false;
  double timeout_s = 10.0;
  double every_s = 0.0;
  std::string truth_file;
};

void add_monitor_options(CLI::App& cli, MonitorOptions& options);
// The dds: section of --config (or the defaults) with --domain applied; throws ConfigError.
dds::DdsSettings load_monitor_settings(const MonitorOptions& options);

class MonitorProgram : public app::Program {
 public:
  MonitorProgram(MonitorOptions options, const dds::DdsSettings& settings,
                 std::optional<sim::Scenario> truth);
  ~MonitorProgram() override;
  int run() override;

 private:
  // The latest sample of each topic, taken by the main loop (every 20 ms), and how many came.
  void take_samples();

  MonitorOptions options_;
  dds::DdsSettings settings_;
  std::optional<sim::Scenario> truth_;
  std::unique_ptr<dds::Participant> participant_;
  dds::Reader<radreg::BiasEstimate> bias_reader_;
  dds::Reader<radreg::RegistrarStatus> status_reader_;
  std::optional<radreg::BiasEstimate> bias_;
  std::uint64_t bias_count_ = 0;
  std::optional<radreg::RegistrarStatus> status_;
  std::uint64_t status_count_ = 0;
};

}  // namespace radreg::monitor
