// The chi-square gate: it refuses corrupted co-observations once the estimate is informative,
// counts them, and changes nothing when it refuses nothing.

#include "radreg/core/gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "radreg/core/chi_square.hpp"
#include "radreg/core/registrar.hpp"
#include "test_support.hpp"

namespace radreg::core {
namespace {

TEST(ChiSquare, QuantilesAreCloseToTheExactValues) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-8);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167814, 1e-8);
  EXPECT_NEAR(chi_square_quantile(3, 0.999), 16.266, 0.02 * 16.266);
  EXPECT_NEAR(chi_square_quantile(6, 0.95), 12.592, 0.01 * 12.592);
  EXPECT_NEAR(chi_square_quantile(24000, 0.975), 24431.0, 2.0);
}

TEST(WhitenedGate, TheInversionLemmaGivesTheDirectNormalisedInnovation) {
  // A whitened co-observation on 4 sites of 6, with a correlated estimate.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  GroupObservation obs;
  obs.slots = {4, 1, 3, 0};
  constexpr int kB = kBiasPerSite;
  obs.design = Eigen::MatrixXd::NullaryExpr(15, 4 * kB, [&] { return normal(rng); });
  obs.pseudo_measurement = Eigen::VectorXd::NullaryExpr(15, [&] { return 3.0 * normal(rng); });
  obs.noise_cov.setIdentity(15, 15);
  obs.noise_is_identity = true;
  const Eigen::MatrixXd root =
      Eigen::MatrixXd::NullaryExpr(6 * kB, 6 * kB, [&] { return normal(rng); });
  const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(6 * kB, [&] { return normal(rng); });
  const InformationTerm term = information_term_of(obs);
  for (double scale : {1e-4, 1e-1, 10.0}) {
    const Eigen::MatrixXd p = scale * (root * root.transpose() / (6.0 * kB));
    const double expected = normalized_innovation(obs, b, p);
    const double nis = whitened_normalized_innovation(obs, term, b, site_precision(obs.slots, p));
    EXPECT_NEAR(nis, expected, 1e-9 * expected) << "covariance scale " << scale;
  }
}

struct GateOutcome {
  EpochEstimate last;
  RegistrarCounters counters;
};

GateOutcome feed(RegistrarConfig cfg, const std::vector<Plot>& plots) {
  const sim::Scenario& sc = test::paper_scenario();
  Registrar reg(cfg, nullptr);
  for (const auto& s : sc.sites) reg.register_site(s.descriptor);
  for (const Plot& p : plots) reg.submit(p);
  reg.flush();
  return {*reg.latest(), reg.counters()};
}

class GateOnPaper : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = sim::registrar_config_for(test::paper_scenario());
    plots_ = test::run_plots(test::paper_scenario(), 0);
  }
  // Site B's plots of target 2 at the given steps get a gross range error.
  std::vector<Plot> corrupted(std::initializer_list<int> steps, double error_m) const {
    std::vector<Plot> out = plots_;
    for (Plot& p : out) {
      for (int k : steps) {
        if (p.site_id == "B" && p.target_id == 2 && p.stamp_ns == k * 1'000'000'000LL)
          p.range_m += error_m;
      }
    }
    return out;
  }
  double error_in_sd(const EpochEstimate& e, int i) const {
    const Eigen::VectorXd truth = test::paper_scenario().true_bias_vector();
    return (e.fused.bias[i] - truth[i]) / std::sqrt(e.fused.covariance(i, i));
  }
  RegistrarConfig cfg_;
  std::vector<Plot> plots_;
};

TEST_F(GateOnPaper, AGateThatRefusesNothingChangesNothingBitForBit) {
  RegistrarConfig off = cfg_;
  off.gate.enabled = false;
  RegistrarConfig wide = cfg_;
  wide.gate.probability = 1.0 - 1e-15;
  wide.gate.after_co_observations = 0;
  const GateOutcome a = feed(off, plots_), b = feed(wide, plots_);
  EXPECT_EQ(b.counters.gated, 0u);
  EXPECT_TRUE(a.last.fused.bias == b.last.fused.bias);
  EXPECT_TRUE(a.last.fused.covariance == b.last.fused.covariance);
}

