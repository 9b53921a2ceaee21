#include "radreg/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "radreg/sim/crlb.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "test_support.hpp"

namespace radreg::core {
namespace {

// The simulation side drives these tests.
using namespace radreg::sim;  // NOLINT(google-build-using-namespace)

TEST(Scenario, PaperTracksAreInSiteAsEnuFrame) {
  const Scenario& sc = test::paper_scenario();
  const SiteDescriptor& site_a = sc.sites[0].descriptor;
  const SiteFrame a(
      Geodetic{site_a.lat_deg * kDegToRad, site_a.lon_deg * kDegToRad, site_a.height_m});
  // Track 1 at k = 10: (10000, 200*10 - 15000, 10*10 + 3500).
  const Eigen::Vector3d enu = a.ecef_to_enu(*sc.target_position(sc.targets[0], 10));
  EXPECT_LT((enu - Eigen::Vector3d(10000, -13000, 3600)).norm(), 1e-6);
  EXPECT_EQ(sc.stamp_of_step(3), 3'000'000'000);
}

TEST(Scenario, PlotsAreTruthPlusBiasPlusNoiseAndReproducible) {
  const Scenario sc = load_scenario(test::scenario_path("zhang2013.yaml"));
  PlotGenerator g1(sc, 11, 4, 1), g2(sc, 11, 4, 1), other_run(sc, 11, 5, 1);
  const auto p1 = g1.step(1), p2 = g2.step(1), p3 = other_run.step(1);
  ASSERT_EQ(p1.size(), 4u);
  for (std::size_t i = 0; i < p1.size(); ++i) {
    EXPECT_EQ(p1[i].range_m, p2[i].range_m);
    EXPECT_NE(p1[i].range_m, p3[i].range_m);
    EXPECT_EQ(p1[i].site_id, "B");
    EXPECT_EQ(p1[i].sequence, i + 1);
  }
  // The mean error over many steps is the bias.
  const SiteDescriptor& site_b = sc.sites[1].descriptor;
  const SiteFrame b(
      Geodetic{site_b.lat_deg * kDegToRad, site_b.lon_deg * kDegToRad, site_b.height_m});
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const int steps = 100;
  PlotGenerator g(sc, 1, 0, 1);
  for (int k = 1; k <= steps; ++k) {
    const auto plots = g.step(k);
    const Eigen::Vector3d truth =
        enu_to_polar(b.ecef_to_enu(*sc.target_position(sc.targets[0], k)));
    sum += Eigen::Vector3d(plots[0].range_m, plots[0].azimuth_rad, plots[0].elevation_rad) - truth;
  }
  const Eigen::Vector3d mean = sum / steps;
  const SiteBias& bias = sc.sites[1].true_bias;
  EXPECT_NEAR(mean[0], bias.range_m, 4 * site_b.sigma_range_m / std::sqrt(steps));
  EXPECT_NEAR(mean[1], bias.azimuth_rad, 4 * site_b.sigma_azimuth_rad / std::sqrt(steps));
  EXPECT_NEAR(mean[2], bias.elevation_rad, 4 * site_b.sigma_elevation_rad / std::sqrt(steps));
}

TEST(Scenario, NoiseIsStandardNormal) {
  NoiseSource n(3);
  double sum = 0, sq = 0;
  const int count = 200000;
  for (int i = 0; i < count; ++i) {
    const double x = n.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / count, 0.0, 0.01);
  EXPECT_NEAR(sq / count, 1.0, 0.01);
}

TEST(Scenario, WaypointTargetsAreSeenOnlyWithinTheirTimesAndRangeLimitHolds) {
  const Scenario sc = load_scenario(test::scenario_path("three-site.yaml"));
  const auto& w = sc.targets[3];
  EXPECT_TRUE(sc.target_position(w, 60).has_value());
  const Eigen::Vector3d at60 = *sc.target_position(w, 60);
  const Geodetic g = ecef_to_geodetic(at60);
  EXPECT_NEAR(g.lat_rad / kDegToRad, 57.80, 1e-9);
  EXPECT_NEAR(g.height_m, 11000, 1e-6);
  PlotGenerator c(sc, sc.seed, 0, 2);
  std::size_t fewer = 0;
  for (int k = 1; k <= sc.steps; ++k) fewer += c.step(k).size() < sc.targets.size() ? 1 : 0;
  EXPECT_GT(fewer, 0u) << "site C's max_range_m should hide some targets";
}

TEST(MonteCarlo, StatisticsDoNotDependOnTheThreadCount) {
  const Scenario sc = load_scenario(test::scenario_path("zhang2013.yaml"));
  MonteCarloOptions opt;
  opt.runs = 24;
  opt.seed = 9;
  opt.threads = 1;
  const MonteCarloResult one = run_monte_carlo(sc, opt);
  opt.threads = 3;
  const MonteCarloResult three = run_monte_carlo(sc, opt);
  ASSERT_EQ(one.estimates.size(), 5u);
  for (std::size_t e = 0; e < one.estimates.size(); ++e) {
    EXPECT_TRUE(one.estimates[e].squared_error == three.estimates[e].squared_error);
    EXPECT_TRUE(one.estimates[e].nees_sum == three.estimates[e].nees_sum);
  }
  EXPECT_EQ(one.fused().count[sc.steps - 1], 24.0);
}

// Leaving out the per-target estimates (radreg-sim --fused-only) changes nothing of the fused
// one: the same statistics, bit for bit, on aligned asynchronous scans and on the paper's.
TEST(MonteCarlo, FusedOnlyGivesTheSameFusedStatistics) {
  for (const char* name : {"zhang2013.yaml", "scan-rates.yaml"}) {
    const Scenario sc = load_scenario(test::scenario_path(name));
    MonteCarloOptions opt;
    opt.runs = 6;
    opt.seed = 4;
    const MonteCarloResult all = run_monte_carlo(sc, opt);
    opt.per_target = false;
    const MonteCarloResult fused = run_monte_carlo(sc, opt);
    ASSERT_GT(all.estimates.size(), 1u) << name;
    ASSERT_EQ(fused.estimates.size(), 1u) << name;
    EXPECT_TRUE(all.fused().squared_error == fused.fused().squared_error) << name;
    EXPECT_TRUE(all.fused().nees_sum == fused.fused().nees_sum) << name;
    EXPECT_TRUE(all.crlb == fused.crlb) << name;
  }
}

TEST(MonteCarlo, CrlbShrinksWithEveryStep) {
  const Scenario sc = load_scenario(test::scenario_path("zhang2013.yaml"));
  const Eigen::MatrixXd bound = crlb_sd(sc);
  ASSERT_EQ(bound.rows(), sc.steps);
  for (int k = 1; k < sc.steps; ++k) {
    for (int c = 0; c < 6; ++c) EXPECT_LE(bound(k, c), bound(k - 1, c) * (1 + 1e-12));
  }
  EXPECT_LT(bound(0, 0), 2000.0);
}

}  // namespace
}  // namespace radreg::core
