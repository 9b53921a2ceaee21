#include "radreg/core/registrar.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "test_support.hpp"

namespace radreg::core {
namespace {

// The simulation side drives these tests.
using namespace radreg::sim;  // NOLINT(google-build-using-namespace)

struct Outcome {
  std::vector<EpochEstimate> epochs;
  RegistrarCounters counters;
  std::size_t targets_held = 0;
};

Outcome feed(const Scenario& sc, RegistrarConfig cfg, const std::vector<Plot>& plots) {
  Outcome out;
  Registrar reg(cfg, [&](const EpochEstimate& e) { out.epochs.push_back(e); });
  for (const auto& s : sc.sites) reg.register_site(s.descriptor);
  for (const Plot& p : plots) reg.submit(p);
  reg.flush();
  out.counters = reg.counters();
  out.targets_held = reg.targets_held();
  return out;
}

void expect_identical(const Outcome& a, const Outcome& b) {
  ASSERT_EQ(a.epochs.size(), b.epochs.size());
  for (std::size_t i = 0; i < a.epochs.size(); ++i) {
    const auto& x = a.epochs[i];
    const auto& y = b.epochs[i];
    EXPECT_EQ(x.epoch_index, y.epoch_index);
    EXPECT_EQ(x.co_observations_used, y.co_observations_used);
    // Bit for bit: the same sums in the same order.
    EXPECT_TRUE(x.fused.bias == y.fused.bias) << "epoch " << x.epoch_index;
    EXPECT_TRUE(x.fused.covariance == y.fused.covariance) << "epoch " << x.epoch_index;
    ASSERT_EQ(x.targets.size(), y.targets.size());
    for (std::size_t t = 0; t < x.targets.size(); ++t) {
      EXPECT_EQ(x.targets[t].target_id, y.targets[t].target_id);
      EXPECT_TRUE(x.targets[t].estimate.bias == y.targets[t].estimate.bias);
    }
  }
}

class RegistrarOnPaper : public ::testing::TestWithParam<EstimatorKind> {
 protected:
  void SetUp() override {
    sc_ = load_scenario(test::scenario_path("zhang2013.yaml"));
    cfg_ = registrar_config_for(sc_);
    cfg_.estimator = GetParam();
    plots_ = test::run_plots(sc_, 3);
  }
  Scenario sc_;
  RegistrarConfig cfg_;
  std::vector<Plot> plots_;
};

TEST_P(RegistrarOnPaper, SameResultForEveryWorkerCount) {
  const Outcome inline_run = feed(sc_, cfg_, plots_);
  ASSERT_EQ(inline_run.epochs.size(), static_cast<std::size_t>(sc_.steps));
  EXPECT_EQ(inline_run.counters.co_observations, 4u * sc_.steps);
  for (int workers : {1, 2, 4}) {
    RegistrarConfig c = cfg_;
    c.workers = workers;
    expect_identical(inline_run, feed(sc_, c, plots_));
  }
}

TEST_P(RegistrarOnPaper, ArrivalOrderWithinTheAllowedLatenessDoesNotChangeTheResult) {
  cfg_.allowed_lateness_ns = 3 * cfg_.epoch_ns;
  const Outcome ordered = feed(sc_, cfg_, plots_);
  // Shuffle inside blocks of 3 steps: nothing arrives later than the allowed lateness.
  std::vector<Plot> shuffled = plots_;
  std::mt19937 rng(5);
  const std::size_t block = 3 * 8;  // 3 steps x 2 sites x 4 targets
  for (std::size_t i = 0; i < shuffled.size(); i += block) {
    auto end = shuffled.begin() + static_cast<std::ptrdiff_t>(std::min(shuffled.size(), i + block));
    std::shuffle(shuffled.begin() + static_cast<std::ptrdiff_t>(i), end, rng);
  }
  // Sequence numbers must still rise per site: renumber in arrival order.
  std::map<SiteId, std::uint64_t> seq;
  for (Plot& p : shuffled) p.sequence = ++seq[p.site_id];
  const Outcome reordered = feed(sc_, cfg_, shuffled);
  EXPECT_EQ(reordered.counters.rejected_total(), 0u);
  for (std::size_t r = 0; r < kRejectReasonCount; ++r) {
    EXPECT_EQ(reordered.counters.rejected[r], 0u) << to_string(static_cast<RejectReason>(r));
  }
  expect_identical(ordered, reordered);
}

TEST_P(RegistrarOnPaper, BadPlotsAreCountedByReasonAndChangeNothing) {
  const Outcome clean = feed(sc_, cfg_, plots_);
  std::vector<Plot> dirty;
  RejectCounts expected{};
  std::uint64_t extra = 0;
  auto add_bad = [&](Plot p, RejectReason r) {
    dirty.push_back(p);
    ++expected[static_cast<std::size_t>(r)];
  };
  for (std::size_t i = 0; i < plots_.size(); ++i) {
    const Plot& good = plots_[i];
    dirty.push_back(good);
    if (i % 50 != 7) continue;
    Plot p = good;
    // Bad plots carry the sequence of the good one: they are rejected before the sequence check
    // can see them, so the good stream stays in order.
    p.range_m = std::numeric_limits<double>::quiet_NaN();
    add_bad(p, RejectReason::not_finite);
    p = good;
    p.azimuth_rad = std::numeric_limits<double>::infinity();
    add_bad(p, RejectReason::not_finite);
    p = good;
    p.range_m = -5.0;
    add_bad(p, RejectReason::range_not_positive);
    p = good;
    p.azimuth_rad = 7.0;
    add_bad(p, RejectReason::azimuth_out_of_range);
    p = good;
    p.elevation_rad = 1.6;
    add_bad(p, RejectReason::elevation_out_of_range);
    p = good;
    p.site_id = "Z";
    add_bad(p, RejectReason::unknown_site);
    add_bad(good, RejectReason::duplicate_sequence);
    p = good;
    p.sequence = good.sequence - 1;
    if (good.sequence > 1) add_bad(p, RejectReason::stale_sequence);
    p = good;
    p.stamp_ns += 7200LL * 1'000'000'000;
    p.sequence = good.sequence + 1'000'000;  // a fresh sequence: only the time is wrong
    add_bad(p, RejectReason::time_jump);
    ++extra;
  }
  const Outcome result = feed(sc_, cfg_, dirty);
  ASSERT_GT(extra, 0u);
  for (std::size_t r = 0; r < kRejectReasonCount; ++r) {
    EXPECT_EQ(result.counters.rejected[r], expected[r]) << to_string(static_cast<RejectReason>(r));
  }
  EXPECT_EQ(result.counters.accepted, plots_.size());
  expect_identical(clean, result);
}

INSTANTIATE_TEST_SUITE_P(Estimators, RegistrarOnPaper,
                         ::testing::Values(EstimatorKind::relinearized, EstimatorKind::paper),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

TEST_P(RegistrarOnPaper, EvictedTargetsKeepTheirInformationAndFreeTheirMemory) {
  // Every aircraft changes its identity every 10 s (a new Mode S code), so that the old ones
  // fall silent: 10 generations of targets over the run.
  std::vector<Plot> plots = plots_;
  for (Plot& p : plots)
    p.target_id = p.target_id * 1000 + static_cast<TargetId>((p.stamp_ns - 1) / 10'000'000'000);
  RegistrarConfig never = cfg_;
  never.target_timeout_ns = 0;
  RegistrarConfig evicting = cfg_;
  evicting.target_timeout_ns = 5'000'000'000;
  const Outcome all = feed(sc_, never, plots);
  const Outcome evicted = feed(sc_, evicting, plots);
  const std::size_t targets = sc_.targets.size();
  EXPECT_EQ(all.targets_held, 10 * targets);
  EXPECT_LE(evicted.targets_held, 2 * targets);  // the current generation and the one before
  EXPECT_EQ(evicted.counters.evicted_targets, 10 * targets - evicted.targets_held);
  EXPECT_EQ(all.counters.evicted_targets, 0u);
  // The information of an evicted target stays in the fusion: the same estimate, up to the
  // order of the sums.
  const Estimate& a = all.epochs.back().fused;
  const Estimate& b = evicted.epochs.back().fused;
  EXPECT_EQ(all.epochs.back().epoch_index, evicted.epochs.back().epoch_index);
  EXPECT_LT((a.bias - b.bias).norm(), 1e-9 * a.bias.norm());
  EXPECT_LT((a.covariance - b.covariance).norm(), 1e-9 * a.covariance.norm());
  // And it does not depend on the worker count, bit for bit.
  RegistrarConfig threaded = evicting;
  threaded.workers = 3;
  const Outcome with_workers = feed(sc_, threaded, plots);
  expect_identical(evicted, with_workers);
  EXPECT_EQ(with_workers.targets_held, evicted.targets_held);
}

class RegistrarBasics : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = load_scenario(test::scenario_path("zhang2013.yaml"));
    cfg_ = registrar_config_for(sc_);
  }
  Plot plot(const char* site, TargetId target, double t_s, std::uint64_t seq) const {
    Plot p;
    p.site_id = site;
    p.target_id = target;
    p.stamp_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
    p.sequence = seq;
    p.range_m = 100000;
    p.azimuth_rad = 1.0;
    p.elevation_rad = 0.01;
    return p;
  }
  Scenario sc_;
  RegistrarConfig cfg_;
};

TEST_F(RegistrarBasics, WithoutAlignmentPlotsFurtherApartThanTheToleranceAreNotPaired) {
  cfg_.pairing_tolerance_ns = 50'000'000;
  cfg_.alignment.enabled = false;
  Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  reg.submit(plot("A", 1, 1.00, 1));
  reg.submit(plot("B", 1, 1.04, 1));  // pairs with A
  reg.submit(plot("A", 2, 1.10, 2));
  reg.submit(plot("B", 2, 1.20, 2));  // 100 ms apart: two unpaired plots
  reg.flush();
  EXPECT_EQ(reg.counters().co_observations, 1u);
  EXPECT_EQ(reg.counters().unpaired_plots, 2u);
}

TEST_F(RegistrarBasics, PlotForAClosedEpochIsLate) {
  Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  std::uint64_t seq_a = 0, seq_b = 0;
  for (int k = 1; k <= 5; ++k) {
    reg.submit(plot("A", 1, k, ++seq_a));
    reg.submit(plot("B", 1, k, ++seq_b));
  }
  EXPECT_GE(reg.counters().epochs_closed, 3u);
  EXPECT_EQ(reg.submit(plot("A", 1, 2.0, ++seq_a)), RejectReason::late);
  EXPECT_EQ(reg.counters().rejected[static_cast<std::size_t>(RejectReason::late)], 1u);
}

TEST_F(RegistrarBasics, ARestartedSiteIsANewIncarnationWhoseSequenceStartsAgain) {
  Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  const auto with = [&](Plot p, std::uint64_t incarnation) {
    p.incarnation = incarnation;
    return p;
  };
  EXPECT_FALSE(reg.submit(with(plot("A", 1, 1.0, 1), 100)).has_value());
  EXPECT_FALSE(reg.submit(with(plot("A", 1, 2.0, 2), 100)).has_value());
  EXPECT_EQ(reg.submit(with(plot("A", 1, 2.5, 2), 100)), RejectReason::duplicate_sequence);
  EXPECT_EQ(reg.counters().site_restarts, 0u);
  // Site A's process starts again and numbers its plots from 1.
  EXPECT_FALSE(reg.submit(with(plot("A", 1, 3.0, 1), 200)).has_value());
  EXPECT_EQ(reg.counters().site_restarts, 1u);
  ASSERT_TRUE(reg.last_site_restart().has_value());
  EXPECT_EQ(reg.last_site_restart()->site, "A");
  EXPECT_EQ(reg.last_site_restart()->previous_incarnation, 100u);
  EXPECT_EQ(reg.last_site_restart()->incarnation, 200u);
  EXPECT_FALSE(reg.submit(with(plot("A", 1, 4.0, 2), 200)).has_value());
  // Duplicates are still dropped, per incarnation; the old incarnation's plots are stale.
  EXPECT_EQ(reg.submit(with(plot("A", 1, 4.0, 2), 200)), RejectReason::duplicate_sequence);
  EXPECT_EQ(reg.submit(with(plot("A", 1, 4.2, 3), 100)), RejectReason::stale_incarnation);
  EXPECT_EQ(reg.counters().site_restarts, 1u);
  // Another site's incarnations are its own; 0 (not given) is an incarnation like any other.
  EXPECT_FALSE(reg.submit(plot("B", 1, 1.0, 1)).has_value());
  EXPECT_FALSE(reg.submit(plot("B", 1, 2.0, 2)).has_value());
  EXPECT_EQ(reg.submit(plot("B", 1, 2.0, 1)), RejectReason::stale_sequence);
  EXPECT_EQ(reg.counters().site_restarts, 1u);
  EXPECT_EQ(reg.counters().rejected[static_cast<std::size_t>(RejectReason::stale_incarnation)], 1u);
}

TEST_F(RegistrarBasics, ASilentSiteStopsHoldingTheWatermark) {
  cfg_.site_timeout_ns = 5'000'000'000;
  std::vector<EpochEstimate> out;
  Registrar reg(cfg_, [&](const EpochEstimate& e) { out.push_back(e); });
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  reg.submit(plot("B", 1, 1, 1));
  for (int k = 1; k <= 20; ++k) reg.submit(plot("A", 1, k, static_cast<std::uint64_t>(k)));
  // B fell silent at t = 1 s: after its timeout the epochs close on A's clock alone.
  EXPECT_GE(reg.counters().epochs_closed, 10u);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].co_observations_in_epoch, 1u);
}

