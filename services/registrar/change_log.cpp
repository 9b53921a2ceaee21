#include "change_log.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <vector>

#include "radreg/core/types.hpp"

namespace radreg::registrar {

std::string describe(const radreg::BiasChangeReport& c) {
  return fmt::format(
      "site {} at epoch {} (stamp_ns {}), onset epoch {} (stamp_ns {}), {}, GLR {:.1f}",
      c.site_id(), c.detected_epoch(), c.detected_stamp_ns(), c.onset_epoch(), c.onset_stamp_ns(),
      c.components().empty() ? std::string("none")
                             : fmt::format("{}", fmt::join(c.components(), "+")),
      c.statistic());
}

bool ChangeLog::add(const core::EpochEstimate& e) {
  for (const auto& change : e.bias_changes) {
    radreg::BiasChangeReport c;
    c.site_id(change.site);
    c.detected_epoch(e.epoch_index);
    c.detected_stamp_ns(e.stamp_ns);
    c.onset_epoch(change.onset_epoch);
    c.onset_stamp_ns(change.onset_stamp_ns);
    std::vector<std::string> components;
    for (int k = 0; k < core::kBiasPerSite; ++k) {
      if ((change.components & (1u << k)) != 0) components.emplace_back(core::bias_field_name(k));
    }
    c.components(components);
    c.statistic(change.statistic);
    c.step(std::vector<double>(change.step.data(), change.step.data() + core::kBiasPerSite));
    c.step_sd(
        std::vector<double>(change.step_sd.data(), change.step_sd.data() + core::kBiasPerSite));
    c.site_changes(++per_site_[change.site]);
    last_text_ = describe(c);
    spdlog::warn(
        "bias of {}: a change was located; the estimate was run again from its onset with the "
        "site's covariance re-inflated there",
        last_text_);
    recent_.push_back(std::move(c));
    while (recent_.size() > kKept) recent_.pop_front();
  }
  return !e.bias_changes.empty();
}

void ChangeLog::fill(radreg::RegistrarStatus& status) const {
  status.last_bias_change(last_text_);
  status.recent_bias_changes(std::vector<radreg::BiasChangeReport>(recent_.begin(), recent_.end()));
}

void ChangeLog::save(core::CheckpointWriter& w) const {
  w.text(last_text_);
  w.u64(per_site_.size());
  for (const auto& [site, n] : per_site_) {
    w.text(site);
    w.u64(n);
  }
  w.u64(recent_.size());
  for (const auto& c : recent_) {
    w.text(c.site_id());
    w.i64(c.detected_epoch());
    w.i64(c.detected_stamp_ns());
    w.i64(c.onset_epoch());
    w.i64(c.onset_stamp_ns());
    w.u64(c.components().size());
    for (const auto& name : c.components()) w.text(name);
    w.f64(c.statistic());
    for (double v : c.step()) w.f64(v);
    for (double v : c.step_sd()) w.f64(v);
    w.u64(c.site_changes());
  }
}

void ChangeLog::load(core::CheckpointReader& r) {
  clear();
  last_text_ = r.text("the last bias change");
  const std::size_t sites = r.count("the sites' bias changes");
  for (std::size_t i = 0; i < sites; ++i) {
    std::string site = r.text("a site of bias changes");
    per_site_[site] = r.u64("a site's bias changes");
  }
  const std::size_t n = r.count("the recent bias changes");
  if (n > kKept) r.fail("more recent bias changes than are kept");
  for (std::size_t i = 0; i < n; ++i) {
    radreg::BiasChangeReport c;
    c.site_id(r.text("a bias change's site"));
    c.detected_epoch(r.i64("a bias change's epoch"));
    c.detected_stamp_ns(r.i64("a bias change's stamp"));
    c.onset_epoch(r.i64("a bias change's onset"));
    c.onset_stamp_ns(r.i64("a bias change's onset stamp"));
    const std::size_t components = r.count("a bias change's components");
    if (components > core::kBiasPerSite) r.fail("a bias change of more than five components");
    std::vector<std::string> names;
    for (std::size_t k = 0; k < components; ++k) names.push_back(r.text("a component"));
    c.components(names);
    c.statistic(r.f64("a bias change's statistic"));
    std::vector<double> step(core::kBiasPerSite), sd(core::kBiasPerSite);
    for (double& v : step) v = r.f64("a bias change's step");
    for (double& v : sd) v = r.f64("a bias change's step sd");
    c.step(step);
    c.step_sd(sd);
    c.site_changes(r.u64("a site's bias changes"));
    recent_.push_back(std::move(c));
  }
}

void ChangeLog::clear() {
  recent_.clear();
  per_site_.clear();
  last_text_.clear();
}

}  // namespace radreg::registrar
