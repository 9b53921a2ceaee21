#include "web_state.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace radreg::web {
namespace {

constexpr std::size_t kChangesKept = 200;

// A label value in the text format: backslash, double quote and line feed escaped.
std::string label(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  return fmt::format("{}", v);
}

class Exposition {
 public:
  // One metric family: its help, type, and samples (labels, value).
  void family(const std::string& name, const std::string& type, const std::string& help) {
    text_ += fmt::format("# HELP {} {}\n# TYPE {} {}\n", name, help, name, type);
    name_ = name;
  }
  void sample(const std::vector<std::pair<std::string, std::string>>& labels, double v) {
    sample("", labels, v);
  }
  // A sample of the family under a suffixed name (a histogram's _bucket, _sum, _count).
  void sample(const char* suffix, const std::vector<std::pair<std::string, std::string>>& labels,
              double v) {
    text_ += name_;
    text_ += suffix;
    if (!labels.empty()) {
      text_ += '{';
      for (std::size_t i = 0; i < labels.size(); ++i) {
        text_ += fmt::format("{}{}=\"{}\"", i ? "," : "", labels[i].first, label(labels[i].second));
      }
      text_ += '}';
    }
    text_ += ' ' + number(v) + '\n';
  }
  std::string text() && { return std::move(text_); }

 private:
  std::string text_;
  std::string name_;
};

}  // namespace

void WebState::changed() {
  ++version_;
  cv_.notify_all();
}

void WebState::put_bias(const nlohmann::json& bias, std::int64_t now_ns) {
  nlohmann::json entry = bias;
  entry.erase("covariance");
  entry["received_ns"] = now_ns;
  std::lock_guard lock(mutex_);
  bias_ = bias;
  bias_received_ns_ = now_ns;
  // A republished epoch (the periodic publication) replaces its entry.
  if (!history_.empty() && history_.back()["epoch_index"] == entry["epoch_index"] &&
      history_.back()["registrar_id"] == entry["registrar_id"]) {
    history_.back() = std::move(entry);
  } else {
    history_.push_back(std::move(entry));
    while (history_.size() > history_epochs_) history_.pop_front();
  }
  changed();
}

void WebState::put_status(const nlohmann::json& status, std::int64_t now_ns) {
  std::lock_guard lock(mutex_);
  const std::string id = status.value("registrar_id", "");
  auto& kept = statuses_[id];
  const auto add = [&](nlohmann::json change) {
    change["registrar_id"] = id;
    change["received_ns"] = now_ns;
    changes_.push_back(std::move(change));
    while (changes_.size() > kChangesKept) changes_.pop_front();
  };
  // Bias changes from the status's recent list (each once, by site and epoch: a late page sees
  // those before it came), with their event times for the charts; a registrar that sends no
  // list, by its text.
  const auto& recent = status.contains("recent_bias_changes") ? status["recent_bias_changes"]
                                                              : nlohmann::json::array();
  for (const auto& c : recent) {
    const std::string key = fmt::format("{}/{}/{}", id, c.value("site_id", ""),
                                        c.value("detected_epoch", std::int64_t{0}));
    if (!seen_changes_.insert(key).second) continue;
    nlohmann::json change = c;
    change["kind"] = "bias change";
    change["text"] = fmt::format(
        "site {} at epoch {} (onset epoch {}), {}, GLR {:.1f}", c.value("site_id", ""),
        c.value("detected_epoch", std::int64_t{0}), c.value("onset_epoch", std::int64_t{0}),
        c.contains("components") && !c["components"].empty()
            ? fmt::format("{}", fmt::join(c["components"].get<std::vector<std::string>>(), "+"))
            : std::string("none"),
        c.value("statistic", 0.0));
    add(std::move(change));
  }
  for (const char* key : {"last_bias_change", "last_site_restart"}) {
    const bool bias_change = std::string(key) == "last_bias_change";
    if (bias_change && !recent.empty()) continue;
    const std::string now_text = status.value(key, "");
    const std::string before = kept.is_null() ? "" : kept.value(key, "");
    if (!now_text.empty() && now_text != before)
      add({{"kind", bias_change ? "bias change" : "site restart"}, {"text", now_text}});
  }
  kept = status;
  kept["received_ns"] = now_ns;
  kept["alive"] = true;
  changed();
}

