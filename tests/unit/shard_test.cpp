// Registrars in shards: N shard registrars and a fusion node, exchanging their parts and fused
// states as the DDS services do (here in memory, with the states held back a while so that
// shards wait), give the whole registrar's estimate at every epoch to 1e-9. A shard restarted
// from its checkpoint and given its plots again changes nothing; a shard whose parts do not
// come holds the fusion, which says which shard it waits for.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/fusion.hpp"
#include "radreg/core/fusion_node.hpp"
#include "radreg/core/registrar.hpp"
#include "test_support.hpp"

namespace radreg::core {
namespace {

using namespace radreg::sim;  // NOLINT(google-build-using-namespace)

std::vector<EpochEstimate> whole_run(const Scenario& sc, const RegistrarConfig& cfg,
                                     const std::vector<Plot>& plots) {
  std::vector<EpochEstimate> out;
  Registrar reg(cfg, [&](const EpochEstimate& e) { out.push_back(e); });
  for (const auto& s : sc.sites) reg.register_site(s.descriptor);
  for (const Plot& p : plots) reg.submit(p);
  reg.flush();
  return out;
}

// N shards and a fusion node; what one sends reaches the other when deliver() is called.
class ShardedNetwork {
 public:
  ShardedNetwork(const Scenario& sc, const RegistrarConfig& cfg, int n) : cfg_(cfg) {
    node_ = std::make_unique<FusionNode>(
        cfg, n, [this](const EpochEstimate& e) { epochs.push_back(e); },
        [this](const FusedState& s) { states_.push_back(s); });
    for (int i = 0; i < n; ++i) shards_.push_back(make_shard(i));
    for (auto& shard : shards_)
      for (const auto& s : sc.sites) shard->register_site(s.descriptor);
  }

  std::unique_ptr<Registrar> make_shard(int i) {
    RegistrarConfig c = cfg_;
    c.shard_count = static_cast<int>(shards_.size() > static_cast<std::size_t>(i)
                                         ? shards_.size()
                                         : static_cast<std::size_t>(node_->shards()));
    c.shard_index = i;
    return std::make_unique<Registrar>(c, nullptr,
                                       [this](const EpochInformation& p) { parts_.push_back(p); });
  }

  void submit(const Plot& p, int only = -1) {
    for (int i = 0; i < static_cast<int>(shards_.size()); ++i) {
      if (only < 0 || only == i) shards_[static_cast<std::size_t>(i)]->submit(p);
    }
  }

  // Parts to the node (but those of `held_back`), states to every shard that waits for one,
  // until nothing moves.
  void deliver(int held_back = -1) {
    bool moved = true;
    while (moved) {
      moved = false;
      std::deque<EpochInformation> parts;
      parts.swap(parts_);
      for (auto& p : parts) {
        if (p.shard_index == held_back) {
          kept_.push_back(std::move(p));
          continue;
        }
        node_->add(p);
        delivered_.push_back(p);  // the shards' writers keep their parts for a late reader
        moved = true;
      }
      for (auto& shard : shards_) {
        const auto awaited = shard->awaited_epoch();
        if (!awaited) continue;
        for (const FusedState& s : states_) {
          if (s.epoch_index == *awaited && shard->apply_fused_state(s)) {
            moved = true;
            break;
          }
        }
      }
    }
  }
  void release_kept() {
    for (auto& p : kept_) parts_.push_back(std::move(p));
    kept_.clear();
  }

  void flush() {
    for (int round = 0; round < 10000; ++round) {
      for (auto& shard : shards_) shard->flush();
      deliver();
      bool open = false;
      for (auto& shard : shards_) open = open || shard->awaited_epoch() || shard->has_open_epochs();
      if (!open) return;
    }
    FAIL() << "the shards never finished";
  }

  Registrar& shard(int i) { return *shards_[static_cast<std::size_t>(i)]; }
  void replace(int i, std::unique_ptr<Registrar> r) {
    shards_[static_cast<std::size_t>(i)] = std::move(r);
  }
  FusionNode& node() { return *node_; }
  // The fusion node killed and started again from `checkpoint`: what it fused since is lost
  // (its estimates of those epochs are taken back here: they come again), and the shards'
  // parts it had read are read again from their writers' history.
  void restart_node(const std::string& checkpoint) {
    auto node = std::make_unique<FusionNode>(
        cfg_, node_->shards(), [this](const EpochEstimate& e) { epochs.push_back(e); },
        [this](const FusedState& s) { states_.push_back(s); });
    CheckpointReader r(checkpoint);
    node->load(r);
    ASSERT_TRUE(r.at_end());
    const std::int64_t last = node->last_fused().value_or(-1);
    std::erase_if(epochs, [&](const EpochEstimate& e) { return e.epoch_index > last; });
    node_ = std::move(node);
    for (const EpochInformation& p : delivered_) node_->add(p);
  }

  std::vector<EpochEstimate> epochs;

