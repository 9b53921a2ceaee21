#pragma once
// The shape of every radreg executable. main() only parses the command line, loads, constructs
// and runs:
//
//   int main(int argc, char** argv) {
//     CLI::App cli{"..."};
//     Options options;              // the program's own flags, added to cli
//     app::CommonOptions common;    // --version, --log-level
//     app::add_common_options(cli, common);
//     return app::run_main(cli, argc, argv, common, [&] {
//       return std::make_unique<MyProgram>(load(options));   // load + construct
//     });
//   }
//
// run_main maps every failure to an exit code the same way for every executable, and turns
// SIGINT and SIGTERM into Program::stop() on a thread of its own (a signal handler could only
// set a flag; this way stop() may also wake what run() waits on).

#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace radreg::app {

enum ExitCode : int {
  kOk = 0,
  kRuntimeError = 1,   // anything that went wrong while running
  kUsageError = 2,     // the command line
  kConfigError = 3,    // a configuration or input file (config::ConfigError)
  kTimeout = 4,        // waited for something (e.g. an estimate) that did not come
  kInterrupted = 130,  // stopped before it could produce its result
};

// A command-line value that CLI11 could not check (e.g. "--speed fast"): exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Program {
 public:
  virtual ~Program() = default;
  // Does the program's work; returns its exit code. Returns soon (well within 2 s) after
  // stop(); a program that a signal stopped and that ended cleanly returns kOk.
  virtual int run() = 0;
  // Asks run() to end. Called from another thread (the signal thread); may be called twice.
  virtual void stop() { stop_requested_.store(true); }

 protected:
  bool stop_requested() const { return stop_requested_.load(); }
  const std::atomic<bool>& stop_flag() const { return stop_requested_; }

 private:
  std::atomic<bool> stop_requested_{false};
};

struct CommonOptions {
  std::string log_level;
  explicit CommonOptions(std::string default_level = "info")
      : log_level(std::move(default_level)) {}
};

// Adds --version and --log-level.
void add_common_options(CLI::App& cli, CommonOptions& common);

// The whole of a main(); see the top of this file. Exit codes: --help/--version 0; a usage
// error 2; config::ConfigError 3; UsageError 2; any other std::exception 1, each logged with
// its message; otherwise what run() returned.
int run_main(CLI::App& cli, int argc, char** argv, CommonOptions& common,
             const std::function<std::unique_ptr<Program>()>& make);

}  // namespace radreg::app
