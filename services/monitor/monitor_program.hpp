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
  template <typename T>
  class Latest;

  MonitorOptions options_;
  dds::DdsSettings settings_;
  std::optional<sim::Scenario> truth_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<Latest<radreg::BiasEstimate>> bias_;
  std::unique_ptr<Latest<radreg::RegistrarStatus>> status_;
  dds::fdds::DataReader* bias_reader_ = nullptr;
  dds::fdds::DataReader* status_reader_ = nullptr;
};

}  // namespace radreg::monitor
