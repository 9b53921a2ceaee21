// radreg-sim: Monte Carlo of a scenario through the radreg engine (see sim_program.hpp).

#include <memory>
#include <string>
#include <utility>

#include "radreg/app/program.hpp"
#include "radreg/sim/scenario_file.hpp"
#include "sim_program.hpp"

int main(int argc, char** argv) {
  namespace sim = radreg::sim;
  CLI::App cli{
      "radreg-sim: Monte Carlo of a radar-network bias registration scenario, run through "
      "the radreg engine. Writes summary.json, rmse.csv and PNG figures to --out."};
  sim::SimOptions options;
  sim::add_sim_options(cli, options);
  radreg::app::CommonOptions common;
  radreg::app::add_common_options(cli, common);
  return radreg::app::run_main(cli, argc, argv, common, [&] {
    sim::Scenario scenario = sim::load_scenario(options.scenario_file);
    return std::make_unique<sim::SimProgram>(options, std::move(scenario));
  });
}