 private:
  RegistrarConfig cfg_;
  std::unique_ptr<FusionNode> node_;
  std::vector<std::unique_ptr<Registrar>> shards_;
  std::deque<EpochInformation> parts_;
  std::deque<EpochInformation> kept_;
  std::vector<EpochInformation> delivered_;
  std::vector<FusedState> states_;
};

void expect_close(const std::vector<EpochEstimate>& whole,
                  const std::vector<EpochEstimate>& sharded) {
  ASSERT_EQ(whole.size(), sharded.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < whole.size(); ++i) {
    const EpochEstimate& a = whole[i];
    const EpochEstimate& b = sharded[i];
    ASSERT_EQ(a.epoch_index, b.epoch_index);
    EXPECT_EQ(a.co_observations_used, b.co_observations_used) << "epoch " << a.epoch_index;
    EXPECT_EQ(a.targets_used, b.targets_used) << "epoch " << a.epoch_index;
    EXPECT_EQ(a.excluded_targets, b.excluded_targets) << "epoch " << a.epoch_index;
    EXPECT_EQ(a.bias_changes.size(), b.bias_changes.size()) << "epoch " << a.epoch_index;
    for (Eigen::Index k = 0; k < a.fused.bias.size(); ++k) {
      const double d =
          std::abs(a.fused.bias[k] - b.fused.bias[k]) / (1.0 + std::abs(a.fused.bias[k]));
      worst = std::max(worst, d);
      EXPECT_LE(d, 1e-9) << "epoch " << a.epoch_index << " row " << k;
    }
    const double scale = 1.0 + a.fused.covariance.cwiseAbs().maxCoeff();
    EXPECT_LE((a.fused.covariance - b.fused.covariance).cwiseAbs().maxCoeff() / scale, 1e-9)
        << "epoch " << a.epoch_index;
  }
  ::testing::Test::RecordProperty("worst_relative_bias_difference", std::to_string(worst));
}

struct Case {
  const char* scenario;
  EstimatorKind estimator;
  int shards;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scenario << " " << to_string(c.estimator) << " " << c.shards << " shards";
}

class ShardedRegistrar : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    sc_ = load_scenario(test::scenario_path(GetParam().scenario));
    cfg_ = registrar_config_for(sc_);
    cfg_.estimator = GetParam().estimator;
    plots_ = test::run_plots(sc_, 1);
    whole_ = whole_run(sc_, cfg_, plots_);
    ASSERT_GT(whole_.size(), 10u);
  }
  Scenario sc_;
  RegistrarConfig cfg_;
  std::vector<Plot> plots_;
  std::vector<EpochEstimate> whole_;
};

TEST_P(ShardedRegistrar, GivesTheWholeRegistrarsEstimateAtEveryEpoch) {
  ShardedNetwork net(sc_, cfg_, GetParam().shards);
  // States reach the shards only every 37 plots: they wait, and take plots meanwhile.
  for (std::size_t i = 0; i < plots_.size(); ++i) {
    net.submit(plots_[i]);
    if (i % 37 == 36) net.deliver();
  }
  net.flush();
  expect_close(whole_, net.epochs);
  EXPECT_EQ(net.node().counters().skipped, 0u);
}

TEST_P(ShardedRegistrar, AShardRestartedFromItsCheckpointChangesNothing) {
  const int n = GetParam().shards;
  ShardedNetwork net(sc_, cfg_, n);
  const std::size_t saved_at = plots_.size() / 3;
  const std::size_t killed_at = plots_.size() / 2;
  std::string checkpoint;
  for (std::size_t i = 0; i < plots_.size(); ++i) {
    if (i == saved_at) {
      CheckpointWriter w;
      net.shard(n - 1).save(w);
      checkpoint = w.bytes();
    }
    if (i == killed_at) {
      // Killed: what it did since the checkpoint is lost; its sites' history gives it the
      // plots since then again, and the fusion node holds the states it needs.
      auto restarted = net.make_shard(n - 1);
      CheckpointReader r(checkpoint);
      restarted->restore(r);
      ASSERT_TRUE(r.at_end());
      net.replace(n - 1, std::move(restarted));
      for (std::size_t j = saved_at; j < killed_at; ++j) {
        net.submit(plots_[j], n - 1);
        if (j % 11 == 0) net.deliver();
      }
    }
    net.submit(plots_[i]);
    if (i % 23 == 22) net.deliver();
  }
  net.flush();
  expect_close(whole_, net.epochs);
  EXPECT_GT(net.node().counters().duplicates, 0u) << "the restarted shard sent its parts again";
}

