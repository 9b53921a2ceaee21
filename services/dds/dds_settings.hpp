#pragma once
// What a radreg participant is configured with: domain, transports, QoS profiles, DDS-Security.
// No Fast DDS here, so that the config readers build and are fuzzed without the middleware.

#include <cstdint>
#include <optional>
#include <string>

#include "dds/security.hpp"

namespace radreg::dds {

struct DdsSettings {
  int domain = 0;
  std::string qos_profiles;  // Fast DDS XML profiles file; empty: code defaults only
  // Shared-memory transport (with UDPv4 beside it). Fast DDS's default segment, 512 KiB, drops
  // bursts of plots that the reliability protocol must then repair: 20 000 plots written at
  // once went 5.7k plots/s with it and 40-67k plots/s with 8-32 MiB (radreg-bench e2e).
  // 0: Fast DDS's default transports.
  std::uint32_t shm_segment_bytes = 16U * 1024U * 1024U;
  std::uint32_t shm_port_queue = 8192;
  // UDPv4 only: for hosts that share no /dev/shm (containers, separate machines).
  bool udp_only = false;
  // DDS-Security with these files; none: an open participant.
  std::optional<SecuritySettings> security;
};

}  // namespace radreg::dds