// Before: a site that had sent nothing held the watermark at the first stamp seen, so its own
// first plot, older than that (its scan began earlier, its plots arrived later), was late.
TEST_F(RegistrarBasics, ASitesFirstPlotOlderThanTheOthersIsNotLate) {
  Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  for (int k = 5; k <= 9; ++k) reg.submit(plot("B", 1, k, static_cast<std::uint64_t>(k)));
  EXPECT_EQ(reg.counters().epochs_closed, 0u);
  EXPECT_FALSE(reg.submit(plot("A", 1, 1.0, 1)).has_value());
  for (int k = 5; k <= 9; ++k)
    EXPECT_FALSE(reg.submit(plot("A", 1, k, static_cast<std::uint64_t>(k))).has_value());
  EXPECT_EQ(reg.counters().rejected[static_cast<std::size_t>(RejectReason::late)], 0u);
  EXPECT_GE(reg.counters().epochs_closed, 3u);
}

// A site that never sends holds the epochs only until its timeout, counted from the first stamp.
TEST_F(RegistrarBasics, ASiteThatNeverSendsHoldsTheEpochsUntilItsTimeout) {
  cfg_.site_timeout_ns = 5'000'000'000;
  Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  for (int k = 1; k <= 6; ++k) reg.submit(plot("B", 1, k, static_cast<std::uint64_t>(k)));
  EXPECT_EQ(reg.counters().epochs_closed, 0u);
  for (int k = 7; k <= 12; ++k) reg.submit(plot("B", 1, k, static_cast<std::uint64_t>(k)));
  EXPECT_GE(reg.counters().epochs_closed, 5u);
}

