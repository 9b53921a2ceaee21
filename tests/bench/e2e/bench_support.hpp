#pragma once
// What the radreg-bench subcommands share: clocks, percentiles, and the registrar process they
// measure (started, and its memory and CPU read from /proc).

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace radreg::bench {

std::int64_t wall_ns();
// Nearest-rank percentile, p in [0, 1]; NaN for no values.
double percentile(std::vector<double> v, double p);
// Starts `program --config config [extra...]` with stdout and stderr to `log`; throws
// std::runtime_error.
pid_t spawn_registrar(const std::string& program, const std::string& config, const std::string& log,
                      const std::vector<std::string>& extra = {});
// The resident set of a process, in KiB (/proc/PID/status VmRSS); -1 if unknown.
long rss_kib(pid_t pid);
// User plus system CPU time a process has used, in seconds (/proc/PID/stat); -1 if unknown.
double cpu_seconds(pid_t pid);

}  // namespace radreg::bench
