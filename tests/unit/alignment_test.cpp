// Time alignment (docs/design.md §4.3): co-observations of plots taken at different times.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "radreg/core/atmosphere.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/sim/aligned_bound.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "test_support.hpp"

namespace radreg::sim {
namespace {

// The plots of one run without noise: truth + bias, at the generator's stamps.
std::vector<core::Plot> noise_free(const Scenario& sc, const std::vector<core::Plot>& plots) {
  std::map<SiteId, const ScenarioSite*> site_of;
  for (const auto& s : sc.sites) site_of[s.descriptor.site_id] = &s;
  std::map<TargetId, const ScenarioTarget*> target_of;
  for (const auto& t : sc.targets) target_of[t.id] = &t;
  std::vector<core::Plot> out;
  for (core::Plot p : plots) {
    const ScenarioSite& s = *site_of.at(p.site_id);
    // A radar's plot stamped t + time_s is of the position at t.
    const double time_bias = s.descriptor.kind == core::SiteKind::adsb ? 0.0 : s.true_bias.time_s;
    const double t_s = static_cast<double>(p.stamp_ns - sc.start_stamp_ns) * 1e-9 - time_bias;
    const auto x = sc.target_position_at(*target_of.at(p.target_id), t_s);
    const core::SiteFrame frame(core::Geodetic{s.descriptor.lat_deg * core::kDegToRad,
                                               s.descriptor.lon_deg * core::kDegToRad,
                                               s.descriptor.height_m});
    const Eigen::Vector3d polar = core::enu_to_polar(frame.ecef_to_enu(*x));
    const core::Geodetic truth = core::ecef_to_geodetic(*x);
    if (s.descriptor.kind == core::SiteKind::adsb) {
      p.lat_deg = truth.lat_rad / core::kDegToRad;
      p.lon_deg = truth.lon_rad / core::kDegToRad;
      p.height_m = truth.height_m;
      out.push_back(p);
      continue;
    }
    p.range_m = (1.0 + s.true_bias.range_gain) * polar[0] + s.true_bias.range_m;
    p.azimuth_rad = core::wrap_two_pi(polar[1] + s.true_bias.azimuth_rad);
    if (s.descriptor.kind == core::SiteKind::radar_2d) {
      // An exact altimeter, unquantised.
      p.pressure_altitude_m =
          core::pressure_altitude_of_height(truth.height_m, s.descriptor.atmosphere);
    } else {
      p.elevation_rad = polar[2] + s.true_bias.elevation_rad;
    }
    out.push_back(p);
  }
  return out;
}

// The engine's information about the biases from noise-free plots, linearised at the truth,
// is the bound's: the interpolation, the knot choice and the whitening of the correlated
// co-observations are what the bound's joint Fisher information says.
void expect_information_is_the_bound(const Scenario& sc, const std::string& scenario,
                                     double tolerance = 1e-6, double error_sd = 1e-3) {
  const auto plots = test::run_plots(sc, 0);
  core::RegistrarConfig cfg = registrar_config_for(sc);
  cfg.gate.enabled = false;
  cfg.alignment.manoeuvre_accel_mps2 = 0.0;  // the bound's targets fly straight
  // A noise-free plot's point is eq. 3 as printed; the debiasing would move it.
  cfg.debias_conversion = false;
  // The prior at the truth: every co-observation is linearised there.
  cfg.prior_mean = sc.sites[0].true_bias;
  for (const auto& s : sc.sites) {
    if (s.descriptor.kind == core::SiteKind::adsb) continue;  // no bias: nothing to linearise
    ASSERT_EQ(s.true_bias.range_m, cfg.prior_mean.range_m) << "the test needs equal biases";
    ASSERT_EQ(s.true_bias.azimuth_rad, cfg.prior_mean.azimuth_rad) << "the test needs equal biases";
    ASSERT_EQ(s.true_bias.range_gain, cfg.prior_mean.range_gain) << "the test needs equal biases";
    ASSERT_EQ(s.true_bias.time_s, cfg.prior_mean.time_s) << "the test needs equal biases";
  }
  Scenario bound_sc = sc;
  bound_sc.registrar = cfg;
  core::Registrar reg(cfg, nullptr);
  for (const auto& s : sc.sites) reg.register_site(s.descriptor);
  for (const auto& p : noise_free(sc, plots)) reg.submit(p);
  reg.flush();
  ASSERT_TRUE(reg.latest());
  const Eigen::MatrixXd bound = aligned_bound_variance(bound_sc, plots);
  const Eigen::VectorXd engine = reg.latest()->fused.covariance.diagonal();
  const Eigen::VectorXd error = reg.latest()->fused.bias - sc.true_bias_vector();
  for (int i = 0; i < engine.size(); ++i) {
    if (bound(sc.steps - 1, i) == 0.0) {  // fixed by the site's bias model: 0 in both
      EXPECT_EQ(engine[i], 0.0) << scenario << " column " << i;
      EXPECT_EQ(error[i], 0.0) << scenario << " column " << i;
      continue;
    }
    EXPECT_NEAR(std::sqrt(engine[i]) / std::sqrt(bound(sc.steps - 1, i)), 1.0, tolerance)
        << scenario << " column " << i;
    // Without noise the estimate stays at the truth (to the model's second-order terms).
    EXPECT_LT(std::abs(error[i]), error_sd * std::sqrt(engine[i])) << scenario << " column " << i;
  }
}

void expect_information_is_the_bound(const char* scenario) {
  expect_information_is_the_bound(load_scenario(test::scenario_path(scenario)), scenario);
}

TEST(Alignment, InformationOfTwoSitesOneAfterTheOtherIsTheBound) {
  expect_information_is_the_bound("async-2site.yaml");
}

TEST(Alignment, InformationOfDifferentScanRatesIsTheBound) {
  expect_information_is_the_bound("scan-rates.yaml");
}

// A 2d radar against ADS-B: each aircraft's altimeter offset a nuisance of its own in the
// engine's units and in the bound's joint Fisher information alike, and the radar's time bias
// (a 2d radar's default model). Measured: the sds 0.27-0.42 % above the bound's, for the reason
// the next test gives (to 1e-6 with the model [range, azimuth]).
TEST(Alignment, InformationOfA2dRadarAgainstAdsbIsTheBound) {
  expect_information_is_the_bound(load_scenario(test::scenario_path("single-radar-adsb.yaml")),
                                  "single-radar-adsb.yaml", 6e-3);
}

// A 2d radar with range gain and time bias against ADS-B: the gain's column (rho times the
// range's) and the time's (the target's velocity from its knot plots) as the bound has them.
// Measured: the sds 0.2-0.5 % above the bound's, which uses every plot: the engine forms no
// co-observation of a target until its track has two points older than the unit (target_partition
// .hpp, TrackHistory), which costs each target its first 5-8 s.
TEST(Alignment, InformationOfARadarWithRangeGainAndTimeBiasIsTheBound) {
  expect_information_is_the_bound(
      load_scenario(test::scenario_path("single-radar-adsb-gain-time.yaml")),
      "single-radar-adsb-gain-time.yaml", 6e-3);
}

// Four 2d radars and ADS-B (their biases made equal, which the test needs): units of 2d plots
// interpolated between 2d or ADS-B knots, conditioned on the unit before, the offset's column
// through all of it, and every radar's time bias. Measured: the sds 0.27-1.3 % above the
// bound's (the largest R1's range and azimuth), the estimate within 1.1e-3 sd of the truth. The
// bound uses every plot; the engine forms no co-observation with a time-estimating radar until
// the target's track has two points older than the unit (its first 5-10 s). With the model
// [range, azimuth] it was to 3e-5 everywhere but R2's range (1.001): the engine linearises each
// 2d plot at its reported height, the bound at the truth (docs/design.md §4.6).
TEST(Alignment, InformationOfA2dNetworkWithAdsbIsTheBound) {
  Scenario sc = load_scenario(test::scenario_path("atc-2d-adsb.yaml"));
  sc.steps = 200;
  for (ScenarioSite& s : sc.sites) {
    if (s.descriptor.kind != core::SiteKind::adsb) s.true_bias = sc.sites[0].true_bias;
  }
  expect_information_is_the_bound(sc, "atc-2d-adsb.yaml, equal biases", 1.5e-2, 2e-3);
}

// From the default prior (every bias 0) the first co-observations are linearised far from the
// truth; the gate's review forms them again once the estimate is informative, so noise-free
// plots end at the truth.
TEST(Alignment, NoiseFreePlotsFromAWrongPriorEndAtTheTruth) {
  for (const char* name : {"async-2site.yaml", "scan-rates.yaml"}) {
    const Scenario sc = load_scenario(test::scenario_path(name));
    const auto plots = noise_free(sc, test::run_plots(sc, 0));
    core::Registrar reg(registrar_config_for(sc), nullptr);
    for (const auto& s : sc.sites) reg.register_site(s.descriptor);
    for (const auto& p : plots) reg.submit(p);
    reg.flush();
    const Eigen::VectorXd error = reg.latest()->fused.bias - sc.true_bias_vector();
    const Eigen::VectorXd sd = reg.latest()->fused.covariance.diagonal().cwiseSqrt();
    for (int i = 0; i < error.size(); ++i) {
      if (sd[i] == 0.0) {  // a parameter the site's model fixes
        EXPECT_EQ(error[i], 0.0) << name << " column " << i;
        continue;
      }
      EXPECT_LT(std::abs(error[i]), 0.05 * sd[i]) << name << " column " << i;
    }
  }
}

// With equal stamps nothing is interpolated: alignment on gives today's estimates bit for bit,
// with the gate off and on (zhang2013: both sites see every target; three-site: targets come
// and go out of site C's range and site A's horizon).
TEST(Alignment, SynchronousPlotsGiveTheEstimatesOfPairingBitForBit) {
  for (const char* name : {"zhang2013.yaml", "three-site.yaml"}) {
    for (bool gate : {false, true}) {
      Scenario on = load_scenario(test::scenario_path(name));
      on.registrar.gate.enabled = gate;
      ASSERT_TRUE(on.registrar.alignment.enabled) << "alignment is on by default";
      Scenario off = on;
      off.registrar.alignment.enabled = false;
      MonteCarloOptions opt;
      opt.runs = 20;
      opt.seed = on.seed;
      const MonteCarloResult a = run_monte_carlo(on, opt);
      const MonteCarloResult b = run_monte_carlo(off, opt);
      for (std::size_t i = 0; i < a.estimates.size(); ++i) {
        EXPECT_TRUE(a.estimates[i].squared_error == b.estimates[i].squared_error)
            << name << " gate " << gate << " " << a.estimates[i].name;
        EXPECT_TRUE(a.estimates[i].nees_sum == b.estimates[i].nees_sum)
            << name << " gate " << gate << " " << a.estimates[i].name;
      }
    }
  }
}

class AlignmentRules : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = load_scenario(test::scenario_path("zhang2013.yaml"));
    cfg_ = registrar_config_for(sc_);
    cfg_.gate.enabled = false;
  }
  core::Plot plot(const char* site, TargetId target, double t_s, std::uint64_t seq) const {
    core::Plot p;
    p.site_id = site;
    p.target_id = target;
    p.stamp_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
    p.sequence = seq;
    p.range_m = 100000 + 10 * t_s;
    p.azimuth_rad = 1.0;
    p.elevation_rad = 0.01;
    return p;
  }
  Scenario sc_;
  core::RegistrarConfig cfg_;
};

