// Scenarios of real networks (schema version 1, keys added without breaking old files): scan
// rates and phases, stamp jitter, missed detections, visibility, drifting and stepping biases,
// corrupted plots. A scenario that uses none of them gives the plots it gave before they existed.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "radreg/config/yaml_field.hpp"
#include "test_support.hpp"

namespace radreg::sim {
namespace {

std::string paper_text() {
  std::ifstream in(test::scenario_path("zhang2013.yaml"));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The paper's scenario with `extra` keys added to site `site` (0 = A, 1 = B) and `root` keys.
Scenario paper_with(const std::string& extra_a, const std::string& extra_b = "",
                    const std::string& root = "") {
  std::string text = paper_text();
  const std::string marker = "    min_elevation_deg: -90   # as the paper: no earth shadow\n";
  const auto a = text.find(marker);
  const auto b = text.find(marker, a + 1);
  EXPECT_NE(b, std::string::npos);
  text.insert(b + marker.size(), extra_b);
  text.insert(a + marker.size(), extra_a);
  return parse_scenario(text + root, "paper-with.yaml");
}

std::vector<core::Plot> all_plots(const Scenario& sc, int site, int run = 0) {
  PlotGenerator g(sc, sc.seed, run, site);
  std::vector<core::Plot> plots;
  for (int k = 1; k <= sc.steps; ++k) {
    for (auto& p : g.step(k)) plots.push_back(p);
  }
  return plots;
}

void expect_same_plots(const std::vector<core::Plot>& a, const std::vector<core::Plot>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].stamp_ns, b[i].stamp_ns);
    EXPECT_EQ(a[i].target_id, b[i].target_id);
    EXPECT_EQ(a[i].range_m, b[i].range_m);
    EXPECT_EQ(a[i].azimuth_rad, b[i].azimuth_rad);
    EXPECT_EQ(a[i].elevation_rad, b[i].elevation_rad);
  }
}

TEST(RealNetwork, TheDefaultsSpelledOutGiveTheSamePlots) {
  const Scenario plain = test::paper_scenario();
  const Scenario spelled = paper_with(
      "    scan_period_s: 1\n    time_offset_s: 0\n    time_jitter_s: 0\n"
      "    detection_probability: 1\n    bias_drift: {range_m: 0, azimuth_rad: 0, "
      "elevation_rad: 0}\n",
      "", "outliers: {fraction: 0}\n");
  EXPECT_FALSE(spelled.biases_move());
  EXPECT_TRUE(spelled.synchronous());
  for (int site : {0, 1}) expect_same_plots(all_plots(plain, site), all_plots(spelled, site));
}

