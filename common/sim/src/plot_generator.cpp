#include "radreg/sim/plot_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "radreg/core/adsb_accuracy.hpp"
#include "radreg/core/atmosphere.hpp"
#include "radreg/core/hash.hpp"
#include "radreg/core/observation.hpp"

namespace radreg::sim {

double NoiseSource::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Marsaglia's polar method on 53-bit uniforms in (-1, 1).
  for (;;) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-52 - 1.0;
    const double v = static_cast<double>(engine_() >> 11) * 0x1.0p-52 - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) {
      const double m = std::sqrt(-2.0 * std::log(s) / s);
      spare_ = v * m;
      has_spare_ = true;
      return u * m;
    }
  }
}

double NoiseSource::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

std::uint64_t run_seed(std::uint64_t seed, int run, int site_index) {
  using core::splitmix64;
  return splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(run)) ^
                    static_cast<std::uint64_t>(site_index));
}

double altimeter_offset_m(const Scenario& scenario, std::uint64_t seed, int run, TargetId target) {
  constexpr std::uint64_t kAltimeterStream = 0x616c74696d657472ULL;
  NoiseSource source(core::splitmix64(run_seed(seed, run, -1) ^ kAltimeterStream) ^ target);
  return scenario.sigma_baro_m * source.normal();
}

namespace {
core::SiteFrame frame_of(const SiteDescriptor& d) {
  return core::SiteFrame(
      core::Geodetic{d.lat_deg * core::kDegToRad, d.lon_deg * core::kDegToRad, d.height_m});
}

// Distinct streams of one (seed, run, site).
constexpr std::uint64_t kEventsStream = 0x6576656e74735f31ULL;
constexpr std::uint64_t kWalkStream = 0x77616c6b5f5f5f31ULL;

std::int64_t to_ns(double s) { return std::llround(s * 1e9); }
}  // namespace

PlotGenerator::PlotGenerator(const Scenario& scenario, std::uint64_t seed, int run, int site_index)
    : scenario_(scenario),
      site_index_(site_index),
      frame_(frame_of(scenario.sites[static_cast<std::size_t>(site_index)].descriptor)),
      noise_(run_seed(seed, run, site_index)),
      events_(run_seed(seed, run, site_index) ^ kEventsStream),
      seed_(seed),
      run_(run) {
  const ScenarioSite& site = scenario_.sites[static_cast<std::size_t>(site_index_)];
  if (site.drifts()) {
    NoiseSource walk(run_seed(seed, run, site_index) ^ kWalkStream);
    const core::BiasVector sd =
        core::bias_vector_of(site.bias_drift_sd) * std::sqrt(scenario_.period_s);
    // Range gain and time walk only when asked to: the polar walk's draws stay those of before.
    const bool walks_more = sd[core::kRangeGainParameter] > 0.0 || sd[core::kTimeParameter] > 0.0;
    walk_.assign(static_cast<std::size_t>(scenario_.steps) + 1, core::BiasVector::Zero());
    for (std::size_t j = 1; j < walk_.size(); ++j) {
      core::BiasVector step = core::BiasVector::Zero();
      for (int c = 0; c < (walks_more ? core::kBiasPerSite : core::kPolarParameters); ++c)
        step[c] = walk.normal();
      walk_[j] = walk_[j - 1] + step.cwiseProduct(sd);
    }
  }
}

SiteBias PlotGenerator::true_bias_at(double t_s) const {
  const ScenarioSite& site = scenario_.sites[static_cast<std::size_t>(site_index_)];
  core::BiasVector b = core::bias_vector_of(site.true_bias);
  for (const BiasStep& step : site.bias_steps) {
    if (step.t_s > t_s) break;
    b += core::bias_vector_of(step.change);
  }
  if (!walk_.empty()) {
    // The walk is constant between sampling instants: its value at the last one at or before t.
    const auto j = static_cast<std::size_t>(std::clamp(std::floor(t_s / scenario_.period_s), 0.0,
                                                       static_cast<double>(walk_.size() - 1)));
    b += walk_[j];
  }
  return core::site_bias_of(b);
}

