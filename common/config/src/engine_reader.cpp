#include "radreg/config/engine_reader.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>

#include "radreg/core/estimator.hpp"
#include "radreg/core/types.hpp"

namespace radreg::config {
namespace {

const char* key_name(EngineKey k) {
  switch (k) {
    case EngineKey::estimator:
      return "estimator";
    case EngineKey::workers:
      return "workers";
    case EngineKey::epoch_s:
      return "epoch_s";
    case EngineKey::epoch_offset_s:
      return "epoch_offset_s";
    case EngineKey::pairing_tolerance_s:
      return "pairing_tolerance_s";
    case EngineKey::allowed_lateness_s:
      return "allowed_lateness_s";
    case EngineKey::site_timeout_s:
      return "site_timeout_s";
    case EngineKey::target_timeout_s:
      return "target_timeout_s";
    case EngineKey::max_time_jump_s:
      return "max_time_jump_s";
    case EngineKey::prior:
      return "prior";
    case EngineKey::gate:
      return "gate";
    case EngineKey::alignment:
      return "alignment";
    case EngineKey::process_noise:
      return "process_noise";
    case EngineKey::change_detection:
      return "change_detection";
  }
  return "?";
}

struct BiasReading {
  core::SiteBias bias;
  std::map<std::string, YamlField> where;  // "range_m" -> its key
};

BiasReading read_bias_values(const YamlField& f, bool only_these = true) {
  if (only_these) f.only_keys({"range_m", "azimuth_rad", "elevation_rad"});
  BiasReading r;
  const YamlField range = f["range_m"], azimuth = f["azimuth_rad"], elevation = f["elevation_rad"];
  r.bias = {range.number(), azimuth.number(), elevation.number()};
  r.where.emplace("range_m", range);
  r.where.emplace("azimuth_rad", azimuth);
  r.where.emplace("elevation_rad", elevation);
  return r;
}

}  // namespace

void FieldMap::bind(const std::string& field, const YamlField& where) {
  where_.insert_or_assign(field, where);
}

void FieldMap::raise_first(const std::vector<core::ConfigProblem>& problems,
                           const YamlField& fallback) const {
  if (problems.empty()) return;
  const core::ConfigProblem& p = problems.front();
  const std::string subject = p.subject.empty() ? p.fields.front() : p.subject;
  for (std::size_t i = 0; i < p.fields.size(); ++i) {
    auto it = where_.find(p.fields[i]);
    if (it == where_.end()) continue;
    if (i == 0) it->second.fail_value(p.why);
    it->second.fail_value("gives a " + subject + " that " + p.why);
  }
  fallback.fail("the default " + subject + " " + p.why);
}

const std::vector<std::string>& site_descriptor_keys() {
  static const std::vector<std::string> keys = {"lat_deg",           "lon_deg",
                                                "height_m",          "sigma_range_m",
                                                "sigma_azimuth_deg", "sigma_elevation_deg",
                                                "scan_period_s"};
  return keys;
}

core::SiteDescriptor read_site_descriptor(const YamlField& f, const core::SiteId& id) {
  core::SiteDescriptor d;
  d.site_id = id;
  FieldMap map;
  const auto read = [&](const char* key, const char* field, double scale) {
    const YamlField v = f[key];
    map.bind(field, v);
    return v.number() * scale;
  };
  d.lat_deg = read("lat_deg", "lat_deg", 1.0);
  d.lon_deg = read("lon_deg", "lon_deg", 1.0);
  d.height_m = read("height_m", "height_m", 1.0);
  d.sigma_range_m = read("sigma_range_m", "sigma_range_m", 1.0);
  d.sigma_azimuth_rad = read("sigma_azimuth_deg", "sigma_azimuth_rad", core::kDegToRad);
  d.sigma_elevation_rad = read("sigma_elevation_deg", "sigma_elevation_rad", core::kDegToRad);
  if (auto p = f.optional("scan_period_s")) {
    d.scan_period_s = p->number();
    map.bind("scan_period_s", *p);
  }
  map.raise_first(core::check(d), f);
  return d;
}

core::SiteBias read_site_bias(const YamlField& f, core::BiasRole role) {
  const BiasReading r = read_bias_values(f);
  FieldMap map;
  for (const auto& [name, where] : r.where) map.bind(name, where);
  map.raise_first(core::check(r.bias, role, ""), f);
  return r.bias;
}

core::SiteBias read_site_bias_fields(const YamlField& f, core::BiasRole role) {
  const BiasReading r = read_bias_values(f, false);
  FieldMap map;
  for (const auto& [name, where] : r.where) map.bind(name, where);
  map.raise_first(core::check(r.bias, role, ""), f);
  return r.bias;
}

void read_engine_section(const YamlField& section, const std::vector<EngineKey>& allowed,
                         core::RegistrarConfig& c, FieldMap& map) {
  std::vector<std::string> names;
  for (EngineKey k : allowed) names.emplace_back(key_name(k));
  section.only_keys(names);
  const auto has = [&](EngineKey k) {
    return std::find(allowed.begin(), allowed.end(), k) != allowed.end();
  };
  const auto duration = [&](EngineKey key, const char* field, std::int64_t& out) {
    if (!has(key)) return;
    if (auto f = section.optional(key_name(key))) {
      out = f->seconds_as_ns();
      map.bind(field, *f);
    }
  };
  if (has(EngineKey::estimator)) {
    if (auto f = section.optional("estimator")) {
      const std::vector<std::string> names_of(core::kEstimatorNames.begin(),
                                              core::kEstimatorNames.end());
      c.estimator = *core::parse_estimator(f->one_of(names_of));
    }
  }
  if (has(EngineKey::workers)) {
    if (auto f = section.optional("workers")) {
      c.workers = static_cast<int>(f->integer_in(-1'000'000, 1'000'000));
      map.bind("workers", *f);
    }
  }
  duration(EngineKey::epoch_s, "epoch_ns", c.epoch_ns);
  duration(EngineKey::epoch_offset_s, "epoch_offset_ns", c.epoch_offset_ns);
  duration(EngineKey::pairing_tolerance_s, "pairing_tolerance_ns", c.pairing_tolerance_ns);
  duration(EngineKey::allowed_lateness_s, "allowed_lateness_ns", c.allowed_lateness_ns);
  duration(EngineKey::site_timeout_s, "site_timeout_ns", c.site_timeout_ns);
  duration(EngineKey::target_timeout_s, "target_timeout_ns", c.target_timeout_ns);
  duration(EngineKey::max_time_jump_s, "max_time_jump_ns", c.max_time_jump_ns);
  if (has(EngineKey::gate)) {
    if (auto g = section.optional("gate")) {
      g->only_keys({"enabled", "probability", "after_co_observations", "consistency_window",
                    "consistency_probability"});
      if (auto f = g->optional("consistency_window")) {
        c.gate.consistency_window = static_cast<int>(f->integer_in(-1'000'000'000, 1'000'000'000));
        map.bind("gate.consistency_window", *f);
      }
      if (auto f = g->optional("consistency_probability")) {
        c.gate.consistency_probability = f->number();
        map.bind("gate.consistency_probability", *f);
      }
      if (auto f = g->optional("enabled")) c.gate.enabled = f->boolean();
      if (auto f = g->optional("probability")) {
        c.gate.probability = f->number();
        map.bind("gate.probability", *f);
      }
      if (auto f = g->optional("after_co_observations")) {
        c.gate.after_co_observations =
            static_cast<int>(f->integer_in(-1'000'000'000, 1'000'000'000));
        map.bind("gate.after_co_observations", *f);
      }
    }
  }
  if (has(EngineKey::alignment)) {
    if (auto a = section.optional("alignment")) {
      a->only_keys({"enabled", "max_gap_s", "manoeuvre_accel_mps2"});
      if (auto f = a->optional("enabled")) c.alignment.enabled = f->boolean();
      if (auto f = a->optional("max_gap_s")) {
        c.alignment.max_gap_ns = f->seconds_as_ns();
        map.bind("alignment.max_gap_ns", *f);
      }
      if (auto f = a->optional("manoeuvre_accel_mps2")) {
        c.alignment.manoeuvre_accel_mps2 = f->number();
        map.bind("alignment.manoeuvre_accel_mps2", *f);
      }
    }
  }
  if (has(EngineKey::process_noise)) {
    if (auto q = section.optional("process_noise")) {
      const BiasReading r = read_bias_values(*q);
      c.drift.process_noise = r.bias;
      for (const auto& [name, where] : r.where) map.bind("drift.process_noise." + name, where);
    }
  }
  if (has(EngineKey::change_detection)) {
    if (auto d = section.optional("change_detection")) {
      d->only_keys({"enabled", "window_epochs", "probability", "reinflate_sd"});
      if (auto f = d->optional("enabled")) c.change_detection.enabled = f->boolean();
      if (auto f = d->optional("window_epochs")) {
        c.change_detection.window_epochs =
            static_cast<int>(f->integer_in(-1'000'000'000, 1'000'000'000));
        map.bind("change_detection.window_epochs", *f);
      }
      if (auto f = d->optional("probability")) {
        c.change_detection.probability = f->number();
        map.bind("change_detection.probability", *f);
      }
      if (auto f = d->optional("reinflate_sd")) {
        const BiasReading r = read_bias_values(*f);
        c.change_detection.reinflate_sd = r.bias;
        for (const auto& [name, where] : r.where)
          map.bind("change_detection.reinflate_sd." + name, where);
      }
    }
  }
  if (has(EngineKey::prior)) {
    if (auto p = section.optional("prior")) {
      p->only_keys({"beta0", "sd"});
      const BiasReading mean = read_bias_values((*p)["beta0"]);
      const BiasReading sd = read_bias_values((*p)["sd"]);
      c.prior_mean = mean.bias;
      c.prior_sd = sd.bias;
      for (const auto& [name, where] : mean.where) map.bind("prior_mean." + name, where);
      for (const auto& [name, where] : sd.where) map.bind("prior_sd." + name, where);
    }
  }
}

const std::vector<EngineKey>& all_engine_keys() {
  static const std::vector<EngineKey> keys = {EngineKey::estimator,
                                              EngineKey::workers,
                                              EngineKey::epoch_s,
                                              EngineKey::epoch_offset_s,
                                              EngineKey::pairing_tolerance_s,
                                              EngineKey::allowed_lateness_s,
                                              EngineKey::site_timeout_s,
                                              EngineKey::target_timeout_s,
                                              EngineKey::max_time_jump_s,
                                              EngineKey::prior,
                                              EngineKey::gate,
                                              EngineKey::alignment,
                                              EngineKey::process_noise,
                                              EngineKey::change_detection};
  return keys;
}

core::RegistrarConfig load_engine_config(const std::string& path) {
  const YamlField root = YamlField::load_file(path);
  root.only_keys({"version", "dds", "registrar", "engine", "publish"});
  root["version"].integer_in(1, 1);
  core::RegistrarConfig c;
  FieldMap where;
  if (auto e = root.optional("engine")) read_engine_section(*e, all_engine_keys(), c, where);
  where.raise_first(core::check(c), root.optional("engine").value_or(root));
  return c;
}

}  // namespace radreg::config
