#pragma once
// The targets one worker owns: their pending plots, the pairing of those plots into
// co-observations, and their filters. A partition is touched by one thread at a time only.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "aligned_unit.hpp"
#include "radreg/core/alignment.hpp"
#include "radreg/core/checkpoint.hpp"
#include "radreg/core/epoch_estimate.hpp"
#include "radreg/core/gate.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/site_model.hpp"
#include "radreg/core/target_filter.hpp"
#include "radreg/core/track_history.hpp"

namespace radreg::core {

// A plot as the engine keeps it: its measurement as SiteMeasurement holds one (observation.hpp).
struct PendingPlot {
  std::int64_t stamp_ns = 0;
  int slot = 0;
  std::uint64_t sequence = 0;
  Eigen::Vector3d polar = Eigen::Vector3d::Zero();
  double horizontal_sd_m = 0.0;  // adsb: the report's; 0: the site's
};

// A plot of a provisional co-observation, to form it again.
struct MeasuredPlot {
  int slot = 0;
  Eigen::Vector3d polar = Eigen::Vector3d::Zero();
  double horizontal_sd_m = 0.0;
  Eigen::Vector3d velocity_ecef = Eigen::Vector3d::Zero();
  double lead_s = 0.0;
};

// A co-observation applied before the gate could act on its sites, and its plots, to form it
// again at a later estimate.
struct ProvisionalCoObservation {
  InformationTerm applied;                       // what it added, to take back
  std::vector<MeasuredPlot> plots;               // reference first
  std::shared_ptr<const UnitRecipe> aligned;     // set for an aligned unit: its recipe
  std::shared_ptr<const WhitenedUnit> whitened;  // and what its successor was whitened on
  std::vector<int> counted_slots;                // the sites it counted for
};

// A target's chain of aligned co-observations (alignment.hpp): its knot site, the last knot
// plot, and the last unit applied, which the next one is whitened against.
struct AlignmentChain {
  enum class Tail { none, plain, whitened };
  int knot_slot = -1;  // -1: not chosen yet
  bool has_knot = false;
  PendingPlot last_knot;
  BiasVector last_knot_lin = BiasVector::Zero();  // the bias it was linearised at
  Tail tail = Tail::none;
  UnitRecipe plain;  // Tail::plain: the unit, whitened only if the next one shares its knot
  std::shared_ptr<const WhitenedUnit> whitened;  // Tail::whitened

