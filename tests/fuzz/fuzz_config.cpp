// libFuzzer target: any text as a scenario file and as an engine: section (the YAML readers the
// executables share). Bad input must end in a config::ConfigError, never in a crash or another
// exception.

#include <cstddef>
#include <cstdint>
#include <string>

#include "radreg/config/engine_reader.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/sim/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)radreg::sim::parse_scenario(text, "fuzz.yaml");
  } catch (const radreg::config::ConfigError&) {
  }
  try {
    const auto root = radreg::config::YamlField::from_string(text, "fuzz.yaml");
    radreg::core::RegistrarConfig engine;
    radreg::config::FieldMap where;
    radreg::config::read_engine_section(root, radreg::core::engine_sections(), engine, where);
    where.raise_first(radreg::core::check(engine), root);
  } catch (const radreg::config::ConfigError&) {
  }
  return 0;
}
