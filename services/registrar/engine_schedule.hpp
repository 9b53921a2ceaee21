#pragma once
// When the registrar's engine thread does its timed work, apart from the plots: the checkpoint
// every period (and at the stop), and the idle flush that closes the open epochs when plots
// stopped coming (the end of a stream). Times are wall-clock ns supplied by the caller.

#include <cstdint>

namespace radreg::registrar {

class CheckpointSchedule {
 public:
  // period_ns <= 0 or off: never due.
  CheckpointSchedule(bool on, std::int64_t period_ns, std::int64_t start_ns)
      : on_(on), period_ns_(period_ns), last_ns_(start_ns) {}
  bool on() const { return on_; }
  bool due(std::int64_t now_ns) const { return on_ && now_ns - last_ns_ >= period_ns_; }
  void written(std::int64_t now_ns) { last_ns_ = now_ns; }

 private:
  bool on_;
  std::int64_t period_ns_;
  std::int64_t last_ns_;
};

class IdleFlush {
 public:
  // idle_ns <= 0: never.
  IdleFlush(std::int64_t idle_ns, std::int64_t start_ns)
      : idle_ns_(idle_ns), last_plot_ns_(start_ns), last_pass_ns_(start_ns) {}

  // At the start of every pass of the engine loop. A pass long after the one before (the
  // process was stopped or starved): plots may be waiting in the middleware, so that time is
  // not idleness (a shard stopped for 8 s flushed its open epochs at once on waking, and its
  // plots of them came late).
  void pass(std::int64_t now_ns);
  // A plot was taken from the middleware (held or not).
  void plot_taken(std::int64_t now_ns) { last_plot_ns_ = now_ns; }
  // Plots reached the engine in this pass: plots the startup hold released just now are as
  // new as any, or the flush would close the epochs before a late site's plots could join.
  void plots_submitted(std::int64_t now_ns);
  // The flush ends a stream, so it waits for the first plot of this process's life: a
  // registrar restored from its checkpoint holds open epochs at once, and its sites may take
  // longer than the idle time to be discovered (seconds under load).
  bool due(std::int64_t now_ns, bool plots_held, bool open_epochs) const;

 private:
  std::int64_t idle_ns_;
  std::int64_t last_plot_ns_;
  std::int64_t last_pass_ns_;
  bool plots_since_start_ = false;
};

}  // namespace radreg::registrar
