#pragma once
// The fusion node of registrars in shards (docs/design.md §1, registrars in shards): it takes each
// shard's part of each epoch, in any order and more than once, and fuses an epoch once every shard
// has given its part of it, or shown that it did not close that epoch (its next part names an
// earlier previous epoch). Epochs are fused in order; one missing shard holds them all, and
// waiting() says which, so that it is reported and never silently dropped. An epoch whose part a
// shard is known to have sent and that never came (the part after it did) is not fused, and
// counted.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/epoch_estimate.hpp"
#include "radreg/core/fusion.hpp"

namespace radreg::core {

class FusionNode {
 public:
  using EstimateSink = std::function<void(const EpochEstimate&)>;
  using StateSink = std::function<void(const FusedState&)>;

  // Throws std::invalid_argument for a bad config or a shard count outside [1, 256].
  FusionNode(const RegistrarConfig& config, int shards, EstimateSink estimates, StateSink states);

  enum class PartOutcome {
    held,       // kept (and fused, with what was ready)
    duplicate,  // this shard's part of this epoch is already held
    past,       // of an epoch fused already (a restarted shard going over its epochs again)
  };
  // Throws FusionProblem for a part of another shard count, an index out of range, or sites
  // that do not fit the others'.
  PartOutcome add(const EpochInformation& part);

  struct Waiting {
    std::int64_t epoch = 0;
    std::vector<int> shards;  // the shards whose part of it is missing
  };
  // The oldest epoch held and not yet fused, and what it waits for.
  std::optional<Waiting> waiting() const;

  struct Counters {
    std::uint64_t parts = 0;       // held
    std::uint64_t duplicates = 0;  // duplicate or past
    std::uint64_t epochs_fused = 0;
    std::uint64_t skipped = 0;      // parts of a shard that did not close an epoch the others did
    std::uint64_t lost_epochs = 0;  // not fused: a shard's part of it was lost (see fuse_ready)
  };
  const Counters& counters() const { return counters_; }
  const std::optional<EpochEstimate>& latest() const { return latest_; }
  std::optional<std::int64_t> last_fused() const { return last_fused_; }
  std::optional<std::int64_t> last_lost() const { return last_lost_; }
  int shards() const { return shards_; }
  std::uint64_t bias_changes() const { return fusion_.bias_changes(); }

  // Checkpoint: the fusion, the parts held and the latest fused, the latest estimate and the
  // counters, so that a fusion node restarted goes on from its last fused epoch (the shards'
  // parts of it and before are then past). load throws CheckpointError for a checkpoint of
  // another shard count, and leaves this node as it was.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);

 private:
  void fuse_ready();
  // Shard i's part held for an epoch after `epoch`, if any (the first of them).
  const EpochInformation* next_part(int shard, std::int64_t epoch) const;

  RegistrarConfig config_;
  int shards_;
  EstimateSink estimates_;
  StateSink states_;
  Fusion fusion_;
  std::map<std::int64_t, std::vector<std::optional<EpochInformation>>> held_;
  std::vector<std::optional<EpochInformation>> last_;  // per shard, its latest part fused
  std::optional<std::int64_t> last_fused_;
  std::optional<std::int64_t> last_lost_;
  std::optional<EpochEstimate> latest_;
  Counters counters_;
};

}  // namespace radreg::core
