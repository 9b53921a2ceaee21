#pragma once
// Which registrar publishes radreg/bias (docs/operations.md, failover): of those alive on the
// domain, the one of lowest rank, then id. The others are heard from radreg/status; one not
// heard from for the timeout, or whose status instance lost its writer, is gone. Times are
// wall-clock ns supplied by the caller, so the decision is testable without DDS or a clock.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace radreg::registrar {

class Failover {
 public:
  Failover(std::string own_id, std::uint32_t own_rank, std::int64_t timeout_ns);

  // A status of registrar `id` (this registrar's own is ignored).
  void heard(const std::string& id, std::uint32_t rank, std::int64_t now_ns);
  // Its status instance lost its writer: it stopped, or its participant's lease ran out.
  void gone(const std::string& id);
  // The alive registrar preferred to this one, if any.
  std::optional<std::string> preferred(std::int64_t now_ns) const;
  // Stands by until `until_ns` whatever it hears: a process that starts (or restarts) first
  // hears who else is alive, so that it never publishes beside a better-ranked one.
  void hold(std::int64_t until_ns);
  // Decides again; true when this registrar's role changed (publishing() tells which way).
  bool decide(std::int64_t now_ns);
  bool publishing() const { return publishing_; }
  std::uint32_t rank_of(const std::string& id) const;
  std::uint32_t own_rank() const { return own_rank_; }

 private:
  struct Peer {
    std::uint32_t rank = 0;
    std::int64_t heard_ns = 0;
    bool alive = true;
  };
  std::string own_id_;
  std::uint32_t own_rank_;
  std::int64_t timeout_ns_;
  std::map<std::string, Peer> peers_;
  bool publishing_ = true;
  std::int64_t hold_until_ns_ = 0;
};

}  // namespace radreg::registrar
