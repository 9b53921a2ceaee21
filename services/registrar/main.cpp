// radreg-registrar: the central service (see registrar_service.hpp).

#include <optional>
#include <string>

#include "dds/dds_config.hpp"
#include "radreg/app/program.hpp"
#include "radreg/config/engine_settings_text.hpp"
#include "registrar_service_config.hpp"
#include "role.hpp"

int main(int argc, char** argv) {
  namespace app = radreg::app;
  namespace registrar = radreg::registrar;
  CLI::App cli{
      "radreg-registrar: estimates every radar site's bias from the plots on radreg/plots "
      "and publishes the fused estimate on radreg/bias."};
  std::string config_file;
  std::optional<int> domain;
  std::optional<int> workers;
  std::optional<std::string> id;
  std::optional<int> rank;
  std::optional<std::string> checkpoint;
  std::optional<std::string> shard;
  std::optional<registrar::ShardSpec> shard_spec;
  std::optional<int> fuse;
  cli.add_option("--config", config_file,
                 "registrar configuration YAML (see deploy/config/registrar.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  radreg::dds::add_domain_option(cli, domain);
  cli.add_option("--workers", workers, "engine worker threads, overrides engine.workers")
      ->check(CLI::Range(0, 256));
  cli.add_option("--id", id, "this registrar's id, overrides registrar.id");
  cli.add_option("--rank", rank,
                 "failover rank, overrides registrar.rank (0 first: the alive registrar of lowest "
                 "rank publishes radreg/bias)")
      ->check(CLI::Range(0, 1000));
  cli.add_option("--checkpoint", checkpoint,
                 "checkpoint file, overrides registrar.checkpoint.file (on with its period, 10 s "
                 "by default): the state is written there every period and at a stop, and "
                 "restored from there at start");
  auto* shard_option =
      cli.add_option("--shard", shard,
                     "I/N: run as shard I (0..N-1) of N: keep the targets hashed to I, publish "
                     "each epoch's information on radreg/information and linearise at the "
                     "fusion node's radreg/fused_state (id and checkpoint file get -shardI)")
          ->check([](const std::string& v) -> std::string {
            if (registrar::parse_shard(v)) return "";
            return "--shard " + v + ": must be I/N with 1 <= N <= 256 and 0 <= I < N, e.g. 0/2";
          })
          ->each([&](const std::string& v) { shard_spec = registrar::parse_shard(v); });
  cli.add_option("--fuse", fuse,
                 "N: run as a fusion node of N shards: fuse their radreg/information and "
                 "publish radreg/bias and radreg/fused_state (of several fusion nodes, the "
                 "alive one of lowest --rank; the others stand by)")
      ->check(CLI::Range(1, 256))
      ->excludes(shard_option);
  cli.footer(radreg::config::section_help("registrar", registrar::registrar_section_keys()) + "\n" +
             radreg::config::section_help("publish", registrar::publish_section_keys()) + "\n" +
             radreg::config::engine_settings_help());
  app::CommonOptions common;
  app::add_common_options(cli, common);
  return app::run_main(cli, argc, argv, common, [&] {
    registrar::RegistrarServiceConfig config = registrar::load_registrar_config(config_file);
    if (domain) config.dds.domain = *domain;
    if (workers) config.engine.workers = *workers;
    if (id) config.id = *id;
    if (rank) config.rank = *rank;
    if (shard_spec)
      registrar::apply_shard(*shard_spec, id.has_value(), checkpoint.has_value(), config);
    if (checkpoint) config.checkpoint_file = *checkpoint;
    if (fuse) config.fuse_shards = *fuse;
    return registrar::make_registrar_program(config);
  });
}
