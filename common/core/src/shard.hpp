#pragma once
// The targets one worker owns: their pending plots, the pairing of those plots into
// co-observations, and their filters. A shard is touched by one thread at a time only.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "radreg/core/gate.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/core/site_model.hpp"
#include "radreg/core/target_filter.hpp"

namespace radreg::core {

struct PendingPlot {
  std::int64_t stamp_ns = 0;
  int slot = 0;
  std::uint64_t sequence = 0;
  Eigen::Vector3d polar = Eigen::Vector3d::Zero();
};

// A co-observation applied before the gate could act on its sites, and its plots, to form it
// again at a later estimate.
struct ProvisionalCoObservation {
  GroupObservation applied;
  std::vector<std::pair<int, Eigen::Vector3d>> plots;  // slot, measured polar; reference first
};

struct TargetState {
  explicit TargetState(EstimatorKind kind, const Prior& prior) : filter(kind, prior) {}
  std::vector<PendingPlot> pending;  // sorted by (stamp, slot, sequence)
  TargetFilter filter;
  int co_observations_in_epoch = 0;
  // Applied before the gate could act on their sites: tested again once it can.
  std::vector<ProvisionalCoObservation> provisional;
  // The consistency test's window: the last gated innovations (NIS, its dimension).
  std::deque<std::pair<double, int>> consistency;
  double consistency_nis = 0.0;
  int consistency_dof = 0;
  std::uint64_t consistency_epoch = 0;  // the generation the window belongs to
};

// What closing one epoch did in one shard.
struct ShardEpochResult {
  std::uint64_t co_observations = 0;  // applied
  std::uint64_t gated = 0;            // formed, and refused by the gate
  std::uint64_t revoked = 0;          // provisional ones taken back (also counted in gated)
  std::vector<TargetId> excluded;     // targets that failed the consistency test in this epoch
  std::uint64_t unpaired_plots = 0;   // plots no other site saw within the tolerance
  // Targets whose first co-observation came in this epoch, by id; the filter lives as long as
  // the shard.
  std::vector<std::pair<TargetId, const TargetFilter*>> new_targets;
  std::vector<TargetEstimate> updated;             // targets with new co-observations
  std::vector<std::int64_t> site_co_observations;  // per slot: applied minus taken back
};

struct EpochCommand {
  std::int64_t epoch_end_ns = 0;  // plots stamped before this are anchors
  std::int64_t pairing_tolerance_ns = 0;
  const Eigen::VectorXd* linearization = nullptr;  // per-site bias for relinearized
  bool per_target_estimates = false;
  // The gate, when on: the covariance of the linearisation point, every site's co-observations
  // so far, and the threshold by the number of rows of a co-observation.
  const GateSettings* gate = nullptr;
  const Eigen::MatrixXd* linearization_covariance = nullptr;
  const std::vector<std::uint64_t>* site_co_observations = nullptr;
  const std::vector<double>* gate_threshold_by_rows = nullptr;
  // Counts the exclusions so far: when it changes every consistency window restarts, as their
  // innovations were measured against an estimate the excluded target had pulled.
  std::uint64_t consistency_generation = 0;
};

class Shard {
 public:
  Shard(EstimatorKind kind, const std::vector<std::unique_ptr<SiteModel>>* sites,
        const Prior* prior);

  void add_plot(TargetId target, const PendingPlot& plot);
  void close_epoch(const EpochCommand& command, ShardEpochResult& result);
  // After a site registration: every filter grows to the prior's dimension.
  void resize_filters();

 private:
  // Whether the gate acts on every site of the co-observation.
  template <int K>
  bool gate_active(const CoObservation<K>& obs, const EpochCommand& command) const;
  // The co-observation's normalised innovation when the gate acts on it, else -1.
  template <int K>
  double gate_nis(const CoObservation<K>& obs, const EpochCommand& command) const;
  // Adds a gated innovation to the target's consistency window; true when the target fails.
  bool inconsistent(TargetState& state, double nis, int rows, const EpochCommand& command) const;
  // Tests the provisional co-observations whose sites the gate now acts on.
  void review_provisional(const EpochCommand& command, ShardEpochResult& result);
  // Groups the target's plots of the closing epoch into co-observations and applies them.
  void apply_co_observations(TargetState& state, const EpochCommand& command,
                             ShardEpochResult& result);

  EstimatorKind kind_;
  const std::vector<std::unique_ptr<SiteModel>>* sites_;
  const Prior* prior_;
  // Node-based: TargetState addresses stay valid, so with_pending_ and the registrar's fusion
  // list can point at them.
  std::unordered_map<TargetId, TargetState> targets_;
  std::vector<std::pair<TargetId, TargetState*>> with_pending_;  // targets holding pending plots
  std::vector<std::pair<TargetId, TargetState*>> with_provisional_;
  TargetId id_of_current_ = 0;  // the target apply_co_observations works on
  // Scratch, kept to avoid allocation per epoch.
  std::vector<SiteMeasurement> group_;
  std::vector<std::size_t> group_index_;
  GroupObservation group_observation_;
  PairObservation pair_observation_;
};

}  // namespace radreg::core
