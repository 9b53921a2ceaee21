#include "target_partition.hpp"

#include <algorithm>
#include <optional>

#include "radreg/core/chi_square.hpp"

namespace radreg::core {

TargetPartition::TargetPartition(EstimatorKind kind,
                                 const std::vector<std::unique_ptr<SiteModel>>* sites,
                                 const Prior* prior)
    : kind_(kind), sites_(sites), prior_(prior) {
  resize_filters();
}

bool TargetPartition::track_velocity(TargetState& state, const PendingPlot* plot,
                                     std::int64_t before_ns, std::span<SiteMeasurement> plots,
                                     const EpochCommand& command) const {
  if (!tracks_velocity_) return true;
  if (plot != nullptr) state.track.add(plot->slot, plot->stamp_ns, plot->polar);
  std::optional<Eigen::Vector3d> v;
  if (state.track.slot >= 0) {
    // Every point where the track's site's newest linearisation bias puts it (track_history.hpp).
    const SiteModel* site = (*sites_)[static_cast<std::size_t>(state.track.slot)].get();
    const BiasVector bias = lin_bias(state.track.slot, command);
    v = state.track.velocity(before_ns, [&](const Eigen::Vector3d& reading) {
      const SiteMeasurement m{site, reading, bias, 0.0, Eigen::Vector3d::Zero(), 0.0};
      return detail::site_terms(m).position_ecef;
    });
  }
  for (SiteMeasurement& m : plots) m.velocity_ecef = v.value_or(Eigen::Vector3d::Zero());
  // Without a velocity, a plot of a site that estimates its time bias cannot be moved by it.
  return v.has_value() || std::none_of(plots.begin(), plots.end(), [](const SiteMeasurement& m) {
           return m.site->estimates(kTimeParameter);
         });
}

const PendingPlot* TargetPartition::track_plot(const TargetState& state) const {
  if (!tracks_velocity_ || group_index_.empty()) return nullptr;
  for (std::size_t g : group_index_) {
    if (state.pending[g].slot == state.track.slot) return &state.pending[g];
  }
  return &state.pending[group_index_.front()];  // the lowest slot (group_plots sorted them)
}

void TargetPartition::add_plot(TargetId target, const PendingPlot& plot) {
  auto it = targets_.find(target);
  if (it == targets_.end()) {
    it = targets_.try_emplace(target, kind_, *prior_).first;
  }
  auto& pending = it->second.pending;
  if (pending.empty()) with_pending_.emplace_back(target, &it->second);
  it->second.last_stamp_ns = std::max(it->second.last_stamp_ns, plot.stamp_ns);
  const auto later = [](const PendingPlot& a, const PendingPlot& b) {
    if (a.stamp_ns != b.stamp_ns) return a.stamp_ns < b.stamp_ns;
    if (a.slot != b.slot) return a.slot < b.slot;
    return a.sequence < b.sequence;
  };
  // Plots mostly arrive in time order: inserting at the right place keeps the order a
  // function of the plots, not of their arrival.
  pending.insert(std::upper_bound(pending.begin(), pending.end(), plot, later), plot);
}

void TargetPartition::review_provisional(const EpochCommand& command,
                                         PartitionEpochResult& result) {
  if (command.gate == nullptr || with_provisional_.empty()) return;
  std::sort(with_provisional_.begin(), with_provisional_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto& sites = *sites_;
  std::size_t kept = 0;
  for (auto& [id, state] : with_provisional_) {
    auto& list = state->provisional;
    std::size_t w = 0;
    // Aligned units formed again, old -> new (null: refused): a unit whitened against one of
    // them is whitened against what replaced it, so that no old linearisation lingers.
    reformed_.clear();
    const auto replacement =
        [&](const WhitenedUnit* old) -> std::optional<std::shared_ptr<const WhitenedUnit>> {
      for (const auto& [from, to] : reformed_) {
        if (from == old) return to;
      }
      return std::nullopt;
    };
    for (std::size_t i = 0; i < list.size(); ++i) {
      ProvisionalCoObservation& p = list[i];
      if (!gate_active(p.applied.slots, command)) {
        if (w != i) list[w] = std::move(p);
        ++w;
        continue;
      }
      // Linearised at an estimate the prior still dominated: take it back, form it again at
      // the current estimate, and let the gate decide as for a new one.
      state->filter.revoke(p.applied);
      std::shared_ptr<WhitenedUnit> whitened;
      if (p.aligned) {
        UnitRecipe again = *p.aligned;
        if (again.previous) {
          if (auto r = replacement(again.previous.get())) {
            again.previous = *r;
            if (!again.previous) again.shared_knot = -1;
          }
        }
        for (SiteMeasurement& m : again.plots) m.lin_bias = lin_bias(m.site->slot, command);
        whitened = std::make_shared<WhitenedUnit>();
        form_unit(again, command.manoeuvre_variance, group_observation_, whitened.get());
      } else {
        group_.clear();
        for (const MeasuredPlot& m : p.plots) {
          group_.push_back({sites[static_cast<std::size_t>(m.slot)].get(), m.polar,
                            lin_bias(m.slot, command), m.horizontal_sd_m, m.velocity_ecef,
                            m.lead_s});
        }
      }
      const bool eliminated = !p.aligned && uses_group_information();
      InformationTerm again_term;
      double nis = 0.0;
      int rows = 0;
      if (eliminated) {
        build_group_information(group_, group_information_);
        nis = group_nis(group_information_, command);
        rows = group_information_.rows();
      } else if (p.aligned) {
        again_term = information_term_of(group_observation_);
        nis = whitened_nis(group_observation_, again_term, command);
        rows = static_cast<int>(group_observation_.pseudo_measurement.size());
      } else {
        build_co_observation<Eigen::Dynamic>(group_, group_observation_);
        nis = normalized_innovation(group_observation_, *command.linearization,
                                    *command.linearization_covariance);
        rows = static_cast<int>(group_observation_.pseudo_measurement.size());
      }
      const bool refused = nis > gate_threshold(rows, command);
      if (refused) {
        ++result.revoked;
        ++result.gated;
        for (int slot : p.counted_slots)
          --result.site_co_observations[static_cast<std::size_t>(slot)];
      } else if (eliminated) {
        state->filter.apply(group_information_);
      } else if (p.aligned) {
        state->filter.apply(again_term);
      } else {
        state->filter.apply(group_observation_);
      }
      if (p.whitened) {
        reformed_.emplace_back(p.whitened.get(),
                               refused ? nullptr : std::shared_ptr<const WhitenedUnit>(whitened));
      }
    }
    AlignmentChain& chain = state->chain;
    if (chain.tail == AlignmentChain::Tail::whitened) {
      if (auto r = replacement(chain.whitened.get())) {
        chain.whitened = *r;
        if (!chain.whitened) chain.tail = AlignmentChain::Tail::none;
      }
    }
    list.resize(w);
    if (!list.empty()) with_provisional_[kept++] = {id, state};
  }
  with_provisional_.resize(kept);
}

void TargetPartition::close_epoch(const EpochCommand& command, PartitionEpochResult& result) {
  result = PartitionEpochResult{};
  result.site_co_observations.assign(sites_->size(), 0);
  if (command.change_evidence) {
    result.change_evidence.reset(kBiasPerSite * static_cast<int>(sites_->size()));
  }
  gains_.clear();  // the fused covariance changed since the last epoch
  precisions_.clear();
  review_provisional(command, result);
  // Sorted so that filters are updated, and reported, in target order.
  std::sort(with_pending_.begin(), with_pending_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::size_t kept = 0;
  for (auto& [id, state] : with_pending_) {
    id_of_current_ = id;
    apply_co_observations(*state, command, result);
    if (!state->in_fusion && state->filter.co_observations_applied() > 0) {
      // Once: a target whose co-observations were all taken back and that gets one again is
      // already in the fusion order (counting it twice would double its information).
      state->in_fusion = true;
      result.new_targets.emplace_back(id, &state->filter);
    }
    if (state->co_observations_in_epoch > 0 && command.per_target_estimates) {
      result.updated.push_back(
          {id, state->filter.estimate(*prior_), state->filter.co_observations_applied()});
    }
    if (!state->pending.empty()) with_pending_[kept++] = {id, state};
  }
  with_pending_.resize(kept);
  evict(command, result);
}

void TargetPartition::evict(const EpochCommand& command, PartitionEpochResult& result) {
  if (command.target_timeout_ns <= 0) return;
  const std::int64_t before = command.epoch_end_ns - command.target_timeout_ns;
  for (auto it = targets_.begin(); it != targets_.end();) {
    TargetState& state = it->second;
    // Pending plots or provisional co-observations still have work to do.
    if (state.last_stamp_ns >= before || !state.pending.empty() || !state.provisional.empty()) {
      ++it;
      continue;
    }
    Information terms(static_cast<int>(prior_->mean.size()));
    state.filter.add_fusion_terms(terms);
    result.evicted.emplace_back(it->first, std::move(terms));
    it = targets_.erase(it);
  }
}

template <class Slots>
bool TargetPartition::gate_active(const Slots& slots, const EpochCommand& command) const {
  if (command.gate == nullptr) return false;
  for (const int s : slots) {
    const auto slot = static_cast<std::size_t>(s);
    if ((*command.site_co_observations)[slot] <
        static_cast<std::uint64_t>(command.gate->after_co_observations)) {
      return false;  // not yet informative about this site
    }
  }
  return true;
}

template <int K>
void TargetPartition::gather_evidence(const CoObservation<K>& obs, const EpochCommand& command,
                                      PartitionEpochResult& result) const {
  if (!command.change_evidence) return;
  add_change_evidence(obs, result.change_evidence);
}

template <int K>
double TargetPartition::gate_nis(const CoObservation<K>& obs, const EpochCommand& command) const {
  last_offset_ = {};
  if (!gate_active(obs.slots, command)) return -1.0;
  if (obs.nuisance_prior_information > 0.0) {
    last_offset_ = offset_terms(obs, *command.linearization, *command.linearization_covariance);
    return last_offset_.nis();
  }
  return normalized_innovation(obs, *command.linearization, *command.linearization_covariance);
}

double TargetPartition::gate_nis(const GroupInformation& group, const EpochCommand& command) {
  last_offset_ = {};
  if (!gate_active(group.slots, command)) return -1.0;
  return group_nis(group, command);
}

double TargetPartition::gate_nis(const GroupObservation& whitened, const InformationTerm& term,
                                 const EpochCommand& command) {
  last_offset_ = {};
  if (!gate_active(whitened.slots, command)) return -1.0;
  return whitened_nis(whitened, term, command);
}

double TargetPartition::whitened_nis(const GroupObservation& whitened, const InformationTerm& term,
                                     const EpochCommand& command) {
  auto it = precisions_.find(whitened.slots);
  if (it == precisions_.end()) {
    it = precisions_
             .emplace(whitened.slots,
                      site_precision(whitened.slots, *command.linearization_covariance))
             .first;
  }
  if (whitened.nuisance_prior_information > 0.0) {
    last_offset_ =
        it->second.size() == 0
            ? offset_terms(whitened, *command.linearization, *command.linearization_covariance)
            : whitened_offset_terms(whitened, term,
                                    whitened_innovation(whitened, *command.linearization),
                                    it->second);
    return last_offset_.nis();
  }
  last_offset_ = {};
  if (it->second.size() == 0) {
    return normalized_innovation(whitened, *command.linearization,
                                 *command.linearization_covariance);
  }
  return whitened_normalized_innovation(whitened, term, *command.linearization, it->second);
}

double TargetPartition::group_nis(const GroupInformation& group, const EpochCommand& command) {
  auto it = gains_.find(group.slots);
  if (it == gains_.end())
    it = gains_.emplace(group.slots, group_gain(group, *command.linearization_covariance)).first;
  return group_normalized_innovation(group, *command.linearization, it->second);
}

bool TargetPartition::inconsistent(TargetState& state, double nis, int rows,
                                   const EpochCommand& command) const {
  const int window = command.gate->consistency_window;
  if (window <= 0) return false;
  if (state.consistency_epoch != command.consistency_generation) {
    state.consistency.clear();
    state.consistency_epoch = command.consistency_generation;
  }
  state.consistency.push_back({nis, rows, last_offset_});
  if (static_cast<int>(state.consistency.size()) > window) state.consistency.pop_front();
  if (static_cast<int>(state.consistency.size()) < window) return false;
  // The window's innovations are independent but for the target's altimeter offset, which every
  // 2d one shares: eliminated jointly (its prior the weakest of the window's), the sum is a
  // chi-square of the summed dimension. Summed one by one, the offset counted once per
  // innovation: aircraft whose altimeter was 2 sd off failed the test and were excluded
  // (docs/design.md §4.2.3).
  double statistic = 0.0, q = 0.0, u = 0.0, w = 0.0, prior = 0.0;
  int dof = 0;
  for (const TargetState::ConsistencyEntry& e : state.consistency) {
    dof += e.dof;
    if (e.offset.prior_information > 0.0) {
      q += e.offset.q;
      u += e.offset.u;
      w += e.offset.w;
      prior = weaker_offset_prior(prior, e.offset.prior_information);
    } else {
      statistic += e.nis;
    }
  }
  if (prior > 0.0) statistic += q - u * u / (prior + w);
  return statistic > chi_square_quantile(dof, command.gate->consistency_probability);
}

double TargetPartition::gate_threshold(int rows, const EpochCommand& command) const {
  const auto& table = *command.gate_threshold_by_rows;
  if (static_cast<std::size_t>(rows) < table.size()) return table[static_cast<std::size_t>(rows)];
  return chi_square_quantile(rows, command.gate->probability);
}

BiasVector TargetPartition::lin_bias(int slot, const EpochCommand& command) const {
  return command.linearization != nullptr
             ? BiasVector(command.linearization->segment<kBiasPerSite>(kBiasPerSite * slot))
             : BiasVector::Zero();
}

int TargetPartition::adsb_slot_of(const std::vector<SiteMeasurement>& plots) {
  for (const SiteMeasurement& m : plots) {
    if (m.site->kind() == SiteKind::adsb) return m.site->slot;
  }
  return -1;
}

bool TargetPartition::admit(TargetState& state, double nis, int rows, int adsb_slot,
                            const EpochCommand& command, PartitionEpochResult& result) {
  if (state.filter.excluded()) {
    ++result.gated;  // an excluded target's co-observations count as refused
    return false;
  }
  if (nis >= 0.0 && nis > gate_threshold(rows, command)) {
    ++result.gated;  // a single outlier: refused, and no evidence against the target itself
    return false;
  }
  if (nis >= 0.0 && inconsistent(state, nis, rows, command)) {
    state.filter.exclude();
    result.excluded.push_back(id_of_current_);
    if (adsb_slot >= 0) result.adsb_disagreements.emplace_back(id_of_current_, adsb_slot);
    ++result.gated;
    return false;
  }
  return true;
}

void TargetPartition::group_plots(const std::vector<PendingPlot>& pending,
                                  const EpochCommand& command) {
  // Reference = lowest slot, so that the same plots give the same model whatever arrived first.
  std::sort(group_index_.begin(), group_index_.end(),
            [&](std::size_t a, std::size_t b) { return pending[a].slot < pending[b].slot; });
  group_.clear();
  const std::int64_t reference_ns = pending[group_index_.front()].stamp_ns;
  for (std::size_t g : group_index_) {
    const PendingPlot& p = pending[g];
    // Compared at the reference plot's stamp: each plot moves there along the target's velocity
    // (track_velocity; none unless a site estimates its time bias).
    const double lead_s = static_cast<double>(reference_ns - p.stamp_ns) * 1e-9;
    group_.push_back({(*sites_)[static_cast<std::size_t>(p.slot)].get(), p.polar,
                      lin_bias(p.slot, command), p.horizontal_sd_m, Eigen::Vector3d::Zero(),
                      lead_s});
  }
}

bool TargetPartition::uses_group_information() const {
  // The paper's estimator is the covariance-form filter of eq. 9 on the stacked differences.
  // The position is eliminated through each site's A_s^-1 and diagonal noise: 3d radars that
  // estimate the polar offsets only (with range gain or time bias, a site's own term depends on
  // the plot and the gain is no longer one per set of sites).
  if (group_.size() < 3 || kind_ != EstimatorKind::relinearized) return false;
  return std::all_of(group_.begin(), group_.end(), [](const SiteMeasurement& m) {
    return m.site->kind() == SiteKind::radar_3d && m.site->polar_only();
  });
}

bool TargetPartition::offer_group(TargetState& state, const EpochCommand& command,
                                  PartitionEpochResult& result) {
  double nis = -1.0;
  int rows = 0;
  const bool eliminated = uses_group_information();
  if (group_.size() == 2) {
    build_co_observation<2>(group_, pair_observation_);
    if (!state.filter.excluded()) gather_evidence(pair_observation_, command, result);
    nis = gate_nis(pair_observation_, command);
    rows = static_cast<int>(pair_observation_.pseudo_measurement.size());
  } else if (eliminated) {
    build_group_information(group_, group_information_);
    if (!state.filter.excluded() && command.change_evidence) {
      build_co_observation<Eigen::Dynamic>(group_, group_observation_);
      gather_evidence(group_observation_, command, result);
    }
    nis = gate_nis(group_information_, command);
    rows = group_information_.rows();
  } else {
    build_co_observation<Eigen::Dynamic>(group_, group_observation_);
    if (!state.filter.excluded()) gather_evidence(group_observation_, command, result);
    nis = gate_nis(group_observation_, command);
    rows = static_cast<int>(group_observation_.pseudo_measurement.size());
  }
  if (!admit(state, nis, rows, adsb_slot_of(group_), command, result)) return false;
  if (group_.size() == 2) {
    state.filter.apply(pair_observation_);
  } else if (eliminated) {
    state.filter.apply(group_information_);
  } else {
    state.filter.apply(group_observation_);
  }
  if (command.gate != nullptr && nis < 0.0) {  // the gate did not act on it: provisional
    if (state.provisional.empty()) with_provisional_.emplace_back(id_of_current_, &state);
    ProvisionalCoObservation p;
    if (group_.size() == 2) {
      p.applied = information_term_of(pair_observation_);
    } else if (eliminated) {
      p.applied = {
          group_information_.slots, group_information_.matrix, group_information_.vector, {}};
    } else {
      p.applied = information_term_of(group_observation_);
    }
    for (const SiteMeasurement& m : group_) {
      p.plots.push_back({m.site->slot, m.polar, m.horizontal_sd_m, m.velocity_ecef, m.lead_s});
      p.counted_slots.push_back(m.site->slot);
    }
    state.provisional.push_back(std::move(p));
  }
  for (const SiteMeasurement& m : group_)
    ++result.site_co_observations[static_cast<std::size_t>(m.site->slot)];
  ++state.co_observations_in_epoch;
  ++result.co_observations;
  return true;
}

bool TargetPartition::offer_unit(TargetState& state, const UnitRecipe& recipe,
                                 const EpochCommand& command, PartitionEpochResult& result,
                                 const std::shared_ptr<WhitenedUnit>& whitened) {
  // A unit of one row block on two sites (two radars: one plot between two knot plots) in the
  // fixed-size types of a pair, as in the synchronous case.
  const bool pair = recipe.rows.size() == 1 && unit_sites(recipe) == 2;
  const GroupObservation& unit = group_observation_;
  InformationTerm term;
  double nis = -1.0;
  int rows = 3;
  if (pair) {
    form_unit(recipe, command.manoeuvre_variance, pair_observation_, whitened.get());
    if (!state.filter.excluded()) gather_evidence(pair_observation_, command, result);
    nis = gate_nis(pair_observation_, command);
  } else {
    form_unit(recipe, command.manoeuvre_variance, group_observation_, whitened.get());
    rows = static_cast<int>(unit.pseudo_measurement.size());
    if (!state.filter.excluded()) gather_evidence(unit, command, result);
    // Its compact information serves the gate (whitened_normalized_innovation) and the filter.
    term = information_term_of(unit);
    nis = gate_nis(unit, term, command);
  }
  if (!admit(state, nis, rows, adsb_slot_of(recipe.plots), command, result)) return false;
  if (pair) {
    state.filter.apply(pair_observation_);
  } else if (kind_ == EstimatorKind::relinearized) {
    state.filter.apply(term);
  } else {
    state.filter.apply(unit);
  }
  std::vector<int>& counted = counted_;
  counted.clear();
  for (const SiteMeasurement& m : recipe.plots) {
    if (std::find(counted.begin(), counted.end(), m.site->slot) == counted.end())
      counted.push_back(m.site->slot);
  }
  if (command.gate != nullptr && nis < 0.0) {
    if (state.provisional.empty()) with_provisional_.emplace_back(id_of_current_, &state);
    ProvisionalCoObservation p;
    p.applied = pair ? information_term_of(pair_observation_) : std::move(term);
    p.aligned = std::make_shared<const UnitRecipe>(recipe);
    p.whitened = whitened;
    p.counted_slots = counted;
    state.provisional.push_back(std::move(p));
  }
  for (int slot : counted) ++result.site_co_observations[static_cast<std::size_t>(slot)];
  ++state.co_observations_in_epoch;
  ++result.co_observations;
  return true;
}

void TargetPartition::apply_co_observations(TargetState& state, const EpochCommand& command,
                                            PartitionEpochResult& result) {
  state.co_observations_in_epoch = 0;
  if (command.alignment != nullptr) {
    apply_aligned(state, command, result);
    return;
  }
  auto& pending = state.pending;
  std::vector<bool>& used = used_;
  used.assign(pending.size(), false);
  std::size_t consumed = 0;
  for (std::size_t anchor = 0; anchor < pending.size(); ++anchor) {
    if (used[anchor]) continue;
    if (pending[anchor].stamp_ns >= command.epoch_end_ns) break;
    // The anchor and, from every other site, its earliest unused plot within the tolerance.
    group_index_.clear();
    group_index_.push_back(anchor);
    const std::int64_t limit = pending[anchor].stamp_ns + command.pairing_tolerance_ns;
    for (std::size_t j = anchor + 1; j < pending.size() && pending[j].stamp_ns <= limit; ++j) {
      if (used[j]) continue;
      const bool site_taken =
          std::any_of(group_index_.begin(), group_index_.end(),
                      [&](std::size_t g) { return pending[g].slot == pending[j].slot; });
      if (!site_taken) group_index_.push_back(j);
    }
    for (std::size_t g : group_index_) used[g] = true;
    consumed += group_index_.size();
    if (group_index_.size() < 2) {
      ++result.unpaired_plots;
      continue;
    }
    group_plots(pending, command);
    // The velocity of the track before the group's earliest plot.
    if (!track_velocity(state, track_plot(state), pending[anchor].stamp_ns, group_, command)) {
      result.unpaired_plots += group_.size();
      continue;
    }
    offer_group(state, command, result);
  }
  if (consumed > 0) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      if (!used[i]) pending[w++] = pending[i];
    }
    pending.resize(w);
  }
}

void TargetPartition::apply_aligned(TargetState& state, const EpochCommand& command,
                                    PartitionEpochResult& result) {
  auto& pending = state.pending;
  AlignmentChain& chain = state.chain;
  const auto& sites = *sites_;
  const std::int64_t end = command.epoch_end_ns;
  const std::int64_t max_gap = command.alignment->max_gap_ns;
  // Plots stamped before the epoch's end are all here (the watermark passed it); later ones
  // may still be arriving, so nothing depends on them yet.
  const std::size_t ready = static_cast<std::size_t>(
      std::partition_point(pending.begin(), pending.end(),
                           [&](const PendingPlot& p) { return p.stamp_ns < end; }) -
      pending.begin());
  used_.assign(pending.size(), false);
  const auto drop = [&](std::size_t i) {
    used_[i] = true;
    ++result.unpaired_plots;
  };
  const auto compact = [&] {
    std::size_t w = 0;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      if (!used_[i]) pending[w++] = pending[i];
    }
    pending.resize(w);
  };

