#include "dds/dds_config.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace radreg::dds {

void add_domain_option(CLI::App& cli, std::optional<int>& domain) {
  cli.add_option("--domain", domain, "DDS domain id, overrides dds.domain")
      ->check(CLI::Range(0, kMaxDomain));
}

DdsSettings parse_dds_settings(const config::YamlField& root) {
  DdsSettings s;
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env != nullptr && *env) {
    s.qos_profiles = env;
  }
  if (const char* env = std::getenv("RADREG_DDS_TRANSPORT"); env != nullptr && *env) {
    const std::string t = env;
    if (t != "udp" && t != "shm+udp") {
      throw config::ConfigError("RADREG_DDS_TRANSPORT: value \"" + t +
                                "\" is not allowed; allowed: udp, shm+udp");
    }
    s.udp_only = t == "udp";
  }
  auto dds = root.optional("dds");
  if (!dds) return s;
  dds->only_keys(
      {"domain", "qos_profiles", "transport", "shm_segment_mb", "shm_port_queue", "security"});
  if (auto sec = dds->optional("security")) s.security = parse_security_settings(*sec);
  if (auto t = dds->optional("transport")) s.udp_only = t->one_of({"shm+udp", "udp"}) == "udp";
  if (auto d = dds->optional("domain")) s.domain = static_cast<int>(d->integer_in(0, kMaxDomain));
  if (auto f = dds->optional("shm_segment_mb")) {
    s.shm_segment_bytes = static_cast<std::uint32_t>(f->integer_in(0, 1024)) * 1024U * 1024U;
  }
  if (auto f = dds->optional("shm_port_queue")) {
    s.shm_port_queue = static_cast<std::uint32_t>(f->integer_in(16, 1'000'000));
  }
  if (auto q = dds->optional("qos_profiles")) {
    s.qos_profiles = q->path_relative_to_file();
    if (!std::filesystem::is_regular_file(s.qos_profiles)) {
      q->fail("file \"" + s.qos_profiles + "\" does not exist");
    }
  }
  return s;
}

}  // namespace radreg::dds
