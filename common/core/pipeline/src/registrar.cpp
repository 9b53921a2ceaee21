#include "radreg/core/registrar.hpp"

#include <algorithm>
#include <deque>
#include <latch>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "radreg/core/atmosphere.hpp"
#include "radreg/core/chi_square.hpp"
#include "radreg/core/elevation_of_height.hpp"
#include "radreg/core/hash.hpp"
#include "radreg/core/site_kind.hpp"
#include "radreg/core/site_model.hpp"
#include "registrar_impl.hpp"

namespace radreg::core {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

constexpr std::size_t kBatch = 256;

}  // namespace

std::uint64_t RegistrarCounters::rejected_total() const {
  std::uint64_t n = 0;
  for (auto c : rejected) n += c;
  return n;
}

Registrar::Impl::Impl(const RegistrarConfig& config, Sink sink, PartSink parts)
    : config_(config), sink_(std::move(sink)), part_sink_(std::move(parts)), fusion_(config) {
  validate(config_);
  rebuild_prior();
  const int partition_count = std::max(1, config_.workers);
  for (int i = 0; i < partition_count; ++i) {
    partitions_.push_back(std::make_unique<TargetPartition>(config_.estimator, &sites_, &prior_));
  }
  partition_results_.resize(partitions_.size());
  outbox_.resize(partitions_.size());
  if (config_.workers > 0) pool_ = std::make_unique<WorkerPool>(partitions_);
}

void Registrar::Impl::rebuild_prior() {
  const int n = static_cast<int>(sites_.size()) * kBiasPerSite;
  prior_ = make_prior(config_.prior_mean, config_.prior_sd, bias_models());
  prior_information_ = prior_.information();
  retired_.resize(n);
  grow_with_prior(linearization_, linearization_covariance_, prior_);
  site_co_observations_.resize(sites_.size(), 0);
  own_site_co_observations_.resize(sites_.size(), 0);
  if (own_information_) own_information_->resize(n);
  fusion_.set_sites(site_ids(), bias_models());
  gate_threshold_by_rows_.assign(static_cast<std::size_t>(n) + 1, 0.0);
  for (int rows = 1; rows <= n; ++rows) {
    gate_threshold_by_rows_[static_cast<std::size_t>(rows)] =
        chi_square_quantile(rows, config_.gate.probability);
  }
}

SiteRegistration Registrar::Impl::register_site(const SiteDescriptor& d) {
  validate(d);
  if (config_.estimator == EstimatorKind::paper && !d.bias_model.polar_only())
    throw std::invalid_argument("site " + d.site_id + ": bias_model " + to_string(d.bias_model) +
                                " needs the relinearized estimator (the paper's per-target "
                                "filter estimates every parameter of every site)");
  wait_idle();
  auto it = slot_by_id_.find(d.site_id);
  if (it != slot_by_id_.end()) {
    SiteModel& existing = *sites_[it->second];
    const auto& e = existing.descriptor;
    if (e.kind != d.kind || e.bias_model != d.bias_model)
      throw std::invalid_argument(
          "site " + d.site_id + ": kind " + std::string(to_string(d.kind)) + ", bias_model " +
          to_string(d.bias_model) + " where it was registered as " +
          std::string(to_string(e.kind)) + ", " + to_string(e.bias_model) +
          ": what a site estimates cannot change while the registrar holds it (start afresh)");
    if (e.lat_deg == d.lat_deg && e.lon_deg == d.lon_deg && e.height_m == d.height_m &&
        e.sigma_range_m == d.sigma_range_m && e.sigma_azimuth_rad == d.sigma_azimuth_rad &&
        e.sigma_elevation_rad == d.sigma_elevation_rad && e.scan_period_s == d.scan_period_s &&
        e.sigma_horizontal_m == d.sigma_horizontal_m && e.sigma_vertical_m == d.sigma_vertical_m &&
        e.atmosphere == d.atmosphere && e.sigma_baro_m == d.sigma_baro_m &&
        e.altitude_resolution_m == d.altitude_resolution_m) {
      return SiteRegistration::unchanged;
    }
    existing = SiteModel(d, existing.slot, conversion());
    return SiteRegistration::updated;
  }
  const int slot = static_cast<int>(sites_.size());
  sites_.push_back(std::make_unique<SiteModel>(d, slot, conversion()));
  slot_by_id_.emplace(d.site_id, static_cast<std::size_t>(slot));
  clocks_.emplace_back();
  rebuild_prior();
  for (auto& partition : partitions_) partition->resize_filters();
  return SiteRegistration::added;
}