// Before: the stamp was subtracted from the newest one as int64 before the time-jump check
// (signed overflow on a hostile stamp), and not_finite, which claims the stamp, ignored it: a
// first plot stamped INT64_MIN was accepted and every later plot became a time jump.
TEST_F(RegistrarBasics, AStampBeyondTheEnginesRangeIsNotFiniteAndOverflowsNothing) {
  Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  Plot p = plot("A", 1, 1.0, 1);
  p.stamp_ns = std::numeric_limits<std::int64_t>::min();
  EXPECT_EQ(reg.submit(p), RejectReason::not_finite);
  p.stamp_ns = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(reg.submit(p), RejectReason::not_finite);
  p.stamp_ns = kMaxStampNs + 1;
  EXPECT_EQ(reg.submit(p), RejectReason::not_finite);
  EXPECT_EQ(reg.submit(plot("A", 1, 1.0, 1)), std::nullopt);
  // At the ends of the range: far from the newest stamp, and the difference still fits.
  Plot far = plot("A", 1, 1.0, 2);
  far.stamp_ns = kMaxStampNs;
  EXPECT_EQ(reg.submit(far), RejectReason::time_jump);
  far.stamp_ns = -kMaxStampNs;
  EXPECT_EQ(reg.submit(far), RejectReason::time_jump);
  EXPECT_EQ(reg.submit(plot("B", 1, 1.0, 1)), std::nullopt);
  reg.flush();
  EXPECT_EQ(reg.counters().rejected[static_cast<std::size_t>(RejectReason::not_finite)], 3u);
  EXPECT_EQ(reg.counters().rejected[static_cast<std::size_t>(RejectReason::time_jump)], 2u);
  EXPECT_EQ(reg.counters().co_observations, 1u);
}

