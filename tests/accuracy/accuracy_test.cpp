// The paper reproduced, and the relinearized estimator on the Cramér-Rao bound.
// zhang2013 with 4000 Monte Carlo runs: the Monte Carlo noise on an RMSE is then about 1 %.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "radreg/sim/csv_formats.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_file.hpp"
#include "radreg/sim/statistics.hpp"

namespace radreg::core {
namespace {

// The simulation side drives these tests.
using namespace radreg::sim;  // NOLINT(google-build-using-namespace)

std::string scenario_path(const char* name) {
  return std::string(RADREG_SOURCE_DIR) + "/deploy/scenarios/" + name;
}

// The columns of every site's polar offsets (range, azimuth, elevation) in beta.
std::vector<int> polar_columns(int sites) {
  std::vector<int> out;
  for (int s = 0; s < sites; ++s)
    for (int c = 0; c < kPolarParameters; ++c) out.push_back(kBiasPerSite * s + c);
  return out;
}

// The fused estimate only unless a test compares it with the targets' own (network-16 runs 3.5x
// faster without them; the fused estimate does not depend on them).
MonteCarloResult run(const Scenario& sc, EstimatorKind estimator, int runs,
                     bool per_target = false) {
  MonteCarloOptions opt;
  opt.runs = runs;
  opt.per_target = per_target;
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
    for (int c = 0; c < kBiasPerSite; ++c) {
      const int col = kBiasPerSite * static_cast<int>(i) + c;
      if (c >= kPolarParameters && r.crlb(k - 1, col) == 0.0) continue;  // not estimated
      fmt::print("{:<5} {:<14} {:>12.5g} {:>12.5g} {:>9.3f}", r.sites[i], component_name(c),
                 r.fused().rmse(k, col), r.crlb(k - 1, col),
                 r.fused().rmse(k, col) / r.crlb(k - 1, col));
      for (std::size_t t = 1; t < r.estimates.size(); ++t)
        fmt::print(" {:>12.5g}", r.estimates[t].rmse(k, col));
      fmt::print("\n");
    }
  }
  fmt::print("mean NEES of the fused estimate: {:.3f} (dim {})\n", r.fused().mean_nees(k),
             r.estimated_dimension);
}

// The mean NEES over the runs inside the 95 % band of a mean over that many runs.
void expect_nees_in_band(const MonteCarloResult& r, int k) {
  const int dim = r.estimated_dimension;
  const auto [lo, hi] = nees_band(dim, r.runs);
  const double mean = r.fused().mean_nees(k);
  fmt::print(
      "mean NEES at k = {}: {:.3f}, 95 % band of a {}-run mean of dim {}: {:.3f} .. {:.3f}\n", k,
      mean, r.runs, dim, lo, hi);
  EXPECT_GE(mean, lo) << "k=" << k;
  EXPECT_LE(mean, hi) << "k=" << k;
}

// The largest fused RMSE / bound at step k over every site and component.
double worst_ratio(const MonteCarloResult& r, const Eigen::MatrixXd& bound, int k) {
  double worst = 0;
  for (int col = 0; col < static_cast<int>(bound.cols()); ++col)
    worst = std::max(worst, r.fused().rmse(k, col) / bound(k - 1, col));
  return worst;
}

// Fused RMSE / bound <= limit for every site and component half-way and at the end, and the
// mean NEES in its band there.
void expect_on_the_bound(const MonteCarloResult& r, const char* what, int steps, double limit) {
  for (int k : {steps / 2, steps}) {
    print_table(r, what, k);
    for (int col = 0; col < static_cast<int>(r.crlb.cols()); ++col) {
      if (r.crlb(k - 1, col) == 0.0) {
        // Fixed by the site's bias model (an ADS-B reference): exactly 0 in every run.
        EXPECT_EQ(r.fused().rmse(k, col), 0.0) << what << ": column " << col;
        continue;
      }
      EXPECT_LE(r.fused().rmse(k, col) / r.crlb(k - 1, col), limit)
          << what << ": site " << r.sites[static_cast<std::size_t>(col / kBiasPerSite)] << " "
          << component_name(col % kBiasPerSite) << " k=" << k;
    }
    expect_nees_in_band(r, k);
  }
}

TEST(Accuracy, RelinearizedSitsOnTheCramerRaoBoundWithAConsistentCovariance) {
  const Scenario sc = load_scenario(scenario_path("zhang2013.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, 4000);
  for (int k : {50, 100}) {
    print_table(r, "relinearized", k);
    for (int col : polar_columns(2)) {
      EXPECT_LE(r.fused().rmse(k, col) / r.crlb(k - 1, col), 1.05)
          << "site " << r.sites[static_cast<std::size_t>(col / kBiasPerSite)] << " "
          << component_name(col % kBiasPerSite) << " k=" << k;
    }
    expect_nees_in_band(r, k);
  }
}

TEST(Accuracy, PaperFusionBeatsEverySingleTargetFromStepTen) {
  const Scenario sc = load_scenario(scenario_path("zhang2013.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::paper, 4000, true);
  print_table(r, "paper", 50);
  print_table(r, "paper", 100);
  int violations = 0;
  for (int k = 10; k <= sc.steps; ++k) {
    for (int col : polar_columns(2)) {
      for (std::size_t t = 1; t < r.estimates.size(); ++t) {
        if (r.fused().rmse(k, col) >= r.estimates[t].rmse(k, col)) {
          ++violations;
          ADD_FAILURE() << "k=" << k << " " << r.sites[static_cast<std::size_t>(col / kBiasPerSite)]
                        << " " << component_name(col % kBiasPerSite) << ": fused "
                        << r.fused().rmse(k, col) << " >= " << r.estimates[t].name << " "
                        << r.estimates[t].rmse(k, col);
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
  for (int col : polar_columns(3)) {
    // 2000 runs: the Monte Carlo noise on an RMSE is about 1.6 %.
    EXPECT_LE(r.fused().rmse(k, col) / r.crlb(k - 1, col), 1.06) << col;
  }
  expect_nees_in_band(r, k);
}

// 1 % of the plots corrupted (deploy/scenarios/outliers.yaml): with the gate (the default) the
// fused estimate stays on the bound of the clean plots, half-way and at the end, with an
// honest covariance; without it, it does not (reported, not asserted).
TEST(Accuracy, OutliersAreGatedAndTheEstimateStaysOnTheBound) {
  Scenario sc = load_scenario(scenario_path("outliers.yaml"));
  ASSERT_TRUE(sc.registrar.gate.enabled);
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, sc.runs);
  expect_on_the_bound(r, "relinearized, gate on (outliers)", sc.steps, 1.10);
  sc.registrar.gate.enabled = false;
  const MonteCarloResult off = run(sc, EstimatorKind::relinearized, sc.runs);
  print_table(off, "relinearized, gate off (outliers)", sc.steps);
  const double worst = worst_ratio(off, off.crlb, sc.steps);
  fmt::print("gate off: worst RMSE/CRLB at k = {}: {:.2f}\n", sc.steps, worst);
  EXPECT_GT(worst, 1.10) << "without the gate the outliers should show";
}

// Site B 0.4 s after site A (deploy/scenarios/async-2site.yaml): aligned, on the bound of
// asynchronous plots (aligned_bound.hpp) with an honest covariance; paired as if simultaneous
// (alignment off, tolerance 0.45 s) the estimate is biased (reported, and asserted to show).
TEST(Accuracy, AsynchronousSitesAreAlignedOnTheBound) {
  Scenario sc = load_scenario(scenario_path("async-2site.yaml"));
  ASSERT_TRUE(sc.registrar.alignment.enabled);
  ASSERT_TRUE(sc.registrar.gate.enabled);
  // 2000 runs: the Monte Carlo noise on an RMSE is then about 1.6 %.
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, 2000);
  expect_on_the_bound(r, "relinearized, aligned (async-2site)", sc.steps, 1.10);
  sc.registrar.alignment.enabled = false;
  sc.registrar.pairing_tolerance_ns = 450'000'000;
  const MonteCarloResult naive = run(sc, EstimatorKind::relinearized, 1000);
  print_table(naive, "relinearized, paired within 0.45 s (async-2site)", sc.steps);
  const double worst = worst_ratio(naive, r.crlb, sc.steps);
  fmt::print("paired as if simultaneous: worst RMSE / bound at k = {}: {:.2f}\n", sc.steps, worst);
  EXPECT_GT(worst, 1.5) << "pairing plots 0.4 s apart as simultaneous should show";
}

// The paper's sites scanning every 4 s and 10 s (deploy/scenarios/scan-rates.yaml): no two plots
// are simultaneous; aligned to the 4 s site, on the bound.
TEST(Accuracy, DifferentScanRatesAreAlignedOnTheBound) {
  const Scenario sc = load_scenario(scenario_path("scan-rates.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, sc.runs);
  expect_on_the_bound(r, "relinearized, aligned (scan-rates)", sc.steps, 1.10);
}

// One radar and one ADS-B station (deploy/scenarios/single-radar-adsb.yaml): the reports pin
// the radar's biases absolutely; aligned to the 1 s reports, on the bound, 1000 runs.
TEST(Accuracy, OneRadarAgainstAdsbAloneOnTheBound) {
  const Scenario sc = load_scenario(scenario_path("single-radar-adsb.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, sc.runs);
  EXPECT_EQ(r.estimated_dimension, 3);  // a 2d radar: range, azimuth and time
  expect_on_the_bound(r, "relinearized, aligned, 2d against ADS-B (single-radar-adsb)", sc.steps,
                      1.10);
}

// One 2d radar with a range gain (2e-4) and a time bias (0.3 s) against ADS-B
// (deploy/scenarios/single-radar-adsb-gain-time.yaml), 500 runs: every parameter, the gain and
// the time included, on the aligned bound half-way and at the end, and consistent.
TEST(Accuracy, RangeGainAndTimeBiasAgainstAdsbOnTheBound) {
  const Scenario sc = load_scenario(scenario_path("single-radar-adsb-gain-time.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, sc.runs);
  EXPECT_EQ(r.estimated_dimension, 4);  // range, azimuth, range gain, time
  expect_on_the_bound(r, "relinearized, aligned, gain and time against ADS-B", sc.steps, 1.10);
  const int k = sc.steps;
  for (int c : {kRangeParameter, kAzimuthParameter, kRangeGainParameter, kTimeParameter}) {
    const double z = r.fused().mean_normalized_error(k, c);
    fmt::print("{}: mean (error / sd) {:.3f}\n", component_name(c), z);
    EXPECT_LT(std::abs(z), 0.15) << component_name(c);  // standard error 0.045 over 500 runs
  }
}

// One 3d radar against ADS-B (deploy/scenarios/radar-3d-adsb.yaml), 500 runs with the plots'
// points debiased (the default) and 500 as eq. 3 prints them (docs/design.md §4.7). Against an
// unbiased reference the conversion's second-order residual reads as a range bias: measured,
// mean (error / sd) of the range 0.180 as printed, -0.011 debiased; its standard error is 0.045.
TEST(Accuracy, A3dRadarAgainstAdsbIsUnbiasedWithTheDebiasedConversion) {
  Scenario sc = load_scenario(scenario_path("radar-3d-adsb.yaml"));
  ASSERT_TRUE(sc.registrar.debias_conversion);
  const MonteCarloResult debiased = run(sc, EstimatorKind::relinearized, 500);
  sc.registrar.debias_conversion = false;
  const MonteCarloResult as_printed = run(sc, EstimatorKind::relinearized, 500);
  const int k = sc.steps;
  for (int c = 0; c < 3; ++c) {
    const double with = debiased.fused().mean_normalized_error(k, c);
    const double without = as_printed.fused().mean_normalized_error(k, c);
    fmt::print("component {}: mean (error / sd) {:.3f} debiased, {:.3f} as printed\n", c, with,
               without);
    EXPECT_LT(std::abs(with), 0.13) << "component " << c;
  }
  EXPECT_GT(as_printed.fused().mean_normalized_error(k, 0), 0.13) << "the effect is gone";
  expect_on_the_bound(debiased, "relinearized, aligned, 3d against ADS-B (radar-3d-adsb)", k, 1.10);
}

// Four 2d Mode S radars and an ADS-B station, 40 aircraft each with its own altimeter offset
// (deploy/scenarios/atc-2d-adsb.yaml), 500 runs: every parameter on the bound half-way and at the
// end, and consistent. Measured: worst RMSE / bound 1.052 (k = 300) and 1.077 (k = 600, R1's
// range), NEES 8.148 / 8.219 (dim 8). Before the consistency test eliminated each aircraft's
// altimeter offset once per window (docs/design.md §4.2.3) it excluded aircraft whose altimeter
// was far off: R1's range was 1.118.
TEST(Accuracy, AirTrafficNetworkOf2dRadarsAndAdsbOnTheBound) {
  const Scenario sc = load_scenario(scenario_path("atc-2d-adsb.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, 500);
  EXPECT_EQ(r.estimated_dimension, 12);
  expect_on_the_bound(r, "relinearized, aligned (atc-2d-adsb)", sc.steps, 1.10);
}

// The same four radars without ADS-B (deploy/scenarios/atc-2d.yaml), 500 runs: their range and
// azimuth on the bound half-way and at the end; their common clock offset is not observable
// (a unit test says the engine names it): the estimate stays at the prior's mean there, so that
// direction adds about nothing to the NEES, and the mean NEES lies in the band of the 11
// observable directions. Measured: range and azimuth 0.957-1.042 at k = 600, NEES 10.745.
TEST(Accuracy, AirTrafficNetworkWithoutAdsbOnTheBoundWhereObservable) {
  const Scenario sc = load_scenario(scenario_path("atc-2d.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, 500);
  ASSERT_EQ(r.estimated_dimension, 12);
  for (int k : {sc.steps / 2, sc.steps}) {
    print_table(r, "relinearized, aligned, no ADS-B (atc-2d)", k);
    for (std::size_t i = 0; i < r.sites.size(); ++i) {
      for (int c : {kRangeParameter, kAzimuthParameter}) {
        const int col = kBiasPerSite * static_cast<int>(i) + c;
        EXPECT_LE(r.fused().rmse(k, col) / r.crlb(k - 1, col), 1.10)
            << r.sites[i] << " " << component_name(c) << " k=" << k;
      }
    }
    const auto [lo, hi] = nees_band(r.estimated_dimension - 1, r.runs);
    const double mean = r.fused().mean_nees(k);
    fmt::print(
        "mean NEES at k = {}: {:.3f}, band of the 11 observable directions {:.3f} .. {:.3f}\n", k,
        mean, lo, hi);
    EXPECT_GE(mean, lo) << "k=" << k;
    EXPECT_LE(mean, hi) << "k=" << k;
  }
}

// 16 radars scanning at 4-12 s, 56 aircraft each seen by the radars it is in range and above the
// horizon of (deploy/scenarios/network-16.yaml): on the bound of asynchronous plots, 500 runs.
TEST(Accuracy, SixteenSiteNetworkOnTheBound) {
  const Scenario sc = load_scenario(scenario_path("network-16.yaml"));
  const auto start = std::chrono::steady_clock::now();
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, sc.runs);
  fmt::print("network-16: {} runs in {:.1f} s\n", sc.runs,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  expect_on_the_bound(r, "relinearized, aligned (network-16)", sc.steps, 1.10);
}

// Drifting biases and a 200 m range step of site B at 30 s (deploy/scenarios/drift.yaml): with
// process noise and change detection, on the posterior bound of the drift model (crlb.hpp: the
// random walk, and the step at a known time with the re-inflation's sd: the oracle the detector
// approaches) with an honest covariance; the step detected and the estimate back within 2 sd.
TEST(Accuracy, DriftingBiasesOnThePosteriorBoundAndTheStepDetected) {
  const Scenario sc = load_scenario(scenario_path("drift.yaml"));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, sc.runs);
  // At the end only: 30 s after the step (k = 60) some runs have not yet declared it (the
  // detector waits for a GLR twice its threshold, docs/changes.md).
  const int k = sc.steps;
  print_table(r, "relinearized, process noise and change detection (drift)", k);
  for (int col = 0; col < static_cast<int>(r.crlb.cols()); ++col) {
    if (r.crlb(k - 1, col) == 0.0) continue;
    EXPECT_LE(r.fused().rmse(k, col) / r.crlb(k - 1, col), 1.15)
        << "site " << r.sites[static_cast<std::size_t>(col / kBiasPerSite)] << " "
        << component_name(col % kBiasPerSite);
  }
  expect_nees_in_band(r, k);
  ASSERT_EQ(r.steps_seen.size(), 1u);
  const StepSummary s = summarize(r.steps_seen[0]);
  fmt::print("{}\nchanges detected where no step was: {}\n", describe(r.steps_seen[0]),
             r.false_alarms);
  EXPECT_GE(s.detected, 0.99 * sc.runs);
  EXPECT_LE(s.delay_median_s, 20.0);
  EXPECT_LE(s.reconverged_median_s, 30.0);
  EXPECT_LE(r.runs_with_false_alarm, 0.01 * sc.runs);
}

// A bias step located (docs/changes.md): the stepped sites blamed, no other site re-inflated,
// and at the end an estimate whose sd is honest and whose error is the bound's of an estimator
// that knows the onset (the aligned bound with the re-inflation at the step, aligned_bound.hpp).
struct LocatedLimits {
  double blamed = 0.99;      // runs in which each stepped site was blamed after its step
  double only_them = 0.97;   // runs in which no other site was
  double within_2sd = 0.93;  // runs with each estimated component within 2 sd at the end
  double bound_ratio = 1.15;
  // The largest mean (error / sd)^2 accepted; 0: the 95 % band of the runs' mean.
  double z2_max = 0.0;
};

void expect_change_located(const char* file, const LocatedLimits& limits = {}) {
  const Scenario sc = load_scenario(scenario_path(file));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, sc.runs);
  const int k = sc.steps;
  for (const StepReport& step : r.steps_seen) {
    fmt::print("{}: {}\n", file, describe(step));
    EXPECT_GE(summarize(step).detected, limits.blamed * r.runs) << file << " site " << step.site;
  }
  fmt::print("{}: another site blamed in {} of {} runs ({} changes)\n", file,
             r.runs_with_false_alarm, r.runs, r.false_alarms);
  EXPECT_LE(r.runs_with_false_alarm, (1.0 - limits.only_them) * r.runs) << file;
  // (error / sd)^2 is chi-square(1) for an honest sd: its mean over R runs has sd sqrt(2 / R).
  const double half_band = 1.96 * std::sqrt(2.0 / r.runs);
  fmt::print("{} at k = {}: {:<4} {:<14} {:>8} {:>8} {:>8}\n", file, k, "site", "component",
             "RMSE/bd", "z^2", "in 2 sd");
  for (std::size_t i = 0; i < r.sites.size(); ++i) {
    for (int c = 0; c < kBiasPerSite; ++c) {
      const int col = kBiasPerSite * static_cast<int>(i) + c;
      if (r.crlb(k - 1, col) == 0.0) continue;  // fixed by the model
      const double ratio = r.fused().rmse(k, col) / r.crlb(k - 1, col);
      const double z2 = r.fused().mean_squared_normalized_error(k, col);
      const double within = r.fused().fraction_within_two_sd(k, col);
      fmt::print("{:>{}} {:<4} {:<14} {:>8.3f} {:>8.3f} {:>8.3f}\n", "", std::string(file).size(),
                 r.sites[i], component_name(c), ratio, z2, within);
      EXPECT_LE(ratio, limits.bound_ratio) << file << " " << r.sites[i] << " " << component_name(c);
      EXPECT_GE(z2, 1.0 - half_band) << file << " " << r.sites[i] << " " << component_name(c);
      EXPECT_LE(z2, limits.z2_max > 0.0 ? limits.z2_max : 1.0 + half_band)
          << file << " " << r.sites[i] << " " << component_name(c);
      EXPECT_GE(within, limits.within_2sd) << file << " " << r.sites[i] << " " << component_name(c);
    }
  }
}

TEST(Accuracy, AStepOfTheAnchorSiteIsBlamedOnItAndForgotten) {
  expect_change_located("steps-anchor.yaml");
}

// A's step was once blamed on C in one run of 500, which alone put A's and C's azimuth at mean
// (error / sd)^2 1.22; the review of the blame (docs/changes.md) puts it right. Measured: A
// blamed in 500 of 500, RMSE <= 1.001 x the known-onset bound, (error / sd)^2 0.94-1.128. The
// largest is B's range (B did not step; 1.129 before the review too), past the band's 1.124: with
// 60 components over the step scenarios a 95 % band leaves about three outside by chance, hence
// 1.15 here.
TEST(Accuracy, AStepOfAnotherSiteIsBlamedOnItAndForgotten) {
  LocatedLimits limits;
  limits.z2_max = 1.15;
  expect_change_located("steps-other.yaml", limits);
}

// Two of four radars step at once (A's range, B's azimuth). With three radars two stepping is
// nearly confounded with the other pairs (steps-two-of-three.yaml, docs/changes.md: a limit).
TEST(Accuracy, StepsOfTwoSitesAtOnceAreBlamedOnBoth) {
  expect_change_located("steps-two-sites.yaml");
}

// The false-alarm rate the shipped threshold gives on a clean network (steps-clean.yaml, its
// change_detection as in deploy/config): at most 1 per site per 24 h of event time, here over
// 100 h (1200 runs of 300 s). docs/changes.md has the 1000 h measurement (radreg-sim, 12 000
// runs: none).
TEST(Accuracy, FalseAlarmsOnACleanNetworkAreFewerThanOnePerSitePerDay) {
  const Scenario sc = load_scenario(scenario_path("steps-clean.yaml"));
  const int runs = static_cast<int>(std::ceil(100.0 * 3600.0 / (sc.steps * sc.period_s)));
  const MonteCarloResult r = run(sc, EstimatorKind::relinearized, runs);
  fmt::print(
      "steps-clean.yaml: {} false alarms in {} of {} runs, {:.0f} h of event time: {:.3f} per "
      "site per 24 h\n",
      r.false_alarms, r.runs_with_false_alarm, r.runs, r.event_hours,
      r.false_alarms_per_site_day());
  EXPECT_GE(r.event_hours, 100.0);
  EXPECT_LE(r.false_alarms_per_site_day(), 1.0);
}

TEST(Accuracy, AStepInAzimuthAloneIsLocated) { expect_change_located("steps-azimuth-only.yaml"); }

TEST(Accuracy, AStepInRangeAloneOfTheAnchorIsLocated) {
  expect_change_located("steps-range-only.yaml");
}

// A clock reset: A's time offset alone steps by 0.45 s (about 10 sd), twelve aircraft on
// straight lines of every heading (steps-time-only.yaml). Before the track's points were placed
// with their site's bias (track_history.hpp) A's time ended at (error/sd)^2 1.16 and C's range
// at 1.13, out of the band.
TEST(Accuracy, AStepInTimeAloneIsLocated) { expect_change_located("steps-time-only.yaml"); }

}  // namespace
}  // namespace radreg::core
