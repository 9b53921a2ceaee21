#include "registrar_service_config.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "dds/dds_config.hpp"
#include "radreg/config/engine_reader.hpp"
#include "radreg/config/section_table.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/core/value_text.hpp"

namespace radreg::registrar {
namespace {

using C = RegistrarServiceConfig;
using Key = config::SectionKey<C>;

std::int64_t ns(double s) { return std::llround(s * 1e9); }

}  // namespace

const std::vector<config::SectionKey<RegistrarServiceConfig>>& registrar_section_keys() {
  static const std::vector<Key> keys = {
      {"id", "", "this registrar's id, in radreg/status (--id overrides)",
       [](const config::YamlField& f, C& c) { c.id = f.text(); }, [](const C& c) { return c.id; }},
      config::integer_key<C>(
          "rank", "",
          "failover rank: of the registrars alive on the domain (of the fusion nodes, with "
          "--fuse), the one of lowest rank (then id) publishes radreg/bias (--rank overrides)",
          &C::rank, 0, 1000),
      config::seconds_key<C>(
          "failover_timeout_s",
          "a registrar of a better rank not heard from for this long is gone; more than "
          "publish.status_period_s",
          &C::failover_timeout_s, 0.1, 3600),
      {"expected_sites", "",
       "sites waited for at start, registered in this order (the bias vector's order)",
       [](const config::YamlField& f, C& c) {
         for (const auto& s : f.sequence()) c.expected_sites.push_back(s.text());
       },
       [](const C& c) {
         return c.expected_sites.empty()
                    ? std::string()
                    : "[" + fmt::format("{}", fmt::join(c.expected_sites, ", ")) + "]";
       }},
      config::seconds_key<C>(
          "startup_wait_s",
          "plots are held at start until every expected site announced itself, or this long",
          &C::startup_wait_s, 0, 3600),
      config::seconds_key<C>(
          "unknown_site_wait_s",
          "then a plot of a site not yet announced waits this long for its descriptor",
          &C::unknown_site_wait_s, 0, 3600),
      config::seconds_key<C>(
          "idle_flush_s",
          "no plot for this long closes every open epoch (the end of a stream); 0: never",
          &C::idle_flush_s, 0, 86400),
      config::integer_key<C>("plot_reader_depth", "plots", "the radreg/plots reader's history",
                             &C::plot_reader_depth, 1000, 10000000),
      config::integer_key<C>("batch_reader_depth", "batches",
                             "the radreg/plot_batches reader's history (up to 4096 plots a batch)",
                             &C::batch_reader_depth, 16, 1000000),
      {"checkpoint.file", "",
       "the engine's whole state, written every period_s and at a stop, restored at start "
       "(relative to this file; --checkpoint overrides); no checkpoint: off",
       [](const config::YamlField& f, C& c) {
         c.checkpoint_file = f.path_relative_to_file();
         if (c.checkpoint_file.empty()) f.fail_value("must name a file");
       },
       [](const C& c) { return c.checkpoint_file; }, true},
      config::seconds_key<C>("checkpoint.period_s", "the checkpoint's period",
                             &C::checkpoint_period_s, 0.1, 86400),
      config::integer_key<C>(
          "shards.state_history", "epochs",
          "parts and fused states their writers keep for a shard or fusion node that "
          "restarts: more than checkpoint.period_s / engine.epoch_s",
          &C::state_history, 2, 10000),
      config::seconds_key<C>(
          "shards.missing_report_s",
          "an epoch held this long for a missing shard's part (or a shard waiting this long "
          "for a fused state) is logged and in health",
          &C::missing_report_s, 0.1, 3600),
  };
  return keys;
}

const std::vector<config::SectionKey<RegistrarServiceConfig>>& publish_section_keys() {
  static const std::vector<Key> keys = {
      {"bias_period_s", "s", "radreg/bias at least this often (the latest estimate)",
       [](const config::YamlField& f, C& c) {
         c.publication.period_ns = ns(f.number_in(1e-3, 3600, "0.001 to 3600 s"));
       },
       [](const C& c) {
         return config::number_text(static_cast<double>(c.publication.period_ns) / 1e9);
       }},
      {"change_fraction", "sd",
       "...and at once when a site's estimate moved by more than this fraction of its sd since "
       "the last publication (0: every epoch)",
       [](const config::YamlField& f, C& c) {
         c.publication.change_fraction = f.number_in(0, 100, "0 to 100 (fractions of the sd)");
       },
       [](const C& c) { return config::number_text(c.publication.change_fraction); }},
      {"target_bias", "", "per-target estimates on radreg/target_bias",
       [](const config::YamlField& f, C& c) { c.publish_target_bias = f.boolean(); },
       [](const C& c) { return std::string(c.publish_target_bias ? "true" : "false"); }},
      config::seconds_key<C>("status_period_s", "radreg/status period", &C::status_period_s, 1e-2,
                             3600),
      {"converged_sd", "m, rad, rad, 1, s",
       "converged needs every site's sd at or below these (and min_information_ratio)",
       [](const config::YamlField& f, C& c) {
         c.publication.converged_sd = config::read_site_bias(
             f, core::BiasRole::sd, true, core::PublicationSettings{}.converged_sd);
       },
       [](const C& c) { return core::bias_text(c.publication.converged_sd); }},
      {"min_information_ratio", "",
       "converged needs every site observable: the data inform its least informed direction "
       "this many times more than its prior does",
       [](const config::YamlField& f, C& c) {
         c.publication.min_information_ratio =
             f.number_in(0, 1e9, "0 to 1e9 (data information over prior information)");
       },
       [](const C& c) { return config::number_text(c.publication.min_information_ratio); }},
  };
  return keys;
}

RegistrarServiceConfig load_registrar_config(const std::string& path) {
  return parse_registrar_config(config::YamlField::load_file(path));
}

RegistrarServiceConfig parse_registrar_config(const config::YamlField& root) {
  root.only_keys({"version", "dds", "registrar", "engine", "publish"});
  root["version"].integer_in(1, 1);
  RegistrarServiceConfig c;
  c.dds = dds::parse_dds_settings(root);
  if (auto r = root.optional("registrar")) config::read_section(*r, registrar_section_keys(), c);
  config::FieldMap where;
  if (auto e = root.optional("engine")) {
    config::read_engine_section(*e, core::engine_sections(), c.engine, where);
  }
  if (auto p = root.optional("publish")) config::read_section(*p, publish_section_keys(), c);
  c.engine.per_target_estimates = c.publish_target_bias;
  if (c.failover_timeout_s <= c.status_period_s) {
    // Named at whichever of the two keys was written (the failover timeout first).
    std::optional<config::YamlField> at;
    if (auto r = root.optional("registrar")) at = r->optional("failover_timeout_s");
    if (!at) {
      if (auto p = root.optional("publish")) at = p->optional("status_period_s");
    }
    at.value_or(root).fail_value(
        fmt::format("must be longer than the status period: registrar.failover_timeout_s {} s, "
                    "publish.status_period_s {} s (a registrar is heard from once a status period)",
                    c.failover_timeout_s, c.status_period_s));
  }
  where.raise_first(core::check(c.engine), root.optional("engine").value_or(root));
  return c;
}

}  // namespace radreg::registrar
