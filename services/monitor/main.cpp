// radreg-monitor: subscribes like a C2 display. A live table of the fused bias per site with
// its sd, convergence and the registrar's health; or, with --once --json, the latest
// BiasEstimate as one JSON object.

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <mutex>
#include <optional>
#include <thread>

#include "bias_json.hpp"
#include "dds/dds_config.hpp"
#include "dds/participant.hpp"
#include "radreg/app.hpp"
#include "radreg/scenario.hpp"
#include "radreg/yaml_reader.hpp"

namespace {

namespace app = radreg::app;
namespace rdds = radreg::dds;
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

// The latest sample of a topic, filled from a DDS thread and read from the main one.
template <typename T>
class Latest : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    T sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard lock(mutex_);
      value_ = sample;
      ++count_;
    }
  }
  std::optional<T> get(std::uint64_t* count = nullptr) const {
    std::lock_guard lock(mutex_);
    if (count != nullptr) *count = count_;
    return value_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<T> value_;
  std::uint64_t count_ = 0;
};

// The estimate against a scenario's true biases: what a demo ends with.
void print_truth(const radreg::BiasEstimate& b, const radreg::core::Scenario& truth) {
  fmt::print("\nfinal estimate (epoch {}, {} pairs) vs the true bias of {}\n", b.epoch_index(),
             b.pairs_used(), truth.name);
  fmt::print("{:<6} {:<14} {:>14} {:>12} {:>14} {:>10}\n", "site", "component", "estimate", "sd",
             "true", "error/sd");
  for (const auto& site : b.sites()) {
    const int i = truth.site_index(site.site_id());
    if (i < 0) continue;
    const auto& t = truth.sites[static_cast<std::size_t>(i)].true_bias;
    const double est[] = {site.range_m(), site.azimuth_rad(), site.elevation_rad()};
    const double sd[] = {site.sd_range_m(), site.sd_azimuth_rad(), site.sd_elevation_rad()};
    const double tru[] = {t.range_m, t.azimuth_rad, t.elevation_rad};
    const char* names[] = {"range_m", "azimuth_rad", "elevation_rad"};
    for (int c = 0; c < 3; ++c) {
      fmt::print("{:<6} {:<14} {:>14.6g} {:>12.4g} {:>14.6g} {:>+10.2f}\n", site.site_id(),
                 names[c], est[c], sd[c], tru[c], (est[c] - tru[c]) / sd[c]);
    }
  }
}