void WebState::status_gone(const std::string& registrar_id) {
  std::lock_guard lock(mutex_);
  auto it = statuses_.find(registrar_id);
  if (it == statuses_.end()) return;
  it->second["alive"] = false;
  changed();
}

void WebState::put_site(const nlohmann::json& descriptor) {
  std::lock_guard lock(mutex_);
  sites_[descriptor.value("site_id", "")] = descriptor;
  changed();
}

void WebState::put_target_update(std::int64_t /*now_ns*/) {
  std::lock_guard lock(mutex_);
  ++target_updates_;
}

void WebState::expire_targets(std::int64_t now_ns) {
  if (targets_.size() < kTargetsKept) return;
  std::erase_if(targets_, [&](const auto& entry) {
    const auto& t = entry.second;
    return now_ns - std::max(t.position_ns, t.used_ns) > kTargetExpiryNs;
  });
  // Still full: the oldest half goes.
  if (targets_.size() >= kTargetsKept) {
    std::vector<std::int64_t> seen;
    for (const auto& [id, t] : targets_) seen.push_back(std::max(t.position_ns, t.used_ns));
    std::nth_element(seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(seen.size() / 2),
                     seen.end());
    const std::int64_t median = seen[seen.size() / 2];
    std::erase_if(targets_, [&](const auto& entry) {
      return std::max(entry.second.position_ns, entry.second.used_ns) < median;
    });
  }
}

void WebState::put_target_position(std::uint64_t target, double lat_deg, double lon_deg,
                                   const std::string& site, std::int64_t now_ns) {
  std::lock_guard lock(mutex_);
  expire_targets(now_ns);
  TargetSeen& t = targets_[target];
  t.lat_deg = lat_deg;
  t.lon_deg = lon_deg;
  t.site = site;
  t.position_ns = now_ns;
}

void WebState::put_target_used(std::uint64_t target, std::int64_t now_ns) {
  std::lock_guard lock(mutex_);
  expire_targets(now_ns);
  targets_[target].used_ns = now_ns;
}

bool WebState::position_due(std::uint64_t target, std::int64_t now_ns,
                            std::int64_t period_ns) const {
  std::lock_guard lock(mutex_);
  const auto it = targets_.find(target);
  return it == targets_.end() || it->second.position_ns == 0 ||
         now_ns - it->second.position_ns >= period_ns;
}

nlohmann::json WebState::targets(std::int64_t now_ns) const {
  std::lock_guard lock(mutex_);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [id, t] : targets_) {
    if (t.position_ns == 0 || now_ns - t.position_ns > kTargetExpiryNs) continue;
    out.push_back({{"target_id", std::to_string(id)},
                   {"lat_deg", t.lat_deg},
                   {"lon_deg", t.lon_deg},
                   {"site_id", t.site},
                   {"age_s", static_cast<double>(now_ns - t.position_ns) * 1e-9},
                   {"used", t.used_ns != 0 && now_ns - t.used_ns <= kTargetExpiryNs}});
  }
  return out;
}

nlohmann::json WebState::bias() const {
  std::lock_guard lock(mutex_);
  return bias_;
}

nlohmann::json WebState::history(const std::optional<std::string>& site,
                                 std::optional<std::size_t> limit) const {
  std::lock_guard lock(mutex_);
  nlohmann::json estimates = nlohmann::json::array();
  for (const auto& e : history_) {
    if (!site) {
      estimates.push_back(e);
      continue;
    }
    nlohmann::json one = e;
    nlohmann::json sites = nlohmann::json::array();
    for (const auto& s : e.value("sites", nlohmann::json::array()))
      if (s.value("site_id", "") == *site) sites.push_back(s);
    if (sites.empty()) continue;
    one["sites"] = std::move(sites);
    estimates.push_back(std::move(one));
  }
  if (limit && estimates.size() > *limit)
    estimates.erase(estimates.begin(),
                    estimates.begin() + static_cast<std::ptrdiff_t>(estimates.size() - *limit));
  nlohmann::json changes = nlohmann::json::array();
  for (const auto& c : changes_) changes.push_back(c);
  return {{"estimates", estimates}, {"changes", changes}, {"kept", history_epochs_}};
}