std::int64_t Registrar::Impl::epoch_of(std::int64_t stamp_ns) const {
  return floor_div(stamp_ns - config_.epoch_offset_ns, config_.epoch_ns);
}

std::int64_t Registrar::Impl::epoch_end(std::int64_t epoch) const {
  return config_.epoch_offset_ns + (epoch + 1) * config_.epoch_ns;
}

std::size_t Registrar::Impl::partition_of(TargetId target) const {
  return static_cast<std::size_t>(splitmix64(target) % partitions_.size());
}

std::optional<RejectReason> Registrar::Impl::submit(const Plot& plot) {
  ++counters_.received;
  const auto reject = [this](RejectReason r) {
    ++counters_.rejected[static_cast<std::size_t>(r)];
    return std::optional<RejectReason>(r);
  };
  auto it = slot_by_id_.find(plot.site_id);
  const SiteKind kind =
      it == slot_by_id_.end() ? SiteKind::radar_3d : sites_[it->second]->descriptor.kind;
  if (auto bad = check_plot_values(plot, kind)) return reject(*bad);
  if (it == slot_by_id_.end()) return reject(RejectReason::unknown_site);
  const SiteModel& site = *sites_[it->second];
  double height_m = 0.0;  // 2d: the target's, from its altitude report
  if (kind == SiteKind::radar_2d) {
    height_m = height_of_pressure_altitude(plot.pressure_altitude_m, site.descriptor.atmosphere);
    const auto elevation =
        elevation_of_height(site.frame, plot.range_m, plot.azimuth_rad, height_m);
    if (!elevation || *elevation > kMax2dElevationRad)
      return reject(RejectReason::altitude_out_of_range);
  }
  SiteClock& clock = clocks_[it->second];
  if (clock.has_incarnation && plot.incarnation != clock.incarnation) {
    const auto& past = clock.past_incarnations;
    if (std::find(past.begin(), past.end(), plot.incarnation) != past.end())
      return reject(RejectReason::stale_incarnation);
    // The site's process started again: duplicates and order are judged per incarnation.
    clock.past_incarnations.push_back(clock.incarnation);
    if (clock.past_incarnations.size() > kPastIncarnations) clock.past_incarnations.pop_front();
    last_site_restart_ =
        SiteRestart{plot.site_id, clock.incarnation, plot.incarnation, plot.stamp_ns};
    ++counters_.site_restarts;
    clock.has_sequence = false;
  }
  clock.incarnation = plot.incarnation;
  clock.has_incarnation = true;
  if (clock.has_sequence && plot.sequence <= clock.last_sequence) {
    return reject(plot.sequence == clock.last_sequence ? RejectReason::duplicate_sequence
                                                       : RejectReason::stale_sequence);
  }
  if (newest_stamp_ns_) {
    // Both stamps lie within kMaxStampNs of zero (check_plot_values), so this cannot overflow.
    const std::int64_t jump = plot.stamp_ns - *newest_stamp_ns_;
    if (jump > config_.max_time_jump_ns || jump < -config_.max_time_jump_ns) {
      return reject(RejectReason::time_jump);
    }
  }
  const std::int64_t epoch = epoch_of(plot.stamp_ns);
  if (next_epoch_ && epoch < *next_epoch_) return reject(RejectReason::late);

  ++counters_.accepted;
  clock.last_sequence = plot.sequence;
  clock.has_sequence = true;
  clock.silent = false;
  if (!clock.has_stamp || plot.stamp_ns > clock.latest_stamp_ns) {
    clock.latest_stamp_ns = plot.stamp_ns;
    clock.has_stamp = true;
  }
  if (!newest_stamp_ns_ || plot.stamp_ns > *newest_stamp_ns_) newest_stamp_ns_ = plot.stamp_ns;
  if (!first_stamp_ns_) first_stamp_ns_ = plot.stamp_ns;
  ++open_epochs_[epoch];
  // Another shard's target: it counted for the clocks and epochs above, which every shard
  // must share, and goes no further here.
  if (!owns(plot.target_id)) {
    close_ready_epochs();
    return std::nullopt;
  }

  PendingPlot pending{plot.stamp_ns, static_cast<int>(it->second), plot.sequence,
                      Eigen::Vector3d(plot.range_m, plot.azimuth_rad, plot.elevation_rad)};
  if (kind == SiteKind::adsb) {
    pending.polar << plot.lat_deg * kDegToRad, plot.lon_deg * kDegToRad, plot.height_m;
    pending.horizontal_sd_m = plot.horizontal_sd_m;
  } else if (kind == SiteKind::radar_2d) {
    pending.polar[2] = height_m;
  }
  const std::size_t partition = partition_of(plot.target_id);
  if (pool_) {
    outbox_[partition].emplace_back(plot.target_id, pending);
    if (outbox_[partition].size() >= kBatch) send_outbox(partition);
  } else {
    partitions_[partition]->add_plot(plot.target_id, pending);
  }
  close_ready_epochs();
  return std::nullopt;
}

