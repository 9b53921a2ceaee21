#pragma once
// Eq. 10-11 as a step of its own, so that one registrar or several in shards use the same code
// (docs/design.md §1, registrars in shards). Information from different targets adds: a shard
// holding some targets sums their information into an EpochInformation; the Fusion adds the parts
// of one epoch in shard order, adds the prior once, and gives the estimate and the FusedState every
// shard linearises its next epoch at. One whole registrar is the case of one part.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <stdexcept>

#include "radreg/core/change_evidence.hpp"
#include "radreg/core/checkpoint.hpp"
#include "radreg/core/epoch_estimate.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

class FusedFilter;
struct DetectedChange;

// One shard's part of one closed epoch. The sums and counts are cumulative (since start), so
// the latest part of a shard stands for everything it holds.
struct EpochInformation {
  int shard_index = 0;
  int shard_count = 1;
  std::int64_t epoch_index = 0;
  std::int64_t stamp_ns = 0;  // end of the epoch
  // The epoch whose FusedState this one was linearised at (the shard's previous closed epoch);
  // none: the prior. An epoch between the two is one this shard did not close.
  std::optional<std::int64_t> previous_epoch;
  std::vector<SiteId> sites;  // slot order; rows [3i, 3i+3) are sites[i]
  // Each site's bias model, in slot order; empty: every parameter estimated (a part from a
  // shard that does not send them).
  std::vector<BiasModel> bias_models;
  Information information;  // retired + every target's fusion terms, without the prior
  std::vector<std::uint64_t> site_co_observations;  // per site: applied minus taken back
  std::uint64_t co_observations = 0;                // applied minus taken back
  std::uint64_t co_observations_in_epoch = 0;
  std::uint64_t excluded_total = 0;  // targets excluded by the consistency test
  std::uint64_t targets_used = 0;    // targets with a co-observation, not excluded, now
  // Anything applied, taken back, excluded or evicted in this epoch: else the estimate stays.
  bool changed = false;
  std::vector<TargetId> excluded_in_epoch;  // by id
  // Change detection on: this epoch's evidence of a step (change_evidence.hpp); empty if off.
  ChangeEvidence change_evidence;
  // Targets with new co-observations in this epoch, by id: published by the shard itself (a
  // target's estimate is its own), not sent to the fusion.
  std::vector<TargetEstimate> targets;
};

// What a shard needs of the fusion to close its next epoch as one whole registrar would.
struct FusedState {
  std::int64_t epoch_index = 0;  // the epoch it results from
  std::vector<SiteId> sites;
  Eigen::VectorXd bias;                             // the linearisation point
  Eigen::MatrixXd covariance;                       // the gate's
  std::vector<std::uint64_t> site_co_observations;  // all shards'
  std::uint64_t consistency_generation = 0;         // exclusions + bias changes, all shards
};

struct FusionProblem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Fusion {
 public:
  explicit Fusion(const RegistrarConfig& config);
  ~Fusion();
  Fusion(const Fusion&) = delete;
  Fusion& operator=(const Fusion&) = delete;
  Fusion(Fusion&&) noexcept;
  Fusion& operator=(Fusion&&) noexcept;

  // Sites as a list that only grows at its end, with their bias models (empty: every parameter
  // estimated). A site's model cannot change: FusionProblem.
  void set_sites(const std::vector<SiteId>& sites, const std::vector<BiasModel>& models = {});
  const std::vector<SiteId>& sites() const { return sites_; }
  const std::vector<BiasModel>& bias_models() const { return bias_models_; }

  // Fuses one epoch from its parts, one per shard in shard order. A part over fewer sites (a
  // shard that registered a site later) counts zero for the others; sites that are not a
  // prefix of this Fusion's throw FusionProblem naming them. Returns the estimate when a part
  // changed something (its `targets` left empty), else nothing: the estimate stays.
  std::optional<EpochEstimate> fuse(std::int64_t epoch, std::int64_t stamp_ns,
                                    std::span<const EpochInformation* const> parts);
  // After fuse: what the next epoch is linearised at.
  FusedState state(std::int64_t epoch) const;
  std::uint64_t bias_changes() const { return bias_changes_; }
  std::uint64_t consistency_generation() const { return consistency_generation_; }

  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r, int sites);

 private:
  // One entry per site that stepped.
  std::vector<EpochEstimate::BiasChange> bias_changes_of(const DetectedChange& change,
                                                         std::int64_t epoch,
                                                         std::int64_t stamp_ns) const;
  RegistrarConfig config_;
  std::vector<SiteId> sites_;
  std::vector<BiasModel> bias_models_;
  Prior prior_;
  Information prior_information_;
  std::unique_ptr<FusedFilter> fused_filter_;
  std::optional<std::int64_t> filtered_epoch_;
  Eigen::VectorXd bias_;
  Eigen::MatrixXd covariance_;
  std::vector<std::uint64_t> site_co_observations_;
  std::uint64_t bias_changes_ = 0;
  std::uint64_t consistency_generation_ = 0;
  bool built_ = false;
};

// The registrar shard (of `count`) that owns a target: a hash of its id, independent of the
// worker threads' own split inside a registrar.
int registrar_shard_of(TargetId target, int count);

}  // namespace radreg::core
