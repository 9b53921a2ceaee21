#pragma once
// What every radreg executable shares: exit codes, log level, and SIGINT/SIGTERM handling.

#include <CLI/CLI.hpp>
#include <atomic>
#include <optional>
#include <string>

namespace radreg::app {

enum ExitCode : int {
  kOk = 0,
  kRuntimeError = 1,
  kUsageError = 2,
  kConfigError = 3,
  kTimeout = 4,  // waited for something (e.g. an estimate) that did not come
  kInterrupted = 130,
};

// Adds --version and --log-level to an app; the level is applied by apply_log_level().
void add_common_options(CLI::App& app, std::string& log_level);
// Throws CLI::ValidationError for an unknown level.
void apply_log_level(const std::string& level);

// Parses the command line; on success applies the log level and installs the stop handlers.
// Returns the exit code to leave with when parsing ended the run (--help, --version: 0;
// a usage error: kUsageError), nothing when the program should go on.
std::optional<int> parse_command_line(CLI::App& cli, int argc, char** argv,
                                      const std::string& log_level);

// After install_stop_handlers(), SIGINT and SIGTERM set the flag that stop_requested() reads.
void install_stop_handlers();
bool stop_requested();
const std::atomic<bool>& stop_flag();

}  // namespace radreg::app
