#pragma once
// Shared by the engine tests: the project's scenarios and their plots.

#include <string>
#include <vector>

#include "radreg/scenario.hpp"

namespace radreg::core::test {

inline std::string scenario_path(const std::string& name) {
  return std::string(RADREG_SOURCE_DIR) + "/deploy/scenarios/" + name;
}

// Every plot of one Monte Carlo run, in the order the sites publish them step by step.
inline std::vector<Plot> run_plots(const Scenario& sc, int run, int steps = -1) {
  std::vector<PlotGenerator> gens;
  for (std::size_t i = 0; i < sc.sites.size(); ++i)
    gens.emplace_back(sc, sc.seed, run, static_cast<int>(i));
  std::vector<Plot> plots;
  const int last = steps < 0 ? sc.steps : steps;
  for (int k = 1; k <= last; ++k) {
    for (auto& g : gens) {
      for (Plot& p : g.step(k)) plots.push_back(std::move(p));
    }
  }
  return plots;
}

}  // namespace radreg::core::test
