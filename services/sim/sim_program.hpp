#pragma once
// radreg-sim: the offline twin of the registration service. Runs the Monte Carlo of a scenario
// through the same Registrar as the live service and writes statistics and figures.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "radreg/app/program.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

struct SimOptions {
  std::string scenario_file;
  std::optional<int> runs;
  std::optional<std::uint64_t> seed;
  std::string estimator;  // empty: the scenario's
  int threads = 1;
  int workers = 0;
  std::string out_dir = "sim-out";
  bool dump = false;
  bool no_figures = false;
  bool fused_only = false;
  // --asterix-out: instead of the Monte Carlo, one run's plots as ASTERIX recordings.
  std::string asterix_out;
  int asterix_run = 0;
  int asterix_sac = 0;
  std::string asterix_earth_model = "four_thirds";
  // Replay instead of a Monte Carlo (replay_program.hpp).
  std::string replay_plots;
  std::vector<std::string> replay_asterix;  // --replay-asterix: recordings
  bool run_per_file = false;
  std::string replay_sites;
  std::string registrar_config;
};

// Adds the options above to the command line.
void add_sim_options(CLI::App& cli, SimOptions& options);

class SimProgram : public app::Program {
 public:
  SimProgram(SimOptions options, Scenario scenario);
  int run() override;

 private:
  void print_summary(const MonteCarloResult& result) const;

  SimOptions options_;
  Scenario scenario_;
  MonteCarloOptions monte_carlo_;
};

}  // namespace radreg::sim