TEST_F(RegistrarBasics, RejectsInvalidSiteDescriptors) {
  Registrar reg(cfg_, nullptr);
  SiteDescriptor d = sc_.sites[0].descriptor;
  d.sigma_range_m = 0;
  EXPECT_THROW(reg.register_site(d), std::invalid_argument);
  d = sc_.sites[0].descriptor;
  d.lat_deg = 95;
  EXPECT_THROW(reg.register_site(d), std::invalid_argument);
  d.lat_deg = std::nan("");
  EXPECT_THROW(reg.register_site(d), std::invalid_argument);
  EXPECT_EQ(reg.register_site(sc_.sites[0].descriptor), SiteRegistration::added);
  EXPECT_EQ(reg.register_site(sc_.sites[0].descriptor), SiteRegistration::unchanged);
  d = sc_.sites[0].descriptor;
  d.sigma_range_m = 300;
  EXPECT_EQ(reg.register_site(d), SiteRegistration::updated);
}

TEST_F(RegistrarBasics, RejectsInvalidConfiguration) {
  RegistrarConfig c = cfg_;
  c.pairing_tolerance_ns = c.epoch_ns;
  EXPECT_THROW(Registrar(c, nullptr), std::invalid_argument);
  c = cfg_;
  c.prior_sd.range_m = 0;
  EXPECT_THROW(Registrar(c, nullptr), std::invalid_argument);
  c = cfg_;
  c.workers = -1;
  EXPECT_THROW(Registrar(c, nullptr), std::invalid_argument);
  c = cfg_;
  c.target_timeout_ns = c.epoch_ns;  // would evict a target in the epoch that made it
  EXPECT_THROW(Registrar(c, nullptr), std::invalid_argument);
}

