#pragma once
// radreg-registrar's configuration file (see deploy/config/registrar.yaml for every key).

#include <string>
#include <vector>

#include "dds/dds_settings.hpp"
#include "radreg/config/section_table.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/core/publication_policy.hpp"
#include "radreg/core/registrar.hpp"

namespace radreg::registrar {

struct RegistrarServiceConfig {
  dds::DdsSettings dds;
  std::string id = "registrar";
  // Failover: of the registrars alive on the domain, the one of lowest rank (then id) publishes
  // radreg/bias; a better one not heard from (radreg/status) for failover_timeout_s is gone.
  int rank = 0;
  double failover_timeout_s = 3.0;
  std::vector<core::SiteId> expected_sites;
  double startup_wait_s = 10.0;
  double unknown_site_wait_s = 5.0;
  double idle_flush_s = 2.0;  // close every open epoch when no plot came for this long (0: never)
  core::RegistrarConfig engine;
  core::PublicationSettings publication;
  bool publish_target_bias = true;
  double status_period_s = 1.0;
  int plot_reader_depth = 100000;
  int batch_reader_depth = 1024;  // PlotBatch samples (up to 4096 plots each)
  // Checkpoint (registrar.checkpoint): the engine's whole state written every period and at a
  // stop, restored at start. Empty file: off.
  std::string checkpoint_file;
  double checkpoint_period_s = 10.0;
  // Registrars in shards (registrar.shards; --shard I/N sets engine.shard_*, --fuse N this).
  int fuse_shards = 0;  // N > 0: this process is the fusion node of N shards
  // Parts and fused states kept by their writers for a process that starts late: at least the
  // epochs in a checkpoint period (checkpoint.period_s / engine.epoch_s), with room.
  int state_history = 64;
  // An epoch held this long for a shard's part (fusion node), or a shard waiting this long
  // for a fused state, is reported (log and radreg/status health).
  double missing_report_s = 5.0;
};

// The keys of the registrar: and publish: sections (docs/service.md holds them as tables).
const std::vector<config::SectionKey<RegistrarServiceConfig>>& registrar_section_keys();
const std::vector<config::SectionKey<RegistrarServiceConfig>>& publish_section_keys();

// Throws config::ConfigError (file, key, line, value, what is allowed).
RegistrarServiceConfig load_registrar_config(const std::string& path);
// The same from YAML already read (what load_registrar_config does after reading the file).
RegistrarServiceConfig parse_registrar_config(const config::YamlField& root);

}  // namespace radreg::registrar
