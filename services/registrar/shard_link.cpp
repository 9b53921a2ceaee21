#include "shard_link.hpp"

#include <fmt/format.h>

#include <utility>

namespace radreg::registrar {

ShardLink::ShardLink(std::size_t history, std::int64_t missing_report_ns)
    : history_(history), missing_report_ns_(missing_report_ns) {}

void ShardLink::received(core::FusedState state) {
  const std::int64_t epoch = state.epoch_index;
  states_.insert_or_assign(epoch, std::move(state));
  while (states_.size() > history_) states_.erase(states_.begin());
}

const core::FusedState* ShardLink::state_of(std::int64_t epoch) const {
  const auto it = states_.find(epoch);
  return it == states_.end() ? nullptr : &it->second;
}

void ShardLink::part_sent(std::int64_t now_ns) {
  ++parts_sent_;
  awaiting_since_ns_ = now_ns;
}

std::optional<double> ShardLink::applied(std::int64_t epoch, std::int64_t now_ns) {
  accepted();
  if (reported_ != epoch) return std::nullopt;
  reported_.reset();
  return static_cast<double>(now_ns - awaiting_since_ns_.value_or(now_ns)) * 1e-9;
}

bool ShardLink::overdue(std::int64_t awaited, std::int64_t now_ns) {
  if (!awaiting_since_ns_ || reported_ == awaited ||
      now_ns - *awaiting_since_ns_ < missing_report_ns_)
    return false;
  reported_ = awaited;
  return true;
}

bool ShardLink::refused(const std::string& why) {
  const bool is_new = problem_ != why;
  problem_ = why;
  return is_new;
}

std::optional<std::string> ShardLink::waiting_reason(std::optional<std::int64_t> awaited,
                                                     std::int64_t now_ns) const {
  if (!reported_ || awaited != reported_) return std::nullopt;
  return fmt::format("waiting {:.0f} s for the fused state of epoch {}",
                     static_cast<double>(now_ns - awaiting_since_ns_.value_or(now_ns)) * 1e-9,
                     *reported_);
}

}  // namespace radreg::registrar
