// radreg-registrar: the central service (see registrar_service.hpp).

#include <memory>
#include <optional>
#include <string>

#include "dds/dds_config.hpp"
#include "radreg/app/program.hpp"
#include "registrar_config.hpp"
#include "registrar_service.hpp"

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
  app::CommonOptions common;
  app::add_common_options(cli, common);
  return app::run_main(cli, argc, argv, common, [&] {
    registrar::RegistrarServiceConfig config = registrar::load_registrar_config(config_file);
    if (domain) config.dds.domain = *domain;
    if (workers) config.engine.workers = *workers;
    if (id) config.id = *id;
    if (rank) config.rank = *rank;
    if (checkpoint) config.checkpoint_file = *checkpoint;
    return std::make_unique<registrar::RegistrarService>(config);
  });
}
