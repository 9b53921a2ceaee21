#include "sim_program.hpp"

#include "asterix_export.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "radreg/core/estimator.hpp"
#include "radreg/sim/csv_formats.hpp"
#include "radreg/sim/statistics.hpp"
#include "report.hpp"

namespace radreg::sim {
namespace {

namespace fs = std::filesystem;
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

void add_sim_options(CLI::App& cli, SimOptions& o) {
  o.threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  auto* scenario = cli.add_option("--scenario,--config", o.scenario_file,
                                  "scenario YAML file (schema version 1): run its Monte Carlo")
                       ->check(CLI::ExistingFile);
  auto* replay = cli.add_option("--replay", o.replay_plots,
                                "instead: replay every run of a recorded plots.csv (columns as "
                                "--dump writes them; rows in any order)")
                     ->check(CLI::ExistingFile)
                     ->excludes(scenario);
  auto* replay_asterix =
      cli.add_option("--replay-asterix", o.replay_asterix,
                     "instead: replay a whole network's ASTERIX recording (pcap, pcapng or data "
                     "blocks; several files of one recording together): CAT048, CAT034 and "
                     "CAT021 of every site of --sites by its sac and sic")
          ->check(CLI::ExistingFile)
          ->excludes(scenario)
          ->excludes(replay);
  cli.add_flag("--run-per-file", o.run_per_file,
               "with --replay-asterix: each file its own run (run = its position, from 0)")
      ->needs(replay_asterix);
  cli.add_option("--sites", o.replay_sites,
                 "with --replay or --replay-asterix: YAML of the sites (version: 1, sites: as in "
                 "a scenario, with sac and sic for --replay-asterix; bias optional, and with it "
                 "RMSE and NEES in summary.json; date: the recording's UTC date)")
      ->check(CLI::ExistingFile);
  cli.add_option("--registrar-config", o.registrar_config,
                 "with --replay or --replay-asterix: a radreg-registrar config whose engine: "
                 "section to use (default: the engine's defaults)")
      ->check(CLI::ExistingFile);
  cli.add_option("--runs", o.runs, "Monte Carlo runs (default: the scenario's runs)")
      ->check(CLI::Range(1, 10000000));
  cli.add_option("--seed", o.seed, "random seed (default: the scenario's seed)");
  const std::vector<std::string> estimators(core::kEstimatorNames.begin(),
                                            core::kEstimatorNames.end());
  cli.add_option("--estimator", o.estimator,
                 "paper or relinearized (default: the scenario's filter.estimator)")
      ->check(CLI::IsMember(estimators));
  cli.add_option("--threads", o.threads, "threads running Monte Carlo runs in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cli.add_option("--workers", o.workers,
                 "worker threads of each run's Registrar (0 = inline; the result is the same "
                 "for every value)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  cli.add_option("--out", o.out_dir, "output directory")->capture_default_str();
  auto* dump =
      cli.add_flag("--dump", o.dump, "also write plots.csv and estimates.csv (every run and step)");
  cli.add_flag("--no-figures", o.no_figures, "do not draw the PNG figures");
  cli.add_flag("--fused-only", o.fused_only,
               "report the fused estimate only, not every target's own (far faster on a network "
               "of many targets; the fused estimate is the same)");
  auto* asterix_out =
      cli.add_option("--asterix-out", o.asterix_out,
                     "instead of the Monte Carlo: write each site's plots of run --asterix-run as "
                     "the radar would send them, DIR/<site>.ast (ASTERIX CAT034 north markers and "
                     "CAT048 target reports; an ADS-B station's CAT021 reports), for "
                     "radreg-site's source: asterix")
          ->excludes(replay)
          ->excludes(replay_asterix)
          ->excludes(dump);
  cli.add_option("--asterix-run", o.asterix_run, "the run --asterix-out writes")
      ->check(CLI::Range(0, 10000000))
      ->needs(asterix_out)
      ->capture_default_str();
  cli.add_option("--asterix-sac", o.asterix_sac,
                 "the SAC of every site in --asterix-out (its SIC is its position in the "
                 "scenario, from 1)")
      ->check(CLI::Range(0, 255))
      ->needs(asterix_out)
      ->capture_default_str();
  cli.add_option("--asterix-earth-model", o.asterix_earth_model,
                 "how heights are derived from elevations in --asterix-out")
      ->check(CLI::IsMember({"four_thirds", "spherical"}))
      ->needs(asterix_out)
      ->capture_default_str();
}

SimProgram::SimProgram(SimOptions options, Scenario scenario)
    : options_(std::move(options)), scenario_(std::move(scenario)) {
  monte_carlo_.runs = options_.runs.value_or(scenario_.runs);
  monte_carlo_.seed = options_.seed.value_or(scenario_.seed);
  monte_carlo_.estimator = scenario_.registrar.estimator;
  if (!options_.estimator.empty())
    monte_carlo_.estimator = *core::parse_estimator(options_.estimator);
  monte_carlo_.threads = options_.threads;
  monte_carlo_.workers = options_.workers;
  monte_carlo_.dump = options_.dump;
  monte_carlo_.per_target = !options_.fused_only;
  monte_carlo_.cancel = &stop_flag();
}

int SimProgram::run() {
  if (!options_.asterix_out.empty()) {
    AsterixExport e;
    e.out_dir = options_.asterix_out;
    e.run = options_.asterix_run;
    e.seed = monte_carlo_.seed;
    e.sac = static_cast<std::uint8_t>(options_.asterix_sac);
    e.earth_model = *asterix::parse_earth_model(options_.asterix_earth_model);
    const auto counts = export_asterix(scenario_, e);
    for (std::size_t i = 0; i < counts.size(); ++i) {
      const auto& n = counts[i];
      if (!n.not_written.empty()) {
        spdlog::warn("site {}: no file written: {}", scenario_.sites[i].descriptor.site_id,
                     n.not_written);
        continue;
      }
      const bool adsb = scenario_.sites[i].descriptor.kind == core::SiteKind::adsb;
      spdlog::info(
          "site {} (SAC {} SIC {}): {}/{}.ast, {} {} reports, {} CAT034 north markers{}",
          scenario_.sites[i].descriptor.site_id, e.sac, i + 1, e.out_dir,
          scenario_.sites[i].descriptor.site_id, n.written, adsb ? "CAT021" : "CAT048",
          n.north_markers,
          n.beyond_format > 0
              ? fmt::format("; {} plots beyond what CAT048 can hold left out (the first: {})",
                            n.beyond_format, n.first_beyond_format)
              : "");
    }
    return app::kOk;
  }
  const RunInfo info{scenario_.name, std::string(core::to_string(monte_carlo_.estimator)),
                     monte_carlo_.runs, monte_carlo_.seed};
  const fs::path out(options_.out_dir);
  fs::create_directories(out);
  std::optional<fmt::ostream> plots_csv, estimates_csv;
  MonteCarloOptions opt = monte_carlo_;
  if (options_.dump) {
    plots_csv.emplace(fmt::output_file((out / "plots.csv").string()));
    estimates_csv.emplace(fmt::output_file((out / "estimates.csv").string()));
    plots_csv->print("{}\n", kPlotsCsvHeader);
    estimates_csv->print("{}\n", kEstimatesCsvHeader);
    opt.dump_sink = [&](const std::string& plots, const std::string& estimates) {
      plots_csv->print("{}", plots);
      estimates_csv->print("{}", estimates);
    };
  }
  spdlog::info(
      "scenario {} ({}): {} sites, {} targets, {} steps; {} runs, seed {}, estimator {}, "
      "{} threads",
      scenario_.name, options_.scenario_file, scenario_.sites.size(), scenario_.targets.size(),
      scenario_.steps, opt.runs, opt.seed, info.estimator, opt.threads);
  if (!scenario_.scans_synchronous()) {
    spdlog::info(
        "scenario {} has asynchronous scans: the bound reported is that of asynchronous plots "
        "(each target's positions at its knot site's plot times as the nuisance, the mean of "
        "every run's bound; docs/design.md §5.2)",
        scenario_.name);
  }
  if (scenario_.biases_move()) {
    spdlog::warn(
        "scenario {} has drifting or stepping biases: the bound reported is that of constant "
        "biases and is not the bound of this scenario",
        scenario_.name);
  }
  Progress progress(opt.runs);
  opt.progress = [&](int done, int /*total*/) { progress.update(done); };
  const auto start = Clock::now();
  MonteCarloResult result;
  try {
    result = run_monte_carlo(scenario_, opt);
  } catch (const Cancelled& c) {
    if (options_.dump) {
      spdlog::warn(
          "interrupted: plots.csv and estimates.csv in {} hold the first {} of {} runs; "
          "no summary, rmse.csv or figures written",
          out.string(), c.runs_done, opt.runs);
    } else {
      spdlog::warn("interrupted after {} of {} runs: no output written", c.runs_done, opt.runs);
    }
    return app::kInterrupted;
  }
  spdlog::info("{} runs in {:.2f} s", opt.runs,
               std::chrono::duration<double>(Clock::now() - start).count());
  write_summary_json(out / "summary.json", info, result);
  if (registrar_config_for(scenario_).change_detection.enabled) {
    auto changes = fmt::output_file((out / "changes.csv").string());
    changes.print("{}\n{}", kChangesCsvHeader, result.changes_csv);
  }
  write_rmse_csv(out / "rmse.csv", info, result);
  if (!options_.no_figures) {
    for (const auto& png : draw_figures(out, info, result)) spdlog::info("figure {}", png.string());
  }
  print_summary(result);
  spdlog::info("wrote {}", out.string());
  return app::kOk;
}

// The table a person reads first: the fused estimate at the last step against the bound.
void SimProgram::print_summary(const MonteCarloResult& result) const {
  const int k = result.steps;
  fmt::print("fused estimate at k = {} ({}, {} runs)\n", k, core::to_string(monte_carlo_.estimator),
             result.runs);
  fmt::print("{:<6} {:<14} {:>14} {:>14} {:>10}\n", "site", "component", "RMSE", "CRLB",
             "RMSE/CRLB");
  for (std::size_t i = 0; i < result.sites.size(); ++i) {
    for (int c = 0; c < core::kBiasPerSite; ++c) {
      const int col = core::kBiasPerSite * static_cast<int>(i) + c;
      const double rmse = result.fused().rmse(k, col);
      const double bound = result.crlb(k - 1, col);
      if (bound == 0.0 && rmse == 0.0) {
        // Fixed by the site's bias model (an ADS-B reference's every component); range gain and
        // time, which most sites do not estimate, are left out.
        if (c >= core::kPolarParameters) continue;
        fmt::print("{:<6} {:<14} {:>14} {:>14} {:>10}\n", result.sites[i], component_name(c),
                   "fixed", "fixed", "");
        continue;
      }
      fmt::print("{:<6} {:<14} {:>14.6g} {:>14.6g} {:>10.3f}\n", result.sites[i], component_name(c),
                 rmse, bound, rmse / bound);
    }
  }
  const int dim = result.estimated_dimension;
  const auto band = nees_band(dim, result.runs);
  fmt::print("mean NEES at k = {}: {:.3f} (dim {}, 95 % band of the mean {:.3f} .. {:.3f})\n", k,
             result.fused().mean_nees(k), dim, band.first, band.second);
  for (const StepReport& step : result.steps_seen) fmt::print("{}\n", describe(step));
  if (!result.steps_seen.empty() || result.false_alarms > 0) {
    fmt::print(
        "changes detected where no step was: {} in {} runs ({:.1f} h of events: {:.3f} per site "
        "per 24 h)\n",
        result.false_alarms, result.runs_with_false_alarm, result.event_hours,
        result.false_alarms_per_site_day());
  }
}

}  // namespace radreg::sim