TEST_P(ShardedRegistrar, AFusionNodeRestartedFromItsCheckpointChangesNothing) {
  ShardedNetwork net(sc_, cfg_, GetParam().shards);
  const std::size_t saved_at = plots_.size() / 3;
  const std::size_t killed_at = plots_.size() / 2;
  std::string checkpoint;
  for (std::size_t i = 0; i < plots_.size(); ++i) {
    if (i == saved_at) {
      net.deliver();
      CheckpointWriter w;
      net.node().save(w);
      checkpoint = w.bytes();
    }
    if (i == killed_at) net.restart_node(checkpoint);
    net.submit(plots_[i]);
    if (i % 29 == 28) net.deliver();
  }
  net.flush();
  expect_close(whole_, net.epochs);
  EXPECT_GT(net.node().counters().duplicates, 0u) << "the parts before the checkpoint came again";
}

TEST_P(ShardedRegistrar, AMissingShardHoldsTheFusionAndIsNamed) {
  const int n = GetParam().shards;
  ShardedNetwork net(sc_, cfg_, n);
  const std::size_t stop_at = plots_.size() / 2;
  for (std::size_t i = 0; i < stop_at; ++i) {
    net.submit(plots_[i]);
    net.deliver(i > plots_.size() / 4 ? 1 : -1);
  }
  const auto waiting = net.node().waiting();
  ASSERT_TRUE(waiting.has_value());
  EXPECT_EQ(waiting->shards, std::vector<int>{1});
  const std::size_t published = net.epochs.size();
  ASSERT_GT(published, 0u);
  EXPECT_LE(net.epochs.back().epoch_index, waiting->epoch - 1) << "nothing past the gap";
  // Its parts come after all: the epochs held are fused, none dropped.
  net.release_kept();
  for (std::size_t i = stop_at; i < plots_.size(); ++i) {
    net.submit(plots_[i]);
    net.deliver();
  }
  net.flush();
  EXPECT_FALSE(net.node().waiting().has_value());
  expect_close(whole_, net.epochs);
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, ShardedRegistrar,
    ::testing::Values(Case{"zhang2013.yaml", EstimatorKind::relinearized, 2},
                      Case{"zhang2013.yaml", EstimatorKind::relinearized, 4},
                      Case{"zhang2013.yaml", EstimatorKind::paper, 2},
                      Case{"scan-rates.yaml", EstimatorKind::relinearized, 4},
                      Case{"outliers.yaml", EstimatorKind::relinearized, 2},
                      Case{"outliers.yaml", EstimatorKind::relinearized, 4},
                      Case{"drift.yaml", EstimatorKind::relinearized, 4},
                      Case{"single-radar-adsb.yaml", EstimatorKind::relinearized, 2},
                      Case{"single-radar-adsb-gain-time.yaml", EstimatorKind::relinearized, 2}),
    [](const auto& param_info) {
      std::string name = std::string(param_info.param.scenario) + "_" +
                         std::string(to_string(param_info.param.estimator)) + "_" +
                         std::to_string(param_info.param.shards);
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(FusionNode, RefusesAPartOfAnotherShardCount) {
  RegistrarConfig cfg;
  FusionNode node(cfg, 2, nullptr, nullptr);
  EpochInformation p;
  p.shard_count = 3;
  p.shard_index = 2;
  EXPECT_THROW(node.add(p), FusionProblem);
}

TEST(FusionNode, AShardThatDidNotCloseAnEpochCountsWithWhatItHeld) {
  RegistrarConfig cfg;
  std::vector<std::int64_t> fused;
  FusionNode node(cfg, 2, nullptr, [&](const FusedState& s) { fused.push_back(s.epoch_index); });
  EpochInformation a;
  a.shard_count = 2;
  a.epoch_index = 5;
  node.add(a);
  EXPECT_TRUE(fused.empty());
  EpochInformation b = a;
  b.shard_index = 1;
  b.epoch_index = 6;  // shard 1 went from nothing to epoch 6: it did not close epoch 5
  node.add(b);
  EXPECT_EQ(fused, std::vector<std::int64_t>{5});
  EXPECT_EQ(node.counters().skipped, 1u);
  ASSERT_TRUE(node.waiting().has_value());
  EXPECT_EQ(node.waiting()->shards, std::vector<int>{0});
}

TEST(FusionNode, AnEpochWhosePartWasLostIsCountedAndTheNextOneFused) {
  RegistrarConfig cfg;
  std::vector<std::int64_t> fused;
  FusionNode node(cfg, 2, nullptr, [&](const FusedState& s) { fused.push_back(s.epoch_index); });
  EpochInformation a;
  a.shard_count = 2;
  a.epoch_index = 5;
  node.add(a);
  EpochInformation b = a;
  b.shard_index = 1;
  b.epoch_index = 6;
  b.previous_epoch = 5;  // shard 1 closed epoch 5, and its part of it never came
  node.add(b);
  EXPECT_TRUE(fused.empty());
  EXPECT_EQ(node.counters().lost_epochs, 1u);
  EXPECT_EQ(node.last_lost(), 5);
  a.epoch_index = 6;
  a.previous_epoch = 5;
  node.add(a);
  EXPECT_EQ(fused, std::vector<std::int64_t>{6});
}

}  // namespace
}  // namespace radreg::core
