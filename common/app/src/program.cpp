#include "radreg/app/program.hpp"

#include <pthread.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <exception>
#include <thread>

#include "radreg/app/version.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::app {
namespace {

// SIGUSR1 only wakes the signal thread when the program ends by itself.
sigset_t handled_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);
  return set;
}

// Waits for SIGINT/SIGTERM and calls program.stop(); gone when the program has returned.
class SignalThread {
 public:
  explicit SignalThread(Program& program)
      : thread_([&program] {
          const sigset_t set = handled_signals();
          for (;;) {
            int signal = 0;
            if (sigwait(&set, &signal) != 0) continue;
            if (signal == SIGUSR1) return;
            spdlog::debug("signal {}: stopping", signal);
            program.stop();
          }
        }) {}
  ~SignalThread() {
    pthread_kill(thread_.native_handle(), SIGUSR1);
    thread_.join();
  }
  SignalThread(const SignalThread&) = delete;
  SignalThread& operator=(const SignalThread&) = delete;

 private:
  std::thread thread_;
};

}  // namespace

void add_common_options(CLI::App& cli, CommonOptions& common) {
  cli.set_version_flag("--version", std::string("radreg ") + radreg::kVersion);
  cli.add_option("--log-level", common.log_level,
                 "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
}

int run_main(CLI::App& cli, int argc, char** argv, CommonOptions& common,
             const std::function<std::unique_ptr<Program>()>& make) {
  // Before any thread exists, so that every thread (Fast DDS's, workers) inherits the mask and
  // the signals go to the signal thread only. Children started later inherit it too.
  const sigset_t set = handled_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? kOk : kUsageError;
  }
  // The log on stderr: stdout carries what an executable outputs (JSON, tables, plots.csv).
  spdlog::set_default_logger(spdlog::stderr_color_mt("radreg"));
  spdlog::set_level(spdlog::level::from_str(common.log_level));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
  try {
    const std::unique_ptr<Program> program = make();
    const SignalThread signals(*program);
    return program->run();
  } catch (const config::ConfigError& e) {
    spdlog::error("{}", e.what());
    return kConfigError;
  } catch (const UsageError& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kRuntimeError;
  }
}

}  // namespace radreg::app
