#pragma once
// The Registrar's state, shared by registrar.cpp (the pipeline) and registrar_checkpoint.cpp
// (writing and restoring it).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/fusion.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/core/site_model.hpp"
#include "target_partition.hpp"
#include "worker_pool.hpp"

namespace radreg::core {

// Past incarnations remembered per site, to refuse their late plots (a few suffice: a site
// restarts rarely, and an old writer's plots stop soon after it died).
inline constexpr std::size_t kPastIncarnations = 16;

class Registrar::Impl {
 public:
  Impl(const RegistrarConfig& config, Sink sink, PartSink parts);

  SiteRegistration register_site(const SiteDescriptor& site);
  std::optional<RejectReason> submit(const Plot& plot);
  void flush();
  void mark_site_silent(const SiteId& id);
  bool apply_fused_state(const FusedState& state);
  std::vector<SiteId> site_ids() const;
  std::vector<BiasModel> bias_models() const;
  std::vector<std::size_t> queue_depths() const;
  // registrar_checkpoint.cpp
  void save(CheckpointWriter& w);
  void restore(CheckpointReader& r);

  std::size_t targets_held() {
    wait_idle();
    std::size_t n = 0;
    for (const auto& partition : partitions_) n += partition->targets_held();
    return n;
  }

  RegistrarConfig config_;
  Sink sink_;
  PartSink part_sink_;
  RegistrarCounters counters_;
  std::optional<EpochEstimate> latest_;
  std::optional<SiteRestart> last_site_restart_;
  std::optional<AdsbDisagreement> last_adsb_disagreement_;
  // The fusion terms of evicted targets, summed in target order as they were evicted.
  Information retired_;
  // Every target with a co-observation, sorted by id: the fixed order of the fusion sum.
  std::vector<std::pair<TargetId, const TargetFilter*>> fusion_order_;
  std::map<std::int64_t, std::uint64_t> open_epochs_;  // epoch -> plots queued in it
  // Epochs up to this one may close (the watermark passed them, or a flush); a shard closes
  // them one at a time, each after the FusedState of the one before.
  std::optional<std::int64_t> closable_through_;
  std::optional<std::int64_t> awaiting_;     // a shard: the epoch whose FusedState it waits for
  std::optional<std::int64_t> last_closed_;  // the previous part's epoch
  std::optional<EpochInformation> awaited_part_;

 private:
  struct SiteClock {
    std::uint64_t incarnation = 0;
    bool has_incarnation = false;
    // Incarnations replaced, newest last; kept to refuse their late plots (a few suffice: a
    // site restarts rarely, and an old writer's plots stop soon after it died).
    std::deque<std::uint64_t> past_incarnations;
    std::uint64_t last_sequence = 0;
    bool has_sequence = false;
    std::int64_t latest_stamp_ns = 0;
    bool has_stamp = false;
    bool silent = false;
  };

  std::int64_t epoch_of(std::int64_t stamp_ns) const;
  std::int64_t epoch_end(std::int64_t epoch) const;
  std::optional<std::int64_t> watermark() const;
  void close_ready_epochs();
  void close_allowed_epochs();
  void close_epoch(std::int64_t epoch);
  // close_epoch's phases, in order.
  struct EpochTotals {
    std::uint64_t co_observations = 0;  // applied in the epoch
    std::uint64_t revoked = 0;          // taken back in the epoch
    std::size_t evicted = 0;
  };
  EpochCommand epoch_command(std::int64_t epoch) const;
  void run_partitions(const EpochCommand& command);
  EpochInformation start_part(std::int64_t epoch, const EpochCommand& command) const;
  std::vector<TargetId> retire_evicted();
  EpochTotals merge_partition_results(EpochInformation& part);
  void complete_part(EpochInformation& part, std::uint64_t co_observations, bool whole);
  void send_part(std::int64_t epoch, EpochInformation part);
  void fuse_own_part(std::int64_t epoch, EpochInformation& part);
  bool owns(TargetId target) const {
    return config_.shard_count == 0 ||
           registrar_shard_of(target, config_.shard_count) == config_.shard_index;
  }
  void rebuild_prior();
  PolarConversion conversion() const {
    return config_.debias_conversion ? PolarConversion::debiased : PolarConversion::as_printed;
  }
  void wait_idle();
  void send_outbox(std::size_t partition);
  std::size_t partition_of(TargetId target) const;

  std::vector<std::unique_ptr<SiteModel>> sites_;
  std::unordered_map<SiteId, std::size_t> slot_by_id_;
  std::vector<SiteClock> clocks_;
  Prior prior_;
  Information prior_information_;
  std::vector<std::unique_ptr<TargetPartition>> partitions_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<PartitionEpochResult> partition_results_;
  // Plots waiting to go to each worker: sent in batches, since a queue operation per plot
  // would cost more than the plot's own work.
  std::vector<std::vector<std::pair<TargetId, PendingPlot>>> outbox_;
  std::optional<std::int64_t> next_epoch_;  // lowest epoch not yet closed
  std::optional<std::int64_t> newest_stamp_ns_;
  std::optional<std::int64_t> first_stamp_ns_;
  Eigen::VectorXd linearization_;
  // The gate's: the covariance of linearization_, every site's co-observations so far (by
  // slot), and the threshold by the rows of a co-observation.
  Eigen::MatrixXd linearization_covariance_;
  std::vector<std::uint64_t> site_co_observations_;  // every shard's, from the fusion
  std::uint64_t consistency_generation_ = 0;         // likewise
  std::vector<double> gate_threshold_by_rows_;
  // This registrar's own co-observations per site (a whole registrar: the same as above).
  std::vector<std::uint64_t> own_site_co_observations_;
  // A whole registrar's fusion of its one part (a shard's is in another process).
  Fusion fusion_;
  // A shard's information as of its last change: sent again for an epoch that changed nothing
  // (a whole registrar sums only when something changed, and keeps none).
  std::optional<Information> own_information_;
};

}  // namespace radreg::core