TEST_F(GateOnPaper, GrossErrorsAreRefusedAndCounted) {
  const auto dirty = corrupted({40, 50, 60, 70, 80}, 8000.0);
  const GateOutcome gated = feed(cfg_, dirty);
  const GateOutcome clean = feed(cfg_, plots_);
  RegistrarConfig off = cfg_;
  off.gate.enabled = false;
  const GateOutcome ungated = feed(off, dirty);
  EXPECT_GE(gated.counters.gated, clean.counters.gated + 5);
  EXPECT_LE(gated.counters.gated, clean.counters.gated + 6);
  EXPECT_EQ(gated.counters.co_observations + gated.counters.gated,
            clean.counters.co_observations + clean.counters.gated);
  // Site B's range bias: the gated estimate stays with the clean one; the ungated is pulled off.
  EXPECT_LT(std::abs(error_in_sd(gated.last, kBiasPerSite) - error_in_sd(clean.last, kBiasPerSite)),
            0.2);
  EXPECT_GT(
      std::abs(error_in_sd(ungated.last, kBiasPerSite) - error_in_sd(clean.last, kBiasPerSite)),
      1.0);
}

// At step 2 each site has 4 co-observations, fewer than after_co_observations (30): the gate
// cannot tell an outlier from the prior's uncertainty yet, so the co-observation is applied,
// provisionally; once the gate acts it is formed again at the estimate of then, tested, and
// taken back.
TEST_F(GateOnPaper, EarlyCoObservationsAreTestedAgainOnceTheGateActs) {
  const GateOutcome clean = feed(cfg_, plots_);
  const GateOutcome early = feed(cfg_, corrupted({2}, 8000.0));
  EXPECT_EQ(early.counters.gated, clean.counters.gated + 1);
  EXPECT_EQ(early.counters.co_observations + 1, clean.counters.co_observations);
  EXPECT_LT(std::abs(error_in_sd(early.last, kBiasPerSite) - error_in_sd(clean.last, kBiasPerSite)),
            0.2);
  RegistrarConfig off = cfg_;
  off.gate.enabled = false;
  EXPECT_GT(std::abs(error_in_sd(feed(off, corrupted({2}, 8000.0)).last, kBiasPerSite) -
                     error_in_sd(feed(off, plots_).last, kBiasPerSite)),
            0.5);
}

// Target 2's plots at site B belong to another aircraft 1.5 or 2 km further out in range (a
// shared or misread identity): each co-observation passes the gate, their sum does not.
// Measured: 1000 m is too subtle for a 40-co-observation window (kept, with its pull), 3000 m is
// refused co-observation by co-observation by the gate itself (the target stays, unused).
class WrongIdentity : public GateOnPaper, public ::testing::WithParamInterface<double> {};

TEST_P(WrongIdentity, ATargetWhoseInnovationsStayInconsistentIsExcluded) {
  const double offset_m = GetParam();
  std::vector<Plot> wrong = plots_;
  for (Plot& p : wrong) {
    if (p.site_id == "B" && p.target_id == 2) p.range_m += offset_m;
  }
  std::vector<EpochEstimate> epochs;
  Registrar reg(cfg_, [&](const EpochEstimate& e) { epochs.push_back(e); });
  for (const auto& s : test::paper_scenario().sites) reg.register_site(s.descriptor);
  for (const Plot& p : wrong) reg.submit(p);
  reg.flush();
  EXPECT_EQ(reg.counters().excluded_targets, 1u);
  std::vector<TargetId> excluded;
  for (const auto& e : epochs)
    excluded.insert(excluded.end(), e.excluded_targets.begin(), e.excluded_targets.end());
  EXPECT_EQ(excluded, (std::vector<TargetId>{2}));
  EXPECT_EQ(reg.active_targets(), 3u);
  EXPECT_EQ(epochs.back().targets_used, 3u);
  // Without target 2 the estimate is what the three others say; with the test off, target 2
  // pulls site B's range bias away.
  std::vector<Plot> without;
  for (const Plot& p : plots_) {
    if (p.target_id != 2) without.push_back(p);
  }
  const GateOutcome three = feed(cfg_, without);
  EXPECT_LT(
      std::abs(error_in_sd(epochs.back(), kBiasPerSite) - error_in_sd(three.last, kBiasPerSite)),
      0.5);
  RegistrarConfig off = cfg_;
  off.gate.consistency_window = 0;
  const GateOutcome kept = feed(off, wrong);
  EXPECT_EQ(kept.counters.excluded_targets, 0u);
  EXPECT_GT(std::abs(error_in_sd(kept.last, kBiasPerSite) - error_in_sd(three.last, kBiasPerSite)),
            1.0);
  // Clean plots: nobody is excluded.
  EXPECT_EQ(feed(cfg_, plots_).counters.excluded_targets, 0u);
}

INSTANTIATE_TEST_SUITE_P(Offsets, WrongIdentity, ::testing::Values(1500.0, 2000.0));

TEST_F(GateOnPaper, ThePapersEstimatorIsNeverGated) {
  cfg_.estimator = EstimatorKind::paper;
  EXPECT_EQ(feed(cfg_, corrupted({40, 50}, 8000.0)).counters.gated, 0u);
}

}  // namespace
}  // namespace radreg::core
