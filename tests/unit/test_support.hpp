#pragma once
// Shared by the engine tests: the project's scenarios and their plots.

#include <string>
#include <vector>

#include "radreg/sim/plot_generator.hpp"
#include "radreg/sim/scenario.hpp"
#include "radreg/sim/scenario_file.hpp"

namespace radreg::test {

inline std::string source_path(const std::string& relative) {
  return std::string(RADREG_SOURCE_DIR) + "/" + relative;
}

inline std::string scenario_path(const std::string& name) {
  return source_path("deploy/scenarios/" + name);
}

// The paper's section 2 as the project ships it: its sites, true biases and tracks are read
// from there rather than repeated in tests.
inline const sim::Scenario& paper_scenario() {
  static const sim::Scenario sc = sim::load_scenario(scenario_path("zhang2013.yaml"));
  return sc;
}

// Every plot of one Monte Carlo run, in the order the sites publish them step by step.
inline std::vector<core::Plot> run_plots(const sim::Scenario& sc, int run, int steps = -1) {
  std::vector<sim::PlotGenerator> gens;
  for (std::size_t i = 0; i < sc.sites.size(); ++i)
    gens.emplace_back(sc, sc.seed, run, static_cast<int>(i));
  std::vector<core::Plot> plots;
  const int last = steps < 0 ? sc.steps : steps;
  for (int k = 1; k <= last; ++k) {
    for (auto& g : gens) {
      for (core::Plot& p : g.step(k)) plots.push_back(std::move(p));
    }
  }
  return plots;
}

}  // namespace radreg::test
