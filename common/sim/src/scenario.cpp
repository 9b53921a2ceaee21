#include "radreg/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "radreg/core/hash.hpp"

namespace radreg::sim {

std::int64_t Scenario::stamp_of_step(int k) const {
  return start_stamp_ns + std::llround(static_cast<double>(k) * period_s * 1e9);
}

int Scenario::site_index(const SiteId& id) const {
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (sites[i].descriptor.site_id == id) return static_cast<int>(i);
  }
  return -1;
}

std::optional<Eigen::Vector3d> Scenario::target_position(const ScenarioTarget& target,
                                                         int k) const {
  return target_position_at(target, k * period_s);
}

bool Scenario::visible(int site, const Eigen::Vector3d& polar) const {
  const ScenarioSite& s = sites[static_cast<std::size_t>(site)];
  if (s.max_range_m && polar[0] > *s.max_range_m) return false;
  return polar[2] >= s.min_elevation_rad;
}

core::Prior Scenario::prior() const {
  const core::RegistrarConfig cfg = registrar_config_for(*this);
  std::vector<core::BiasModel> models;
  for (const ScenarioSite& s : sites) models.push_back(s.descriptor.bias_model);
  return core::make_prior(cfg.prior_mean, cfg.prior_sd, models);
}

int Scenario::estimated_dimension() const {
  return core::kBiasPerSite * static_cast<int>(sites.size()) -
         static_cast<int>(prior().fixed.size());
}

bool Scenario::equipped(int site, TargetId target) const {
  const ScenarioSite& s = sites[static_cast<std::size_t>(site)];
  if (s.equipped_fraction >= 1.0) return true;
  const std::uint64_t h = core::splitmix64(core::splitmix64(seed ^ 0x616473625f657175ULL) ^ target);
  return static_cast<double>(h >> 11) * 0x1.0p-53 < s.equipped_fraction;
}

bool Scenario::scans_synchronous() const {
  for (const ScenarioSite& s : sites) {
    if (s.scan_period(period_s) != period_s || s.time_offset_s != 0.0 || s.time_jitter_s > 0.0 ||
        s.detection_probability < 1.0) {
      return false;
    }
  }
  return true;
}

bool Scenario::synchronous() const { return scans_synchronous() && !biases_move(); }

bool Scenario::biases_move() const {
  for (const ScenarioSite& s : sites) {
    if (s.drifts() || !s.bias_steps.empty()) return true;
  }
  return false;
}

std::optional<Eigen::Vector3d> Scenario::target_position_at(const ScenarioTarget& target,
                                                            double t) const {
  const Trajectory& tr = target.trajectory;
  if (tr.kind == Trajectory::Kind::linear) {
    const SiteDescriptor& s = sites[static_cast<std::size_t>(tr.frame_site)].descriptor;
    const core::SiteFrame frame(
        core::Geodetic{s.lat_deg * core::kDegToRad, s.lon_deg * core::kDegToRad, s.height_m});
    return frame.enu_to_ecef(tr.p0_m + tr.velocity_mps * t);
  }
  const auto& w = tr.waypoints;
  if (t < w.front().t_s || t > w.back().t_s) return std::nullopt;
  std::size_t i = 1;
  while (i + 1 < w.size() && w[i].t_s < t) ++i;
  const double u = (t - w[i - 1].t_s) / (w[i].t_s - w[i - 1].t_s);
  const Eigen::Vector3d a = core::geodetic_to_ecef(w[i - 1].position);
  const Eigen::Vector3d b = core::geodetic_to_ecef(w[i].position);
  return a + u * (b - a);
}

Eigen::Vector3d Scenario::target_velocity_at(const ScenarioTarget& target, double t) const {
  const Trajectory& tr = target.trajectory;
  if (tr.kind == Trajectory::Kind::linear) {
    const SiteDescriptor& s = sites[static_cast<std::size_t>(tr.frame_site)].descriptor;
    const core::SiteFrame frame(
        core::Geodetic{s.lat_deg * core::kDegToRad, s.lon_deg * core::kDegToRad, s.height_m});
    return frame.rotation() * tr.velocity_mps;
  }
  const auto& w = tr.waypoints;
  std::size_t i = 1;
  while (i + 1 < w.size() && w[i].t_s < t) ++i;
  return (core::geodetic_to_ecef(w[i].position) - core::geodetic_to_ecef(w[i - 1].position)) /
         (w[i].t_s - w[i - 1].t_s);
}

Eigen::VectorXd Scenario::true_bias_vector() const {
  Eigen::VectorXd b(core::kBiasPerSite * static_cast<int>(sites.size()));
  for (std::size_t i = 0; i < sites.size(); ++i) {
    b.segment<core::kBiasPerSite>(core::kBiasPerSite * static_cast<int>(i)) =
        core::bias_vector_of(sites[i].true_bias);
  }
  return b;
}

core::RegistrarConfig registrar_config_for(const Scenario& sc) {
  core::RegistrarConfig c = sc.registrar;
  c.epoch_ns = std::llround(sc.period_s * 1e9);
  c.epoch_offset_ns = sc.start_stamp_ns - c.epoch_ns / 2;
  c.site_timeout_ns = std::max<std::int64_t>(c.site_timeout_ns, 10 * c.epoch_ns);
  return c;
}

}  // namespace radreg::sim
