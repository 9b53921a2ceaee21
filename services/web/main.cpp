// radreg-web: the C2 web view (see web_service.hpp).

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "dds/dds_config.hpp"
#include "radreg/app/program.hpp"
#include "web_config.hpp"
#include "web_service.hpp"

int main(int argc, char** argv) {
  namespace app = radreg::app;
  namespace web = radreg::web;
  CLI::App cli{
      "radreg-web: serves a live page of every radar's bias (radreg/bias, radreg/status, "
      "radreg/sites), its JSON API and Prometheus /metrics over HTTP; it only reads the "
      "domain."};
  std::string config_file;
  std::optional<int> domain;
  std::optional<std::string> listen;
  cli.add_option("--config", config_file, "web configuration YAML (see deploy/config/web.yaml)")
      ->check(CLI::ExistingFile);
  radreg::dds::add_domain_option(cli, domain);
  cli.add_option("--listen", listen,
                 "ADDRESS:PORT of the HTTP server, overrides web.listen (default 127.0.0.1:8080)");
  app::CommonOptions common;
  app::add_common_options(cli, common);
  return app::run_main(cli, argc, argv, common, [&] {
    web::WebConfig config = config_file.empty()
                                ? web::parse_web_config(radreg::config::YamlField::from_string(
                                      "version: 1", "<defaults>"))
                                : web::load_web_config(config_file);
    if (domain) config.dds.domain = *domain;
    if (listen) {
      try {
        web::split_listen(*listen);
      } catch (const std::invalid_argument& e) {
        throw app::UsageError(std::string("--listen ") + e.what());
      }
      config.listen = *listen;
    }
    return std::make_unique<web::WebService>(config);
  });
}
