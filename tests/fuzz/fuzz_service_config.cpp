// libFuzzer target: any text as a registrar config and as a site config (the services' own
// sections: dds: with dds.security, registrar:, publish:, site: with site.asterix, on top of
// the shared engine: and descriptor readers). Bad input must end in a config::ConfigError,
// never in a crash, a hang or another exception.

#include <cstddef>
#include <cstdint>
#include <string>

#include "radreg/config/yaml_field.hpp"
#include "registrar_service_config.hpp"
#include "site_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)radreg::registrar::parse_registrar_config(
        radreg::config::YamlField::from_string(text, "fuzz.yaml"));
  } catch (const radreg::config::ConfigError&) {
  }
  try {
    (void)radreg::site::parse_site_config(
        radreg::config::YamlField::from_string(text, "fuzz.yaml"));
  } catch (const radreg::config::ConfigError&) {
  }
  return 0;
}
