#pragma once
// Readers of what the scenario files and the service configs share: a site's descriptor, a
// bias or its sd, and the engine's settings. They read values; the rules those values must
// obey are the engine's (core::check), and each broken rule is reported at the key that was
// written: file, line, key path, value, what is allowed.

#include <map>
#include <string>
#include <vector>

#include "radreg/config/yaml_field.hpp"
#include "radreg/core/engine_settings.hpp"
#include "radreg/core/registrar_config.hpp"

namespace radreg::config {

// Where each engine field was read from.
class FieldMap {
 public:
  void bind(const std::string& field, const YamlField& where);
  // Throws ConfigError for the first problem, at the first of its fields read from the file;
  // if none was (all defaults), at `fallback`, naming the field. Nothing if problems is empty.
  void raise_first(const std::vector<core::ConfigProblem>& problems,
                   const YamlField& fallback) const;

 private:
  std::map<std::string, YamlField> where_;
};

// The keys of a site descriptor in a file (angles in degrees there, radians in the engine).
const std::vector<std::string>& site_descriptor_keys();

// The day's atmosphere and the altimeters' sd, what a 2d site turns flight levels into heights
// with: `atmosphere: {qnh_hpa, temperature_offset_c, geoid_undulation_m, sigma_baro_m}`, each
// key optional (what is left out stays as in `defaults`), checked.
struct SiteWeather {
  core::Atmosphere atmosphere;
  double sigma_baro_m = 30.0;
};
SiteWeather read_atmosphere(const YamlField& f, const SiteWeather& defaults = {});

// Reads those keys of `f` (the caller decides what else `f` may hold) and checks the result. A
// 2d site without its own `atmosphere` has `weather` (a scenario's or a SITES.yaml's).
core::SiteDescriptor read_site_descriptor(const YamlField& f, const core::SiteId& id,
                                          const SiteWeather& weather = {});

// {range_m, azimuth_rad, elevation_rad, range_gain, time_s}, checked as a bias, an sd or a rate;
// elevation_rad may be left out (0) unless `elevation_required` (a 2d radar has none);
// range_gain and time_s may be left out (those of `defaults`).
core::SiteBias read_site_bias(const YamlField& f, core::BiasRole role,
                              bool elevation_required = true,
                              const core::SiteBias& defaults = core::SiteBias{});
// The same keys of a mapping that holds others too (the caller checks its keys).
core::SiteBias read_site_bias_fields(const YamlField& f, core::BiasRole role);

// Reads the settings (core/engine_settings.hpp) of `section` whose top-level keys are in
// `allowed` (core::engine_sections() for all; a key not in it is an error) into `config` and
// records where each came from in `map`. Does not check the result: the caller may still
// derive fields (a scenario's epoch is its sampling period) before calling
// map.raise_first(core::check(config)).
void read_engine_section(const YamlField& section, const std::vector<std::string>& allowed,
                         core::RegistrarConfig& config, FieldMap& map);

// The engine settings of a radreg-registrar config file (its engine: section, checked; the
// other sections are the service's and are not read here). Throws ConfigError.
core::RegistrarConfig load_engine_config(const std::string& path);

}  // namespace radreg::config
