#include "radreg/core/registrar_config.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "radreg/core/atmosphere.hpp"
#include "radreg/core/plot_check.hpp"
#include "radreg/core/site_kind.hpp"

namespace radreg::core {
namespace {

std::string trimmed(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// The limits of a duration field, in seconds as the files write them.
void duration_in(std::vector<ConfigProblem>& out, const char* field, std::int64_t value_ns,
                 double lo_s, double hi_s, const char* note = "") {
  const double s = static_cast<double>(value_ns) * 1e-9;
  if (s < lo_s || s > hi_s) {
    out.push_back(
        {{field},
         "must be " + std::string(note) + "in [" + trimmed(lo_s) + ", " + trimmed(hi_s) + "] s"});
  }
}

void join(std::vector<ConfigProblem>& out, std::vector<ConfigProblem> more) {
  for (auto& p : more) out.push_back(std::move(p));
}

[[noreturn]] void throw_all(const std::vector<ConfigProblem>& problems) {
  std::string what;
  for (const auto& p : problems) {
    if (!what.empty()) what += "; ";
    what += p.fields.front() + ": " + p.why;
  }
  throw std::invalid_argument(what);
}

}  // namespace

std::vector<ConfigProblem> check(const SiteBias& b, BiasRole role, const std::string& prefix) {
  std::vector<ConfigProblem> out;
  const struct {
    const char* name;
    double value;
    double limit;
    const char* unit;
  } parts[] = {{"range_m", b.range_m, 1e5, "m"},
               {"azimuth_rad", b.azimuth_rad, 0.5, "rad"},
               {"elevation_rad", b.elevation_rad, 0.5, "rad"},
               {"range_gain", b.range_gain, 0.1, ""},
               {"time_s", b.time_s, 60.0, "s"}};
  for (const auto& p : parts) {
    if (role == BiasRole::sd) {
      if (!(std::isfinite(p.value) && p.value > 0.0))
        out.push_back({{prefix + p.name}, "must be a positive number (an sd)"});
    } else if (role == BiasRole::rate) {
      if (!(std::isfinite(p.value) && p.value >= 0.0 && p.value <= p.limit))
        out.push_back({{prefix + p.name},
                       "must be in [0, " + trimmed(p.limit) + "] " + p.unit + " per sqrt(s)"});
    } else if (!(std::isfinite(p.value) && std::abs(p.value) <= p.limit)) {
      out.push_back({{prefix + p.name},
                     "must be in [-" + trimmed(p.limit) + ", " + trimmed(p.limit) + "] " + p.unit});
    }
  }
  return out;
}

std::vector<ConfigProblem> check(const RegistrarConfig& c) {
  std::vector<ConfigProblem> out;
  if (c.workers < 0 || c.workers > 256)
    out.push_back({{"workers"}, "must be in [0, 256] (0: on the calling thread)"});
  if (c.shard_count < 0 || c.shard_count > 256)
    out.push_back({{"shard_count"}, "must be in [0, 256] (0: a whole registrar)"});
  else if (c.shard_count > 0 && (c.shard_index < 0 || c.shard_index >= c.shard_count))
    out.push_back({{"shard_index", "shard_count"},
                   "must be in [0, " + std::to_string(c.shard_count - 1) + "]"});
  duration_in(out, "epoch_ns", c.epoch_ns, 1e-3, 3600);
  // Any offset whose epochs hold representable stamps: a scenario puts it at its first stamp.
  duration_in(out, "epoch_offset_ns", c.epoch_offset_ns, -kMaxStampNs * 1e-9, kMaxStampNs * 1e-9);
  // A plot pairs with plots up to the tolerance after it, and an epoch closes once the
  // watermark passes its end plus the tolerance: both assume it is shorter than an epoch.
  if (c.pairing_tolerance_ns < 0 || c.pairing_tolerance_ns >= c.epoch_ns) {
    out.push_back({{"pairing_tolerance_ns", "epoch_ns"},
                   "must be at least 0 and less than the epoch (" +
                       trimmed(static_cast<double>(c.epoch_ns) * 1e-9) + " s)",
                   "pairing tolerance " +
                       trimmed(static_cast<double>(c.pairing_tolerance_ns) * 1e-9) + " s"});
  }
  duration_in(out, "allowed_lateness_ns", c.allowed_lateness_ns, 0, 3600);
  duration_in(out, "site_timeout_ns", c.site_timeout_ns, 0, 86400, "0 (never) or ");
  duration_in(out, "target_timeout_ns", c.target_timeout_ns, 0, 86400, "0 (never) or ");
  if (c.target_timeout_ns != 0 && c.target_timeout_ns <= c.epoch_ns)
    out.push_back({{"target_timeout_ns", "epoch_ns"}, "must be 0 (never) or longer than an epoch"});
  duration_in(out, "max_time_jump_ns", c.max_time_jump_ns, 1e-3, 1e6);
  if (!(c.gate.probability > 0.5 && c.gate.probability < 1.0))
    out.push_back({{"gate.probability"}, "must be more than 0.5 and less than 1"});
  if (c.gate.after_co_observations < 0 || c.gate.after_co_observations > 1'000'000)
    out.push_back({{"gate.after_co_observations"}, "must be in [0, 1000000]"});
  if (c.gate.consistency_window < 0 || c.gate.consistency_window > 100'000)
    out.push_back({{"gate.consistency_window"}, "must be in [0, 100000] (0: no test)"});
  if (!(c.gate.consistency_probability > 0.5 && c.gate.consistency_probability < 1.0))
    out.push_back({{"gate.consistency_probability"}, "must be more than 0.5 and less than 1"});
  duration_in(out, "alignment.max_gap_ns", c.alignment.max_gap_ns, 1e-3, 3600);
  if (!(std::isfinite(c.alignment.manoeuvre_accel_mps2) &&
        c.alignment.manoeuvre_accel_mps2 >= 0.0 && c.alignment.manoeuvre_accel_mps2 <= 100.0))
    out.push_back({{"alignment.manoeuvre_accel_mps2"}, "must be in [0, 100] m/s^2"});
  join(out, check(c.drift.process_noise, BiasRole::rate, "drift.process_noise."));
  if ((c.drift.drifts() || c.change_detection.enabled) &&
      c.estimator != EstimatorKind::relinearized)
    out.push_back({{"drift.process_noise.range_m", "estimator"},
                   "needs the relinearized estimator (the paper's is the method as printed)"});
  if (c.change_detection.window_epochs < 1 || c.change_detection.window_epochs > 100'000)
    out.push_back({{"change_detection.window_epochs"}, "must be in [1, 100000]"});
  if (!(c.change_detection.probability > 0.5 && c.change_detection.probability < 1.0))
    out.push_back({{"change_detection.probability"}, "must be more than 0.5 and less than 1"});
  join(out, check(c.change_detection.reinflate_sd, BiasRole::sd, "change_detection.reinflate_sd."));
  join(out, check(c.prior_mean, BiasRole::bias, "prior_mean."));
  join(out, check(c.prior_sd, BiasRole::sd, "prior_sd."));
  return out;
}

std::vector<ConfigProblem> check(const SiteDescriptor& d) {
  std::vector<ConfigProblem> out;
  if (d.site_id.empty()) out.push_back({{"site_id"}, "must not be empty"});
  const auto in = [&](const char* field, double v, double lo, double hi, const char* unit) {
    if (!(std::isfinite(v) && v >= lo && v <= hi)) {
      out.push_back({{field}, "must be in [" + trimmed(lo) + ", " + trimmed(hi) + "] " + unit});
    }
  };
  in("lat_deg", d.lat_deg, -90, 90, "degrees");
  in("lon_deg", d.lon_deg, -180, 180, "degrees");
  in("height_m", d.height_m, -1e4, 1e5, "m above the WGS-84 ellipsoid");
  const std::pair<const char*, double> sigmas[] = {{"sigma_range_m", d.sigma_range_m},
                                                   {"sigma_azimuth_rad", d.sigma_azimuth_rad},
                                                   {"sigma_elevation_rad", d.sigma_elevation_rad}};
  for (const auto& [field, v] : sigmas) {
    if (!(std::isfinite(v) && v > 0.0))
      out.push_back({{field}, "must be a positive number (a noise sd)"});
  }
  in("scan_period_s", d.scan_period_s, 0, 3600, "s (0: not declared)");
  if (auto problem = bias_model_problem(d.kind, d.bias_model))
    out.push_back({{"bias_model"}, *problem});
  if (d.kind == SiteKind::radar_2d) {
    if (!(std::isfinite(d.sigma_baro_m) && d.sigma_baro_m > 0.0))
      out.push_back({{"sigma_baro_m"}, "must be a positive number (an altimeter offset's sd)"});
    // The resolution's quantisation is the only noise of a 2d plot's height: without it two 2d
    // radars' positions of one target would differ by nothing along its vertical.
    in("altitude_resolution_m", d.altitude_resolution_m, 0.01, 1000, "m");
    for (std::string& problem : check(d.atmosphere)) out.push_back({{"atmosphere"}, problem});
  }
  if (d.kind == SiteKind::adsb) {
    for (const auto& [field, v] :
         {std::pair<const char*, double>{"sigma_horizontal_m", d.sigma_horizontal_m},
          {"sigma_vertical_m", d.sigma_vertical_m}}) {
      if (!(std::isfinite(v) && v > 0.0))
        out.push_back({{field}, "must be a positive number (a noise sd)"});
    }
  }
  return out;
}

void validate(const RegistrarConfig& config) {
  if (auto problems = check(config); !problems.empty()) throw_all(problems);
}

void validate(const SiteDescriptor& site) {
  if (auto problems = check(site); !problems.empty()) {
    for (auto& p : problems) p.fields.front() = "site " + site.site_id + ": " + p.fields.front();
    throw_all(problems);
  }
}

}  // namespace radreg::core
