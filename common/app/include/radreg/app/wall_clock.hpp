#pragma once
// Wall-clock time in ns since the Unix epoch: the stamps on the wire (published_ns, a site's
// incarnation) and the services' timers that compare with them.

#include <chrono>
#include <cstdint>

namespace radreg::app {

inline std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace radreg::app