  void reset() {
    knot_slot = -1;
    has_knot = false;
    tail = Tail::none;
    whitened.reset();
  }
};

struct TargetState {
  explicit TargetState(EstimatorKind kind, const Prior& prior) : filter(kind, prior) {}
  std::vector<PendingPlot> pending;  // sorted by (stamp, slot, sequence)
  std::int64_t last_stamp_ns = 0;    // of its latest plot
  TargetFilter filter;
  // In the registrar's fusion order: set once, when its first co-observation is applied (a
  // target whose provisional ones were all taken back stays there, with no information).
  bool in_fusion = false;
  AlignmentChain chain;
  TrackHistory track;  // kept when a site estimates its time bias
  int co_observations_in_epoch = 0;
  // Applied before the gate could act on their sites: tested again once it can.
  std::vector<ProvisionalCoObservation> provisional;
  // The consistency test's window: the last gated innovations, each its NIS and dimension
  // and, with an altimeter offset, its OffsetTerms (gate.hpp): the offset is this target's for
  // every innovation of the window, so the test eliminates it once for all of them.
  struct ConsistencyEntry {
    double nis = 0.0;
    int dof = 0;
    OffsetTerms offset;
  };
  std::deque<ConsistencyEntry> consistency;
  std::uint64_t consistency_epoch = 0;  // the generation the window belongs to
};

// What closing one epoch did in one partition.
struct PartitionEpochResult {
  std::uint64_t co_observations = 0;  // applied
  std::uint64_t gated = 0;            // formed, and refused by the gate
  std::uint64_t revoked = 0;          // provisional ones taken back (also counted in gated)
  std::vector<TargetId> excluded;     // targets that failed the consistency test in this epoch
  // Of those, the ones whose failing co-observation held an ADS-B report: the target's own
  // position disagrees with the radars' (a bad NACp, spoofing, a wrong address), with the
  // station's slot.
  std::vector<std::pair<TargetId, int>> adsb_disagreements;
  std::uint64_t unpaired_plots = 0;  // plots no other site saw within the tolerance
  // Targets whose first co-observation came in this epoch, by id; the filter lives as long as
  // the partition.
  std::vector<std::pair<TargetId, const TargetFilter*>> new_targets;
  std::vector<TargetEstimate> updated;  // targets with new co-observations
  // Targets evicted (no plot for the target timeout), by id, with their fusion terms; their
  // filters are gone.
  std::vector<std::pair<TargetId, Information>> evicted;
  std::vector<std::int64_t> site_co_observations;  // per slot: applied minus taken back
  // Change detection on: the evidence of a step in the sites' biases (change_evidence.hpp),
  // from every co-observation formed, refused ones included.
  ChangeEvidence change_evidence;
};

struct EpochCommand {
  std::int64_t epoch_end_ns = 0;  // plots stamped before this are anchors
  std::int64_t pairing_tolerance_ns = 0;
  const AlignmentSettings* alignment = nullptr;    // null: pairing within the tolerance
  double manoeuvre_variance = 0.0;                 // (m/s^2)^2, per axis
  const Eigen::VectorXd* linearization = nullptr;  // per-site bias for relinearized
  bool per_target_estimates = false;
  // The gate, when on: the covariance of the linearisation point, every site's co-observations
  // so far, and the threshold by the number of rows of a co-observation.
  const GateSettings* gate = nullptr;
  const Eigen::MatrixXd* linearization_covariance = nullptr;
  const std::vector<std::uint64_t>* site_co_observations = nullptr;
  const std::vector<double>* gate_threshold_by_rows = nullptr;  // longer ones computed
  // Counts the exclusions so far: when it changes every consistency window restarts, as their
  // innovations were measured against an estimate the excluded target had pulled.
  std::uint64_t consistency_generation = 0;
  // Change detection: linearization and linearization_covariance are set.
  bool change_evidence = false;
  std::int64_t target_timeout_ns = 0;  // 0: never evict
};

class TargetPartition {
 public:
  TargetPartition(EstimatorKind kind, const std::vector<std::unique_ptr<SiteModel>>* sites,
                  const Prior* prior);

  void add_plot(TargetId target, const PendingPlot& plot);
  void close_epoch(const EpochCommand& command, PartitionEpochResult& result);
  // After a site registration: every filter grows to the prior's dimension.
  void resize_filters();
  std::size_t targets_held() const { return targets_.size(); }

  // Checkpoint (target_partition_checkpoint.cpp). Every target held, by id.
  std::vector<std::pair<TargetId, const TargetState*>> targets_by_id() const;
  static void save_target(const TargetState& state, CheckpointWriter& w);
  // Reads a target saved by save_target into this partition; throws CheckpointError.
  const TargetState& restore_target(TargetId id, CheckpointReader& r);

