#pragma once
// The `dds:` section every service config shares, and path resolution relative to the file.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "dds/dds_settings.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::dds {

// dds: {domain: 0..232, qos_profiles: FILE (relative to the config file), transport: shm+udp|udp,
// shm_segment_mb, shm_port_queue, security: {...} (see security.hpp)}. Missing: defaults;
// FASTRTPS_DEFAULT_PROFILES_FILE and RADREG_DDS_TRANSPORT in the environment apply unless the file
// sets the key.
DdsSettings parse_dds_settings(const config::YamlField& root);

// Domain ids Fast DDS can map to UDP ports (7400 + 250 * domain + ...).
inline constexpr int kMaxDomain = 232;

// --domain N, overriding the config's dds.domain.
void add_domain_option(CLI::App& cli, std::optional<int>& domain);

}  // namespace radreg::dds