nlohmann::json WebState::overview(std::int64_t now_ns) const {
  std::lock_guard lock(mutex_);
  nlohmann::json registrars = nlohmann::json::object();
  nlohmann::json publishing = nullptr;
  for (const auto& [id, s] : statuses_) {
    registrars[id] = s;
    if (s.value("publishing", false) && s.value("alive", false)) publishing = id;
  }
  if (bias_.is_object()) publishing = bias_.value("registrar_id", "");
  nlohmann::json sites = nlohmann::json::array();
  for (const auto& [id, d] : sites_) sites.push_back(d);
  return {{"now_ns", now_ns},
          {"bias_received_ns", bias_received_ns_ > 0 ? nlohmann::json(bias_received_ns_) : nullptr},
          {"registrars", registrars},
          {"sites", sites},
          {"target_updates", target_updates_},
          {"publishing", publishing},
          {"version", version_}};
}

std::vector<std::string> WebState::site_ids() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> ids;
  for (const auto& [id, d] : sites_) ids.push_back(id);
  if (bias_.is_object())
    for (const auto& s : bias_.value("sites", nlohmann::json::array()))
      ids.push_back(s.value("site_id", ""));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::uint64_t WebState::version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

std::uint64_t WebState::wait_change(std::uint64_t seen, int timeout_ms) const {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
               [&] { return closed_ || version_ != seen; });
  return version_;
}

void WebState::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  cv_.notify_all();
}

