#pragma once
// Re-processing recorded plots: every run of a plots.csv through a fresh Registrar, as a user
// re-processes a recorded day of radar data (radreg-sim --replay). The same engine as the live
// service and the Monte Carlo.

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "radreg/core/registrar.hpp"

namespace radreg::sim {

// The sites of a replay (SITES.yaml: version 1, sites: in the scenario's site schema, `bias`
// optional). With every site's bias given, the replay's statistics compare with it.
struct ReplaySites {
  std::vector<core::SiteDescriptor> sites;
  std::optional<Eigen::VectorXd> truth;  // kBiasPerSite per site, when every site has a bias
  // For an ASTERIX recording (radreg-sim --replay-asterix): each site's SAC and SIC (the keys
  // `sac`, `sic` of its entry; nothing where not given), and the UTC date of the recording's
  // first report (top-level `date: YYYY-MM-DD`; default 1970-01-01).
  struct AsterixId {
    std::uint8_t sac = 0;
    std::uint8_t sic = 0;
    std::string cat021_edition = "2";  // an ADS-B station's: "2", "0.23" or "0.26"
  };
  std::vector<std::optional<AsterixId>> asterix;
  std::int64_t date_ns = 0;
};
// Throws config::ConfigError (file, line, key path, value).
ReplaySites load_replay_sites(const std::string& path);

struct RunReplay {
  int run = 0;
  std::size_t plots = 0;
  core::RegistrarCounters counters;
  std::vector<core::EpochEstimate> epochs;  // every fused estimate, in epoch order
};

struct ReplayOptions {
  int threads = 1;
  const std::atomic<bool>* cancel = nullptr;  // checked between runs
  std::function<void(int finished, int total)> progress;
};

// Runs are independent; their results come back in run order whatever the thread count.
// Throws Cancelled (monte_carlo.hpp) when cancel turned true.
std::vector<RunReplay> replay_runs(const ReplaySites& sites,
                                   const std::map<int, std::vector<core::Plot>>& runs,
                                   const core::RegistrarConfig& engine,
                                   const ReplayOptions& options);

// Per epoch index present in any run: RMSE per bias component and mean NEES over the runs that
// have an estimate at or before it (the latest one), against `truth`.
struct ReplayStatistics {
  std::vector<std::int64_t> epochs;
  Eigen::MatrixXd rmse;       // epochs x 3N
  Eigen::VectorXd mean_nees;  // epochs
  Eigen::VectorXd runs;       // epochs: runs counted
};
ReplayStatistics replay_statistics(const std::vector<RunReplay>& runs,
                                   const Eigen::VectorXd& truth);

}  // namespace radreg::sim