void PlotGenerator::adsb_report(const Eigen::Vector3d& position_ecef, core::Plot& p) {
  const ScenarioSite& site = scenario_.sites[static_cast<std::size_t>(site_index_)];
  const auto from_nacp = core::nacp_horizontal_sd_m(site.nacp);
  const double horizontal = from_nacp ? *from_nacp : site.descriptor.sigma_horizontal_m;
  // The error of the aircraft's own navigation, on its own east, north and up axes.
  const core::Geodetic truth = core::ecef_to_geodetic(position_ecef);
  const Eigen::Vector3d error(horizontal * noise_.normal(), horizontal * noise_.normal(),
                              site.descriptor.sigma_vertical_m * noise_.normal());
  const core::Geodetic reported =
      core::ecef_to_geodetic(position_ecef + core::enu_to_ecef_rotation(truth) * error);
  p.lat_deg = reported.lat_rad / core::kDegToRad;
  p.lon_deg = reported.lon_rad / core::kDegToRad;
  p.height_m = reported.height_m;
  p.horizontal_sd_m = from_nacp ? *from_nacp : 0.0;
}

double PlotGenerator::altitude_report(const Eigen::Vector3d& position_ecef, TargetId target) {
  const SiteDescriptor& d = scenario_.sites[static_cast<std::size_t>(site_index_)].descriptor;
  const double height = core::ecef_to_geodetic(position_ecef).height_m +
                        altimeter_offset_m(scenario_, seed_, run_, target);
  const double pressure_altitude = core::pressure_altitude_of_height(height, d.atmosphere);
  return std::round(pressure_altitude / d.altitude_resolution_m) * d.altitude_resolution_m;
}

std::vector<core::Plot> PlotGenerator::step(int k) {
  const ScenarioSite& site = scenario_.sites[static_cast<std::size_t>(site_index_)];
  const SiteDescriptor& d = site.descriptor;
  const Outliers& outliers = scenario_.outliers;
  const double scan_period = site.scan_period(scenario_.period_s);
  const std::int64_t step_end_ns = to_ns(k * scenario_.period_s);
  std::vector<core::Plot> plots;
  for (;; ++next_scan_) {
    const double nominal_s = site.time_offset_s + next_scan_ * scan_period;
    if (to_ns(nominal_s) > step_end_ns) break;
    if (nominal_s <= 0.0) continue;  // a negative offset: scans before the start
    for (const ScenarioTarget& target : scenario_.targets) {
      const double t_s =
          site.time_jitter_s > 0.0 ? nominal_s + site.time_jitter_s * events_.normal() : nominal_s;
      const auto position = scenario_.target_position_at(target, t_s);
      if (!position) continue;
      const Eigen::Vector3d truth = core::enu_to_polar(frame_.ecef_to_enu(*position));
      if (!scenario_.visible(site_index_, truth)) continue;
      if (site.detection_probability < 1.0 && events_.uniform() >= site.detection_probability) {
        continue;
      }
      core::Plot p;
      p.site_id = d.site_id;
      p.target_id = target.id;
      p.stamp_ns = scenario_.start_stamp_ns + to_ns(t_s);
      if (d.kind == core::SiteKind::adsb) {
        if (!scenario_.equipped(site_index_, target.id)) continue;
        p.sequence = ++sequence_;
        adsb_report(*position, p);
        plots.push_back(p);
        continue;
      }
      const SiteBias bias = true_bias_at(t_s);
      p.sequence = ++sequence_;
      // The radar's clock is off by the time bias: it stamps what it saw at t as t + dt.
      if (bias.time_s != 0.0) p.stamp_ns = scenario_.start_stamp_ns + to_ns(t_s + bias.time_s);
      p.range_m =
          (1.0 + bias.range_gain) * truth[0] + bias.range_m + d.sigma_range_m * noise_.normal();
      p.azimuth_rad =
          core::wrap_two_pi(truth[1] + bias.azimuth_rad + d.sigma_azimuth_rad * noise_.normal());
      if (d.kind == core::SiteKind::radar_2d) {
        p.pressure_altitude_m = altitude_report(*position, target.id);
      } else {
        p.elevation_rad = truth[2] + bias.elevation_rad + d.sigma_elevation_rad * noise_.normal();
      }
      if (outliers.fraction > 0.0 && events_.uniform() < outliers.fraction) {
        if (scenario_.targets.size() > 1 && events_.uniform() < outliers.swap_fraction) {
          // Another target's id: a mis-association (a Mode S code read wrong).
          const auto other = static_cast<std::size_t>(
              events_.uniform() * static_cast<double>(scenario_.targets.size() - 1));
          std::size_t index = other;
          if (&scenario_.targets[index] == &target) index = scenario_.targets.size() - 1;
          p.target_id = scenario_.targets[index].id;
        } else {
          p.range_m += events_.uniform() < 0.5 ? -outliers.range_error_m : outliers.range_error_m;
        }
      }
      plots.push_back(p);
    }
  }
  return plots;
}

}  // namespace radreg::sim