std::optional<std::int64_t> Registrar::Impl::watermark() const {
  if (!newest_stamp_ns_) return std::nullopt;
  std::optional<std::int64_t> oldest;
  for (const SiteClock& c : clocks_) {
    if (c.silent) continue;
    // A registered site that has sent nothing yet may start with plots older than any seen so
    // far (its radar's scan began before the others' first plots arrived). It holds every epoch
    // open until its first plot, its silence, or its timeout counted from the first stamp seen.
    const std::int64_t latest = c.has_stamp ? c.latest_stamp_ns : *first_stamp_ns_;
    if (config_.site_timeout_ns > 0 && latest < *newest_stamp_ns_ - config_.site_timeout_ns)
      continue;
    if (!c.has_stamp) return std::nullopt;
    if (!oldest || latest < *oldest) oldest = latest;
  }
  if (!oldest) return std::nullopt;
  return *oldest - config_.allowed_lateness_ns;
}

void Registrar::Impl::close_ready_epochs() {
  const auto mark = watermark();
  if (!mark) return;
  const std::int64_t closable =
      floor_div(*mark - config_.pairing_tolerance_ns - config_.epoch_offset_ns, config_.epoch_ns) -
      1;
  if (!closable_through_ || closable > *closable_through_) closable_through_ = closable;
  if (!next_epoch_ || closable + 1 > *next_epoch_) next_epoch_ = closable + 1;
  close_allowed_epochs();
}

void Registrar::Impl::close_allowed_epochs() {
  while (!awaiting_ && closable_through_ && !open_epochs_.empty() &&
         open_epochs_.begin()->first <= *closable_through_) {
    const std::int64_t epoch = open_epochs_.begin()->first;
    open_epochs_.erase(open_epochs_.begin());
    close_epoch(epoch);
  }
}

void Registrar::Impl::flush() {
  if (open_epochs_.empty()) return;
  const std::int64_t last = open_epochs_.rbegin()->first;
  if (!closable_through_ || last > *closable_through_) closable_through_ = last;
  if (!next_epoch_ || last + 1 > *next_epoch_) next_epoch_ = last + 1;
  close_allowed_epochs();
}

void Registrar::Impl::send_outbox(std::size_t partition) {
  if (outbox_[partition].empty()) return;
  WorkerPool::Task task;
  task.kind = WorkerPool::Task::Kind::plots;
  task.plots.swap(outbox_[partition]);
  outbox_[partition].reserve(kBatch);
  pool_->push(partition, std::move(task));
}

void Registrar::Impl::mark_site_silent(const SiteId& id) {
  auto it = slot_by_id_.find(id);
  if (it == slot_by_id_.end() || clocks_[it->second].silent) return;
  clocks_[it->second].silent = true;
  close_ready_epochs();
}

void Registrar::Impl::wait_idle() {
  if (!pool_) return;
  for (std::size_t i = 0; i < outbox_.size(); ++i) send_outbox(i);
  std::latch done(static_cast<std::ptrdiff_t>(pool_->size()));
  for (std::size_t i = 0; i < pool_->size(); ++i) {
    WorkerPool::Task task;
    task.kind = WorkerPool::Task::Kind::barrier;
    task.done = &done;
    pool_->push(i, std::move(task));
  }
  done.wait();
}

