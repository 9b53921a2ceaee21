#pragma once
// Scenario files (YAML schema version 1; the keys are listed in docs/simulator.md). Every error
// names the file, the line, the key path, the value and what is allowed.

#include <string>

#include "radreg/config/engine_reader.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

// Throw config::ConfigError.
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& yaml_text, const std::string& name);
Scenario parse_scenario_field(const config::YamlField& root);
// One entry of a scenario's sites: (the key `bias` may be left out when !bias_required; the
// site's true_bias is then zero). A 2d site without its own `atmosphere` has `weather`.
// `extra_keys` are allowed beside the schema's (the caller reads them).
ScenarioSite parse_scenario_site(const config::YamlField& f, bool bias_required,
                                 const config::SiteWeather& weather = {},
                                 const std::vector<std::string>& extra_keys = {});

}  // namespace radreg::sim
