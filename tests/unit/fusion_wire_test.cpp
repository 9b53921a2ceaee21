// EpochInformation and FusedState survive the wire (radreg/information, radreg/fused_state)
// bit for bit, and a sample whose shapes do not fit its sites is refused by name.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dds/fusion_convert.hpp"

namespace radreg::dds {
namespace {

core::EpochInformation part() {
  core::EpochInformation p;
  p.shard_index = 1;
  p.shard_count = 4;
  p.epoch_index = 42;
  p.stamp_ns = 42'500'000'000;
  p.previous_epoch = 40;
  p.sites = {"A", "B"};
  p.information.matrix = Eigen::MatrixXd::Random(2 * core::kBiasPerSite, 2 * core::kBiasPerSite);
  p.information.vector = Eigen::VectorXd::Random(2 * core::kBiasPerSite);
  p.site_co_observations = {7, 9};
  p.co_observations = 16;
  p.co_observations_in_epoch = 3;
  p.excluded_total = 1;
  p.targets_used = 5;
  p.changed = true;
  p.excluded_in_epoch = {1234567890123ULL};
  p.change_evidence.fisher = Eigen::MatrixXd::Random(10, 10);
  p.change_evidence.vector = Eigen::VectorXd::Random(10);
  p.bias_models = {core::BiasModel{}, core::BiasModel{0}};
  return p;
}

TEST(FusionWire, APartRoundTripsBitForBit) {
  const core::EpochInformation p = part();
  const core::EpochInformation q = to_core(to_wire(p, "r-shard1"));
  EXPECT_EQ(q.shard_index, 1);
  EXPECT_EQ(q.shard_count, 4);
  EXPECT_EQ(q.epoch_index, 42);
  EXPECT_EQ(q.previous_epoch, 40);
  EXPECT_EQ(q.sites, p.sites);
  EXPECT_TRUE(q.information.matrix == p.information.matrix);
  EXPECT_TRUE(q.information.vector == p.information.vector);
  EXPECT_EQ(q.site_co_observations, p.site_co_observations);
  EXPECT_EQ(q.excluded_in_epoch, p.excluded_in_epoch);
  EXPECT_TRUE(q.change_evidence.fisher == p.change_evidence.fisher);
  EXPECT_TRUE(q.change_evidence.vector == p.change_evidence.vector);
  EXPECT_TRUE(q.changed);
  EXPECT_EQ(q.bias_models, p.bias_models);
  radreg::EpochInformation bad = to_wire(p, "r");
  bad.bias_models()[1] = 1u << core::kBiasPerSite;  // no bias parameter has that bit
  EXPECT_THROW(to_core(bad), std::invalid_argument);
  core::EpochInformation first = p;
  first.previous_epoch.reset();
  EXPECT_FALSE(to_core(to_wire(first, "r")).previous_epoch.has_value());
}

TEST(FusionWire, AStateRoundTripsAndBadShapesAreNamed) {
  core::FusedState s;
  s.epoch_index = 9;
  s.sites = {"A", "B"};
  s.bias = Eigen::VectorXd::Random(2 * core::kBiasPerSite);
  s.covariance = Eigen::MatrixXd::Random(2 * core::kBiasPerSite, 2 * core::kBiasPerSite);
  s.site_co_observations = {1, 2};
  s.consistency_generation = 3;
  radreg::FusedState wire = to_wire(s, "fusion");
  const core::FusedState t = to_core(wire);
  EXPECT_TRUE(t.bias == s.bias);
  EXPECT_TRUE(t.covariance == s.covariance);
  EXPECT_EQ(t.consistency_generation, 3u);
  wire.covariance().pop_back();
  try {
    to_core(wire);
    FAIL() << "a short covariance was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("covariance holds 99 numbers where 2 sites need 100"),
              std::string::npos)
        << e.what();
  }
  radreg::EpochInformation w = to_wire(part(), "r");
  w.information_vector().push_back(0.0);
  EXPECT_THROW(to_core(w), std::invalid_argument);
}

}  // namespace
}  // namespace radreg::dds
