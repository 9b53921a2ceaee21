#include "radreg/config/engine_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <variant>

#include "radreg/core/atmosphere.hpp"
#include "radreg/core/engine_settings.hpp"
#include "radreg/core/estimator.hpp"
#include "radreg/core/site_kind.hpp"
#include "radreg/core/types.hpp"

namespace radreg::config {
namespace {

struct BiasReading {
  core::SiteBias bias;
  std::map<std::string, YamlField> where;  // "range_m" -> its key
};

// range_m and azimuth_rad are required, elevation_rad when asked; range_gain and time_s, newer,
// keep `defaults`' when not given (a file written before them still reads the same).
BiasReading read_bias_values(const YamlField& f, bool only_these = true,
                             bool elevation_required = true,
                             const core::SiteBias& defaults = core::SiteBias{}) {
  if (only_these) f.only_keys({"range_m", "azimuth_rad", "elevation_rad", "range_gain", "time_s"});
  BiasReading r;
  const YamlField range = f["range_m"], azimuth = f["azimuth_rad"];
  r.bias = defaults;
  r.bias.range_m = range.number();
  r.bias.azimuth_rad = azimuth.number();
  r.bias.elevation_rad = 0.0;
  r.where.emplace("range_m", range);
  r.where.emplace("azimuth_rad", azimuth);
  if (elevation_required || f.has("elevation_rad")) {
    const YamlField elevation = f["elevation_rad"];
    r.bias.elevation_rad = elevation.number();
    r.where.emplace("elevation_rad", elevation);
  }
  for (const auto& [key, value] :
       {std::pair{"range_gain", &r.bias.range_gain}, std::pair{"time_s", &r.bias.time_s}}) {
    if (!f.has(key)) continue;
    const YamlField given = f[key];
    *value = given.number();
    r.where.emplace(key, given);
  }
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
  static const std::vector<std::string> keys = {"lat_deg",
                                                "lon_deg",
                                                "height_m",
                                                "sigma_range_m",
                                                "sigma_azimuth_deg",
                                                "sigma_elevation_deg",
                                                "scan_period_s",
                                                "kind",
                                                "bias_model",
                                                "sigma_horizontal_m",
                                                "sigma_vertical_m",
                                                "atmosphere",
                                                "altitude_resolution_m"};
  return keys;
}

SiteWeather read_atmosphere(const YamlField& f, const SiteWeather& defaults) {
  f.only_keys({"qnh_hpa", "temperature_offset_c", "geoid_undulation_m", "sigma_baro_m"});
  SiteWeather w = defaults;
  const auto read_if = [&f](const char* key, double& out) {
    if (auto v = f.optional(key)) out = v->number();
  };
  read_if("qnh_hpa", w.atmosphere.qnh_hpa);
  read_if("temperature_offset_c", w.atmosphere.temperature_offset_c);
  read_if("geoid_undulation_m", w.atmosphere.geoid_undulation_m);
  read_if("sigma_baro_m", w.sigma_baro_m);
  for (const std::string& problem : core::check(w.atmosphere)) {
    const std::string key = problem.substr(0, problem.find(' '));
    if (auto v = f.optional(key)) v->fail_value(problem.substr(key.size() + 1));
    f.fail("the default " + problem);
  }
  if (!(std::isfinite(w.sigma_baro_m) && w.sigma_baro_m > 0.0)) {
    if (auto v = f.optional("sigma_baro_m")) v->fail_value("must be a positive number (an sd)");
    f.fail("the default sigma_baro_m must be a positive number (an sd)");
  }
  return w;
}

core::SiteDescriptor read_site_descriptor(const YamlField& f, const core::SiteId& id,
                                          const SiteWeather& weather) {
  core::SiteDescriptor d;
  d.site_id = id;
  FieldMap map;
  const auto read = [&](const char* key, const char* field, double scale) {
    const YamlField v = f[key];
    map.bind(field, v);
    return v.number() * scale;
  };
  // The value if the key is there (an sd the kind does not use may be left out).
  const auto read_if = [&](const char* key, const char* field, double scale, double& out) {
    if (f.has(key)) out = read(key, field, scale);
  };
  if (auto k = f.optional("kind")) {
    const auto kind = core::parse_site_kind(k->one_of({"3d", "2d", "adsb"}));
    d.kind = *kind;
  }
  d.lat_deg = read("lat_deg", "lat_deg", 1.0);
  d.lon_deg = read("lon_deg", "lon_deg", 1.0);
  d.height_m = read("height_m", "height_m", 1.0);
  if (d.kind == core::SiteKind::adsb) {
    read_if("sigma_horizontal_m", "sigma_horizontal_m", 1.0, d.sigma_horizontal_m);
    read_if("sigma_vertical_m", "sigma_vertical_m", 1.0, d.sigma_vertical_m);
  } else {
    for (const char* key : {"sigma_horizontal_m", "sigma_vertical_m"}) {
      if (auto v = f.optional(key))
        v->fail("is for an adsb site; this one is of kind " + std::string(core::to_string(d.kind)));
    }
  }
  if (d.kind == core::SiteKind::radar_2d) {
    SiteWeather w = weather;
    if (auto a = f.optional("atmosphere")) {
      w = read_atmosphere(*a, weather);
      map.bind("atmosphere", *a);
      if (auto s = a->optional("sigma_baro_m")) map.bind("sigma_baro_m", *s);
    }
    d.atmosphere = w.atmosphere;
    d.sigma_baro_m = w.sigma_baro_m;
    read_if("altitude_resolution_m", "altitude_resolution_m", 1.0, d.altitude_resolution_m);
  } else {
    for (const char* key : {"atmosphere", "altitude_resolution_m"}) {
      if (auto v = f.optional(key))
        v->fail("is for a 2d site; this one is of kind " + std::string(core::to_string(d.kind)));
    }
  }
  if (d.kind != core::SiteKind::adsb) {
    d.sigma_range_m = read("sigma_range_m", "sigma_range_m", 1.0);
    d.sigma_azimuth_rad = read("sigma_azimuth_deg", "sigma_azimuth_rad", core::kDegToRad);
    if (d.kind == core::SiteKind::radar_3d) {
      d.sigma_elevation_rad = read("sigma_elevation_deg", "sigma_elevation_rad", core::kDegToRad);
    } else {
      read_if("sigma_elevation_deg", "sigma_elevation_rad", core::kDegToRad, d.sigma_elevation_rad);
    }
  }
  d.bias_model = core::default_bias_model(d.kind);
  if (auto m = f.optional("bias_model")) {
    std::vector<std::string> names;
    for (const YamlField& item : m->list()) {
      const std::string name = item.text();
      if (!core::parse_bias_parameter(name))
        item.fail_value("is no bias parameter (known: " + core::bias_parameter_names() + ")");
      if (std::find(names.begin(), names.end(), name) != names.end())
        item.fail_value("is named twice");
      names.push_back(name);
    }
    d.bias_model = core::bias_model_of(names);
    map.bind("bias_model", *m);
  }
  if (auto p = f.optional("scan_period_s")) {
    d.scan_period_s = p->number();
    map.bind("scan_period_s", *p);
  }
  map.raise_first(core::check(d), f);
  return d;
}

core::SiteBias read_site_bias(const YamlField& f, core::BiasRole role, bool elevation_required,
                              const core::SiteBias& defaults) {
  const BiasReading r = read_bias_values(f, true, elevation_required, defaults);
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

namespace {

// One setting of the table from the value `f` written for it.
void read_setting(const core::EngineSetting& s, const YamlField& f, core::RegistrarConfig& c,
                  FieldMap& map) {
  const core::SettingRef ref = s.ref(c);
  const std::string field(s.field);
  switch (s.kind) {
    case core::SettingKind::choice: {
      const std::vector<std::string> names(core::kEstimatorNames.begin(),
                                           core::kEstimatorNames.end());
      *std::get<core::EstimatorKind*>(ref) = *core::parse_estimator(f.one_of(names));
      break;
    }
    case core::SettingKind::integer:
      *std::get<int*>(ref) = static_cast<int>(f.integer_in(s.min, s.max));
      break;
    case core::SettingKind::seconds:
      *std::get<std::int64_t*>(ref) = f.seconds_as_ns();
      break;
    case core::SettingKind::number:
      *std::get<double*>(ref) = f.number();
      break;
    case core::SettingKind::flag:
      *std::get<bool*>(ref) = f.boolean();
      break;
    case core::SettingKind::bias: {
      const BiasReading r = read_bias_values(f, true, true, *std::get<core::SiteBias*>(ref));
      *std::get<core::SiteBias*>(ref) = r.bias;
      for (const auto& [name, where] : r.where) map.bind(field + "." + name, where);
      return;
    }
  }
  map.bind(field, f);
}

}  // namespace

void read_engine_section(const YamlField& section, const std::vector<std::string>& allowed,
                         core::RegistrarConfig& c, FieldMap& map) {
  section.only_keys(allowed);
  for (const std::string& name : allowed) {
    const std::optional<YamlField> top = section.optional(name);
    if (!top) continue;
    const core::EngineSetting* whole = nullptr;
    std::vector<const core::EngineSetting*> nested;
    for (const core::EngineSetting& s : core::engine_settings()) {
      if (s.key.empty() || core::section_of(s) != name) continue;
      if (s.key == name) {
        whole = &s;
      } else {
        nested.push_back(&s);
      }
    }
    if (whole != nullptr) {
      read_setting(*whole, *top, c, map);
      continue;
    }
    if (nested.empty()) throw std::logic_error("engine section '" + name + "' is in no setting");
    std::vector<std::string> keys;
    for (const core::EngineSetting* s : nested) keys.emplace_back(core::name_in_section(*s));
    top->only_keys(keys);
    for (const core::EngineSetting* s : nested) {
      const std::string key(core::name_in_section(*s));
      if (s->required_in_section) {
        read_setting(*s, (*top)[key], c, map);
      } else if (auto f = top->optional(key)) {
        read_setting(*s, *f, c, map);
      }
    }
  }
}

core::RegistrarConfig load_engine_config(const std::string& path) {
  const YamlField root = YamlField::load_file(path);
  root.only_keys({"version", "dds", "registrar", "engine", "publish"});
  root["version"].integer_in(1, 1);
  core::RegistrarConfig c;
  FieldMap where;
  if (auto e = root.optional("engine")) read_engine_section(*e, core::engine_sections(), c, where);
  where.raise_first(core::check(c), root.optional("engine").value_or(root));
  return c;
}

}  // namespace radreg::config
