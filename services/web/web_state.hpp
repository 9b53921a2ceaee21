#pragma once
// What radreg-web knows, shared between the DDS side (one thread puts) and the HTTP side (any
// number of threads read): the latest estimate, a bounded history of them, every registrar's
// latest status, the sites' descriptors. Puts and reads hold a mutex for a copy only, so a slow
// or stalled HTTP client never holds the DDS side back.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace radreg::web {

class WebState {
 public:
  explicit WebState(std::size_t history_epochs) : history_epochs_(history_epochs) {}

  // `bias`: a BiasEstimate as dds::to_json gives it; now: wall clock, ns.
  void put_bias(const nlohmann::json& bias, std::int64_t now_ns);
  void put_status(const nlohmann::json& status, std::int64_t now_ns);
  void status_gone(const std::string& registrar_id);  // its writer left
  void put_site(const nlohmann::json& descriptor);
  void put_target_update(std::int64_t now_ns);
  // The map's targets: where a plot put it (a site's measurement, not corrected for bias), and
  // the targets with a co-observation (radreg/target_bias). Targets not seen for
  // kTargetExpiryNs leave the map; at most kTargetsKept are held.
  void put_target_position(std::uint64_t target, double lat_deg, double lon_deg,
                           const std::string& site, std::int64_t now_ns);
  void put_target_used(std::uint64_t target, std::int64_t now_ns);
  // Whether a position of this target is older than `period_ns` (or none): plots between are
  // not converted.
  bool position_due(std::uint64_t target, std::int64_t now_ns, std::int64_t period_ns) const;
  // [{"target_id": "…" (a string: JavaScript's numbers hold 53 bits), lat_deg, lon_deg,
  // site_id, age_s, used}]
  nlohmann::json targets(std::int64_t now_ns) const;
  static constexpr std::int64_t kTargetExpiryNs = 60'000'000'000;
  static constexpr std::size_t kTargetsKept = 20000;

  // The latest BiasEstimate as published (null before one came).
  nlohmann::json bias() const;
  // {"estimates": [...oldest first, without covariance], "changes": [...], "kept": N}; with
  // `site`, each estimate holds that site's entry only (estimates without it are left out);
  // with `limit`, only the newest `limit` estimates.
  nlohmann::json history(const std::optional<std::string>& site = std::nullopt,
                         std::optional<std::size_t> limit = std::nullopt) const;
  // The sites that a descriptor or the latest estimate named, in id order.
  std::vector<std::string> site_ids() const;
  // {"now_ns", "bias_received_ns", "registrars": {id: status + "received_ns"}, "sites": [...],
  // "target_updates", "publishing": id or null}
  nlohmann::json overview(std::int64_t now_ns) const;
  // Prometheus text exposition format 0.0.4, by its naming conventions: base units (seconds,
  // metres, radians) named in the family, one unit per family, event times as
  // `…_timestamp_seconds` (Unix time), `radreg_build_info`. `version`: this build's.
  // The HTTP side's own counts, for /metrics beside the state's.
  struct ServerCounts {
    int streams = 0;                            // live pages served now
    std::uint64_t refused_no_credentials = 0;   // web.auth: 401
    std::uint64_t refused_bad_credentials = 0;  // web.auth: 403
  };
  std::string metrics(const ServerCounts& server, const std::string& version) const;

  // Counts every put; wait_change returns once it differs from `seen` or after `timeout_ms`.
  std::uint64_t version() const;
  std::uint64_t wait_change(std::uint64_t seen, int timeout_ms) const;
  // Every wait_change returns now and at once from now on (the service stops).
  void close();

 private:
  void changed();

  std::size_t history_epochs_;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::uint64_t version_ = 0;
  bool closed_ = false;
  nlohmann::json bias_;
  std::int64_t bias_received_ns_ = 0;
  std::deque<nlohmann::json> history_;
  std::deque<nlohmann::json> changes_;  // bias changes and site restarts the statuses reported
  std::set<std::string> seen_changes_;  // registrar/site/epoch of the bias changes in changes_
  std::map<std::string, nlohmann::json> statuses_;
  std::map<std::string, nlohmann::json> sites_;
  std::uint64_t target_updates_ = 0;
  struct TargetSeen {
    double lat_deg = 0.0;
    double lon_deg = 0.0;
    std::string site;
    std::int64_t position_ns = 0;  // wall clock
    std::int64_t used_ns = 0;      // its last TargetBias; 0: none
  };
  std::map<std::uint64_t, TargetSeen> targets_;
  void expire_targets(std::int64_t now_ns);
};

}  // namespace radreg::web
