#pragma once
// The `dds:` section every service config shares, and path resolution relative to the file.

#include <string>

#include "dds/participant.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::dds {

// dds: {domain: 0..232, qos_profiles: FILE (relative to the config file), transport: shm+udp|udp,
// shm_segment_mb, shm_port_queue}. Missing: defaults; FASTRTPS_DEFAULT_PROFILES_FILE and
// RADREG_DDS_TRANSPORT in the environment apply unless the file sets the key.
DdsSettings parse_dds_settings(const config::YamlField& root);

// A path from a config file, relative to that file's directory unless absolute.
std::string resolve_path(const config::YamlField& field);

}  // namespace radreg::dds
