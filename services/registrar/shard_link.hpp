#pragma once
// A shard's side of its link with the fusion node (docs/operations.md, shards): the fused
// states received, kept by epoch (the last `history`, so that a shard going over its epochs
// again after a restart finds them), and how long the one it waits for has been missing.
// Times are wall-clock ns supplied by the caller.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "radreg/core/fusion.hpp"

namespace radreg::registrar {

class ShardLink {
 public:
  ShardLink(std::size_t history, std::int64_t missing_report_ns);

  void received(core::FusedState state);
  const core::FusedState* state_of(std::int64_t epoch) const;
  // This shard's part of an epoch went out: its fused state is awaited from now.
  void part_sent(std::int64_t now_ns);
  std::uint64_t parts_sent() const { return parts_sent_; }
  // The awaited state of `epoch` was applied. When its absence had been reported: how long it
  // was missing (s), for the log.
  std::optional<double> applied(std::int64_t epoch, std::int64_t now_ns);
  // True once per awaited epoch, when its state has been missing for missing_report: report
  // it, and send the part again (the fusion node may never have got it).
  bool overdue(std::int64_t awaited, std::int64_t now_ns);
  // A state the engine refused: true when the reason is new (log it once).
  bool refused(const std::string& why);
  void accepted() { problem_.clear(); }
  // The reasons for a degraded health: the refusal, and a reported epoch still awaited.
  std::optional<std::string> waiting_reason(std::optional<std::int64_t> awaited,
                                            std::int64_t now_ns) const;
  const std::string& problem() const { return problem_; }

 private:
  std::size_t history_;
  std::int64_t missing_report_ns_;
  std::map<std::int64_t, core::FusedState> states_;
  std::uint64_t parts_sent_ = 0;
  std::optional<std::int64_t> awaiting_since_ns_;
  std::optional<std::int64_t> reported_;  // the epoch reported as missing
  std::string problem_;                   // the last state refused
};

}  // namespace radreg::registrar
