#pragma once
// The engine's settings as one table: the key a file writes, the RegistrarConfig field it sets
// (as check() names it), its kind, unit, default and one line of doc. The engine: section
// reader, the scenario file, the checkpoint record, radreg-registrar --engine-settings,
// docs/engine.md and the tests take their keys from here, so a setting is spelled once.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "radreg/core/registrar_config.hpp"

namespace radreg::core {

enum class SettingKind {
  choice,   // one of kEstimatorNames
  integer,  // a whole number in [min, max] as read (check() has the engine's own rules)
  seconds,  // seconds in the files, ns in the engine
  number,
  flag,
  bias,  // {range_m, azimuth_rad, elevation_rad}: a bias, an sd or a rate
};

using SettingRef = std::variant<EstimatorKind*, int*, std::int64_t*, double*, bool*, SiteBias*>;

struct EngineSetting {
  // In a file's engine: section, dotted ("gate.probability"). Empty: the service sets it, not a
  // file (per_target_estimates from publish.target_bias, shard_* from --shard).
  std::string_view key;
  // In RegistrarConfig, dotted as check() names it ("gate.probability", "epoch_ns"); a bias is
  // the prefix of its three fields ("prior_sd" for prior_sd.range_m ...).
  std::string_view field;
  SettingKind kind;
  std::string_view unit;  // in the files
  std::string_view doc;
  // The engine's state depends on it: a checkpoint written with another value is refused.
  bool checkpointed = true;
  // Given its section, the key must be there too (prior: beta0 and sd).
  bool required_in_section = false;
  std::int64_t min = 0, max = 0;  // integer only
  SettingRef (*ref)(RegistrarConfig&) = nullptr;
};

// In the checkpoint record's order (registrar_checkpoint.cpp writes the values in it).
std::span<const EngineSetting> engine_settings();

// The setting's section in a file: "gate" for "gate.probability", the key itself at the top.
std::string_view section_of(const EngineSetting& s);
// The key within its section: "probability" for "gate.probability"; the key at the top.
std::string_view name_in_section(const EngineSetting& s);
// Every top-level key of an engine: section, in table order, once each.
std::vector<std::string> engine_sections();

// The value of a setting in `config`, as written in the files ("1", "0.05", "true",
// "relinearized", "{range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}").
std::string setting_text(const EngineSetting& s, const RegistrarConfig& config);

// What a checkpoint compares: (field, value) of every checkpointed setting in table order, a
// bias as its three fields.
std::vector<std::pair<std::string, double>> checkpointed_values(const RegistrarConfig& config);

}  // namespace radreg::core