  if (chain.knot_slot < 0) {
    // The knot site: the fastest scanning of the sites that saw the target (ties, and sites
    // that declare no period, by slot), so that every other site's plot falls between two
    // knot plots close in time and the unit waits at most one of its scans.
    int best = -1;
    double best_period = 0.0;
    bool several = false;
    for (std::size_t i = 0; i < ready; ++i) {
      const int slot = pending[i].slot;
      if (best >= 0 && slot != pending[0].slot) several = true;
      const double period = knot_preference_of(sites[static_cast<std::size_t>(slot)]->descriptor);
      if (best < 0 || period < best_period || (period == best_period && slot < best)) {
        best = slot;
        best_period = period;
      }
    }
    if (!several) {
      // One site alone: its plots wait, as long as a knot gap, for another site to see it.
      for (std::size_t i = 0; i < ready; ++i) {
        if (pending[i].stamp_ns < end - max_gap) drop(i);
      }
      compact();
      return;
    }
    chain.knot_slot = best;
  }

  for (std::size_t a = 0; a < ready;) {
    std::size_t b = a + 1;
    while (b < ready && pending[b].stamp_ns == pending[a].stamp_ns) ++b;
    std::size_t knot = b;
    for (std::size_t i = a; i < b; ++i) {
      if (pending[i].slot == chain.knot_slot) {
        knot = i;
        break;
      }
    }
    if (knot != b) {
      close_unit(state, a, b, knot, command, result);
    } else {
      // Simultaneous plots of other sites without the knot site: a co-observation as without
      // alignment (a synchronous network stays exactly as it was).
      group_index_.clear();
      for (std::size_t i = a; i < b; ++i) {
        const bool site_taken =
            std::any_of(group_index_.begin(), group_index_.end(),
                        [&](std::size_t g) { return pending[g].slot == pending[i].slot; });
        if (!site_taken) group_index_.push_back(i);
      }
      if (group_index_.size() >= 2) {
        for (std::size_t g : group_index_) used_[g] = true;
        group_plots(pending, command);
        if (track_velocity(state, nullptr, pending[a].stamp_ns, group_, command)) {
          offer_group(state, command, result);
        } else {
          result.unpaired_plots += group_.size();
        }
      }
    }
    a = b;
  }
  if (chain.has_knot && end - chain.last_knot.stamp_ns > max_gap) {
    // The knot site lost the target: what waits for its next plot never gets a bracket.
    for (std::size_t i = 0; i < ready; ++i) {
      if (!used_[i]) drop(i);
    }
    chain.reset();
  }
  compact();
}

