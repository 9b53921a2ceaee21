#pragma once
// radreg-sim --replay: every run of a recorded plots.csv through the engine (replay.hpp);
// --replay-asterix: a network's ASTERIX recording, every site's records by its SAC/SIC
// (network_feed.hpp), as one run or a run per file. Writes estimates.csv and summary.json.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "radreg/app/program.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/sim/replay.hpp"

namespace radreg::sim {

struct ReplayFiles {
  std::string plots;                 // a plots.csv, or
  std::vector<std::string> asterix;  // an ASTERIX recording's files
  bool run_per_file = false;         // asterix: each file its own run
  std::string sites;
  std::string registrar_config;  // empty: the engine's defaults
  std::string out_dir;
  int threads = 1;
};

class ReplayProgram : public app::Program {
 public:
  // Reads every input (throws config::ConfigError naming file, line and value).
  explicit ReplayProgram(ReplayFiles files);
  int run() override;

 private:
  ReplayFiles files_;
  ReplaySites sites_;
  core::RegistrarConfig engine_;
  std::map<int, std::vector<core::Plot>> runs_;
  nlohmann::json asterix_;  // what each run's recording held, per site (summary.json)
};

}  // namespace radreg::sim
