#pragma once
// Holds plots back until their site is known. Sites and plots travel on different topics, so a
// site's first plots (or its whole transient-local history) can overtake its descriptor;
// feeding them to the Registrar then would reject them as unknown_site, or let the other sites
// close epochs that these plots belong to. The hold keeps them, in arrival order:
//  - until every expected site is registered, or startup_wait has passed since the first plot,
//    it holds every plot;
//  - then a plot of a registered site passes; one of an unregistered site waits up to
//    unknown_site_wait for its descriptor, and is then let through (the Registrar rejects it
//    as unknown_site, counted).
// Times are wall-clock ns supplied by the caller, so the hold is testable without a clock.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <set>
#include <vector>

#include "radreg/core/types.hpp"

namespace radreg::core {

class StartupHold {
 public:
  StartupHold(std::vector<SiteId> expected_sites, std::int64_t startup_wait_ns,
              std::int64_t unknown_site_wait_ns, std::size_t max_held);

  void site_registered(const SiteId& site, std::int64_t now_ns, std::vector<Plot>& ready);
  void offer(const Plot& plot, std::int64_t now_ns, std::vector<Plot>& ready);
  // Lets through what has waited long enough.
  void poll(std::int64_t now_ns, std::vector<Plot>& ready);
  // Everything still held, in arrival order (at shutdown).
  void release_all(std::vector<Plot>& ready);

  bool open() const { return open_; }
  std::size_t held() const { return held_.size(); }
  std::uint64_t overflowed() const { return overflowed_; }

 private:
  struct Held {
    Plot plot;
    std::int64_t since_ns;
  };
  void release(std::int64_t now_ns, std::vector<Plot>& ready);

  std::set<SiteId> expected_;
  std::set<SiteId> registered_;
  std::int64_t startup_wait_ns_;
  std::int64_t unknown_site_wait_ns_;
  std::size_t max_held_;
  bool open_ = false;
  bool started_ = false;
  std::int64_t first_offer_ns_ = 0;
  std::deque<Held> held_;
  std::uint64_t overflowed_ = 0;
};

}  // namespace radreg::core
