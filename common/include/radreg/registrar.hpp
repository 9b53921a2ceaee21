#pragma once
// The registration pipeline: plots in, fused bias estimates out. Both the DDS service and the
// offline simulator drive this class, so the same plots give the same estimate.
//
// Event time (DESIGN §3): plots are grouped into epochs by their stamps. An epoch is closed once
// the watermark (the oldest "latest stamp" over the active sites, minus the allowed lateness)
// has passed its end plus the pairing tolerance; its co-observations are then applied and the
// fused estimate is updated. A plot for an epoch already closed is rejected as late. So the
// estimate is a function of the plots, not of their arrival order or of thread timing.
//
// Threading: submit(), register_site() and flush() are called from one thread. With workers > 0
// the per-target filters live in that many shards, each owned by one worker thread; fusion sums
// per-target terms in target-id order, so results are identical for every worker count.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "radreg/information.hpp"
#include "radreg/plot_check.hpp"
#include "radreg/shard.hpp"
#include "radreg/site_model.hpp"
#include "radreg/target_filter.hpp"
#include "radreg/types.hpp"

namespace radreg::core {

struct RegistrarConfig {
  EstimatorKind estimator = EstimatorKind::relinearized;
  int workers = 0;  // 0: everything on the calling thread
  std::int64_t epoch_ns = 1'000'000'000;
  std::int64_t epoch_offset_ns = 0;  // epoch e covers [offset + e*epoch, offset + (e+1)*epoch)
  std::int64_t pairing_tolerance_ns = 50'000'000;
  std::int64_t allowed_lateness_ns = 0;
  // A site whose latest stamp is this far behind the newest stops holding the watermark
  // (event time; 0 = never: a live service decides silence on the wall clock instead, with
  // mark_site_silent()).
  std::int64_t site_timeout_ns = 30'000'000'000;
  std::int64_t max_time_jump_ns = 3'600'000'000'000;
  SiteBias prior_mean{};                  // beta0, the same for every site
  SiteBias prior_sd{2000.0, 0.02, 0.03};  // sqrt(diag(P0)) per site
  bool per_target_estimates = true;
};

// Throw std::invalid_argument naming the bad field.
void validate(const RegistrarConfig& config);
void validate(const SiteDescriptor& site);

struct EpochEstimate {
  std::int64_t epoch_index = 0;
  std::int64_t stamp_ns = 0;  // end of the epoch
  std::vector<SiteId> sites;  // slot order: bias rows [3i, 3i+3) belong to sites[i]
  Estimate fused;
  std::size_t targets_used = 0;
  std::uint64_t pairs_used = 0;  // since start
  std::uint64_t pairs_in_epoch = 0;
  std::vector<TargetEstimate> targets;  // targets with new pairs in this epoch, by id
};

struct RegistrarCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  RejectCounts rejected{};
  std::uint64_t pairs = 0;
  std::uint64_t unpaired_plots = 0;
  std::uint64_t epochs_closed = 0;
  std::uint64_t rejected_total() const;
};

enum class SiteRegistration { added, unchanged, updated };

class Registrar {
 public:
  using Sink = std::function<void(const EpochEstimate&)>;

  Registrar(const RegistrarConfig& config, Sink sink);
  ~Registrar();
  Registrar(const Registrar&) = delete;
  Registrar& operator=(const Registrar&) = delete;

  // Throws std::invalid_argument for an invalid descriptor (non-finite, sigma <= 0, ...).
  SiteRegistration register_site(const SiteDescriptor& site);
  // Validates and queues one plot; closes the epochs the watermark has passed (sink called).
  std::optional<RejectReason> submit(const Plot& plot);
  // Closes every epoch still open: the end of a finite stream.
  void flush();
  // The site stops holding the watermark until its next accepted plot (it fell silent).
  void mark_site_silent(const SiteId& id);

  const RegistrarCounters& counters() const { return counters_; }
  const std::optional<EpochEstimate>& latest() const { return latest_; }
  std::vector<SiteId> site_ids() const;
  const SiteModel* site(const SiteId& id) const;
  std::size_t active_targets() const { return fusion_order_.size(); }
  bool has_open_epochs() const { return !open_epochs_.empty(); }
  // Per worker: plots submitted and not yet in the worker's shard (empty when inline).
  std::vector<std::size_t> queue_depths() const;
  const RegistrarConfig& config() const { return config_; }

 private:
  class WorkerPool;
  struct SiteClock {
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
  void close_epoch(std::int64_t epoch);
  void rebuild_prior();
  void wait_idle();
  std::size_t shard_of(TargetId target) const;

  RegistrarConfig config_;
  Sink sink_;
  std::vector<std::unique_ptr<SiteModel>> sites_;
  std::unordered_map<SiteId, std::size_t> slot_by_id_;
  std::vector<SiteClock> clocks_;
  Prior prior_;
  Information prior_information_;
  std::vector<std::unique_ptr<Shard>> shards_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<ShardEpochResult> shard_results_;
  // Every target with a co-observation, sorted by id: the fixed order of the fusion sum.
  std::vector<std::pair<TargetId, const TargetFilter*>> fusion_order_;
  // Plots waiting to go to each worker: sent in batches, since a queue operation per plot
  // would cost more than the plot's own work.
  std::vector<std::vector<std::pair<TargetId, PendingPlot>>> outbox_;
  void send_outbox(std::size_t shard);
  std::map<std::int64_t, std::uint64_t> open_epochs_;  // epoch -> plots queued in it
  std::optional<std::int64_t> next_epoch_;             // lowest epoch not yet closed
  std::optional<std::int64_t> newest_stamp_ns_;
  std::optional<std::int64_t> first_stamp_ns_;
  Eigen::VectorXd linearization_;
  RegistrarCounters counters_;
  std::optional<EpochEstimate> latest_;
};

}  // namespace radreg::core
