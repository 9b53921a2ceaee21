#include "radreg/app.hpp"

#include <spdlog/spdlog.h>

#include <csignal>

#include "radreg/version.hpp"

namespace radreg::app {
namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }
}  // namespace

void add_common_options(CLI::App& app, std::string& log_level) {
  app.set_version_flag("--version", std::string("radreg ") + radreg::kVersion);
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
}

void apply_log_level(const std::string& level) {
  spdlog::set_level(spdlog::level::from_str(level));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
}

std::optional<int> parse_command_line(CLI::App& cli, int argc, char** argv,
                                      const std::string& log_level) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kOk : kUsageError;
  }
  apply_log_level(log_level);
  install_stop_handlers();
  return std::nullopt;
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() { return g_stop.load(); }
const std::atomic<bool>& stop_flag() { return g_stop; }

}  // namespace radreg::app
