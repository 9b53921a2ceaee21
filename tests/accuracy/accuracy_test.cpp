// The paper reproduced, and the relinearized estimator on the Cramér-Rao bound.
// zhang2013 with 4000 Monte Carlo runs: the Monte Carlo noise on an RMSE is then about 1 %.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "radreg/monte_carlo.hpp"

namespace radreg::core {
namespace {

std::string scenario_path(const char* name) {
  return std::string(RADREG_SOURCE_DIR) + "/deploy/scenarios/" + name;
}

MonteCarloResult run(const Scenario& sc, EstimatorKind estimator, int runs) {
  MonteCarloOptions opt;
  opt.runs = runs;
  opt.seed = sc.seed;
  opt.estimator = estimator;
  opt.threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  return run_monte_carlo(sc, opt);
}

void print_table(const MonteCarloResult& r, const char* estimator, int k) {
  fmt::print("\n{} at k = {} ({} runs)\n{:<5} {:<14} {:>12} {:>12} {:>9}", estimator, k, r.runs,
             "site", "component", "fused RMSE", "CRLB", "ratio");
  for (std::size_t t = 1; t < r.estimates.size(); ++t) fmt::print(" {:>12}", r.estimates[t].name);
  fmt::print("\n");
  for (std::size_t i = 0; i < r.sites.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const int col = 3 * static_cast<int>(i) + c;
      fmt::print("{:<5} {:<14} {:>12.5g} {:>12.5g} {:>9.3f}", r.sites[i], component_name(c),
                 r.fused().rmse(k, col), r.crlb(k - 1, col),
                 r.fused().rmse(k, col) / r.crlb(k - 1, col));
      for (std::size_t t = 1; t < r.estimates.size(); ++t)
        fmt::print(" {:>12.5g}", r.estimates[t].rmse(k, col));
      fmt::print("\n");
    }
  }
  fmt::print("mean NEES of the fused estimate: {:.3f} (dim {})\n", r.fused().mean_nees(k),
             3 * r.sites.size());
}

TEST(Accuracy, RelinearizedSitsOnTheCramerRaoBoundWithAConsistentCovariance) {
  const Scenario sc = load_scenario(scenario_path("zhang2013.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, 4000);
  for (int k : {50, 100}) {
    print_table(r, "relinearized", k);
    for (int col = 0; col < 6; ++col) {
      EXPECT_LE(r.fused().rmse(k, col) / r.crlb(k - 1, col), 1.05)
          << "site " << r.sites[col / 3] << " " << component_name(col % 3) << " k=" << k;
    }
    // 6 +- 0.22: the 95 % chi-square band of a 1000-run mean of a 6-dimensional NEES.
    EXPECT_NEAR(r.fused().mean_nees(k), 6.0, 0.22) << "k=" << k;
  }
}

TEST(Accuracy, PaperFusionBeatsEverySingleTargetFromStepTen) {
  const Scenario sc = load_scenario(scenario_path("zhang2013.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::paper, 4000);
  print_table(r, "paper", 50);
  print_table(r, "paper", 100);
  int violations = 0;
  for (int k = 10; k <= sc.steps; ++k) {
    for (int col = 0; col < 6; ++col) {
      for (std::size_t t = 1; t < r.estimates.size(); ++t) {
        if (r.fused().rmse(k, col) >= r.estimates[t].rmse(k, col)) {
          ++violations;
          ADD_FAILURE() << "k=" << k << " " << r.sites[col / 3] << " " << component_name(col % 3)
                        << ": fused " << r.fused().rmse(k, col) << " >= " << r.estimates[t].name
                        << " " << r.estimates[t].rmse(k, col);
        }
      }
    }
  }
  EXPECT_EQ(violations, 0);
}

TEST(Accuracy, ThreeSitesRelinearizedOnTheBound) {
  const Scenario sc = load_scenario(scenario_path("three-site.yaml"));
  const int runs = 2000;
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, runs);
  const int k = sc.steps;
  print_table(r, "relinearized (three-site)", k);
  for (int col = 0; col < 9; ++col) {
    // 2000 runs: the Monte Carlo noise on an RMSE is about 1.6 %.
    EXPECT_LE(r.fused().rmse(k, col) / r.crlb(k - 1, col), 1.06) << col;
  }
  // 95 % band of a 2000-run mean of a 9-dimensional NEES is about 9 +- 0.19.
  EXPECT_NEAR(r.fused().mean_nees(k), 9.0, 0.25);
}

}  // namespace
}  // namespace radreg::core
