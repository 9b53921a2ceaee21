#include "registrar_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dds/dds_config.hpp"
#include "radreg/scenario.hpp"
#include "radreg/yaml_reader.hpp"

namespace radreg::registrar {
namespace {

double seconds_in(const core::YamlField& f, double lo, double hi) {
  return f.number_in(lo, hi, fmt::format("{} to {} s", lo, hi));
}

std::int64_t ns(double s) { return std::llround(s * 1e9); }

}  // namespace

RegistrarServiceConfig load_registrar_config(const std::string& path) {
  const core::YamlField root = core::YamlField::load_file(path);
  root.only_keys({"version", "dds", "registrar", "engine", "publish"});
  root["version"].integer_in(1, 1);
  RegistrarServiceConfig c;
  c.dds = dds::parse_dds_settings(root);
  if (auto r = root.optional("registrar")) {
    r->only_keys({"id", "expected_sites", "startup_wait_s", "unknown_site_wait_s", "idle_flush_s",
                  "plot_reader_depth"});
    if (auto f = r->optional("id")) c.id = f->text();
    if (auto f = r->optional("expected_sites")) {
      for (const auto& s : f->sequence()) c.expected_sites.push_back(s.text());
    }
    if (auto f = r->optional("startup_wait_s")) c.startup_wait_s = seconds_in(*f, 0, 3600);
    if (auto f = r->optional("unknown_site_wait_s"))
      c.unknown_site_wait_s = seconds_in(*f, 0, 3600);
    if (auto f = r->optional("idle_flush_s")) c.idle_flush_s = seconds_in(*f, 0, 86400);
    if (auto f = r->optional("plot_reader_depth")) {
      c.plot_reader_depth = static_cast<int>(f->integer_in(1000, 10000000));
    }
  }
  if (auto e = root.optional("engine")) {
    e->only_keys({"estimator", "workers", "epoch_s", "epoch_offset_s", "pairing_tolerance_s",
                  "allowed_lateness_s", "site_timeout_s", "max_time_jump_s", "prior"});
    auto& g = c.engine;
    if (auto f = e->optional("estimator")) {
      core::parse_estimator(f->one_of({"paper", "relinearized"}), g.estimator);
    }
    if (auto f = e->optional("workers")) g.workers = static_cast<int>(f->integer_in(0, 256));
    if (auto f = e->optional("epoch_s")) g.epoch_ns = ns(seconds_in(*f, 1e-3, 3600));
    if (auto f = e->optional("epoch_offset_s")) g.epoch_offset_ns = ns(seconds_in(*f, -3600, 3600));
    if (auto f = e->optional("pairing_tolerance_s")) {
      g.pairing_tolerance_ns = ns(seconds_in(*f, 0, 10));
      if (g.pairing_tolerance_ns >= g.epoch_ns) f->fail("must be less than engine.epoch_s");
    }
    if (auto f = e->optional("allowed_lateness_s"))
      g.allowed_lateness_ns = ns(seconds_in(*f, 0, 3600));
    if (auto f = e->optional("site_timeout_s")) g.site_timeout_ns = ns(seconds_in(*f, 1e-3, 86400));
    if (auto f = e->optional("max_time_jump_s")) g.max_time_jump_ns = ns(seconds_in(*f, 1e-3, 1e6));
    if (auto p = e->optional("prior")) {
      p->only_keys({"beta0", "sd"});
      g.prior_mean = core::parse_site_bias((*p)["beta0"], false);
      g.prior_sd = core::parse_site_bias((*p)["sd"], true);
    }
  }
  if (auto p = root.optional("publish")) {
    p->only_keys(
        {"bias_period_s", "change_fraction", "target_bias", "status_period_s", "converged_sd"});
    if (auto f = p->optional("bias_period_s"))
      c.publication.period_ns = ns(seconds_in(*f, 1e-3, 3600));
    if (auto f = p->optional("change_fraction")) {
      c.publication.change_fraction = f->number_in(0, 100, "0 to 100 (fractions of the sd)");
    }
    if (auto f = p->optional("target_bias")) c.publish_target_bias = f->boolean();
    if (auto f = p->optional("status_period_s")) c.status_period_s = seconds_in(*f, 1e-2, 3600);
    if (auto f = p->optional("converged_sd"))
      c.publication.converged_sd = core::parse_site_bias(*f, true);
  }
  c.engine.per_target_estimates = c.publish_target_bias;
  try {
    core::validate(c.engine);
  } catch (const std::invalid_argument& e) {
    root["engine"].fail(e.what());
  }
  return c;
}

}  // namespace radreg::registrar
