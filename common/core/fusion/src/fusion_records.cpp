#include "fusion_records.hpp"

#include "checkpoint_fields.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

void save_epoch(const EpochEstimate& e, CheckpointWriter& w) {
  w.i64(e.epoch_index);
  w.i64(e.stamp_ns);
  w.u64(e.sites.size());
  for (const auto& s : e.sites) w.text(s);
  save_estimate(e.fused, w);
  w.u64(e.targets_used);
  w.u64(e.co_observations_used);
  w.u64(e.co_observations_in_epoch);
  w.u64(e.targets.size());
  for (const TargetEstimate& t : e.targets) {
    w.u64(t.target_id);
    save_estimate(t.estimate, w);
    w.i64(t.co_observations);
  }
  w.u64(e.observability.size());
  for (const SiteObservability& o : e.observability) {
    w.f64(o.information_ratio);
    w.matrix(o.weakest_direction);
    w.i64(o.estimated_parameters);
  }
  w.u64(e.excluded_targets.size());
  for (TargetId t : e.excluded_targets) w.u64(t);
  w.u64(e.bias_changes.size());
  for (const auto& c : e.bias_changes) {
    w.text(c.site);
    w.f64(c.statistic);
    w.i64(c.onset_epoch);
    w.i64(c.onset_stamp_ns);
    w.matrix(c.step);
    w.matrix(c.step_sd);
    w.u64(c.components);
  }
}

EpochEstimate load_epoch(CheckpointReader& r) {
  EpochEstimate e;
  e.epoch_index = r.i64("the latest epoch");
  e.stamp_ns = r.i64("the latest epoch's stamp");
  e.sites.resize(r.count("the latest epoch's sites"));
  for (auto& s : e.sites) s = r.text("the latest epoch's site");
  const auto dim = static_cast<int>(kBiasPerSite * e.sites.size());
  load_estimate(r, "the latest fused estimate", e.fused, dim);
  e.targets_used = r.u64("the latest epoch's targets");
  e.co_observations_used = r.u64("the latest epoch's co-observations");
  e.co_observations_in_epoch = r.u64("the latest epoch's new co-observations");
  e.targets.resize(r.count("the latest epoch's target estimates"));
  for (TargetEstimate& t : e.targets) {
    t.target_id = r.u64("a target estimate's id");
    load_estimate(r, "a target estimate", t.estimate, dim);
    t.co_observations = static_cast<int>(r.i64("a target estimate's co-observations"));
  }
  e.observability.resize(r.count("the latest epoch's observability"));
  for (SiteObservability& o : e.observability) {
    o.information_ratio = r.f64("a site's information ratio");
    r.matrix("a site's weakest direction", o.weakest_direction);
    o.estimated_parameters = static_cast<int>(r.i64("a site's estimated parameters"));
  }
  e.excluded_targets.resize(r.count("the latest epoch's excluded targets"));
  for (TargetId& t : e.excluded_targets) t = r.u64("an excluded target");
  e.bias_changes.resize(r.count("the latest epoch's bias changes"));
  for (auto& c : e.bias_changes) {
    c.site = r.text("a bias change's site");
    c.statistic = r.f64("a bias change's statistic");
    c.onset_epoch = r.i64("a bias change's onset");
    c.onset_stamp_ns = r.i64("a bias change's onset stamp");
    r.matrix("a bias change's step", c.step);
    r.matrix("a bias change's step sd", c.step_sd);
    c.components = static_cast<std::uint8_t>(r.u64("a bias change's components") & 0x1f);
  }
  return e;
}

void save_part(const EpochInformation& p, CheckpointWriter& w) {
  w.i64(p.shard_index);
  w.i64(p.shard_count);
  w.i64(p.epoch_index);
  w.i64(p.stamp_ns);
  w.optional_i64(p.previous_epoch);
  w.u64(p.sites.size());
  for (const auto& s : p.sites) w.text(s);
  w.u64(p.bias_models.size());
  for (BiasModel m : p.bias_models) w.u64(m.estimated);
  save_information(p.information, w);
  for (auto n : p.site_co_observations) w.u64(n);
  for (std::uint64_t v :
       {p.co_observations, p.co_observations_in_epoch, p.excluded_total, p.targets_used})
    w.u64(v);
  w.boolean(p.changed);
  w.u64(p.excluded_in_epoch.size());
  for (TargetId t : p.excluded_in_epoch) w.u64(t);
  w.boolean(!p.change_evidence.empty());
  if (!p.change_evidence.empty()) {
    w.matrix(p.change_evidence.fisher);
    w.matrix(p.change_evidence.vector);
  }
}

EpochInformation load_part(CheckpointReader& r, std::optional<int> expected_dim) {
  EpochInformation p;
  p.shard_index = static_cast<int>(r.i64("the part's shard"));
  p.shard_count = static_cast<int>(r.i64("the part's shard count"));
  p.epoch_index = r.i64("the part's epoch");
  p.stamp_ns = r.i64("the part's stamp");
  p.previous_epoch = r.optional_i64("the part's previous epoch");
  p.sites.resize(r.count("the part's sites"));
  const int dim = static_cast<int>(kBiasPerSite * p.sites.size());
  if (expected_dim && dim != *expected_dim) r.fail("a part of other sites");
  for (auto& s : p.sites) s = r.text("the part's site");
  p.bias_models.resize(r.count("the part's bias models"));
  for (BiasModel& m : p.bias_models)
    m.estimated = static_cast<std::uint8_t>(r.u64("the part's bias model"));
  load_information(r, "the part's information", p.information, dim);
  p.site_co_observations.resize(p.sites.size());
  for (auto& n : p.site_co_observations) n = r.u64("the part's co-observations");
  for (std::uint64_t* v :
       {&p.co_observations, &p.co_observations_in_epoch, &p.excluded_total, &p.targets_used})
    *v = r.u64("a part's count");
  p.changed = r.boolean("the part's change");
  p.excluded_in_epoch.resize(r.count("the part's exclusions"));
  for (TargetId& t : p.excluded_in_epoch) t = r.u64("an excluded target");
  if (r.boolean("the part's change evidence")) {
    read_matrix_of(r, "the change evidence's Fisher information", p.change_evidence.fisher, dim,
                   dim);
    read_matrix_of(r, "the change evidence's vector", p.change_evidence.vector, dim, 1);
  }
  return p;
}

}  // namespace radreg::core