void print_table(const radreg::BiasEstimate& b, const std::optional<radreg::RegistrarStatus>& s,
                 bool tty) {
  std::string out;
  if (tty) out += "\033[H\033[2J";
  out += fmt::format("radreg-monitor  registrar {}  estimator {}  epoch {}  publication {}\n",
                     b.registrar_id(), b.estimator(), b.epoch_index(), b.publication());
  out += fmt::format("targets used {}  pairs used {}  converged {}\n\n", b.targets_used(),
                     b.pairs_used(), b.converged() ? "yes" : "no");
  out += fmt::format("{:<8} {:>12} {:>10} {:>14} {:>12} {:>14} {:>12}\n", "site", "range_m", "sd",
                     "azimuth_rad", "sd", "elevation_rad", "sd");
  for (const auto& site : b.sites()) {
    out += fmt::format("{:<8} {:>12.2f} {:>10.2f} {:>14.6f} {:>12.6f} {:>14.6f} {:>12.6f}\n",
                       site.site_id(), site.range_m(), site.sd_range_m(), site.azimuth_rad(),
                       site.sd_azimuth_rad(), site.elevation_rad(), site.sd_elevation_rad());
  }
  if (s) {
    std::uint64_t rejected = 0;
    for (const auto& r : s->rejected()) rejected += r.count();
    out += fmt::format(
        "\nhealth {}  plots received {}  accepted {}  rejected {}  active targets {}  queue {}\n",
        s->health(), s->received(), s->accepted(), rejected, s->active_targets(), s->queue_depth());
  }
  std::fputs(out.c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "radreg-monitor: shows the fused radar biases published on radreg/bias, like a C2 display."};
  std::string config_file;
  std::optional<int> domain;
  bool once = false, json = false, show_status = false;
  double timeout_s = 10.0;
  double every_s = 0.0;
  std::string truth_file;
  std::string log_level = "warn";
  cli.add_option("--config", config_file,
                 "optional YAML with a dds: section (domain, qos_profiles)")
      ->check(CLI::ExistingFile);
  cli.add_option("--domain", domain, "DDS domain id, overrides the config")
      ->check(CLI::Range(0, 232));
  cli.add_flag("--once", once, "print the latest estimate and exit");
  cli.add_flag("--json", json, "print as JSON (field names as in idl/radreg.idl)");
  cli.add_option("--timeout", timeout_s,
                 "with --once: seconds to wait for an estimate before failing")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cli.add_flag("--status", show_status,
               "with --once --json: print the latest RegistrarStatus instead of the estimate");
  cli.add_option("--every", every_s, "live mode: redraw at most every this many seconds")
      ->check(CLI::Range(0.0, 3600.0));
  cli.add_option("--truth", truth_file,
                 "a scenario file: also show the estimate against its true biases")
      ->check(CLI::ExistingFile);
  app::add_common_options(cli, log_level);
  if (auto done = app::parse_command_line(cli, argc, argv, log_level)) return *done;

  rdds::DdsSettings settings;
  try {
    if (!config_file.empty()) {
      const auto root = radreg::core::YamlField::load_file(config_file);
      settings = rdds::parse_dds_settings(root);
    } else {
      settings = rdds::parse_dds_settings(radreg::core::YamlField::from_string("{}", "<defaults>"));
    }
  } catch (const radreg::core::ConfigError& e) {
    spdlog::error("{}", e.what());
    return app::kConfigError;
  }
  if (domain) settings.domain = *domain;
  std::optional<radreg::core::Scenario> truth;
  try {
    if (!truth_file.empty()) truth = radreg::core::load_scenario(truth_file);
  } catch (const radreg::core::ConfigError& e) {
    spdlog::error("{}", e.what());
    return app::kConfigError;
  }

  try {
    rdds::Participant participant(settings, "radreg-monitor");
    Latest<radreg::BiasEstimate> bias;
    Latest<radreg::RegistrarStatus> status;
    auto* bias_reader =
        participant.reader(participant.bias_topic(), rdds::bias_reader_qos(1), &bias);
    auto* status_reader =
        participant.reader(participant.status_topic(), rdds::status_reader_qos(), &status);
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    const bool tty = isatty(1) != 0;
    std::uint64_t shown = 0;
    auto last_draw = Clock::now() - std::chrono::hours(1);
    int code = app::kOk;
    while (!app::stop_requested()) {
      std::uint64_t count = 0;
      const auto latest = bias.get(&count);
      if (once && show_status) {
        if (const auto s = status.get()) {
          fmt::print("{}\n", radreg::monitor::to_json(*s).dump());
          break;
        }
        if (Clock::now() >= deadline) {
          spdlog::error("no RegistrarStatus on domain {} within {} s", settings.domain, timeout_s);
          code = app::kTimeout;
          break;
        }
      } else if (once) {
        if (latest) {
          if (json) {
            fmt::print("{}\n", radreg::monitor::to_json(*latest).dump());
          } else {
            print_table(*latest, status.get(), false);
            if (truth) print_truth(*latest, *truth);
          }
          break;
        }
        if (Clock::now() >= deadline) {
          spdlog::error("no BiasEstimate on domain {} within {} s", settings.domain, timeout_s);
          code = app::kTimeout;
          break;
        }
      } else if (latest && count != shown &&
                 Clock::now() - last_draw >= std::chrono::duration<double>(every_s)) {
        shown = count;
        last_draw = Clock::now();
        if (json) {
          fmt::print("{}\n", radreg::monitor::to_json(*latest).dump());
          std::fflush(stdout);
        } else {
          print_table(*latest, status.get(), tty);
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    bias_reader->set_listener(nullptr);
    status_reader->set_listener(nullptr);
    return code;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return app::kRuntimeError;
  }
}
