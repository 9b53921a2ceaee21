#include "shard.hpp"

#include <algorithm>

#include "radreg/core/chi_square.hpp"

namespace radreg::core {

Shard::Shard(EstimatorKind kind, const std::vector<std::unique_ptr<SiteModel>>* sites,
             const Prior* prior)
    : kind_(kind), sites_(sites), prior_(prior) {}

void Shard::add_plot(TargetId target, const PendingPlot& plot) {
  auto it = targets_.find(target);
  if (it == targets_.end()) {
    it = targets_.try_emplace(target, kind_, *prior_).first;
  }
  auto& pending = it->second.pending;
  if (pending.empty()) with_pending_.emplace_back(target, &it->second);
  const auto later = [](const PendingPlot& a, const PendingPlot& b) {
    if (a.stamp_ns != b.stamp_ns) return a.stamp_ns < b.stamp_ns;
    if (a.slot != b.slot) return a.slot < b.slot;
    return a.sequence < b.sequence;
  };
  // Plots mostly arrive in time order: inserting at the right place keeps the order a
  // function of the plots, not of their arrival.
  pending.insert(std::upper_bound(pending.begin(), pending.end(), plot, later), plot);
}

void Shard::review_provisional(const EpochCommand& command, ShardEpochResult& result) {
  if (command.gate == nullptr || with_provisional_.empty()) return;
  std::sort(with_provisional_.begin(), with_provisional_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto& sites = *sites_;
  std::size_t kept = 0;
  for (auto& [id, state] : with_provisional_) {
    auto& list = state->provisional;
    std::size_t w = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
      ProvisionalCoObservation& p = list[i];
      if (!gate_active(p.applied, command)) {
        if (w != i) list[w] = std::move(p);
        ++w;
        continue;
      }
      // Linearised at an estimate the prior still dominated: take it back, form it again at
      // the current estimate, and let the gate decide as for a new one.
      state->filter.revoke(p.applied);
      group_.clear();
      for (const auto& [slot, polar] : p.plots) {
        group_.push_back({sites[static_cast<std::size_t>(slot)].get(), polar,
                          Eigen::Vector3d(command.linearization->segment<3>(3 * slot))});
      }
      build_co_observation<Eigen::Dynamic>(group_, group_observation_);
      const double nis = normalized_innovation(group_observation_, *command.linearization,
                                               *command.linearization_covariance);
      if (nis > (*command.gate_threshold_by_rows)[group_observation_.pseudo_measurement.size()]) {
        ++result.revoked;
        ++result.gated;
        for (int slot : p.applied.slots)
          --result.site_co_observations[static_cast<std::size_t>(slot)];
      } else {
        state->filter.apply(group_observation_);
      }
    }
    list.resize(w);
    if (!list.empty()) with_provisional_[kept++] = {id, state};
  }
  with_provisional_.resize(kept);
}

void Shard::close_epoch(const EpochCommand& command, ShardEpochResult& result) {
  result = ShardEpochResult{};
  result.site_co_observations.assign(sites_->size(), 0);
  review_provisional(command, result);
  // Sorted so that filters are updated, and reported, in target order.
  std::sort(with_pending_.begin(), with_pending_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::size_t kept = 0;
  for (auto& [id, state] : with_pending_) {
    const bool is_new = state->filter.co_observations_applied() == 0;
    id_of_current_ = id;
    apply_co_observations(*state, command, result);
    if (is_new && state->filter.co_observations_applied() > 0)
      result.new_targets.emplace_back(id, &state->filter);
    if (state->co_observations_in_epoch > 0 && command.per_target_estimates) {
      result.updated.push_back(
          {id, state->filter.estimate(*prior_), state->filter.co_observations_applied()});
    }
    if (!state->pending.empty()) with_pending_[kept++] = {id, state};
  }
  with_pending_.resize(kept);
}

template <int K>
bool Shard::gate_active(const CoObservation<K>& obs, const EpochCommand& command) const {
  if (command.gate == nullptr) return false;
  for (int a = 0; a < obs.site_count(); ++a) {
    const auto slot = static_cast<std::size_t>(obs.slots[a]);
    if ((*command.site_co_observations)[slot] <
        static_cast<std::uint64_t>(command.gate->after_co_observations)) {
      return false;  // not yet informative about this site
    }
  }
  return true;
}

template <int K>
double Shard::gate_nis(const CoObservation<K>& obs, const EpochCommand& command) const {
  if (!gate_active(obs, command)) return -1.0;
  return normalized_innovation(obs, *command.linearization, *command.linearization_covariance);
}

bool Shard::inconsistent(TargetState& state, double nis, int rows,
                         const EpochCommand& command) const {
  const int window = command.gate->consistency_window;
  if (window <= 0) return false;
  if (state.consistency_epoch != command.consistency_generation) {
    state.consistency.clear();
    state.consistency_nis = 0.0;
    state.consistency_dof = 0;
    state.consistency_epoch = command.consistency_generation;
  }
  state.consistency.emplace_back(nis, rows);
  state.consistency_nis += nis;
  state.consistency_dof += rows;
  if (static_cast<int>(state.consistency.size()) > window) {
    state.consistency_nis -= state.consistency.front().first;
    state.consistency_dof -= state.consistency.front().second;
    state.consistency.pop_front();
  }
  if (static_cast<int>(state.consistency.size()) < window) return false;
  return state.consistency_nis >
         chi_square_quantile(state.consistency_dof, command.gate->consistency_probability);
}

void Shard::apply_co_observations(TargetState& state, const EpochCommand& command,
                                  ShardEpochResult& result) {
  state.co_observations_in_epoch = 0;
  auto& pending = state.pending;
  std::vector<bool> used(pending.size(), false);
  std::size_t consumed = 0;
  const auto& sites = *sites_;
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
    // Reference = lowest slot, so that the same plots give the same model whatever arrived first.
    std::sort(group_index_.begin(), group_index_.end(),
              [&](std::size_t a, std::size_t b) { return pending[a].slot < pending[b].slot; });
    group_.clear();
    for (std::size_t g : group_index_) {
      const PendingPlot& p = pending[g];
      SiteMeasurement m;
      m.site = sites[static_cast<std::size_t>(p.slot)].get();
      m.polar = p.polar;
      m.lin_bias = command.linearization != nullptr
                       ? Eigen::Vector3d(command.linearization->segment<3>(3 * p.slot))
                       : Eigen::Vector3d::Zero();
      group_.push_back(m);
    }
    double nis = -1.0;
    int rows = 0;
    if (group_.size() == 2) {
      build_co_observation<2>(group_, pair_observation_);
      nis = gate_nis(pair_observation_, command);
      rows = static_cast<int>(pair_observation_.pseudo_measurement.size());
    } else {
      build_co_observation<Eigen::Dynamic>(group_, group_observation_);
      nis = gate_nis(group_observation_, command);
      rows = static_cast<int>(group_observation_.pseudo_measurement.size());
    }
    if (state.filter.excluded()) {
      ++result.gated;  // an excluded target's co-observations count as refused
      continue;
    }
    if (nis >= 0.0 && nis > (*command.gate_threshold_by_rows)[static_cast<std::size_t>(rows)]) {
      ++result.gated;  // a single outlier: refused, and no evidence against the target itself
      continue;
    }
    if (nis >= 0.0 && inconsistent(state, nis, rows, command)) {
      state.filter.exclude();
      result.excluded.push_back(id_of_current_);
      ++result.gated;
      continue;
    }
    if (group_.size() == 2) {
      state.filter.apply(pair_observation_);
    } else {
      state.filter.apply(group_observation_);
    }
    if (command.gate != nullptr) {
      if (nis < 0.0) {  // the gate did not act on it: provisional
        if (state.provisional.empty()) with_provisional_.emplace_back(id_of_current_, &state);
        ProvisionalCoObservation p;
        if (group_.size() == 2) {
          p.applied.slots.assign(pair_observation_.slots.begin(), pair_observation_.slots.end());
          p.applied.design = pair_observation_.design;
          p.applied.noise_cov = pair_observation_.noise_cov;
          p.applied.pseudo_measurement = pair_observation_.pseudo_measurement;
        } else {
          p.applied = group_observation_;
        }
        for (const SiteMeasurement& m : group_) p.plots.emplace_back(m.site->slot, m.polar);
        state.provisional.push_back(std::move(p));
      }
    }
    for (const SiteMeasurement& m : group_)
      ++result.site_co_observations[static_cast<std::size_t>(m.site->slot)];
    ++state.co_observations_in_epoch;
    ++result.co_observations;
  }
  if (consumed > 0) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      if (!used[i]) pending[w++] = pending[i];
    }
    pending.resize(w);
  }
}

void Shard::resize_filters() {
  for (auto& [id, state] : targets_) state.filter.resize(*prior_);
}

}  // namespace radreg::core