TEST_F(RegistrarBasics, ASiteRegisteredLaterGrowsTheBiasVector) {
  std::vector<EpochEstimate> out;
  Registrar reg(cfg_, [&](const EpochEstimate& e) { out.push_back(e); });
  reg.register_site(sc_.sites[0].descriptor);
  reg.register_site(sc_.sites[1].descriptor);
  const auto plots = test::run_plots(sc_, 0, 10);
  for (const Plot& p : plots) reg.submit(p);
  reg.flush();
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back().fused.bias.size(), 2 * kBiasPerSite);
  SiteDescriptor c = sc_.sites[0].descriptor;
  c.site_id = "C";
  c.lat_deg = 69.5;
  reg.register_site(c);
  const auto more = test::run_plots(sc_, 0, 12);
  for (std::size_t i = plots.size(); i < more.size(); ++i) reg.submit(more[i]);
  reg.flush();
  EXPECT_EQ(out.back().fused.bias.size(), 3 * kBiasPerSite);
  EXPECT_EQ(out.back().sites, (std::vector<SiteId>{"A", "B", "C"}));
  // C has no plots: its bias stays at the prior, and the data say nothing about it.
  EXPECT_DOUBLE_EQ(out.back().fused.covariance(2 * kBiasPerSite, 2 * kBiasPerSite),
                   cfg_.prior_sd.range_m * cfg_.prior_sd.range_m);
  ASSERT_EQ(out.back().observability.size(), 3u);
  EXPECT_NEAR(out.back().observability[2].information_ratio, 0.0, 1e-6);
  EXPECT_GT(out.back().observability[0].information_ratio, 1.0);
}

