#pragma once
// radreg-sim --replay: every run of a recorded plots.csv through the engine (replay.hpp);
// writes estimates.csv and summary.json.

#include <optional>
#include <string>

#include "radreg/app/program.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/sim/replay.hpp"

namespace radreg::sim {

struct ReplayFiles {
  std::string plots;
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
};

}  // namespace radreg::sim