// One epoch in five phases: what to do (the command), the partitions do it, their results
// are merged in target order into this registrar's part, the part is completed, and it goes
// to the fusion: this registrar's own (whole) or the fusion node (a shard).
void Registrar::Impl::close_epoch(std::int64_t epoch) {
  const EpochCommand command = epoch_command(epoch);
  run_partitions(command);
  EpochInformation part = start_part(epoch, command);
  const EpochTotals totals = merge_partition_results(part);
  ++counters_.epochs_closed;
  last_closed_ = epoch;
  // Taken back: they were counted as applied in the epochs that applied them.
  counters_.co_observations -= totals.revoked;
  counters_.co_observations += totals.co_observations;
  part.changed = totals.co_observations != 0 || totals.revoked != 0 ||
                 !part.excluded_in_epoch.empty() || totals.evicted != 0;
  const bool whole = config_.shard_count == 0;
  if (!part.changed && whole) return;
  complete_part(part, totals.co_observations, whole);
  if (whole) {
    fuse_own_part(epoch, part);
  } else {
    send_part(epoch, std::move(part));
  }
}

EpochCommand Registrar::Impl::epoch_command(std::int64_t epoch) const {
  EpochCommand command;
  command.epoch_end_ns = epoch_end(epoch);
  command.pairing_tolerance_ns = config_.pairing_tolerance_ns;
  if (config_.alignment.enabled) {
    command.alignment = &config_.alignment;
    command.manoeuvre_variance =
        config_.alignment.manoeuvre_accel_mps2 * config_.alignment.manoeuvre_accel_mps2;
  }
  command.linearization =
      config_.estimator == EstimatorKind::relinearized ? &linearization_ : nullptr;
  command.per_target_estimates = config_.per_target_estimates;
  command.target_timeout_ns = config_.target_timeout_ns;
  if (config_.estimator == EstimatorKind::relinearized && config_.gate.enabled) {
    command.gate = &config_.gate;
    command.linearization_covariance = &linearization_covariance_;
    command.site_co_observations = &site_co_observations_;
    command.gate_threshold_by_rows = &gate_threshold_by_rows_;
    command.consistency_generation = consistency_generation_;
  }
  if (config_.estimator == EstimatorKind::relinearized && config_.change_detection.enabled) {
    command.linearization_covariance = &linearization_covariance_;
    command.change_evidence = true;
  }
  return command;
}

void Registrar::Impl::run_partitions(const EpochCommand& command) {
  if (!pool_) {
    partitions_[0]->close_epoch(command, partition_results_[0]);
    return;
  }
  std::latch done(static_cast<std::ptrdiff_t>(partitions_.size()));
  for (std::size_t i = 0; i < partitions_.size(); ++i) {
    send_outbox(i);
    WorkerPool::Task task;
    task.kind = WorkerPool::Task::Kind::close;
    task.command = &command;
    task.result = &partition_results_[i];
    task.done = &done;
    pool_->push(i, std::move(task));
  }
  done.wait();
}

EpochInformation Registrar::Impl::start_part(std::int64_t epoch,
                                             const EpochCommand& command) const {
  EpochInformation part;
  part.shard_index = config_.shard_index;
  part.shard_count = std::max(1, config_.shard_count);
  part.epoch_index = epoch;
  part.stamp_ns = command.epoch_end_ns;
  part.previous_epoch = last_closed_;
  part.sites = site_ids();
  part.bias_models = bias_models();
  if (command.change_evidence) {
    part.change_evidence.reset(kBiasPerSite * static_cast<int>(sites_.size()));
  }
  return part;
}

// Evicted targets: their fusion terms join the retired sum in target order (the same for every
// worker count), and they leave the fusion order (their filters are gone). Returns their ids,
// sorted.
std::vector<TargetId> Registrar::Impl::retire_evicted() {
  std::vector<std::pair<TargetId, Information>*> evicted;
  for (PartitionEpochResult& r : partition_results_) {
    for (auto& e : r.evicted) evicted.push_back(&e);
  }
  std::sort(evicted.begin(), evicted.end(),
            [](const auto* a, const auto* b) { return a->first < b->first; });
  std::vector<TargetId> ids;
  for (const auto* e : evicted) {
    retired_ += e->second;
    ids.push_back(e->first);
  }
  counters_.evicted_targets += ids.size();
  if (!ids.empty()) {
    std::erase_if(fusion_order_, [&](const auto& entry) {
      return std::binary_search(ids.begin(), ids.end(), entry.first);
    });
  }
  return ids;
}

