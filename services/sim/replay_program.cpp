#include "replay_program.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>

#include "radreg/asterix/network_feed.hpp"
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

// A feed's counts by reason, only those that occurred.
nlohmann::json feed_json(const asterix::FeedCounts& c) {
  nlohmann::json j;
  j["records"] = c.decode.records;
  j["plots"] = c.plots;
  j["duplicates"] = c.duplicates;
  j["north_markers"] = c.north_markers;
  j["scan_period_s"] = c.scan_period_s ? nlohmann::json(*c.scan_period_s) : nlohmann::json();
  j["clock_disagreements"] = c.clock_disagreements;
  nlohmann::json ignored = nlohmann::json::object();
  for (std::size_t i = 0; i < c.ignored.size(); ++i) {
    if (c.ignored[i] > 0)
      ignored[std::string(asterix::to_string(static_cast<asterix::Ignored>(i)))] = c.ignored[i];
  }
  j["not_used"] = ignored;
  return j;
}

// One run's plots from the files of one recording: every site's plots numbered in stamp order,
// all sites' merged in stamp order (as they would reach a registrar). `summary` gets what the
// recording held.
std::vector<core::Plot> recording_plots(const ReplaySites& sites,
                                        const std::vector<std::string>& files,
                                        nlohmann::json& summary) {
  std::vector<asterix::RadarSource> sources;
  for (std::size_t i = 0; i < sites.sites.size(); ++i) {
    const core::SiteDescriptor& d = sites.sites[i];
    if (!sites.asterix[i])
      throw config::ConfigError("site " + d.site_id +
                                " has no sac and sic in --sites: --replay-asterix needs them");
    sources.push_back({sites.asterix[i]->sac, sites.asterix[i]->sic, d.site_id, d.height_m,
                       asterix::EarthModel::four_thirds, sites.date_ns, d.kind,
                       *asterix::parse_cat021_edition(sites.asterix[i]->cat021_edition)});
  }
  std::optional<asterix::NetworkFeed> feed;
  try {
    feed.emplace(sources, 2.0);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(std::string("--sites: ") + e.what());
  }
  for (const std::string& file : files) {
    try {
      feed->read_recording(file);
    } catch (const std::runtime_error& e) {  // CaptureError too
      throw config::ConfigError(e.what());
    }
    spdlog::info("{}: {} blocks, {} records so far", file, feed->decode().blocks,
                 feed->decode().records);
  }
  std::vector<core::Plot> all;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    std::vector<core::Plot> plots = feed->plots(i);
    std::stable_sort(plots.begin(), plots.end(), [](const core::Plot& a, const core::Plot& b) {
      return a.stamp_ns < b.stamp_ns;
    });
    std::uint64_t sequence = 0;
    for (core::Plot& p : plots) p.sequence = ++sequence;
    all.insert(all.end(), plots.begin(), plots.end());
    summary["sites"][sources[i].site_id] = feed_json(feed->counts(i));
  }
  std::stable_sort(all.begin(), all.end(), [](const core::Plot& a, const core::Plot& b) {
    return a.stamp_ns < b.stamp_ns;
  });
  summary["files"] = files;
  summary["blocks"] = feed->decode().blocks;
  summary["records"] = feed->decode().records;
  nlohmann::json errors = nlohmann::json::object();
  for (std::size_t i = 0; i < feed->decode().errors.size(); ++i) {
    if (feed->decode().errors[i] > 0)
      errors[std::string(asterix::to_string(static_cast<asterix::DecodeError>(i)))] =
          feed->decode().errors[i];
  }
  summary["not_readable"] = errors;
  nlohmann::json unknown = nlohmann::json::array();
  for (const auto& [key, n] : feed->unknown_sources()) {
    const auto& [category, id] = key;
    unknown.push_back({{"category", category},
                       {"sac", id < 0 ? nlohmann::json() : nlohmann::json(id >> 8)},
                       {"sic", id < 0 ? nlohmann::json() : nlohmann::json(id & 0xff)},
                       {"records", n}});
    spdlog::warn("{} records of CAT{:03} from SAC/SIC {} belong to no site of --sites", n, category,
                 id < 0 ? std::string("-") : fmt::format("{}/{}", id >> 8, id & 0xff));
  }
  summary["other_sources"] = unknown;
  if (const auto& c = feed->capture()) {
    summary["capture"] = {{"frames", c->frames},
                          {"datagrams", c->datagrams},
                          {"other_traffic", c->other_traffic},
                          {"fragments", c->fragments},
                          {"truncated", c->truncated},
                          {"malformed", c->malformed}};
  }
  return all;
}

}  // namespace

ReplayProgram::ReplayProgram(ReplayFiles files) : files_(std::move(files)) {
  sites_ = load_replay_sites(files_.sites);
  if (!files_.registrar_config.empty())
    engine_ = config::load_engine_config(files_.registrar_config);
  if (files_.asterix.empty()) {
    runs_ = read_all_plots_csv(files_.plots);
    if (runs_.empty()) throw config::ConfigError(files_.plots + ": no plots");
    return;
  }
  // As a site reading the same feed announces itself: the format's quantisation is noise too.
  for (core::SiteDescriptor& d : sites_.sites) d = asterix::with_quantisation(d);
  asterix_ = nlohmann::json::array();
  const auto add_run = [&](int run, const std::vector<std::string>& recording) {
    nlohmann::json summary;
    summary["run"] = run;
    runs_[run] = recording_plots(sites_, recording, summary);
    spdlog::info("run {}: {} plots from {} file(s)", run, runs_[run].size(), recording.size());
    asterix_.push_back(std::move(summary));
  };
  if (files_.run_per_file) {
    for (std::size_t i = 0; i < files_.asterix.size(); ++i)
      add_run(static_cast<int>(i), {files_.asterix[i]});
  } else {
    add_run(0, files_.asterix);
  }
}

int ReplayProgram::run() {
  const std::string input =
      files_.asterix.empty() ? files_.plots : fmt::format("{}", fmt::join(files_.asterix, " "));
  spdlog::info("replay {}: {} runs, {} sites, estimator {}, epoch {} s", input, runs_.size(),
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
  if (engine_.change_detection.enabled) {
    auto csv = fmt::output_file((out / "changes.csv").string());
    csv.print("{}\n", kChangesCsvHeader);
    std::string rows;
    for (const RunReplay& r : results) {
      for (const auto& e : r.epochs) append_change_rows(rows, r.run, e);
    }
    csv.print("{}", rows);
  }
  nlohmann::json j;
  if (files_.asterix.empty()) {
    j["plots"] = files_.plots;
  } else {
    j["asterix"] = asterix_;  // per run: its files, and what they held per site
  }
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