// The paper's sites after 100 s: the data know every direction of each site's bias far better
// than the prior (measured ratios 405 for A, 1430 for B); after the first epoch (4 pairs) A,
// whose targets are close, is barely known in its weakest direction (0.44).
TEST_F(RegistrarBasics, ObservabilityGrowsWithTheData) {
  std::vector<EpochEstimate> out;
  Registrar reg(cfg_, [&](const EpochEstimate& e) { out.push_back(e); });
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  for (const Plot& p : test::run_plots(sc_, 0)) reg.submit(p);
  reg.flush();
  ASSERT_EQ(out.size(), 100u);
  EXPECT_LT(out.front().observability[0].information_ratio, 1.0);
  for (int site = 0; site < 2; ++site) {
    const SiteObservability& first = out.front().observability[static_cast<std::size_t>(site)];
    const SiteObservability& last = out.back().observability[static_cast<std::size_t>(site)];
    EXPECT_GT(last.information_ratio, 10.0 * first.information_ratio) << site;
    EXPECT_GT(last.information_ratio, 10.0) << site;
    EXPECT_NEAR(last.weakest_direction.norm(), 1.0, 1e-12);
    // The ratio is the data's information over the prior's: 1 / P_ss = (1 + ratio) / P0 along
    // a principal direction; in range alone it bounds what the sd says.
    const double sd0 = cfg_.prior_sd.range_m;
    const double sd = std::sqrt(out.back().fused.covariance(3 * site, 3 * site));
    EXPECT_LE(last.information_ratio, sd0 * sd0 / (sd * sd) - 1.0 + 1e-6);
  }
}

TEST(RegistrarThreeSites, GroupsOfThreeAreOneCoObservation) {
  const Scenario sc = load_scenario(test::scenario_path("three-site.yaml"));
  RegistrarConfig cfg = registrar_config_for(sc);
  cfg.gate.enabled = false;  // every group counts
  const auto plots = test::run_plots(sc, 0);
  const Outcome a = feed(sc, cfg, plots);
  // Every target at every step is one co-observation, whether 2 or 3 sites saw it.
  std::map<std::pair<TargetId, std::int64_t>, int> seen;
  for (const Plot& p : plots) ++seen[{p.target_id, p.stamp_ns}];
  std::uint64_t groups = 0;
  for (const auto& [key, n] : seen) groups += n >= 2 ? 1 : 0;
  EXPECT_EQ(a.counters.co_observations, groups);
  cfg.workers = 3;
  expect_identical(a, feed(sc, cfg, plots));
}