std::string WebState::metrics(const ServerCounts& server, const std::string& version) const {
  std::lock_guard lock(mutex_);
  Exposition x;
  using Labels = std::vector<std::pair<std::string, std::string>>;
  const auto per_registrar = [&](const std::string& name, const std::string& type,
                                 const std::string& help, const char* field) {
    x.family(name, type, help);
    for (const auto& [id, s] : statuses_) {
      if (s.contains(field) && s[field].is_number())
        x.sample({{"registrar", id}}, s[field].get<double>());
    }
  };
  x.family("radreg_build_info", "gauge", "radreg-web's build: always 1, the version a label.");
  x.sample({{"version", version}}, 1);
  per_registrar("radreg_plots_received_total", "counter",
                "Plots the registrar took from the topics.", "received");
  per_registrar("radreg_plots_accepted_total", "counter", "Plots the engine accepted.", "accepted");
  x.family("radreg_plots_rejected_total", "counter", "Plots rejected, by reason.");
  for (const auto& [id, s] : statuses_) {
    if (!s.contains("rejected")) continue;
    for (const auto& [reason, n] : s["rejected"].items())
      x.sample({{"registrar", id}, {"reason", reason}}, n.get<double>());
  }
  per_registrar("radreg_pairs_total", "counter", "Co-observations (of 2 or more sites) applied.",
                "pairs");
  per_registrar("radreg_unpaired_plots_total", "counter",
                "Plots no other site saw within the tolerance.", "unpaired_plots");
  per_registrar("radreg_gated_total", "counter", "Co-observations the chi-square gate refused.",
                "gated");
  per_registrar("radreg_epochs_closed_total", "counter", "Epochs closed (a fusion node: fused).",
                "epochs_closed");
  per_registrar("radreg_bias_publications_total", "counter",
                "BiasEstimate publications (a shard: parts).", "bias_publications");
  per_registrar("radreg_bias_changes_total", "counter", "Site bias changes detected.",
                "bias_changes");
  // Per site: the count the newest change of that site in the status's recent list carries.
  x.family("radreg_site_bias_changes_total", "counter",
           "Bias changes located per site (of those radreg/status still lists).");
  for (const auto& [id, s] : statuses_) {
    if (!s.contains("recent_bias_changes") || !s["recent_bias_changes"].is_array()) continue;
    std::map<std::string, double> per_site;
    for (const auto& c : s["recent_bias_changes"])
      per_site[c.value("site_id", "")] = c.value("site_changes", 0.0);
    for (const auto& [site, n] : per_site) x.sample({{"registrar", id}, {"site", site}}, n);
  }
  per_registrar("radreg_site_restarts_total", "counter",
                "New incarnations of sites already heard from.", "site_restarts");
  per_registrar("radreg_queue_depth", "gauge", "Plots received and not yet taken by the engine.",
                "queue_depth");
  per_registrar("radreg_active_targets", "gauge", "Targets with a co-observation, not excluded.",
                "active_targets");
  per_registrar("radreg_sites", "gauge", "Sites registered.", "sites");
  // The registrar's own histogram, cumulative since it started (radreg/status).
  x.family("radreg_close_to_publication_seconds", "histogram",
           "From the engine pass that closed an epoch to the write of its BiasEstimate.");
  for (const auto& [id, s] : statuses_) {
    const auto h = s.find("close_to_publication_histogram");
    if (h == s.end() || !h->is_object()) continue;
    const auto& le = (*h)["le_s"];
    const auto& cumulative = (*h)["cumulative"];
    if (!le.is_array() || !cumulative.is_array() || le.size() != cumulative.size() || le.empty())
      continue;  // a registrar older than the histogram
    for (std::size_t i = 0; i < le.size(); ++i)
      x.sample("_bucket", {{"registrar", id}, {"le", number(le[i].get<double>())}},
               cumulative[i].get<double>());
    x.sample("_bucket", {{"registrar", id}, {"le", "+Inf"}}, (*h)["count"].get<double>());
    x.sample("_sum", {{"registrar", id}}, (*h)["sum_s"].get<double>());
    x.sample("_count", {{"registrar", id}}, (*h)["count"].get<double>());
  }
  x.family("radreg_registrar_publishing", "gauge", "1 while this registrar publishes radreg/bias.");
  for (const auto& [id, s] : statuses_)
    x.sample({{"registrar", id}}, s.value("publishing", false) && s.value("alive", false) ? 1 : 0);
  x.family("radreg_registrar_status_timestamp_seconds", "gauge",
           "When radreg-web received this registrar's latest status (Unix time).");
  for (const auto& [id, s] : statuses_)
    x.sample({{"registrar", id}}, static_cast<double>(s.value("received_ns", 0LL)) * 1e-9);
  // The estimate: one family per component, so that no family mixes metres and radians.
  const bool have = bias_.is_object() && bias_.contains("sites");
  struct Component {
    const char* field;
    const char* family;
    const char* unit;
  };
  constexpr Component kComponents[] = {{"range_m", "range", "meters"},
                                       {"azimuth_rad", "azimuth", "radians"},
                                       {"elevation_rad", "elevation", "radians"}};
  for (const bool sd : {false, true}) {
    for (const auto& c : kComponents) {
      x.family(fmt::format("radreg_bias_{}{}_{}", c.family, sd ? "_sd" : "", c.unit), "gauge",
               fmt::format("{} of the fused {} bias per site, in {}.",
                           sd ? "Standard deviation" : "Value", c.family, c.unit));
      if (!have) continue;
      for (const auto& s : bias_["sites"]) {
        const std::string key = sd ? std::string("sd_") + c.field : std::string(c.field);
        if (s.contains(key) && s[key].is_number())
          x.sample({{"site", s.value("site_id", "")}}, s[key].get<double>());
      }
    }
  }
  x.family("radreg_bias_information_ratio", "gauge",
           "Smallest eigenvalue of the data's information about the site relative to its "
           "prior's (observability).");
  if (have) {
    for (const auto& s : bias_["sites"])
      if (s.contains("information_ratio") && s["information_ratio"].is_number())
        x.sample({{"site", s.value("site_id", "")}}, s["information_ratio"].get<double>());
  }
  x.family("radreg_bias_received_timestamp_seconds", "gauge",
           "When radreg-web received the latest BiasEstimate (Unix time).");
  if (bias_received_ns_ > 0) x.sample(Labels{}, static_cast<double>(bias_received_ns_) * 1e-9);
  x.family("radreg_bias_epoch_end_timestamp_seconds", "gauge",
           "Event time at the end of the latest estimate's epoch (the radars' clock).");
  if (have && bias_.contains("stamp_ns") && bias_["stamp_ns"].is_number())
    x.sample(Labels{}, bias_["stamp_ns"].get<double>() * 1e-9);
  x.family("radreg_bias_converged", "gauge", "1 when the registrar says the estimate converged.");
  if (have) x.sample(Labels{}, bias_.value("converged", false) ? 1 : 0);
  x.family("radreg_web_streams", "gauge", "Live pages (Server-Sent Events) served now.");
  x.sample(Labels{}, server.streams);
  x.family("radreg_web_requests_refused_total", "counter",
           "Requests refused for their credentials (web.auth).");
  x.sample(Labels{{"reason", "no_credentials"}},
           static_cast<double>(server.refused_no_credentials));
  x.sample(Labels{{"reason", "bad_credentials"}},
           static_cast<double>(server.refused_bad_credentials));
  return std::move(x).text();
}

}  // namespace radreg::web
