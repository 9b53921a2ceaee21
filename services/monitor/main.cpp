// radreg-monitor: shows the fused radar biases like a C2 display (see monitor_program.hpp).

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "monitor_program.hpp"
#include "radreg/app/program.hpp"
#include "radreg/sim/scenario_file.hpp"

int main(int argc, char** argv) {
  namespace app = radreg::app;
  namespace monitor = radreg::monitor;
  CLI::App cli{
      "radreg-monitor: shows the fused radar biases published on radreg/bias, like a C2 display."};
  monitor::MonitorOptions options;
  monitor::add_monitor_options(cli, options);
  app::CommonOptions common("warn");
  app::add_common_options(cli, common);
  return app::run_main(cli, argc, argv, common, [&] {
    // A status has no table of its own: it is a JSON object or nothing.
    if (options.status && !options.json)
      throw app::UsageError("--status needs --json: a RegistrarStatus is printed as JSON");
    const radreg::dds::DdsSettings settings = monitor::load_monitor_settings(options);
    std::optional<radreg::sim::Scenario> truth;
    if (!options.truth_file.empty()) truth = radreg::sim::load_scenario(options.truth_file);
    return std::make_unique<monitor::MonitorProgram>(options, settings, std::move(truth));
  });
}
