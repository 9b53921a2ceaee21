// radreg-sim: Monte Carlo of a scenario through the radreg engine (see sim_program.hpp).

#include <memory>
#include <string>
#include <utility>

#include "radreg/app/program.hpp"
#include "radreg/sim/scenario_file.hpp"
#include "replay_program.hpp"
#include "sim_program.hpp"

int main(int argc, char** argv) {
  namespace sim = radreg::sim;
  CLI::App cli{
      "radreg-sim: Monte Carlo of a radar-network bias registration scenario, run through "
      "the radreg engine. Writes summary.json, rmse.csv and PNG figures to --out (and "
      "changes.csv, the bias changes located, with change detection on). With --replay, "
      "re-processes recorded plots instead; with --replay-asterix, a network's ASTERIX "
      "recording."};
  sim::SimOptions options;
  sim::add_sim_options(cli, options);
  radreg::app::CommonOptions common;
  radreg::app::add_common_options(cli, common);
  return radreg::app::run_main(
      cli, argc, argv, common, [&]() -> std::unique_ptr<radreg::app::Program> {
        const bool replay = !options.replay_plots.empty() || !options.replay_asterix.empty();
        if (replay) {
          if (options.replay_sites.empty())
            throw radreg::app::UsageError(options.replay_plots.empty()
                                              ? "--replay-asterix needs --sites"
                                              : "--replay needs --sites");
          return std::make_unique<sim::ReplayProgram>(sim::ReplayFiles{
              options.replay_plots, options.replay_asterix, options.run_per_file,
              options.replay_sites, options.registrar_config, options.out_dir, options.threads});
        }
        if (!options.replay_sites.empty() || !options.registrar_config.empty())
          throw radreg::app::UsageError(
              "--sites and --registrar-config belong to --replay or --replay-asterix");
        if (options.scenario_file.empty())
          throw radreg::app::UsageError("--scenario (a Monte Carlo) or --replay is required");
        sim::Scenario scenario = sim::load_scenario(options.scenario_file);
        return std::make_unique<sim::SimProgram>(options, std::move(scenario));
      });
}