Registrar::Impl::EpochTotals Registrar::Impl::merge_partition_results(EpochInformation& part) {
  const std::vector<TargetId> evicted_ids = retire_evicted();
  const auto was_evicted = [&](TargetId id) {
    return std::binary_search(evicted_ids.begin(), evicted_ids.end(), id);
  };
  EpochTotals totals;
  totals.evicted = evicted_ids.size();
  const std::size_t known = fusion_order_.size();
  for (PartitionEpochResult& r : partition_results_) {
    totals.co_observations += r.co_observations;
    counters_.gated += r.gated;
    totals.revoked += r.revoked;
    counters_.excluded_targets += r.excluded.size();
    counters_.adsb_disagreements += r.adsb_disagreements.size();
    for (const auto& [target, slot] : r.adsb_disagreements) {
      if (!last_adsb_disagreement_ || target > last_adsb_disagreement_->target ||
          last_adsb_disagreement_->epoch_index != part.epoch_index) {
        // The latest epoch's, and within it the highest id: the same whatever the workers.
        last_adsb_disagreement_ = AdsbDisagreement{
            target, sites_[static_cast<std::size_t>(slot)]->descriptor.site_id, part.epoch_index};
      }
    }
    part.excluded_in_epoch.insert(part.excluded_in_epoch.end(), r.excluded.begin(),
                                  r.excluded.end());
    for (std::size_t slot = 0; slot < r.site_co_observations.size(); ++slot) {
      own_site_co_observations_[slot] =
          static_cast<std::uint64_t>(static_cast<std::int64_t>(own_site_co_observations_[slot]) +
                                     r.site_co_observations[slot]);
    }
    counters_.unpaired_plots += r.unpaired_plots;
    part.change_evidence += r.change_evidence;
    for (const auto& entry : r.new_targets) {
      if (!was_evicted(entry.first)) fusion_order_.push_back(entry);
    }
    for (auto& t : r.updated) part.targets.push_back(std::move(t));
  }
  if (fusion_order_.size() != known) {
    const auto by_id = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::sort(fusion_order_.begin() + static_cast<std::ptrdiff_t>(known), fusion_order_.end(),
              by_id);
    std::inplace_merge(fusion_order_.begin(),
                       fusion_order_.begin() + static_cast<std::ptrdiff_t>(known),
                       fusion_order_.end(), by_id);
  }
  return totals;
}

void Registrar::Impl::complete_part(EpochInformation& part, std::uint64_t co_observations,
                                    bool whole) {
  part.site_co_observations = own_site_co_observations_;
  part.co_observations = counters_.co_observations;
  part.co_observations_in_epoch = co_observations;
  part.excluded_total = counters_.excluded_targets;
  part.targets_used = static_cast<std::size_t>(
      std::count_if(fusion_order_.begin(), fusion_order_.end(),
                    [](const auto& entry) { return !entry.second->excluded(); }));
  std::sort(part.excluded_in_epoch.begin(), part.excluded_in_epoch.end());
  std::sort(
      part.targets.begin(), part.targets.end(),
      [](const TargetEstimate& a, const TargetEstimate& b) { return a.target_id < b.target_id; });
  // This registrar's targets in target order (eq. 10-11 sums them; the fusion adds the parts).
  // A whole registrar reaches here only when the epoch changed something; a shard sends its
  // part every epoch, the sum kept from the last change when nothing did.
  if (part.changed || !own_information_) {
    part.information = retired_;
    for (const auto& [id, filter] : fusion_order_) filter->add_fusion_terms(part.information);
    if (!whole) own_information_ = part.information;
  } else {
    part.information = *own_information_;
  }
}

// A shard: the part goes to the fusion node, and the next epoch waits for its FusedState.
void Registrar::Impl::send_part(std::int64_t epoch, EpochInformation part) {
  awaiting_ = epoch;
  if (part_sink_) part_sink_(part);
  part.targets.clear();
  awaited_part_ = std::move(part);
}

// A whole registrar: its one part is the whole fusion sum.
void Registrar::Impl::fuse_own_part(std::int64_t epoch, EpochInformation& part) {
  const EpochInformation* parts[] = {&part};
  std::optional<EpochEstimate> out = fusion_.fuse(epoch, part.stamp_ns, parts);
  counters_.bias_changes = fusion_.bias_changes();
  const FusedState state = fusion_.state(epoch);
  site_co_observations_ = state.site_co_observations;
  consistency_generation_ = state.consistency_generation;
  if (!out) return;
  if (config_.estimator == EstimatorKind::relinearized) {
    linearization_ = out->fused.bias;
    linearization_covariance_ = out->fused.covariance;
  }
  out->targets = std::move(part.targets);
  latest_ = std::move(out);
  if (sink_) sink_(*latest_);
}

