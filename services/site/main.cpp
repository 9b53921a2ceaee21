// radreg-site: announces a radar site and publishes its plots on DDS (see site_program.hpp).

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "dds/dds_config.hpp"
#include "radreg/app/program.hpp"
#include "site_config.hpp"
#include "site_program.hpp"

int main(int argc, char** argv) {
  namespace site = radreg::site;
  namespace app = radreg::app;
  CLI::App cli{
      "radreg-site: announces a radar site and publishes its plots on DDS "
      "(topics radreg/sites, and radreg/plots or in batches radreg/plot_batches)."};
  std::string config_file;
  std::optional<int> domain;
  std::string speed;
  std::optional<int> run;
  std::optional<int> batch;
  bool print_plots = false;
  std::string print_sources;
  auto* config_option =
      cli.add_option("--config", config_file,
                     "site configuration YAML (see deploy/config/site-a.yaml); required unless "
                     "--print-sources")
          ->check(CLI::ExistingFile);
  cli.add_option("--print-sources", print_sources,
                 "list what an ASTERIX recording (data blocks, or a pcap/pcapng capture) holds: "
                 "each source's category, SAC/SIC, records, time span and items, a capture's UDP "
                 "destinations; then exit, without a config and without DDS")
      ->check(CLI::ExistingFile)
      ->excludes(config_option);
  radreg::dds::add_domain_option(cli, domain);
  cli.add_option("--speed", speed, "times real time, or \"max\"; overrides site.speed");
  cli.add_option("--run", run, "Monte Carlo run to publish; overrides site.run")
      ->check(CLI::Range(0, 10000000));
  cli.add_option("--batch", batch,
                 "plots per DDS sample (1: each plot on radreg/plots; more: radreg/plot_batches); "
                 "overrides site.batch.max_plots")
      ->check(CLI::Range(1, site::BatchSettings::kMaxPlots));
  cli.add_flag("--print-plots", print_plots,
               "print the plots the site's source gives as plots.csv rows (k: the plot's "
               "sequence number) on stdout and exit, without DDS: to check an input, e.g. an "
               "ASTERIX recording");
  app::CommonOptions common;
  app::add_common_options(cli, common);
  cli.footer(radreg::config::section_help("site", radreg::site::site_section_keys()));
  return app::run_main(cli, argc, argv, common, [&]() -> std::unique_ptr<app::Program> {
    if (!print_sources.empty()) return site::make_source_printer(print_sources);
    if (config_file.empty()) throw app::UsageError("--config is required (or --print-sources)");
    site::SiteConfig config = site::load_site_config(config_file);
    if (domain) config.dds.domain = *domain;
    if (run) config.run = *run;
    if (batch) config.batch.max_plots = *batch;
    if (!speed.empty()) {
      try {
        config.speed = site::parse_speed(speed);
      } catch (const std::invalid_argument& e) {
        throw app::UsageError(std::string("--speed: ") + e.what());
      }
    }
    if (print_plots) return site::make_plot_printer(std::move(config));
    return std::make_unique<site::SiteProgram>(std::move(config));
  });
}
