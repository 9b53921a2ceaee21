#include "engine_schedule.hpp"

namespace radreg::registrar {

void IdleFlush::pass(std::int64_t now_ns) {
  if (now_ns - last_pass_ns_ > idle_ns_ / 2) last_plot_ns_ = now_ns;
  last_pass_ns_ = now_ns;
}

void IdleFlush::plots_submitted(std::int64_t now_ns) {
  last_plot_ns_ = now_ns;
  plots_since_start_ = true;
}

bool IdleFlush::due(std::int64_t now_ns, bool plots_held, bool open_epochs) const {
  return idle_ns_ > 0 && plots_since_start_ && now_ns - last_plot_ns_ >= idle_ns_ && !plots_held &&
         open_epochs;
}

}  // namespace radreg::registrar
