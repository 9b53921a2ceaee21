// A registrar saved mid-run and restored into a new one goes on as if it had never stopped:
// the epochs after the restore are bit for bit those of the uninterrupted run. And a damaged
// or foreign record is refused with a reason, never half-restored.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <ostream>
#include <random>
#include <string>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/registrar.hpp"
#include "test_support.hpp"

namespace radreg::core {
namespace {

using namespace radreg::sim;  // NOLINT(google-build-using-namespace)

struct RunRecord {
  std::vector<EpochEstimate> epochs;
  RegistrarCounters counters;
};

RunRecord uninterrupted(const Scenario& sc, const RegistrarConfig& cfg,
                        const std::vector<Plot>& plots) {
  RunRecord out;
  Registrar reg(cfg, [&](const EpochEstimate& e) { out.epochs.push_back(e); });
  for (const auto& s : sc.sites) reg.register_site(s.descriptor);
  for (const Plot& p : plots) reg.submit(p);
  reg.flush();
  out.counters = reg.counters();
  return out;
}

// Saved after each of `cuts` plots and restored into a new registrar (with `workers` after the
// first restore), the last one running to the end.
RunRecord interrupted(const Scenario& sc, RegistrarConfig cfg, const std::vector<Plot>& plots,
                      const std::vector<std::size_t>& cuts, int workers_after) {
  RunRecord out;
  const auto sink = [&](const EpochEstimate& e) { out.epochs.push_back(e); };
  auto reg = std::make_unique<Registrar>(cfg, sink);
  for (const auto& s : sc.sites) reg->register_site(s.descriptor);
  std::size_t next = 0;
  for (const std::size_t cut : cuts) {
    for (; next < cut; ++next) reg->submit(plots[next]);
    CheckpointWriter w;
    reg->save(w);
    cfg.workers = workers_after;
    reg = std::make_unique<Registrar>(cfg, sink);
    CheckpointReader r(w.bytes());
    reg->restore(r);
    EXPECT_TRUE(r.at_end());
  }
  for (; next < plots.size(); ++next) reg->submit(plots[next]);
  reg->flush();
  out.counters = reg->counters();
  return out;
}

void expect_same_run(const RunRecord& a, const RunRecord& b) {
  ASSERT_EQ(a.epochs.size(), b.epochs.size());
  for (std::size_t i = 0; i < a.epochs.size(); ++i) {
    const auto& x = a.epochs[i];
    const auto& y = b.epochs[i];
    ASSERT_EQ(x.epoch_index, y.epoch_index);
    EXPECT_EQ(x.co_observations_used, y.co_observations_used) << "epoch " << x.epoch_index;
    EXPECT_EQ(x.targets_used, y.targets_used) << "epoch " << x.epoch_index;
    EXPECT_EQ(x.excluded_targets, y.excluded_targets) << "epoch " << x.epoch_index;
    EXPECT_EQ(x.bias_changes.size(), y.bias_changes.size()) << "epoch " << x.epoch_index;
    // Bit for bit: the same state, the same sums in the same order.
    EXPECT_TRUE(x.fused.bias == y.fused.bias) << "epoch " << x.epoch_index;
    EXPECT_TRUE(x.fused.covariance == y.fused.covariance) << "epoch " << x.epoch_index;
  }
  EXPECT_EQ(a.counters.received, b.counters.received);
  EXPECT_EQ(a.counters.accepted, b.counters.accepted);
  EXPECT_EQ(a.counters.rejected, b.counters.rejected);
  EXPECT_EQ(a.counters.co_observations, b.counters.co_observations);
  EXPECT_EQ(a.counters.gated, b.counters.gated);
  EXPECT_EQ(a.counters.unpaired_plots, b.counters.unpaired_plots);
  EXPECT_EQ(a.counters.epochs_closed, b.counters.epochs_closed);
}

struct Case {
  const char* scenario;
  EstimatorKind estimator;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scenario << " " << to_string(c.estimator);
}

class CheckpointRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(CheckpointRoundTrip, ThreeRestoresMidRunChangeNothing) {
  const Scenario sc = load_scenario(test::scenario_path(GetParam().scenario));
  RegistrarConfig cfg = registrar_config_for(sc);
  cfg.estimator = GetParam().estimator;
  cfg.workers = 0;
  const std::vector<Plot> plots = test::run_plots(sc, 1);
  const RunRecord whole = uninterrupted(sc, cfg, plots);
  ASSERT_GT(whole.epochs.size(), 10u);
  // Three moments drawn at random (fixed seed), anywhere in the run, epochs open or not.
  std::mt19937_64 rng(20261216);
  std::uniform_int_distribution<std::size_t> at(1, plots.size() - 1);
  std::vector<std::size_t> cuts{at(rng), at(rng), at(rng)};
  std::sort(cuts.begin(), cuts.end());
  expect_same_run(whole, interrupted(sc, cfg, plots, cuts, 0));
}

TEST_P(CheckpointRoundTrip, RestoredEveryFewPlots) {
  // So that every kind of state is caught in flight somewhere: plots pending, epochs open,
  // chains of aligned units, provisional co-observations, windows half full.
  const Scenario sc = load_scenario(test::scenario_path(GetParam().scenario));
  RegistrarConfig cfg = registrar_config_for(sc);
  cfg.estimator = GetParam().estimator;
  cfg.workers = 0;
  const std::vector<Plot> plots = test::run_plots(sc, 1);
  std::vector<std::size_t> cuts;
  for (std::size_t i = 7; i < plots.size(); i += 7) cuts.push_back(i);
  expect_same_run(uninterrupted(sc, cfg, plots), interrupted(sc, cfg, plots, cuts, 0));
}

TEST_P(CheckpointRoundTrip, RestoredWithAnotherWorkerCount) {
  const Scenario sc = load_scenario(test::scenario_path(GetParam().scenario));
  RegistrarConfig cfg = registrar_config_for(sc);
  cfg.estimator = GetParam().estimator;
  cfg.workers = 0;
  const std::vector<Plot> plots = test::run_plots(sc, 2);
  const RunRecord whole = uninterrupted(sc, cfg, plots);
  const RunRecord resharded = interrupted(sc, cfg, plots, {plots.size() / 3}, 3);
  ASSERT_EQ(whole.epochs.size(), resharded.epochs.size());
  const Estimate& a = whole.epochs.back().fused;
  const Estimate& b = resharded.epochs.back().fused;
  EXPECT_LT((a.bias - b.bias).norm(), 1e-9 * a.bias.norm());
  EXPECT_LT((a.covariance - b.covariance).norm(), 1e-9 * a.covariance.norm());
  EXPECT_EQ(whole.counters.accepted, resharded.counters.accepted);
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, CheckpointRoundTrip,
    ::testing::Values(Case{"zhang2013.yaml", EstimatorKind::relinearized},
                      Case{"zhang2013.yaml", EstimatorKind::paper},
                      Case{"scan-rates.yaml", EstimatorKind::relinearized},
                      Case{"outliers.yaml", EstimatorKind::relinearized},
                      Case{"drift.yaml", EstimatorKind::relinearized},
                      Case{"single-radar-adsb.yaml", EstimatorKind::relinearized},
                      Case{"single-radar-adsb-gain-time.yaml", EstimatorKind::relinearized}),
    [](const auto& param_info) {
      std::string name = std::string(param_info.param.scenario) + "_" +
                         std::string(to_string(param_info.param.estimator));
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

class CheckpointDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = load_scenario(test::scenario_path("scan-rates.yaml"));
    cfg_ = registrar_config_for(sc_);
    const std::vector<Plot> plots = test::run_plots(sc_, 1);
    Registrar reg(cfg_, nullptr);
    for (const auto& s : sc_.sites) reg.register_site(s.descriptor);
    for (std::size_t i = 0; i < plots.size() / 2; ++i) reg.submit(plots[i]);
    CheckpointWriter w;
    reg.save(w);
    bytes_ = w.bytes();
  }
  // Restores into a fresh registrar; the error, or "" when it restored.
  std::string restore(const std::string& bytes, const RegistrarConfig& cfg) const {
    Registrar reg(cfg, nullptr);
    CheckpointReader r(bytes);
    try {
      reg.restore(r);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "";
  }
  Scenario sc_;
  RegistrarConfig cfg_;
  std::string bytes_;
};

TEST_F(CheckpointDamage, EveryTruncationIsRefused) {
  ASSERT_EQ(restore(bytes_, cfg_), "");
  // Every prefix up to a sample of lengths: none restores, none crashes.
  const std::size_t step = std::max<std::size_t>(1, bytes_.size() / 997);
  for (std::size_t n = 0; n < bytes_.size(); n += step)
    EXPECT_NE(restore(bytes_.substr(0, n), cfg_), "") << "prefix of " << n << " bytes";
}

TEST_F(CheckpointDamage, AlteredBytesAreRefusedOrRestoredWithoutCrashing) {
  // Without the file's checksum (the service checks it first), an altered byte may still read
  // as a valid record; it must never crash or read out of bounds (ASan run).
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> at(0, bytes_.size() - 1);
  for (int i = 0; i < 300; ++i) {
    std::string damaged = bytes_;
    damaged[at(rng)] ^= static_cast<char>(1 + rng() % 255);
    (void)restore(damaged, cfg_);
  }
  SUCCEED();
}

TEST_F(CheckpointDamage, AnotherEngineConfigIsNamed) {
  RegistrarConfig other = cfg_;
  other.epoch_ns *= 2;
  const std::string error = restore(bytes_, other);
  EXPECT_NE(error.find("epoch_ns"), std::string::npos) << error;
  EXPECT_NE(error.find("another engine config"), std::string::npos) << error;
  RegistrarConfig threaded = cfg_;
  threaded.workers = 2;  // not part of the state
  EXPECT_EQ(restore(bytes_, threaded), "");
}

TEST_F(CheckpointDamage, OnlyIntoAFreshRegistrar) {
  Registrar reg(cfg_, nullptr);
  reg.register_site(sc_.sites.front().descriptor);
  CheckpointReader r(bytes_);
  EXPECT_THROW(reg.restore(r), std::logic_error);
}

}  // namespace
}  // namespace radreg::core