// One alignment unit, closed at the knot plot `knot` (docs/design.md §4.3): the plots it
// ties to the knot are gathered, then it is offered as a plain co-observation (simultaneous
// plots only) or as an interpolated one, and the knot becomes the chain's last.
void TargetPartition::close_unit(TargetState& state, std::size_t run_begin, std::size_t run_end,
                                 std::size_t knot, const EpochCommand& command,
                                 PartitionEpochResult& result) {
  const PendingPlot right = state.pending[knot];
  // The knot site's plots make the target's track.
  track_velocity(state, &right, right.stamp_ns, {}, command);
  const std::size_t interpolated =
      gather_unit_plots(state, run_begin, run_end, knot, command, result);
  if (interpolated == 0) {
    close_simultaneous_unit(state, knot, command, result);
  } else {
    close_interpolated_unit(state, right, interpolated, command, result);
  }
  AlignmentChain& chain = state.chain;
  chain.last_knot = right;
  chain.last_knot_lin = lin_bias(right.slot, command);
  chain.has_knot = true;
}

// Into group_index_: the plots since the last knot that it and the knot plot bracket (the
// first ones, their count returned), then the simultaneous plots, one per site other than the
// knot site. Every plot looked at is used; those left out count as unpaired.
std::size_t TargetPartition::gather_unit_plots(TargetState& state, std::size_t run_begin,
                                               std::size_t run_end, std::size_t knot,
                                               const EpochCommand& command,
                                               PartitionEpochResult& result) {
  const auto& pending = state.pending;
  AlignmentChain& chain = state.chain;
  const PendingPlot& right = pending[knot];
  // The plots since the last knot: interpolated between it and this one, when not too far.
  group_index_.clear();
  const bool bracketed =
      chain.has_knot && right.stamp_ns - chain.last_knot.stamp_ns <= command.alignment->max_gap_ns;
  for (std::size_t i = 0; i < run_begin; ++i) {
    if (used_[i]) continue;
    if (bracketed && pending[i].stamp_ns > chain.last_knot.stamp_ns) {
      group_index_.push_back(i);
    } else {
      used_[i] = true;  // before the chain's first knot, or across a gap
      ++result.unpaired_plots;
    }
  }
  if (!bracketed) chain.tail = AlignmentChain::Tail::none;
  const std::size_t interpolated = group_index_.size();
  // The simultaneous plots, one per site other than the knot site.
  for (std::size_t i = run_begin; i < run_end; ++i) {
    if (i == knot) continue;
    const bool site_taken =
        pending[i].slot == chain.knot_slot ||
        std::any_of(group_index_.begin() + static_cast<std::ptrdiff_t>(interpolated),
                    group_index_.end(),
                    [&](std::size_t g) { return pending[g].slot == pending[i].slot; });
    if (site_taken) {
      used_[i] = true;
      ++result.unpaired_plots;
    } else {
      group_index_.push_back(i);
    }
  }
  for (std::size_t i = run_begin; i < run_end; ++i) used_[i] = true;
  for (std::size_t g : group_index_) used_[g] = true;
  return interpolated;
}

