#include "replay_program.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>

#include "radreg/config/engine_reader.hpp"
#include "radreg/core/estimator.hpp"
#include "radreg/sim/csv_formats.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/statistics.hpp"

namespace radreg::sim {
namespace {

namespace fs = std::filesystem;

nlohmann::json bias_json(const std::vector<core::SiteId>& sites, const core::Estimate& e) {
  nlohmann::json j;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    for (int c = 0; c < core::kBiasPerSite; ++c) {
      const int row = core::kBiasPerSite * static_cast<int>(i) + c;
      j[sites[i]][std::string(component_name(c))] = e.bias[row];
      j[sites[i]]["sd_" + std::string(component_name(c))] = std::sqrt(e.covariance(row, row));
    }
  }
  return j;
}

}  // namespace

ReplayProgram::ReplayProgram(ReplayFiles files) : files_(std::move(files)) {
  sites_ = load_replay_sites(files_.sites);
  if (!files_.registrar_config.empty())
    engine_ = config::load_engine_config(files_.registrar_config);
  runs_ = read_all_plots_csv(files_.plots);
  if (runs_.empty()) throw config::ConfigError(files_.plots + ": no plots");
}

int ReplayProgram::run() {
  spdlog::info("replay {}: {} runs, {} sites, estimator {}, epoch {} s", files_.plots, runs_.size(),
               sites_.sites.size(), core::to_string(engine_.estimator),
               static_cast<double>(engine_.epoch_ns) * 1e-9);
  ReplayOptions options;
  options.threads = files_.threads;
  options.cancel = &stop_flag();
  options.progress = [](int done, int total) {
    if (done == total || done % std::max(1, total / 10) == 0)
      spdlog::info("{}/{} runs replayed", done, total);
  };
  std::vector<RunReplay> results;
  try {
    results = replay_runs(sites_, runs_, engine_, options);
  } catch (const Cancelled&) {
    spdlog::warn("interrupted: no output written");
    return app::kInterrupted;
  }
  const fs::path out(files_.out_dir);
  fs::create_directories(out);
  std::vector<core::SiteId> ids;
  for (const auto& d : sites_.sites) ids.push_back(d.site_id);
  {
    auto csv = fmt::output_file((out / "estimates.csv").string());
    csv.print("{}\n", kEstimatesCsvHeader);
    std::string rows;
    for (const RunReplay& r : results) {
      rows.clear();
      for (const auto& e : r.epochs)
        append_estimate_rows(rows, r.run, static_cast<int>(e.epoch_index), "fused", ids, e.fused);
      csv.print("{}", rows);
    }
  }
  nlohmann::json j;
  j["plots"] = files_.plots;
  j["sites"] = ids;
  j["estimator"] = std::string(core::to_string(engine_.estimator));
  j["epoch_s"] = static_cast<double>(engine_.epoch_ns) * 1e-9;
  nlohmann::json runs = nlohmann::json::array();
  for (const RunReplay& r : results) {
    nlohmann::json run;
    run["run"] = r.run;
    run["plots"] = r.plots;
    run["accepted"] = r.counters.accepted;
    for (std::size_t reason = 0; reason < core::kRejectReasonCount; ++reason) {
      run["rejected"][std::string(core::to_string(static_cast<core::RejectReason>(reason)))] =
          r.counters.rejected[reason];
    }
    run["co_observations"] = r.counters.co_observations;
    run["gated"] = r.counters.gated;
    run["unpaired_plots"] = r.counters.unpaired_plots;
    if (!r.epochs.empty()) {
      const core::EpochEstimate& last = r.epochs.back();
      run["final"]["epoch_index"] = last.epoch_index;
      run["final"]["bias"] = bias_json(ids, last.fused);
      std::vector<double> cov(last.fused.covariance.data(),
                              last.fused.covariance.data() + last.fused.covariance.size());
      run["final"]["covariance"] = cov;  // symmetric: row-major equals column-major
    } else {
      run["final"] = nullptr;
    }
    runs.push_back(run);
  }
  j["runs"] = runs;
  if (sites_.truth) {
    const ReplayStatistics s = replay_statistics(results, *sites_.truth);
    j["epochs"] = s.epochs;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      for (int c = 0; c < core::kBiasPerSite; ++c) {
        const Eigen::VectorXd col = s.rmse.col(core::kBiasPerSite * static_cast<int>(i) + c);
        j["rmse"][ids[i]][std::string(component_name(c))] =
            std::vector<double>(col.data(), col.data() + col.size());
      }
    }
    j["mean_nees"] =
        std::vector<double>(s.mean_nees.data(), s.mean_nees.data() + s.mean_nees.size());
    j["runs_counted"] = std::vector<double>(s.runs.data(), s.runs.data() + s.runs.size());
    const int dim = core::kBiasPerSite * static_cast<int>(ids.size());
    const auto band = nees_band(dim, static_cast<int>(results.size()));
    j["nees_band_95"] = {band.first, band.second};
    if (!s.epochs.empty()) {
      fmt::print(
          "replay: {} runs; at epoch {} mean NEES {:.3f} (dim {}, 95 % band {:.3f} .. {:.3f})\n",
          results.size(), s.epochs.back(), s.mean_nees[s.mean_nees.size() - 1], dim, band.first,
          band.second);
    }
  }
  std::ofstream(out / "summary.json") << j.dump(1) << '\n';
  // The table a person reads first: each run's final estimate.
  for (const RunReplay& r : results) {
    if (r.epochs.empty()) {
      fmt::print("run {}: no estimate ({} plots, {} co-observations)\n", r.run, r.plots,
                 r.counters.co_observations);
      continue;
    }
    const core::EpochEstimate& last = r.epochs.back();
    fmt::print("run {}: epoch {}, {} co-observations, {} gated\n", r.run, last.epoch_index,
               r.counters.co_observations, r.counters.gated);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      fmt::print("  {:<6}", ids[i]);
      for (int c = 0; c < core::kBiasPerSite; ++c) {
        const int row = core::kBiasPerSite * static_cast<int>(i) + c;
        fmt::print(" {} {:.6g} +- {:.3g}", component_name(c), last.fused.bias[row],
                   std::sqrt(last.fused.covariance(row, row)));
      }
      fmt::print("\n");
    }
  }
  spdlog::info("wrote {}", out.string());
  return app::kOk;
}

}  // namespace radreg::sim
