#include "monitor_program.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "dds/dds_config.hpp"
#include "dds/wire_json.hpp"
#include "radreg.h"
#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/csv_formats.hpp"

namespace radreg::monitor {
using dds::to_json;

using Clock = std::chrono::steady_clock;

namespace {

// The estimate against a scenario's true biases: what a demo ends with.
std::string truth_table(const radreg::BiasEstimate& b, const sim::Scenario& truth) {
  std::string out =
      fmt::format("\nestimate (epoch {}, {} co-observations) vs the true bias of {}\n",
                  b.epoch_index(), b.pairs_used(), truth.name);
  out += fmt::format("{:<6} {:<14} {:>14} {:>12} {:>14} {:>10}\n", "site", "component", "estimate",
                     "sd", "true", "error/sd");
  for (std::size_t n = 0; n < b.sites().size(); ++n) {
    const auto& site = b.sites()[n];
    const int i = truth.site_index(site.site_id());
    if (i < 0) continue;
    const auto& t = truth.sites[static_cast<std::size_t>(i)].true_bias;
    // Range gain and time from the appended fields (a registrar before them sends none).
    const auto appended = [n](const std::vector<double>& v) { return n < v.size() ? v[n] : 0.0; };
    const double est[] = {site.range_m(), site.azimuth_rad(), site.elevation_rad(),
                          appended(b.range_gain()), appended(b.time_s())};
    const double sd[] = {site.sd_range_m(), site.sd_azimuth_rad(), site.sd_elevation_rad(),
                         appended(b.sd_range_gain()), appended(b.sd_time_s())};
    const double tru[] = {t.range_m, t.azimuth_rad, t.elevation_rad, t.range_gain, t.time_s};
    for (int c = 0; c < core::kBiasPerSite; ++c) {
      if (sd[c] == 0.0) continue;  // fixed by the site's model
      out += fmt::format("{:<6} {:<14} {:>14.6g} {:>12.4g} {:>14.6g} {:>+10.2f}\n", site.site_id(),
                         sim::component_name(c), est[c], sd[c], tru[c], (est[c] - tru[c]) / sd[c]);
    }
  }
  return out;
}

// The component that dominates site n's weakest direction: where the data inform it least. From
// the five components of weakest_directions, or the three of a registrar before them.
std::string weakest_component(const radreg::BiasEstimate& b, std::size_t n) {
  const auto& all = b.weakest_directions();
  std::vector<double> v;
  if (all.size() == core::kBiasPerSite * b.sites().size()) {
    v.assign(all.begin() + static_cast<std::ptrdiff_t>(core::kBiasPerSite * n),
             all.begin() + static_cast<std::ptrdiff_t>(core::kBiasPerSite * (n + 1)));
  } else {
    const auto& three = b.sites()[n].weakest_direction();
    v.assign(three.begin(), three.end());
  }
  int best = -1;
  for (int c = 0; c < static_cast<int>(v.size()); ++c) {
    if (v[static_cast<std::size_t>(c)] != 0.0 &&
        (best < 0 ||
         std::abs(v[static_cast<std::size_t>(c)]) > std::abs(v[static_cast<std::size_t>(best)])))
      best = c;
  }
  return best < 0 ? "-" : std::string(sim::component_name(best));
}

std::string bias_table(const radreg::BiasEstimate& b,
                       const std::optional<radreg::RegistrarStatus>& s) {
  std::string out =
      fmt::format("radreg-monitor  registrar {}  estimator {}  epoch {}  publication {}\n",
                  b.registrar_id(), b.estimator(), b.epoch_index(), b.publication());
  out += fmt::format("targets used {}  co-observations used {}  converged {}\n\n", b.targets_used(),
                     b.pairs_used(), b.converged() ? "yes" : "no");
  out +=
      fmt::format("{:<8} {:>12} {:>10} {:>14} {:>12} {:>14} {:>12} {:>10} {}\n", "site", "range_m",
                  "sd", "azimuth_rad", "sd", "elevation_rad", "sd", "info/prior", "weakest");
  for (std::size_t n = 0; n < b.sites().size(); ++n) {
    const auto& site = b.sites()[n];
    out += fmt::format(
        "{:<8} {:>12.2f} {:>10.2f} {:>14.6f} {:>12.6f} {:>14.6f} {:>12.6f} {:>10.3g} {}\n",
        site.site_id(), site.range_m(), site.sd_range_m(), site.azimuth_rad(),
        site.sd_azimuth_rad(), site.elevation_rad(), site.sd_elevation_rad(),
        site.information_ratio(), weakest_component(b, n));
  }
  // Range gain and time bias, for the sites that estimate either.
  bool header = false;
  for (std::size_t n = 0; n < b.sites().size(); ++n) {
    const auto at = [n](const std::vector<double>& v) { return n < v.size() ? v[n] : 0.0; };
    if (at(b.sd_range_gain()) == 0.0 && at(b.sd_time_s()) == 0.0) continue;
    if (!header) {
      out += fmt::format("\n{:<8} {:>14} {:>12} {:>12} {:>10}\n", "site", "range_gain", "sd",
                         "time_s", "sd");
      header = true;
    }
    out +=
        fmt::format("{:<8} {:>14.3e} {:>12.3e} {:>12.5f} {:>10.5f}\n", b.sites()[n].site_id(),
                    at(b.range_gain()), at(b.sd_range_gain()), at(b.time_s()), at(b.sd_time_s()));
  }
  // The bias changes the registrar located, newest last (radreg/status keeps the latest 32).
  if (s && !s->recent_bias_changes().empty()) {
    out += fmt::format("\nbias changes located: {} (the latest {})\n", s->bias_changes(),
                       std::min<std::size_t>(s->recent_bias_changes().size(), 8));
    const auto& changes = s->recent_bias_changes();
    for (std::size_t i = changes.size() > 8 ? changes.size() - 8 : 0; i < changes.size(); ++i) {
      const auto& c = changes[i];
      std::string moved;
      for (std::size_t k = 0; k < c.step().size() && k < c.step_sd().size(); ++k) {
        if (c.step_sd()[k] <= 0.0) continue;
        moved += fmt::format("  {} {:+.4g} (sd {:.2g})", core::bias_field_name(static_cast<int>(k)),
                             c.step()[k], c.step_sd()[k]);
      }
      out +=
          fmt::format("  {:<8} detected epoch {}  onset epoch {}  GLR {:.1f}  moved: {}\n",
                      c.site_id(), c.detected_epoch(), c.onset_epoch(), c.statistic(),
                      c.components().empty() ? std::string("none")
                                             : fmt::format("{}", fmt::join(c.components(), "+")));
      out += "          step" + moved + "\n";
    }
  }
  if (s) {
    std::uint64_t rejected = 0;
    for (const auto& r : s->rejected()) rejected += r.count();
    out += fmt::format(
        "\nhealth {}  plots received {}  accepted {}  rejected {}  active targets {}  queue {}\n",
        s->health(), s->received(), s->accepted(), rejected, s->active_targets(), s->queue_depth());
  }
  return out;
}

void print(const std::string& text) {
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace

void add_monitor_options(CLI::App& cli, MonitorOptions& o) {
  cli.add_option("--config", o.config_file,
                 "optional YAML with a dds: section (domain, qos_profiles)")
      ->check(CLI::ExistingFile);
  dds::add_domain_option(cli, o.domain);
  cli.add_flag("--once", o.once, "print the latest estimate and exit");
  cli.add_flag("--json", o.json, "print as JSON (field names as in idl/radreg.idl)");
  cli.add_option("--timeout", o.timeout_s,
                 "with --once: seconds to wait for an estimate before failing")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cli.add_flag("--status", o.status,
               "with --json: print RegistrarStatus instead of the estimate (with --once the "
               "latest one; live, a JSON line for each one published); reads radreg/status "
               "alone");
  cli.add_option("--every", o.every_s, "live mode: redraw at most every this many seconds")
      ->check(CLI::Range(0.0, 3600.0));
  cli.add_option("--truth", o.truth_file,
                 "a scenario file: also show the estimate against its true biases (live and "
                 "--once, not with --json)")
      ->check(CLI::ExistingFile);
}

dds::DdsSettings load_monitor_settings(const MonitorOptions& o) {
  dds::DdsSettings settings = dds::parse_dds_settings(
      o.config_file.empty() ? config::YamlField::from_string("{}", "<defaults>")
                            : config::YamlField::load_file(o.config_file));
  if (o.domain) settings.domain = *o.domain;
  return settings;
}

MonitorProgram::MonitorProgram(MonitorOptions options, const dds::DdsSettings& settings,
                               std::optional<sim::Scenario> truth)
    : options_(std::move(options)),
      settings_(settings),
      truth_(std::move(truth)),
      participant_(std::make_unique<dds::Participant>(settings, "radreg-monitor")),
      // With --status only radreg/status is read: an identity whose permissions allow that
      // topic alone (a registrar's, for its container's healthcheck) serves.
      bias_reader_(options_.status
                       ? dds::Reader<radreg::BiasEstimate>()
                       : participant_->open_reader<radreg::BiasEstimate>(dds::bias_reader_qos(1))),
      status_reader_(participant_->open_reader<radreg::RegistrarStatus>(dds::status_reader_qos())) {
}

MonitorProgram::~MonitorProgram() {
  bias_reader_ = {};
  status_reader_ = {};
  participant_.reset();
}

void MonitorProgram::take_samples() {
  bias_reader_.take([this](const radreg::BiasEstimate& b) {
    bias_ = b;
    ++bias_count_;
  });
  status_reader_.take([this](const radreg::RegistrarStatus& s) {
    status_ = s;
    ++status_count_;
  });
}

int MonitorProgram::run() {
  const auto deadline = Clock::now() + std::chrono::duration<double>(options_.timeout_s);
  const bool tty = isatty(1) != 0;
  std::uint64_t shown = 0;
  auto last_draw = Clock::now() - std::chrono::hours(1);
  std::optional<Clock::time_point> first_estimate_at;
  while (!stop_requested()) {
    take_samples();
    const std::uint64_t count = bias_count_;
    const auto& latest = bias_;
    if (options_.once && options_.status) {
      if (const auto& s = status_) {
        print(to_json(*s).dump() + "\n");
        return app::kOk;
      }
      if (Clock::now() >= deadline) {
        spdlog::error("no RegistrarStatus on domain {} within {} s", settings_.domain,
                      options_.timeout_s);
        return app::kTimeout;
      }
    } else if (options_.once) {
      // The table shows the registrar's status too (health, bias changes): it comes on its own
      // topic, so give it a moment after the estimate.
      if (latest && !first_estimate_at) first_estimate_at = Clock::now();
      if (latest && (status_ || options_.json ||
                     Clock::now() - *first_estimate_at >= std::chrono::seconds(2))) {
        if (options_.json) {
          print(to_json(*latest).dump() + "\n");
        } else {
          print(bias_table(*latest, status_) +
                (truth_ ? truth_table(*latest, *truth_) : std::string()));
        }
        return app::kOk;
      }
      if (Clock::now() >= deadline) {
        spdlog::error("no BiasEstimate on domain {} within {} s", settings_.domain,
                      options_.timeout_s);
        return app::kTimeout;
      }
    } else if (options_.status) {
      const std::uint64_t status_count = status_count_;
      const auto& s = status_;
      if (s && status_count != shown &&
          Clock::now() - last_draw >= std::chrono::duration<double>(options_.every_s)) {
        shown = status_count;
        last_draw = Clock::now();
        print(to_json(*s).dump() + "\n");
      }
    } else if (latest && count != shown &&
               Clock::now() - last_draw >= std::chrono::duration<double>(options_.every_s)) {
      shown = count;
      last_draw = Clock::now();
      if (options_.json) {
        print(to_json(*latest).dump() + "\n");
      } else {
        print((tty ? "\033[H\033[2J" : "") + bias_table(*latest, status_) +
              (truth_ ? truth_table(*latest, *truth_) : std::string()));
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return app::kOk;
}

}  // namespace radreg::monitor