bool Registrar::Impl::apply_fused_state(const FusedState& state) {
  if (!awaiting_ || state.epoch_index != *awaiting_) return false;
  const std::vector<SiteId> ids = site_ids();
  const std::size_t k = std::min(ids.size(), state.sites.size());
  if (!std::equal(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(k), state.sites.begin()) ||
      state.bias.size() != static_cast<Eigen::Index>(kBiasPerSite * state.sites.size()) ||
      state.covariance.rows() != state.bias.size() ||
      state.covariance.cols() != state.bias.size() ||
      state.site_co_observations.size() != state.sites.size()) {
    throw FusionProblem("the fused state of epoch " + std::to_string(state.epoch_index) +
                        " does not fit this shard's sites: give every shard and the fusion node "
                        "the same registrar.expected_sites");
  }
  // Sites this shard registered after the fusion last heard of them keep their prior.
  const auto rows = static_cast<Eigen::Index>(kBiasPerSite * k);
  if (config_.estimator == EstimatorKind::relinearized) {
    linearization_.head(rows) = state.bias.head(rows);
    linearization_covariance_.topLeftCorner(rows, rows) =
        state.covariance.topLeftCorner(rows, rows);
  }
  std::copy_n(state.site_co_observations.begin(), k, site_co_observations_.begin());
  consistency_generation_ = state.consistency_generation;
  awaiting_.reset();
  awaited_part_.reset();
  close_allowed_epochs();
  return true;
}

std::vector<BiasModel> Registrar::Impl::bias_models() const {
  std::vector<BiasModel> models;
  models.reserve(sites_.size());
  for (const auto& s : sites_) models.push_back(s->descriptor.bias_model);
  return models;
}

std::vector<SiteId> Registrar::Impl::site_ids() const {
  std::vector<SiteId> ids;
  ids.reserve(sites_.size());
  for (const auto& s : sites_) ids.push_back(s->descriptor.site_id);
  return ids;
}

std::vector<std::size_t> Registrar::Impl::queue_depths() const {
  std::vector<std::size_t> d;
  if (!pool_) return d;
  for (std::size_t i = 0; i < pool_->size(); ++i) d.push_back(outbox_[i].size() + pool_->depth(i));
  return d;
}

Registrar::Registrar(const RegistrarConfig& config, Sink sink, PartSink parts)
    : impl_(std::make_unique<Impl>(config, std::move(sink), std::move(parts))) {}
Registrar::~Registrar() = default;
SiteRegistration Registrar::register_site(const SiteDescriptor& site) {
  return impl_->register_site(site);
}
std::optional<RejectReason> Registrar::submit(const Plot& plot) { return impl_->submit(plot); }
void Registrar::flush() { impl_->flush(); }
void Registrar::mark_site_silent(const SiteId& id) { impl_->mark_site_silent(id); }
const RegistrarCounters& Registrar::counters() const { return impl_->counters_; }
const std::optional<EpochEstimate>& Registrar::latest() const { return impl_->latest_; }
const std::optional<AdsbDisagreement>& Registrar::last_adsb_disagreement() const {
  return impl_->last_adsb_disagreement_;
}

const std::optional<SiteRestart>& Registrar::last_site_restart() const {
  return impl_->last_site_restart_;
}
std::vector<SiteId> Registrar::site_ids() const { return impl_->site_ids(); }
std::size_t Registrar::active_targets() const {
  return static_cast<std::size_t>(
      std::count_if(impl_->fusion_order_.begin(), impl_->fusion_order_.end(),
                    [](const auto& entry) { return !entry.second->excluded(); }));
}
std::size_t Registrar::targets_held() const { return impl_->targets_held(); }
bool Registrar::has_open_epochs() const {
  const auto& open = impl_->open_epochs_;
  return !open.empty() &&
         (!impl_->closable_through_ || open.rbegin()->first > *impl_->closable_through_);
}
bool Registrar::apply_fused_state(const FusedState& state) {
  return impl_->apply_fused_state(state);
}
std::optional<std::int64_t> Registrar::awaited_epoch() const { return impl_->awaiting_; }
const EpochInformation* Registrar::awaited_part() const {
  return impl_->awaited_part_ ? &*impl_->awaited_part_ : nullptr;
}
std::vector<std::size_t> Registrar::queue_depths() const { return impl_->queue_depths(); }
void Registrar::save(CheckpointWriter& w) { impl_->save(w); }
void Registrar::restore(CheckpointReader& r) { impl_->restore(r); }

}  // namespace radreg::core
