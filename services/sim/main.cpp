// radreg-sim: the offline twin of the registration service. Runs the Monte Carlo of a scenario
// through the same Registrar as the live service and writes statistics and figures.

#include <fmt/format.h>
#include <fmt/os.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "radreg/app.hpp"
#include "radreg/monte_carlo.hpp"
#include "radreg/scenario.hpp"
#include "radreg/yaml_reader.hpp"
#include "report.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// A progress bar on stderr: redrawn in place on a terminal, one line per 10 % otherwise.
class Progress {
 public:
  explicit Progress(int total) : total_(total), start_(Clock::now()), tty_(isatty(2) != 0) {}
  void update(int done) {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    const int decile = done * 10 / total_;
    if (tty_) {
      if (done != total_ && now - last_ < std::chrono::milliseconds(100)) return;
    } else if (decile == last_decile_ && done != total_) {
      return;
    }
    last_ = now;
    last_decile_ = decile;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = done > 0 ? elapsed * (total_ - done) / done : 0.0;
    const int width = 30;
    const int filled = done * width / total_;
    std::fprintf(stderr, "%s[%s%s] %d/%d runs  %.1f s elapsed, %.1f s left%s", tty_ ? "\r" : "",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total_,
                 elapsed, eta, tty_ ? (done == total_ ? "\n" : "") : "\n");
    std::fflush(stderr);
  }

 private:
  int total_;
  Clock::time_point start_;
  Clock::time_point last_{};
  int last_decile_ = -1;
  bool tty_;
  std::mutex mutex_;
};

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace radreg::core;
  namespace app = radreg::app;
  namespace sim = radreg::sim;
  CLI::App cli{
      "radreg-sim: Monte Carlo of a radar-network bias registration scenario, run through "
      "the radreg engine. Writes summary.json, rmse.csv and PNG figures to --out."};
  std::string scenario_file;
  std::optional<int> runs;
  std::optional<std::uint64_t> seed;
  std::string estimator_name;
  int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  int workers = 0;
  std::string out_dir = "sim-out";
  bool dump = false;
  bool no_figures = false;
  std::string log_level = "info";
  auto* scenario_opt =
      cli.add_option("--scenario,--config", scenario_file, "scenario YAML file (schema version 1)")
          ->required()
          ->check(CLI::ExistingFile);
  (void)scenario_opt;
  cli.add_option("--runs", runs, "Monte Carlo runs (default: the scenario's runs)")
      ->check(CLI::Range(1, 10000000));
  cli.add_option("--seed", seed, "random seed (default: the scenario's seed)");
  cli.add_option("--estimator", estimator_name,
                 "paper or relinearized (default: the scenario's filter.estimator)")
      ->check(CLI::IsMember({"paper", "relinearized"}));
  cli.add_option("--threads", threads, "threads running Monte Carlo runs in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cli.add_option("--workers", workers,
                 "worker threads of each run's Registrar (0 = inline; the result is the same "
                 "for every value)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  cli.add_option("--out", out_dir, "output directory")->capture_default_str();
  cli.add_flag("--dump", dump, "also write plots.csv and estimates.csv (every run and step)");
  cli.add_flag("--no-figures", no_figures, "do not draw the PNG figures");
  app::add_common_options(cli, log_level);
  if (auto done = app::parse_command_line(cli, argc, argv, log_level)) return *done;

  Scenario scenario;
  try {
    scenario = load_scenario(scenario_file);
  } catch (const ConfigError& e) {
    spdlog::error("{}", e.what());
    return app::kConfigError;
  }

  MonteCarloOptions opt;
  opt.runs = runs.value_or(scenario.runs);
  opt.seed = seed.value_or(scenario.seed);
  opt.estimator = scenario.registrar.estimator;
  if (!estimator_name.empty()) parse_estimator(estimator_name, opt.estimator);
  opt.threads = threads;
  opt.workers = workers;
  opt.dump = dump;
  opt.cancel = &app::stop_flag();

  sim::RunInfo info{scenario.name, std::string(to_string(opt.estimator)), opt.runs, opt.seed};
  try {
    fs::create_directories(out_dir);
    std::optional<fmt::ostream> plots_csv, estimates_csv;
    if (dump) {
      plots_csv.emplace(fmt::output_file((fs::path(out_dir) / "plots.csv").string()));
      estimates_csv.emplace(fmt::output_file((fs::path(out_dir) / "estimates.csv").string()));
      plots_csv->print("run,site,target,k,stamp_ns,range_m,azimuth_rad,elevation_rad\n");
      estimates_csv->print("run,k,estimate,site,component,value,sd\n");
      opt.dump_sink = [&](const std::string& plots, const std::string& estimates) {
        plots_csv->print("{}", plots);
        estimates_csv->print("{}", estimates);
      };
    }
    spdlog::info(
        "scenario {} ({}): {} sites, {} targets, {} steps; {} runs, seed {}, estimator {}, "
        "{} threads",
        scenario.name, scenario_file, scenario.sites.size(), scenario.targets.size(),
        scenario.steps, opt.runs, opt.seed, info.estimator, opt.threads);
    Progress progress(opt.runs);
    opt.progress = [&](int done, int total) {
      (void)total;
      progress.update(done);
    };
    const auto start = Clock::now();
    const MonteCarloResult result = run_monte_carlo(scenario, opt);
    spdlog::info("{} runs in {:.2f} s", opt.runs,
                 std::chrono::duration<double>(Clock::now() - start).count());
    const fs::path out(out_dir);
    sim::write_summary_json(out / "summary.json", info, result);
    sim::write_rmse_csv(out / "rmse.csv", info, result);
    if (!no_figures) {
      for (const auto& png : sim::draw_figures(out, info, result))
        spdlog::info("figure {}", png.string());
    }
    // The table a person reads first: the fused estimate at the last step against the bound.
    const int k = result.steps;
    fmt::print("fused estimate at k = {} ({}, {} runs)\n", k, info.estimator, opt.runs);
    fmt::print("{:<6} {:<14} {:>14} {:>14} {:>10}\n", "site", "component", "RMSE", "CRLB",
               "RMSE/CRLB");
    for (std::size_t i = 0; i < result.sites.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        const int col = 3 * static_cast<int>(i) + c;
        const double rmse = result.fused().rmse(k, col);
        const double bound = result.crlb(k - 1, col);
        fmt::print("{:<6} {:<14} {:>14.6g} {:>14.6g} {:>10.3f}\n", result.sites[i],
                   component_name(c), rmse, bound, rmse / bound);
      }
    }
    const auto band = sim::nees_band(3 * static_cast<int>(result.sites.size()), opt.runs);
    fmt::print("mean NEES at k = {}: {:.3f} (dim {}, 95 % band of the mean {:.3f} .. {:.3f})\n", k,
               result.fused().mean_nees(k), 3 * result.sites.size(), band.first, band.second);
    spdlog::info("wrote {}", out.string());
  } catch (const Cancelled&) {
    spdlog::warn("interrupted: no output written");
    return app::kInterrupted;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return app::kRuntimeError;
  }
  return app::kOk;
}
