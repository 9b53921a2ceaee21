#include "radreg/core/engine_settings.hpp"

#include <array>

#include "radreg/core/value_text.hpp"

namespace radreg::core {
namespace {

using K = SettingKind;

// A captureless lambda per setting: a pointer to a nested member does not compose.
#define RADREG_REF(member) [](RegistrarConfig& c) -> SettingRef { return &c.member; }

constexpr std::int64_t kAny = 1'000'000'000;

const std::array kSettings = {
    EngineSetting{"estimator", "estimator", K::choice, "",
                  "relinearized (default) or paper (the method exactly as printed)", true, false, 0,
                  0, RADREG_REF(estimator)},
    EngineSetting{"workers", "workers", K::integer, "",
                  "engine worker threads; 0: on the engine thread (the estimate is the same for "
                  "every value)",
                  false, false, -1'000'000, 1'000'000, RADREG_REF(workers)},
    EngineSetting{"epoch_s", "epoch_ns", K::seconds, "s",
                  "event-time window; its co-observations are applied together", true, false, 0, 0,
                  RADREG_REF(epoch_ns)},
    EngineSetting{"epoch_offset_s", "epoch_offset_ns", K::seconds, "s",
                  "epoch e covers [offset + e*epoch, offset + (e+1)*epoch)", true, false, 0, 0,
                  RADREG_REF(epoch_offset_ns)},
    EngineSetting{"pairing_tolerance_s", "pairing_tolerance_ns", K::seconds, "s",
                  "with alignment off: plots of one target from different sites this close in "
                  "time are one co-observation; less than epoch_s",
                  true, false, 0, 0, RADREG_REF(pairing_tolerance_ns)},
    EngineSetting{"allowed_lateness_s", "allowed_lateness_ns", K::seconds, "s",
                  "how far behind the slowest active site a plot may be", true, false, 0, 0,
                  RADREG_REF(allowed_lateness_ns)},
    EngineSetting{"site_timeout_s", "site_timeout_ns", K::seconds, "s",
                  "a site without a plot for this long stops holding epochs open; 0: never", true,
                  false, 0, 0, RADREG_REF(site_timeout_ns)},
    EngineSetting{"max_time_jump_s", "max_time_jump_ns", K::seconds, "s",
                  "a plot this far from the newest stamp is rejected (time_jump)", true, false, 0,
                  0, RADREG_REF(max_time_jump_ns)},
    EngineSetting{"target_timeout_s", "target_timeout_ns", K::seconds, "s",
                  "a target without a plot for this long (event time) is evicted, its "
                  "information kept; 0: never, else more than epoch_s",
                  true, false, 0, 0, RADREG_REF(target_timeout_ns)},
    EngineSetting{"prior.beta0", "prior_mean", K::bias, "m, rad, rad, 1, s",
                  "the prior mean of every site's bias", true, true, 0, 0, RADREG_REF(prior_mean)},
    EngineSetting{"prior.sd", "prior_sd", K::bias, "m, rad, rad, 1, s",
                  "the prior sd of every site's bias (sqrt of diag P0)", true, true, 0, 0,
                  RADREG_REF(prior_sd)},
    EngineSetting{"", "per_target_estimates", K::flag, "",
                  "per-target estimates are formed (the registrar's publish.target_bias)", true,
                  false, 0, 0, RADREG_REF(per_target_estimates)},
    EngineSetting{"debias_conversion", "debias_conversion", K::flag, "",
                  "a radar plot's point is corrected by the second-order mean of eq. 3's "
                  "residual, which angle noise makes (docs/design.md §4.7); false: eq. 3 as "
                  "printed",
                  true, false, 0, 0, RADREG_REF(debias_conversion)},
    EngineSetting{"gate.enabled", "gate.enabled", K::flag, "",
                  "the chi-square gate on co-observations (relinearized only)", true, false, 0, 0,
                  RADREG_REF(gate.enabled)},
    EngineSetting{"gate.probability", "gate.probability", K::number, "",
                  "a co-observation whose normalised innovation is beyond this chi-square "
                  "quantile is refused (gated)",
                  true, false, 0, 0, RADREG_REF(gate.probability)},
    EngineSetting{"gate.after_co_observations", "gate.after_co_observations", K::integer, "",
                  "the gate acts once every site involved has this many co-observations", true,
                  false, -kAny, kAny, RADREG_REF(gate.after_co_observations)},
    EngineSetting{"gate.consistency_window", "gate.consistency_window", K::integer, "",
                  "a target whose last this many gated innovations fail the consistency test is "
                  "excluded; 0: no test",
                  true, false, -kAny, kAny, RADREG_REF(gate.consistency_window)},
    EngineSetting{"gate.consistency_probability", "gate.consistency_probability", K::number, "",
                  "the consistency test's chi-square level", true, false, 0, 0,
                  RADREG_REF(gate.consistency_probability)},
    EngineSetting{"alignment.enabled", "alignment.enabled", K::flag, "",
                  "plots of a target taken at different times are interpolated to each other "
                  "(docs/design.md §4.3); false: paired within the tolerance",
                  true, false, 0, 0, RADREG_REF(alignment.enabled)},
    EngineSetting{"alignment.max_gap_s", "alignment.max_gap_ns", K::seconds, "s",
                  "knot plots further apart are not interpolated between", true, false, 0, 0,
                  RADREG_REF(alignment.max_gap_ns)},
    EngineSetting{"alignment.manoeuvre_accel_mps2", "alignment.manoeuvre_accel_mps2", K::number,
                  "m/s^2", "sd of a target's acceleration: the interpolation's error in R", true,
                  false, 0, 0, RADREG_REF(alignment.manoeuvre_accel_mps2)},
    EngineSetting{"process_noise", "drift.process_noise", K::bias, "m, rad, rad, 1, s per sqrt(s)",
                  "each site's bias as a random walk (relinearized, docs/design.md §4.4); all 0: "
                  "a constant bias",
                  true, false, 0, 0, RADREG_REF(drift.process_noise)},
    EngineSetting{"change_detection.enabled", "change_detection.enabled", K::flag, "",
                  "locate sudden bias changes (relinearized; docs/changes.md)", true, false, 0, 0,
                  RADREG_REF(change_detection.enabled)},
    EngineSetting{"change_detection.window_epochs", "change_detection.window_epochs", K::integer,
                  "fused epochs",
                  "how far back an onset is sought (memory: 3 (5N)^2 doubles per epoch)", true,
                  false, -kAny, kAny, RADREG_REF(change_detection.window_epochs)},
    EngineSetting{"change_detection.probability", "change_detection.probability", K::number, "",
                  "a change is declared at twice this chi-square quantile (of the step's "
                  "parameters); 1 - 1e-6: no false alarm in 1000 h of steps-clean",
                  true, false, 0, 0, RADREG_REF(change_detection.probability)},
    EngineSetting{"change_detection.reinflate_sd", "change_detection.reinflate_sd", K::bias,
                  "m, rad, rad, 1, s",
                  "a changed site's covariance grows by these sds at the onset", true, false, 0, 0,
                  RADREG_REF(change_detection.reinflate_sd)},
    EngineSetting{"", "shard_count", K::integer, "",
                  "0: a whole registrar; N: one of N shards (radreg-registrar --shard I/N)", true,
                  false, 0, 256, RADREG_REF(shard_count)},
    EngineSetting{"", "shard_index", K::integer, "", "this shard's index (--shard I/N)", true,
                  false, 0, 255, RADREG_REF(shard_index)},
};

#undef RADREG_REF

// ref() gives a field to write; these functions only read through it.
SettingRef read_only(const EngineSetting& s, const RegistrarConfig& config) {
  return s.ref(const_cast<RegistrarConfig&>(config));
}

}  // namespace

std::span<const EngineSetting> engine_settings() { return kSettings; }

std::string_view section_of(const EngineSetting& s) { return s.key.substr(0, s.key.find('.')); }

std::string_view name_in_section(const EngineSetting& s) {
  const auto dot = s.key.find('.');
  return dot == std::string_view::npos ? s.key : s.key.substr(dot + 1);
}

std::vector<std::string> engine_sections() {
  std::vector<std::string> out;
  for (const EngineSetting& s : kSettings) {
    if (s.key.empty()) continue;
    const std::string section(section_of(s));
    if (out.empty() || out.back() != section) out.push_back(section);
  }
  return out;
}

std::string setting_text(const EngineSetting& s, const RegistrarConfig& config) {
  const SettingRef ref = read_only(s, config);
  switch (s.kind) {
    case SettingKind::choice:
      return std::string(kEstimatorNames[static_cast<std::size_t>(*std::get<EstimatorKind*>(ref))]);
    case SettingKind::integer:
      return std::to_string(*std::get<int*>(ref));
    case SettingKind::seconds:
      return number_text(static_cast<double>(*std::get<std::int64_t*>(ref)) / 1e9);
    case SettingKind::number:
      return number_text(*std::get<double*>(ref));
    case SettingKind::flag:
      return *std::get<bool*>(ref) ? "true" : "false";
    case SettingKind::bias:
      return bias_text(*std::get<SiteBias*>(ref));
  }
  return "?";
}

std::vector<std::pair<std::string, double>> checkpointed_values(const RegistrarConfig& config) {
  std::vector<std::pair<std::string, double>> out;
  for (const EngineSetting& s : kSettings) {
    if (!s.checkpointed) continue;
    const std::string field(s.field);
    const SettingRef ref = read_only(s, config);
    switch (s.kind) {
      case SettingKind::choice:
        out.emplace_back(field, static_cast<double>(*std::get<EstimatorKind*>(ref)));
        break;
      case SettingKind::integer:
        out.emplace_back(field, *std::get<int*>(ref));
        break;
      case SettingKind::seconds:
        out.emplace_back(field, static_cast<double>(*std::get<std::int64_t*>(ref)));
        break;
      case SettingKind::number:
        out.emplace_back(field, *std::get<double*>(ref));
        break;
      case SettingKind::flag:
        out.emplace_back(field, *std::get<bool*>(ref) ? 1 : 0);
        break;
      case SettingKind::bias: {
        const SiteBias& b = *std::get<SiteBias*>(ref);
        out.emplace_back(field + ".range_m", b.range_m);
        out.emplace_back(field + ".azimuth_rad", b.azimuth_rad);
        out.emplace_back(field + ".elevation_rad", b.elevation_rad);
        out.emplace_back(field + ".range_gain", b.range_gain);
        out.emplace_back(field + ".time_s", b.time_s);
        break;
      }
    }
  }
  return out;
}

}  // namespace radreg::core
