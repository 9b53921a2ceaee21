#include "failover.hpp"

#include <utility>

namespace radreg::registrar {

Failover::Failover(std::string own_id, std::uint32_t own_rank, std::int64_t timeout_ns)
    : own_id_(std::move(own_id)), own_rank_(own_rank), timeout_ns_(timeout_ns) {}

void Failover::heard(const std::string& id, std::uint32_t rank, std::int64_t now_ns) {
  if (id == own_id_) return;
  Peer& peer = peers_[id];
  peer.rank = rank;
  peer.heard_ns = now_ns;
  peer.alive = true;
}

void Failover::gone(const std::string& id) {
  if (const auto it = peers_.find(id); it != peers_.end()) it->second.alive = false;
}

std::optional<std::string> Failover::preferred(std::int64_t now_ns) const {
  const auto own = std::pair(own_rank_, own_id_);
  std::optional<std::string> best;
  std::pair<std::uint32_t, std::string> best_key;
  for (const auto& [id, peer] : peers_) {
    if (!peer.alive || now_ns - peer.heard_ns > timeout_ns_) continue;
    const auto key = std::pair(peer.rank, id);
    if (key < own && (!best || key < best_key)) {
      best = id;
      best_key = key;
    }
  }
  return best;
}

void Failover::hold(std::int64_t until_ns) {
  hold_until_ns_ = until_ns;
  publishing_ = false;
}

bool Failover::decide(std::int64_t now_ns) {
  const bool publish = now_ns >= hold_until_ns_ && !preferred(now_ns).has_value();
  if (publish == publishing_) return false;
  publishing_ = publish;
  return true;
}

std::uint32_t Failover::rank_of(const std::string& id) const {
  const auto it = peers_.find(id);
  return it == peers_.end() ? 0 : it->second.rank;
}

}  // namespace radreg::registrar
