#pragma once
// What radreg-sim writes: summary.json, rmse.csv and the figures.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "radreg/sim/monte_carlo.hpp"

namespace radreg::sim {

struct RunInfo {
  std::string scenario;
  std::string estimator;
  int runs = 0;
  std::uint64_t seed = 0;
};

void write_summary_json(const std::filesystem::path& file, const RunInfo& info,
                        const MonteCarloResult& result);
void write_rmse_csv(const std::filesystem::path& file, const RunInfo& info,
                    const MonteCarloResult& result);
// Draws the RMSE panels per site and the NEES figure with gnuplot. Returns the PNGs written;
// throws std::runtime_error if gnuplot is missing or fails.
std::vector<std::filesystem::path> draw_figures(const std::filesystem::path& dir,
                                                const RunInfo& info,
                                                const MonteCarloResult& result);

}  // namespace radreg::sim