// The gate that takes co-observations back is the relinearized estimator's.
TEST_F(RegistrarBasics, ATargetWhoseFirstCoObservationsWereAllTakenBackCountsOnce) {
  cfg_.estimator = EstimatorKind::relinearized;
  std::vector<Plot> plots = test::run_plots(sc_, 3);
  // Target 1's first 5 s of site-A plots are 20 km off: applied before the gate acts (its
  // sites have too few co-observations), then formed again at the better estimate and refused,
  // which leaves its filter with none; its later good ones are applied again.
  for (Plot& p : plots) {
    if (p.target_id == 1 && p.site_id == "A" && p.stamp_ns <= 5'000'000'000) p.range_m += 20000;
  }
  Registrar reg(cfg_, nullptr);
  for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
  for (const Plot& p : plots) reg.submit(p);
  reg.flush();
  ASSERT_GE(reg.counters().gated, 5u) << reg.counters().co_observations;
  // Before the fix it joined the fusion order a second time: its information counted twice.
  EXPECT_EQ(reg.active_targets(), sc_.targets.size());
  EXPECT_EQ(reg.latest()->targets_used, sc_.targets.size());
}

// The most sites the engine is built for: 64 radars 110 km apart on an 8 x 8 grid, 49 aircraft
// at 10 km, each plotted by every radar it is above the horizon of and within 250 km of (7-25
// sites per co-observation). From noise-free biased plots the estimate reaches the truth.
TEST(RegistrarManySites, SixtyFourSitesAreRegisteredAndEstimated) {
  constexpr int kGrid = 8;
  std::vector<SiteDescriptor> sites;
  std::vector<std::unique_ptr<SiteModel>> models;
  Eigen::VectorXd truth(3 * kGrid * kGrid);
  for (int i = 0; i < kGrid * kGrid; ++i) {
    SiteDescriptor d;
    d.site_id = fmt::format("R{:02d}", i);
    d.lat_deg = 45.0 + (i / kGrid);
    d.lon_deg = 5.0 + 1.4 * (i % kGrid);
    d.height_m = 100.0 + 10 * (i % 5);
    d.sigma_range_m = 100;
    d.sigma_azimuth_rad = 0.002;
    d.sigma_elevation_rad = 0.002;
    d.scan_period_s = 4.0;
    truth.segment<3>(3 * i) << 200.0 * std::sin(i), 0.004 * std::cos(3.0 * i),
        0.003 * std::sin(5.0 * i);
    sites.push_back(d);
    models.push_back(std::make_unique<SiteModel>(d, i));
  }
  std::vector<Plot> plots;
  std::vector<std::uint64_t> seq(sites.size(), 0);
  std::size_t largest_group = 0;
  for (int k = 1; k <= 40; ++k) {
    for (int t = 0; t < 49; ++t) {
      // Aircraft fly east at 250 m/s from points of a 7 x 7 grid inside the radars'.
      const double lat = 45.5 + (t / 7) + 0.0;
      const double lon = 5.7 + 1.4 * (t % 7);
      const Eigen::Vector3d start = geodetic_to_ecef({lat * kDegToRad, lon * kDegToRad, 10000});
      const Eigen::Vector3d east(-std::sin(lon * kDegToRad), std::cos(lon * kDegToRad), 0.0);
      const Eigen::Vector3d where = start + east * (250.0 * 4.0 * k);
      std::size_t seen = 0;
      for (std::size_t s = 0; s < sites.size(); ++s) {
        const Eigen::Vector3d polar = enu_to_polar(models[s]->frame.ecef_to_enu(where));
        if (polar[0] > 250e3 || polar[2] < 0.0) continue;
        const Eigen::Vector3d m = polar + truth.segment<3>(3 * static_cast<int>(s));
        plots.push_back({sites[s].site_id, static_cast<TargetId>(t + 1),
                         static_cast<std::int64_t>(k) * 4'000'000'000, ++seq[s], m[0],
                         wrap_two_pi(m[1]), m[2]});
        ++seen;
      }
      largest_group = std::max(largest_group, seen);
    }
  }
  ASSERT_GE(largest_group, 16u);
  RegistrarConfig cfg;
  cfg.epoch_ns = 4'000'000'000;
  cfg.epoch_offset_ns = -2'000'000'000;
  cfg.prior_sd = {500.0, 0.01, 0.01, 0.01, 10.0};
  cfg.per_target_estimates = false;  // 192 x 192 per target and epoch: not what is tested
  cfg.debias_conversion = false;     // a noise-free plot's point is eq. 3 as printed
  Registrar reg(cfg, nullptr);
  for (const SiteDescriptor& d : sites) ASSERT_EQ(reg.register_site(d), SiteRegistration::added);
  for (const Plot& p : plots) ASSERT_FALSE(reg.submit(p).has_value());
  reg.flush();
  ASSERT_TRUE(reg.latest().has_value());
  const Estimate& fused = reg.latest()->fused;
  ASSERT_EQ(fused.bias.size(), kBiasPerSite * 64);
  for (int i = 0; i < 64; ++i) {
    const int b = kBiasPerSite * i;
    EXPECT_NEAR(fused.bias[b], truth[3 * i], 0.5) << sites[static_cast<std::size_t>(i)].site_id;
    EXPECT_NEAR(fused.bias[b + 1], truth[3 * i + 1], 1e-5)
        << sites[static_cast<std::size_t>(i)].site_id;
    EXPECT_NEAR(fused.bias[b + 2], truth[3 * i + 2], 1e-5)
        << sites[static_cast<std::size_t>(i)].site_id;
  }
  EXPECT_EQ(reg.counters().gated, 0u);
  EXPECT_EQ(reg.counters().rejected_total(), 0u);
}

}  // namespace
}  // namespace radreg::core