// Only simultaneous plots: the co-observation without alignment, bit for bit.
void TargetPartition::close_simultaneous_unit(TargetState& state, std::size_t knot,
                                              const EpochCommand& command,
                                              PartitionEpochResult& result) {
  const auto& pending = state.pending;
  AlignmentChain& chain = state.chain;
  chain.tail = AlignmentChain::Tail::none;
  if (!group_index_.empty()) {
    group_index_.push_back(knot);
    group_plots(pending, command);
    if (!track_velocity(state, nullptr, pending[knot].stamp_ns, group_, command)) {
      result.unpaired_plots += group_.size() - 1;  // the knot goes on as the chain's last
      return;
    }
    const int closing = static_cast<int>(std::find(group_index_.begin(), group_index_.end(), knot) -
                                         group_index_.begin());
    if (offer_group(state, command, result)) {
      // Kept as a recipe: whitened only if the next unit interpolates against this knot.
      UnitRecipe& r = chain.plain;
      r.clear();
      r.plots.assign(group_.begin(), group_.end());
      for (int j = 1; j < static_cast<int>(group_.size()); ++j) {
        UnitRow row;
        row.own = j;
        row.ref_count = 1;
        row.ref[0] = 0;
        row.coefficient[0] = 1.0;
        r.rows.push_back(row);
      }
      r.closing_knot = closing;
      chain.tail = AlignmentChain::Tail::plain;
    }
  }
}

