// radreg-registrar: the central service. Subscribes radreg/sites and radreg/plots, runs the
// registration engine and publishes radreg/bias, radreg/target_bias and radreg/status.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <optional>

#include "radreg/app.hpp"
#include "radreg/yaml_reader.hpp"
#include "registrar_config.hpp"
#include "registrar_service.hpp"

int main(int argc, char** argv) {
  namespace app = radreg::app;
  CLI::App cli{
      "radreg-registrar: estimates every radar site's bias from the plots on radreg/plots "
      "and publishes the fused estimate on radreg/bias."};
  std::string config_file;
  std::optional<int> domain;
  std::optional<int> workers;
  std::string log_level = "info";
  cli.add_option("--config", config_file,
                 "registrar configuration YAML (see deploy/config/registrar.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cli.add_option("--domain", domain, "DDS domain id, overrides dds.domain")
      ->check(CLI::Range(0, 232));
  cli.add_option("--workers", workers, "engine worker threads, overrides engine.workers")
      ->check(CLI::Range(0, 256));
  app::add_common_options(cli, log_level);
  if (auto done = app::parse_command_line(cli, argc, argv, log_level)) return *done;
  radreg::registrar::RegistrarServiceConfig config;
  try {
    config = radreg::registrar::load_registrar_config(config_file);
    if (domain) config.dds.domain = *domain;
    if (workers) config.engine.workers = *workers;
  } catch (const radreg::core::ConfigError& e) {
    spdlog::error("{}", e.what());
    return app::kConfigError;
  }
  try {
    radreg::registrar::RegistrarService service(config);
    service.run(app::stop_flag());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return app::kRuntimeError;
  }
  return app::kOk;
}