TEST(RealNetwork, EachSiteScansAtItsOwnPeriodAndPhase) {
  const Scenario sc = paper_with("    scan_period_s: 4\n    time_offset_s: 0.3\n",
                                 "    scan_period_s: 10\n    time_offset_s: -2\n");
  EXPECT_FALSE(sc.synchronous());
  const auto a = all_plots(sc, 0), b = all_plots(sc, 1);
  // A: 0.3 + 4n <= 100 for n = 1..24; B: -2 + 10n for n = 1..10 (8 s is the first).
  ASSERT_EQ(a.size(), 24u * 4);
  ASSERT_EQ(b.size(), 10u * 4);
  EXPECT_EQ(a.front().stamp_ns, 4'300'000'000);
  EXPECT_EQ(a.back().stamp_ns, 96'300'000'000);
  EXPECT_EQ(b.front().stamp_ns, 8'000'000'000);
  EXPECT_EQ(b.back().stamp_ns, 98'000'000'000);
  // Step k holds the scans of ((k-1), k] s.
  PlotGenerator g(sc, sc.seed, 0, 0);
  for (int k = 1; k <= 4; ++k) EXPECT_TRUE(g.step(k).empty()) << k;
  EXPECT_EQ(g.step(5).size(), 4u);  // 4.3 s
  // The measurement is taken at the stamp: the error against the truth there is bias + noise.
  const ScenarioSite& site = sc.sites[0];
  const core::SiteFrame frame(core::Geodetic{site.descriptor.lat_deg * core::kDegToRad,
                                             site.descriptor.lon_deg * core::kDegToRad,
                                             site.descriptor.height_m});
  double sum = 0;
  for (const auto& p : a) {
    const auto truth = core::enu_to_polar(frame.ecef_to_enu(
        *sc.target_position_at(sc.targets[static_cast<std::size_t>(p.target_id - 1)],
                               static_cast<double>(p.stamp_ns) * 1e-9)));
    sum += p.range_m - truth[0];
  }
  EXPECT_NEAR(sum / static_cast<double>(a.size()), site.true_bias.range_m,
              4 * site.descriptor.sigma_range_m / std::sqrt(static_cast<double>(a.size())));
}

TEST(RealNetwork, JitterMovesTheStampsAndMissedDetectionsDropPlots) {
  const Scenario sc = paper_with("    time_jitter_s: 0.05\n    detection_probability: 0.8\n");
  const auto a = all_plots(sc, 0);
  const double expected = 0.8 * 100 * 4;
  EXPECT_NEAR(static_cast<double>(a.size()), expected, 4 * std::sqrt(expected * 0.2));
  double sq = 0;
  for (const auto& p : a) {
    const double nominal = std::round(static_cast<double>(p.stamp_ns) * 1e-9);
    sq += std::pow(static_cast<double>(p.stamp_ns) * 1e-9 - nominal, 2);
  }
  EXPECT_NEAR(std::sqrt(sq / static_cast<double>(a.size())), 0.05, 0.01);
  // B has no events: its plots are as in the paper's scenario.
  expect_same_plots(all_plots(sc, 1), all_plots(test::paper_scenario(), 1));
}

TEST(RealNetwork, TheHorizonHidesTargetsUnlessTheScenarioSaysOtherwise) {
  std::string text = paper_text();
  for (std::size_t at; (at = text.find("    min_elevation_deg: -90")) != std::string::npos;)
    text.erase(at, text.find('\n', at) - at + 1);
  const Scenario horizon = parse_scenario(text, "horizon.yaml");
  // Site B is ~490 km away: every target is below its horizon plane; track 3 below A's.
  EXPECT_TRUE(all_plots(horizon, 1).empty());
  EXPECT_EQ(all_plots(horizon, 0).size(), 3u * 100);
}

TEST(RealNetwork, BiasesDriftAndStep) {
  const Scenario sc = paper_with(
      "    bias_drift: {range_m: 2, azimuth_rad: 0, elevation_rad: 1e-5}\n"
      "    bias_steps:\n      - {t_s: 50, range_m: 200, azimuth_rad: 0, elevation_rad: 0}\n");
  PlotGenerator a(sc, sc.seed, 3, 0);
  const SiteBias b0 = sc.sites[0].true_bias;
  EXPECT_EQ(a.true_bias_at(0).range_m, b0.range_m);
  EXPECT_EQ(a.true_bias_at(10).azimuth_rad, b0.azimuth_rad);  // no drift in azimuth
  EXPECT_NE(a.true_bias_at(10).range_m, b0.range_m);
  // The step: +200 m from t = 50 s on, on top of the walk.
  const double before = a.true_bias_at(49.999).range_m, at = a.true_bias_at(50).range_m;
  EXPECT_NEAR(at - before, 200, 4 * 2 * std::sqrt(1.0));
  // A random walk: over runs, the sd of the range bias at t = 100 s is 2 m * sqrt(100).
  double sq = 0;
  const int runs = 400;
  for (int r = 0; r < runs; ++r) {
    PlotGenerator g(sc, sc.seed, r, 0);
    sq += std::pow(g.true_bias_at(100).range_m - b0.range_m - 200, 2);
  }
  EXPECT_NEAR(std::sqrt(sq / runs), 20.0, 20.0 * 4 / std::sqrt(2.0 * runs));
  // The same run gives the same walk.
  PlotGenerator again(sc, sc.seed, 3, 0);
  EXPECT_EQ(again.true_bias_at(77).range_m, a.true_bias_at(77).range_m);
}

TEST(RealNetwork, OutliersCorruptTheGivenFractionOfPlots) {
  const Scenario sc =
      paper_with("", "", "outliers: {fraction: 0.05, range_error_m: 5000, swap_fraction: 0.5}\n");
  const auto clean = all_plots(test::paper_scenario(), 0);
  const auto dirty = all_plots(sc, 0);
  ASSERT_EQ(clean.size(), dirty.size());
  int swapped = 0, ranged = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    if (dirty[i].target_id != clean[i].target_id) ++swapped;
    if (std::abs(std::abs(dirty[i].range_m - clean[i].range_m) - 5000) < 1e-6) ++ranged;
  }
  const double n = static_cast<double>(clean.size()) * 0.05 * 0.5;
  EXPECT_NEAR(swapped, n, 4 * std::sqrt(n));
  EXPECT_NEAR(ranged, n, 4 * std::sqrt(n));
}

void expect_error(const std::string& extra_a, const std::string& root,
                  std::initializer_list<std::string> parts) {
  try {
    paper_with(extra_a, "", root);
    ADD_FAILURE() << "no error for " << extra_a << root;
  } catch (const config::ConfigError& e) {
    for (const auto& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(RealNetwork, BadValuesAreNamed) {
  expect_error("    scan_period_s: 0\n", "", {"sites[0].scan_period_s", "\"0\""});
  expect_error("    detection_probability: 1.5\n", "", {"sites[0].detection_probability"});
  expect_error("    bias_drift: {range_m: -1, azimuth_rad: 0, elevation_rad: 0}\n", "",
               {"sites[0].bias_drift.range_m", "\"-1\"", "per sqrt(s)"});
  expect_error(
      "    bias_steps:\n      - {t_s: 50, range_m: 1, azimuth_rad: 0, elevation_rad: 0}\n"
      "      - {t_s: 40, range_m: 1, azimuth_rad: 0, elevation_rad: 0}\n",
      "", {"sites[0].bias_steps[1].t_s", "earlier"});
  expect_error("", "outliers: {fraction: 2}\n", {"outliers.fraction", "\"2\""});
  expect_error("", "outliers: {fraction: 0.1, swap: 1}\n", {"outliers.swap", "unknown key"});
}

}  // namespace
}  // namespace radreg::sim
