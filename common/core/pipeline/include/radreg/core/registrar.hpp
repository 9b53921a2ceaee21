#pragma once
// The registration pipeline: plots in, fused bias estimates out. Both the DDS service and the
// offline simulator drive this class, so the same plots give the same estimate.
//
// Event time (docs/design.md §2): plots are grouped into epochs by their stamps. An epoch is
// closed once the watermark (the oldest "latest stamp" over the active sites, minus the allowed
// lateness) has passed its end plus the pairing tolerance; its co-observations are then applied
// and the fused estimate is updated. A plot for an epoch already closed is rejected as late. So
// the estimate is a function of the plots, not of their arrival order or of thread timing.
//
// Threading: every member is called from one thread. With workers > 0 the per-target filters
// live in that many partitions, each owned by one worker thread; fusion sums per-target terms in
// target-id order, so results are identical for every worker count.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/epoch_estimate.hpp"
#include "radreg/core/plot_check.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

struct EpochInformation;
struct FusedState;

struct RegistrarCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  RejectCounts rejected{};
  std::uint64_t co_observations = 0;
  std::uint64_t gated = 0;             // co-observations the gate refused
  std::uint64_t excluded_targets = 0;  // targets the consistency test excluded from the fusion
  // Of those, the ones whose ADS-B reports disagreed with the radars (the failing
  // co-observation held a report).
  std::uint64_t adsb_disagreements = 0;
  std::uint64_t bias_changes = 0;     // site bias changes detected
  std::uint64_t site_restarts = 0;    // new incarnations of sites already heard from
  std::uint64_t evicted_targets = 0;  // targets without a plot for the target timeout
  std::uint64_t unpaired_plots = 0;   // plots no other site saw within the tolerance
  std::uint64_t epochs_closed = 0;
  std::uint64_t rejected_total() const;
};

enum class SiteRegistration { added, unchanged, updated };

// A site whose plots came from a new incarnation of its process (a restart): its sequence
// numbers start again, and plots of the incarnation before are stale from now on.
struct SiteRestart {
  SiteId site;
  std::uint64_t previous_incarnation = 0;
  std::uint64_t incarnation = 0;
  std::int64_t stamp_ns = 0;  // of the new incarnation's first plot
};

// The latest target excluded because its ADS-B reports disagree with the radars.
struct AdsbDisagreement {
  TargetId target = 0;
  SiteId station;
  std::int64_t epoch_index = 0;
};

class Registrar {
 public:
  using Sink = std::function<void(const EpochEstimate&)>;
  using PartSink = std::function<void(const EpochInformation&)>;

  // Throws std::invalid_argument naming every bad field of the config. A shard
  // (config.shard_count > 0) gives each closed epoch's information to `parts` and calls no
  // Sink: the fusion is elsewhere (fusion.hpp).
  Registrar(const RegistrarConfig& config, Sink sink, PartSink parts = {});
  ~Registrar();
  Registrar(const Registrar&) = delete;
  Registrar& operator=(const Registrar&) = delete;

  // Throws std::invalid_argument for an invalid descriptor (non-finite, sigma <= 0, ...).
  SiteRegistration register_site(const SiteDescriptor& site);
  // Validates and queues one plot; closes the epochs the watermark has passed (sink called).
  // Returns why the plot was rejected, or nothing when it was accepted.
  std::optional<RejectReason> submit(const Plot& plot);
  // Closes every epoch still open: the end of a finite stream.
  void flush();
  // The site stops holding the watermark until its next accepted plot (it fell silent).
  void mark_site_silent(const SiteId& id);
  // A shard: after each closed epoch it waits for that epoch's FusedState before it closes the
  // next (plots are taken meanwhile). Returns false for a state it does not wait for (another
  // epoch: a duplicate, or one a restarted shard has passed); throws FusionProblem for one of
  // other sites. The awaited state closes the epochs held since, as far as the next part.
  bool apply_fused_state(const FusedState& state);
  // A shard: the epoch whose FusedState it waits for, and the part it sent for it (without its
  // targets), kept in the checkpoint: a restarted shard sends it again, in case the fusion
  // node never got it.
  std::optional<std::int64_t> awaited_epoch() const;
  const EpochInformation* awaited_part() const;

  const RegistrarCounters& counters() const;
  const std::optional<EpochEstimate>& latest() const;
  const std::optional<SiteRestart>& last_site_restart() const;
  const std::optional<AdsbDisagreement>& last_adsb_disagreement() const;
  std::vector<SiteId> site_ids() const;
  std::size_t active_targets() const;  // targets with a co-observation, not excluded
  std::size_t targets_held() const;    // targets in memory (not evicted), with or without one
  // Epochs with plots that the watermark has not yet allowed to close (flush closes them).
  bool has_open_epochs() const;
  // Per worker: plots submitted and not yet in the worker's shard (empty when inline).
  std::vector<std::size_t> queue_depths() const;

  // Checkpoint (checkpoint.hpp): everything the registrar holds (sites, sequences per site and
  // incarnation, pending plots, filters, alignment chains, the fused estimate, counters), so
  // that a Registrar of the same config restores it and goes on as if it had never stopped:
  // the same plots after it give the same estimates. Waits for the workers.
  void save(CheckpointWriter& w);
  // Only into a Registrar that has seen no site and no plot. Throws CheckpointError when the
  // record is damaged or was written with another engine config (naming the field and both
  // values; the worker count may differ); this Registrar must then be discarded.
  void restore(CheckpointReader& r);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace radreg::core
