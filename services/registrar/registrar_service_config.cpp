#include "registrar_service_config.hpp"

#include <cmath>
#include <cstdint>
#include <optional>

#include <fmt/format.h>

#include "dds/dds_config.hpp"
#include "radreg/config/engine_reader.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::registrar {
namespace {

double seconds_in(const config::YamlField& f, double lo, double hi) {
  return f.number_in(lo, hi, fmt::format("{} to {} s", lo, hi));
}

std::int64_t ns(double s) { return std::llround(s * 1e9); }

}  // namespace

RegistrarServiceConfig load_registrar_config(const std::string& path) {
  return parse_registrar_config(config::YamlField::load_file(path));
}

RegistrarServiceConfig parse_registrar_config(const config::YamlField& root) {
  root.only_keys({"version", "dds", "registrar", "engine", "publish"});
  root["version"].integer_in(1, 1);
  RegistrarServiceConfig c;
  c.dds = dds::parse_dds_settings(root);
  if (auto r = root.optional("registrar")) {
    r->only_keys({"id", "rank", "failover_timeout_s", "expected_sites", "startup_wait_s",
                  "unknown_site_wait_s", "idle_flush_s", "plot_reader_depth", "batch_reader_depth",
                  "checkpoint", "shards"});
    if (auto f = r->optional("id")) c.id = f->text();
    if (auto f = r->optional("rank")) c.rank = static_cast<int>(f->integer_in(0, 1000));
    if (auto f = r->optional("failover_timeout_s"))
      c.failover_timeout_s = seconds_in(*f, 0.1, 3600);
    if (auto f = r->optional("expected_sites")) {
      for (const auto& s : f->sequence()) c.expected_sites.push_back(s.text());
    }
    if (auto f = r->optional("startup_wait_s")) c.startup_wait_s = seconds_in(*f, 0, 3600);
    if (auto f = r->optional("unknown_site_wait_s"))
      c.unknown_site_wait_s = seconds_in(*f, 0, 3600);
    if (auto f = r->optional("idle_flush_s")) c.idle_flush_s = seconds_in(*f, 0, 86400);
    if (auto f = r->optional("batch_reader_depth"))
      c.batch_reader_depth = static_cast<int>(f->integer_in(16, 1000000));
    if (auto f = r->optional("plot_reader_depth")) {
      c.plot_reader_depth = static_cast<int>(f->integer_in(1000, 10000000));
    }
    if (auto cp = r->optional("checkpoint")) {
      cp->only_keys({"file", "period_s"});
      c.checkpoint_file = (*cp)["file"].path_relative_to_file();
      if (c.checkpoint_file.empty()) (*cp)["file"].fail_value("must name a file");
      if (auto f = cp->optional("period_s")) c.checkpoint_period_s = seconds_in(*f, 0.1, 86400);
    }
    if (auto sh = r->optional("shards")) {
      sh->only_keys({"state_history", "missing_report_s"});
      if (auto f = sh->optional("state_history"))
        c.state_history = static_cast<int>(f->integer_in(2, 10000));
      if (auto f = sh->optional("missing_report_s")) c.missing_report_s = seconds_in(*f, 0.1, 3600);
    }
  }
  config::FieldMap where;
  if (auto e = root.optional("engine")) {
    config::read_engine_section(*e, core::engine_sections(), c.engine, where);
  }
  if (auto p = root.optional("publish")) {
    p->only_keys({"bias_period_s", "change_fraction", "target_bias", "status_period_s",
                  "converged_sd", "min_information_ratio"});
    if (auto f = p->optional("bias_period_s"))
      c.publication.period_ns = ns(seconds_in(*f, 1e-3, 3600));
    if (auto f = p->optional("change_fraction")) {
      c.publication.change_fraction = f->number_in(0, 100, "0 to 100 (fractions of the sd)");
    }
    if (auto f = p->optional("target_bias")) c.publish_target_bias = f->boolean();
    if (auto f = p->optional("status_period_s")) c.status_period_s = seconds_in(*f, 1e-2, 3600);
    if (auto f = p->optional("min_information_ratio")) {
      c.publication.min_information_ratio =
          f->number_in(0, 1e9, "0 to 1e9 (data information over prior information)");
    }
    if (auto f = p->optional("converged_sd"))
      c.publication.converged_sd = config::read_site_bias(*f, core::BiasRole::sd);
  }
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
