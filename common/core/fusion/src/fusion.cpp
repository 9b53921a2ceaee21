#include "radreg/core/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "checkpoint_fields.hpp"
#include "fused_filter.hpp"
#include "radreg/core/hash.hpp"
#include "radreg/core/observability.hpp"
#include "radreg/core/site_kind.hpp"

namespace radreg::core {
namespace {

std::string listed(const std::vector<SiteId>& sites) {
  std::string s = "[";
  for (std::size_t i = 0; i < sites.size(); ++i) s += (i ? ", " : "") + sites[i];
  return s + "]";
}

}  // namespace

std::vector<EpochEstimate::BiasChange> Fusion::bias_changes_of(const DetectedChange& change,
                                                               std::int64_t epoch,
                                                               std::int64_t stamp_ns) const {
  std::vector<EpochEstimate::BiasChange> out;
  const LocatedChange& l = change.located;
  for (int slot : l.slots) {
    EpochEstimate::BiasChange c;
    c.site = sites_[static_cast<std::size_t>(slot)];
    c.statistic = l.statistic;
    c.onset_epoch = change.onset_epoch;
    c.onset_stamp_ns = stamp_ns - (epoch - change.onset_epoch + 1) * config_.epoch_ns;
    c.step = l.step.segment<kBiasPerSite>(kBiasPerSite * slot);
    c.step_sd = l.step_sd.segment<kBiasPerSite>(kBiasPerSite * slot);
    for (int k = 0; k < kBiasPerSite; ++k) {
      if (c.step_sd[k] > 0.0 && std::abs(c.step[k]) > 3.0 * c.step_sd[k])
        c.components = static_cast<std::uint8_t>(c.components | (1u << k));
    }
    out.push_back(std::move(c));
  }
  return out;
}

int registrar_shard_of(TargetId target, int count) {
  return static_cast<int>(splitmix64(splitmix64(target) ^ 0x5bd1e995u) %
                          static_cast<std::uint64_t>(count));
}

Fusion::Fusion(const RegistrarConfig& config) : config_(config) {
  if (config_.drift.drifts() || config_.change_detection.enabled)
    fused_filter_ = std::make_unique<FusedFilter>(config_.drift, config_.change_detection);
  set_sites({});
}

Fusion::~Fusion() = default;
Fusion::Fusion(Fusion&&) noexcept = default;
Fusion& Fusion::operator=(Fusion&&) noexcept = default;

void Fusion::set_sites(const std::vector<SiteId>& sites, const std::vector<BiasModel>& given) {
  std::vector<BiasModel> models = given;
  models.resize(sites.size());
  for (std::size_t s = given.size(); s < std::min(sites_.size(), sites.size()); ++s)
    models[s] = bias_models_[s];
  for (std::size_t s = 0; s < std::min(sites_.size(), sites.size()); ++s) {
    if (models[s] != bias_models_[s])
      throw FusionProblem("site " + sites[s] + " has bias model " + to_string(models[s]) +
                          ", the fusion " + to_string(bias_models_[s]) +
                          ": a site's bias model cannot change while the fusion holds it");
  }
  if (!std::equal(
          sites_.begin(), sites_.end(), sites.begin(),
          sites.begin() + static_cast<std::ptrdiff_t>(std::min(sites.size(), sites_.size()))) ||
      sites.size() < sites_.size()) {
    throw FusionProblem("sites " + listed(sites) + " do not extend the fused sites " +
                        listed(sites_) + ": give every shard the same registrar.expected_sites");
  }
  if (built_ && sites.size() == sites_.size()) return;
  built_ = true;
  sites_ = sites;
  bias_models_ = models;
  prior_ = make_prior(config_.prior_mean, config_.prior_sd, bias_models_);
  prior_information_ = prior_.information();
  grow_with_prior(bias_, covariance_, prior_);
  site_co_observations_.resize(sites_.size(), 0);
  if (fused_filter_) fused_filter_->resize(prior_);
}

std::optional<EpochEstimate> Fusion::fuse(std::int64_t epoch, std::int64_t stamp_ns,
                                          std::span<const EpochInformation* const> parts) {
  for (const EpochInformation* p : parts) {
    if (p->sites.size() > sites_.size()) set_sites(p->sites, p->bias_models);
  }
  const int n = static_cast<int>(sites_.size()) * kBiasPerSite;
  bool changed = false;
  std::uint64_t excluded_total = 0;
  std::vector<std::uint64_t> co_observations(sites_.size(), 0);
  for (const EpochInformation* p : parts) {
    if (!std::equal(p->sites.begin(), p->sites.end(), sites_.begin()))
      throw FusionProblem("shard " + std::to_string(p->shard_index) + " of epoch " +
                          std::to_string(epoch) + " has sites " + listed(p->sites) +
                          ", the fusion " + listed(sites_) +
                          ": give every shard the same registrar.expected_sites");
    for (std::size_t s = 0; s < p->bias_models.size() && s < bias_models_.size(); ++s) {
      if (p->bias_models[s] != bias_models_[s])
        throw FusionProblem("shard " + std::to_string(p->shard_index) + " has bias model " +
                            to_string(p->bias_models[s]) + " for site " + sites_[s] +
                            ", the fusion " + to_string(bias_models_[s]) +
                            ": give every shard the same site descriptors");
    }
    changed = changed || p->changed;
    excluded_total += p->excluded_total;
    for (std::size_t s = 0; s < p->site_co_observations.size(); ++s)
      co_observations[s] += p->site_co_observations[s];
  }
  site_co_observations_ = co_observations;
  consistency_generation_ = excluded_total + bias_changes_;
  if (!changed) return std::nullopt;

  // Eq. 10-11: the parts in shard order, each a sum in target order. relinearized counts the
  // prior once (docs/design.md §4); paper sums every target's P_i^-1, its prior included, as
  // printed.
  const auto grown = [n](const Information& info) {
    Information x = info;
    x.resize(n);
    return x;
  };
  EpochEstimate out;
  if (fused_filter_) {
    // Moving biases: the targets' information since the last epoch updates the filter, after
    // the prediction over the time since then.
    Information sum(n);
    ChangeEvidence evidence;
    if (config_.change_detection.enabled) evidence.reset(n);
    for (const EpochInformation* p : parts) {
      sum += p->information.dim() == n ? p->information : grown(p->information);
      if (!evidence.empty()) evidence += p->change_evidence;
    }
    const double dt_s =
        static_cast<double>((filtered_epoch_ ? epoch - *filtered_epoch_ : 1) * config_.epoch_ns) *
        1e-9;
    filtered_epoch_ = epoch;
    // A site is tested once the gate would act on it: before, the estimate's own error
    // dominates every innovation.
    std::vector<bool> testable(sites_.size());
    for (std::size_t slot = 0; slot < sites_.size(); ++slot) {
      testable[slot] = site_co_observations_[slot] >=
                       static_cast<std::uint64_t>(config_.gate.after_co_observations);
    }
    if (const auto change = fused_filter_->update(epoch, sum, dt_s, evidence, testable))
      out.bias_changes = bias_changes_of(*change, epoch, stamp_ns);
    bias_changes_ += out.bias_changes.size();
    consistency_generation_ = excluded_total + bias_changes_;
    out.fused = fused_filter_->estimate();
  } else {
    Information total =
        config_.estimator == EstimatorKind::relinearized ? prior_information_ : Information(n);
    for (const EpochInformation* p : parts)
      total += p->information.dim() == n ? p->information : grown(p->information);
    out.fused = solve_information(total, prior_.fixed);
  }
  out.epoch_index = epoch;
  out.stamp_ns = stamp_ns;
  out.sites = sites_;
  out.bias_models = bias_models_;
  out.observability = site_observability(out.fused, prior_);
  for (const EpochInformation* p : parts) {
    out.targets_used += p->targets_used;
    out.co_observations_used += p->co_observations;
    out.co_observations_in_epoch += p->co_observations_in_epoch;
    out.excluded_targets.insert(out.excluded_targets.end(), p->excluded_in_epoch.begin(),
                                p->excluded_in_epoch.end());
  }
  std::sort(out.excluded_targets.begin(), out.excluded_targets.end());
  if (config_.estimator == EstimatorKind::relinearized) {
    bias_ = out.fused.bias;
    covariance_ = out.fused.covariance;
  }
  return out;
}

FusedState Fusion::state(std::int64_t epoch) const {
  FusedState s;
  s.epoch_index = epoch;
  s.sites = sites_;
  s.bias = bias_;
  s.covariance = covariance_;
  s.site_co_observations = site_co_observations_;
  s.consistency_generation = consistency_generation_;
  return s;
}

void Fusion::save(CheckpointWriter& w) const {
  w.tag("fusion");
  w.matrix(bias_);
  w.matrix(covariance_);
  w.u64(site_co_observations_.size());
  for (auto n : site_co_observations_) w.u64(n);
  w.u64(bias_changes_);
  w.u64(consistency_generation_);
  w.boolean(fused_filter_ != nullptr);
  if (fused_filter_) fused_filter_->save(w);
  w.optional_i64(filtered_epoch_);
}

void Fusion::load(CheckpointReader& r, int sites) {
  r.tag("fusion");
  const int dim = kBiasPerSite * sites;
  if (static_cast<int>(sites_.size()) != sites) r.fail("a fusion of another site count");
  read_matrix_of(r, "the linearisation point", bias_, dim, 1);
  read_matrix_of(r, "the linearisation covariance", covariance_, dim, dim);
  if (r.count("the sites' co-observations") != sites_.size())
    r.fail("co-observation counts of another site count");
  for (auto& n : site_co_observations_) n = r.u64("a site's co-observations");
  bias_changes_ = r.u64("the bias changes");
  consistency_generation_ = r.u64("the consistency generation");
  if (r.boolean("the fused filter's presence") != (fused_filter_ != nullptr))
    r.fail("a fused filter where the config has none, or none where it has one");
  if (fused_filter_) fused_filter_->load(r, dim);
  filtered_epoch_ = r.optional_i64("the filtered epoch");
}

}  // namespace radreg::core