// Plots interpolated between the last knot and `right` (and the simultaneous ones tied to
// `right`): one unit, whitened against the unit before when they share a knot.
void TargetPartition::close_interpolated_unit(TargetState& state, const PendingPlot& right,
                                              std::size_t interpolated, const EpochCommand& command,
                                              PartitionEpochResult& result) {
  const auto& pending = state.pending;
  AlignmentChain& chain = state.chain;
  const auto& sites = *sites_;
  const auto site_of = [&](const PendingPlot& p) {
    return sites[static_cast<std::size_t>(p.slot)].get();
  };
  UnitRecipe& r = unit_;
  r.clear();
  const PendingPlot& left = chain.last_knot;
  // The shared knot at the linearisation the previous unit had it at: its implied position,
  // linearisation error included, is then one quantity in both units, which the whitening
  // conditions on; at the current estimate instead, that estimate (which the knot's noise
  // has moved) would bias the pair.
  const Eigen::Vector3d unknown = Eigen::Vector3d::Zero();  // set below (track_velocity)
  r.plots.push_back(
      {site_of(left), left.polar, chain.last_knot_lin, left.horizontal_sd_m, unknown, 0.0});
  r.plots.push_back({site_of(right), right.polar, lin_bias(right.slot, command),
                     right.horizontal_sd_m, unknown, 0.0});
  const double span_s = static_cast<double>(right.stamp_ns - left.stamp_ns) * 1e-9;
  for (std::size_t n = 0; n < group_index_.size(); ++n) {
    const PendingPlot& p = pending[group_index_[n]];
    r.plots.push_back(
        {site_of(p), p.polar, lin_bias(p.slot, command), p.horizontal_sd_m, unknown, 0.0});
    UnitRow row;
    row.own = static_cast<int>(r.plots.size()) - 1;
    if (n < interpolated) {
      const double after_s = static_cast<double>(p.stamp_ns - left.stamp_ns) * 1e-9;
      const double before_s = static_cast<double>(right.stamp_ns - p.stamp_ns) * 1e-9;
      const double w = after_s / span_s;
      row.ref_count = 2;
      row.ref = {0, 1};
      row.coefficient = {1.0 - w, w};
      row.lever_s2 = 0.5 * after_s * before_s;
    } else {
      row.ref_count = 1;
      row.ref[0] = 1;
      row.coefficient[0] = 1.0;
    }
    r.rows.push_back(row);
  }
  r.closing_knot = 1;
  if (!track_velocity(state, nullptr, left.stamp_ns, r.plots, command)) {
    result.unpaired_plots += r.plots.size() - 2;  // the knots go on in the chain
    chain.whitened.reset();
    chain.tail = AlignmentChain::Tail::none;
    return;
  }
  if (chain.tail == AlignmentChain::Tail::plain) {
    auto w = std::make_shared<WhitenedUnit>();
    form_unit(chain.plain, 0.0, group_observation_, w.get());
    chain.whitened = std::move(w);
    chain.tail = AlignmentChain::Tail::whitened;
  }
  if (chain.tail == AlignmentChain::Tail::whitened) {
    r.previous = chain.whitened;
    r.shared_knot = 0;
  }
  auto next = std::make_shared<WhitenedUnit>();
  if (offer_unit(state, r, command, result, next)) {
    chain.whitened = std::move(next);
    chain.tail = AlignmentChain::Tail::whitened;
  } else {
    chain.whitened.reset();
    chain.tail = AlignmentChain::Tail::none;
  }
}

void TargetPartition::resize_filters() {
  for (auto& [id, state] : targets_) state.filter.resize(*prior_);
  tracks_velocity_ = std::any_of(sites_->begin(), sites_->end(),
                                 [](const auto& site) { return site->estimates(kTimeParameter); });
}

}  // namespace radreg::core