 private:
  // Whether the gate acts on every site of the co-observation.
  template <class Slots>
  bool gate_active(const Slots& slots, const EpochCommand& command) const;
  // The co-observation's normalised innovation when the gate acts on it, else -1.
  template <int K>
  double gate_nis(const CoObservation<K>& obs, const EpochCommand& command) const;
  // Adds the co-observation's evidence of a step in its sites' biases (change detection).
  template <int K>
  void gather_evidence(const CoObservation<K>& obs, const EpochCommand& command,
                       PartitionEpochResult& result) const;
  // Adds a gated innovation to the target's consistency window; true when the target fails.
  bool inconsistent(TargetState& state, double nis, int rows, const EpochCommand& command) const;
  // Tests the provisional co-observations whose sites the gate now acts on.
  void review_provisional(const EpochCommand& command, PartitionEpochResult& result);
  // Evicts the targets without a plot for the target timeout, with nothing waiting.
  void evict(const EpochCommand& command, PartitionEpochResult& result);
  // Groups the target's plots of the closing epoch into co-observations and applies them.
  void apply_co_observations(TargetState& state, const EpochCommand& command,
                             PartitionEpochResult& result);
  // The same with time alignment: plots tied to the knot site's plots.
  void apply_aligned(TargetState& state, const EpochCommand& command, PartitionEpochResult& result);
  // Forms the unit closed by the knot plot pending[knot], with the plots simultaneous with it
  // in [run_begin, run_end) and those since the last knot.
  void close_unit(TargetState& state, std::size_t run_begin, std::size_t run_end, std::size_t knot,
                  const EpochCommand& command, PartitionEpochResult& result);
  // close_unit's parts.
  std::size_t gather_unit_plots(TargetState& state, std::size_t run_begin, std::size_t run_end,
                                std::size_t knot, const EpochCommand& command,
                                PartitionEpochResult& result);
  void close_simultaneous_unit(TargetState& state, std::size_t knot, const EpochCommand& command,
                               PartitionEpochResult& result);
  void close_interpolated_unit(TargetState& state, const PendingPlot& right,
                               std::size_t interpolated, const EpochCommand& command,
                               PartitionEpochResult& result);
  // Whether a co-observation with this normalised innovation (-1: gate not acting) and rows
  // may be applied; counts what is refused and runs the consistency test.
  static int adsb_slot_of(const std::vector<SiteMeasurement>& plots);  // -1: none
  // `adsb_slot`: the slot of an ADS-B station among the co-observation's plots, or -1.
  bool admit(TargetState& state, double nis, int rows, int adsb_slot, const EpochCommand& command,
             PartitionEpochResult& result);
  // group_ from the pending plots group_index_ points at, in slot order (reference first).
  void group_plots(const std::vector<PendingPlot>& pending, const EpochCommand& command);
  // Whether the simultaneous group in group_ is formed with the target's position eliminated
  // (group_information.hpp) rather than as stacked differences.
  bool uses_group_information() const;
  // Builds the co-observation of group_ (reference first) and applies it if admitted.
  bool offer_group(TargetState& state, const EpochCommand& command, PartitionEpochResult& result);
  // Forms the aligned unit and applies it if admitted; `whitened` gets what the next unit needs.
  bool offer_unit(TargetState& state, const UnitRecipe& recipe, const EpochCommand& command,
                  PartitionEpochResult& result, const std::shared_ptr<WhitenedUnit>& whitened);
  // The same for a group in position-eliminated form; its gain is cached per set of sites.
  double gate_nis(const GroupInformation& group, const EpochCommand& command);
  double group_nis(const GroupInformation& group, const EpochCommand& command);
  // The same for a whitened aligned unit with its compact information; the inverse of the
  // fused covariance on its sites is cached per set of sites.
  double gate_nis(const GroupObservation& whitened, const InformationTerm& term,
                  const EpochCommand& command);
  double whitened_nis(const GroupObservation& whitened, const InformationTerm& term,
                      const EpochCommand& command);
  double gate_threshold(int rows, const EpochCommand& command) const;
  BiasVector lin_bias(int slot, const EpochCommand& command) const;
  // With a site that estimates its time bias: adds `plot` (if any) to the target's track, at
  // the position its site's linearisation bias puts it, and sets every plot's velocity in
  // `plots` from the track's points stamped before `before_ns`. False when there is no
  // velocity yet and a plot's site estimates its time bias: the co-observation cannot be
  // formed.
  bool track_velocity(TargetState& state, const PendingPlot* plot, std::int64_t before_ns,
                      std::span<SiteMeasurement> plots, const EpochCommand& command) const;
  // The plot of group_index_ the track follows (its site), or nullptr.
  const PendingPlot* track_plot(const TargetState& state) const;

  EstimatorKind kind_;
  const std::vector<std::unique_ptr<SiteModel>>* sites_;
  bool tracks_velocity_ = false;  // some site estimates its time bias
  // Of the co-observation the gate judged last: its terms on the altimeter offset (prior 0:
  // none), for the consistency window.
  mutable OffsetTerms last_offset_;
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
  std::vector<bool> used_;
  std::vector<int> counted_;
  std::vector<std::pair<const WhitenedUnit*, std::shared_ptr<const WhitenedUnit>>> reformed_;
  UnitRecipe unit_;
  GroupObservation group_observation_;
  PairObservation pair_observation_;
  GroupInformation group_information_;
  // The gate's gain of each set of sites seen together in this epoch (group_information.hpp):
  // it depends on the fused covariance only, which is fixed while an epoch closes.
  std::map<std::vector<int>, Eigen::MatrixXd> gains_;
  std::map<std::vector<int>, Eigen::MatrixXd> precisions_;  // for whitened units, likewise
};

}  // namespace radreg::core
