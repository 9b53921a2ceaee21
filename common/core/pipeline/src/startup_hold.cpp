#include "radreg/core/startup_hold.hpp"

#include <algorithm>
#include <utility>

namespace radreg::core {

StartupHold::StartupHold(std::vector<SiteId> expected_sites, std::int64_t startup_wait_ns,
                         std::int64_t unknown_site_wait_ns, std::size_t max_held)
    : expected_(expected_sites.begin(), expected_sites.end()),
      startup_wait_ns_(startup_wait_ns),
      unknown_site_wait_ns_(unknown_site_wait_ns),
      max_held_(max_held),
      open_(expected_.empty()) {}

void StartupHold::site_registered(const SiteId& site, std::int64_t now_ns,
                                  std::vector<Plot>& ready) {
  registered_.insert(site);
  release(now_ns, ready);
}

void StartupHold::offer(const Plot& plot, std::int64_t now_ns, std::vector<Plot>& ready) {
  if (!started_) {
    started_ = true;
    first_offer_ns_ = now_ns;
  }
  const bool site_held = std::any_of(held_.begin(), held_.end(),
                                     [&](const Held& h) { return h.plot.site_id == plot.site_id; });
  if (open_ && registered_.count(plot.site_id) != 0 && !site_held) {
    // The common case: nothing is held for this site. Time-outs of other held plots are
    // poll()'s job, so this path allocates nothing.
    ready.push_back(plot);
    return;
  }
  {
    held_.push_back({plot, now_ns});
    if (held_.size() > max_held_) {
      // Full: the oldest goes on as it is, rather than anything being dropped silently.
      ready.push_back(std::move(held_.front().plot));
      held_.pop_front();
      ++overflowed_;
    }
  }
  release(now_ns, ready);
}

void StartupHold::poll(std::int64_t now_ns, std::vector<Plot>& ready) { release(now_ns, ready); }

void StartupHold::release_all(std::vector<Plot>& ready) {
  for (auto& h : held_) ready.push_back(std::move(h.plot));
  held_.clear();
}

void StartupHold::release(std::int64_t now_ns, std::vector<Plot>& ready) {
  if (!open_) {
    bool all = true;
    for (const auto& s : expected_) all = all && registered_.count(s) != 0;
    open_ = all || (started_ && now_ns - first_offer_ns_ >= startup_wait_ns_);
    if (!open_) return;
  }
  // In arrival order; a site's plots stay in order because a held plot blocks its site's later
  // ones (they are held behind it).
  std::set<SiteId> blocked;
  std::deque<Held> still;
  for (auto& h : held_) {
    const bool known = registered_.count(h.plot.site_id) != 0;
    const bool waited = now_ns - h.since_ns >= unknown_site_wait_ns_;
    if (blocked.count(h.plot.site_id) == 0 && (known || waited)) {
      ready.push_back(std::move(h.plot));
    } else {
      blocked.insert(h.plot.site_id);
      still.push_back(std::move(h));
    }
  }
  held_.swap(still);
}

}  // namespace radreg::core