// B's plot at 1.4 s waits for A's plot at 2.0 s, its right bracket: the epoch of 1.4 s closes
// without it, and it is applied in the epoch that holds A's next plot (the latency of
// alignment: up to one scan of the knot site).
TEST_F(AlignmentRules, APlotWaitsForTheKnotPlotAfterIt) {
  std::vector<core::EpochEstimate> out;
  core::Registrar reg(cfg_, [&](const core::EpochEstimate& e) { out.push_back(e); });
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  reg.submit(plot("A", 1, 1.0, 1));
  reg.submit(plot("B", 1, 1.4, 1));
  reg.submit(plot("A", 1, 2.0, 2));
  reg.submit(plot("B", 2, 2.0, 2));  // the watermark passes 1.5 s: the epoch of 1.4 s closes
  EXPECT_EQ(reg.counters().epochs_closed, 1u);
  EXPECT_EQ(reg.counters().co_observations, 0u);
  reg.submit(plot("A", 2, 3.0, 3));
  reg.submit(plot("B", 2, 3.0, 3));               // the epoch of A's 2.0 s plot closes
  EXPECT_EQ(reg.counters().co_observations, 1u);  // target 1's, aligned

  EXPECT_EQ(reg.counters().unpaired_plots, 0u);
}

// Knot plots further apart than max_gap are not interpolated between: what lies between them
// is unpaired.
TEST_F(AlignmentRules, NothingIsInterpolatedAcrossMoreThanTheMaximumGap) {
  cfg_.alignment.max_gap_ns = 5'000'000'000;
  core::Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  reg.submit(plot("A", 1, 1.0, 1));
  reg.submit(plot("B", 1, 1.0, 1));  // simultaneous: a co-observation
  reg.submit(plot("B", 1, 4.0, 2));  // between knots 1 s and 7 s: 6 s apart
  reg.submit(plot("A", 1, 7.0, 2));
  reg.submit(plot("B", 1, 7.5, 3));
  reg.submit(plot("A", 1, 8.0, 3));  // 7.5 s lies between 7 s and 8 s
  reg.flush();
  EXPECT_EQ(reg.counters().co_observations, 2u);
  EXPECT_EQ(reg.counters().unpaired_plots, 1u);
}

}  // namespace
}  // namespace radreg::sim
