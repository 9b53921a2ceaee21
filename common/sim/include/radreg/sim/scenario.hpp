#pragma once
// A simulation scenario: sites with their true biases, target trajectories, sampling, the
// filter settings and the Monte Carlo size. The truth and the noisy plots of any run are a
// function of (scenario, seed, run) only, so a site process and the offline simulator produce
// the same plots. Read from YAML by scenario_file.hpp.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "radreg/core/geodesy.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/core/types.hpp"

namespace radreg::sim {

using core::SiteBias;
using core::SiteDescriptor;
using core::SiteId;
using core::TargetId;

// A change of a site's bias at a time (maintenance, a re-alignment): added from t_s on.
struct BiasStep {
  double t_s = 0.0;
  SiteBias change;
};

struct ScenarioSite {
  SiteDescriptor descriptor;
  SiteBias true_bias;                 // at t = 0
  std::optional<double> max_range_m;  // beyond it the site does not see the target
  // Below it the target is hidden: by default the local horizon plane (0). The paper's
  // scenario sets -90 degrees: its model ignores the earth's shadow.
  double min_elevation_rad = 0.0;
  // Scans at time_offset_s + n * descriptor.scan_period_s (n = 1, 2, ...) up to the scenario's
  // end; the period defaults to sampling.period_s (scenario_file sets it).
  double time_offset_s = 0.0;
  // Each plot's sampling instant is its scan's plus N(0, jitter^2); its stamp is that instant
  // (the radar knows when it looked).
  double time_jitter_s = 0.0;
  double detection_probability = 1.0;
  SiteBias bias_drift_sd{0.0, 0.0, 0.0, 0.0, 0.0};  // random walk, sd per sqrt(s), per component
  std::vector<BiasStep> bias_steps;                 // in time order
  // adsb: the fraction of targets that carry ADS-B (which ones: a hash of the scenario's seed
  // and the target's id, the same in every run), and the NACp their reports give (0: none,
  // the noise then has the site's sigma_horizontal_m).
  double equipped_fraction = 1.0;
  int nacp = 0;

  double scan_period(double sampling_period_s) const {
    return descriptor.scan_period_s > 0.0 ? descriptor.scan_period_s : sampling_period_s;
  }
  bool drifts() const {
    return bias_drift_sd.range_m > 0 || bias_drift_sd.azimuth_rad > 0 ||
           bias_drift_sd.elevation_rad > 0 || bias_drift_sd.range_gain > 0 ||
           bias_drift_sd.time_s > 0;
  }
};

// Corrupted plots: each plot with probability `fraction`; of those, `swap_fraction` carry
// another target's id (a mis-association), the others a range error of +-range_error_m.
struct Outliers {
  double fraction = 0.0;
  double range_error_m = 0.0;
  double swap_fraction = 0.0;
};

struct Waypoint {
  double t_s = 0.0;
  core::Geodetic position;
};

struct Trajectory {
  enum class Kind { linear, waypoints } kind = Kind::linear;
  // linear: p(t) = p0 + v t in the ENU frame of site `frame_site` (paper section 2)
  int frame_site = 0;
  Eigen::Vector3d p0_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  // waypoints: straight lines in ECEF between geodetic points, seen from first to last time
  std::vector<Waypoint> waypoints;
};

struct ScenarioTarget {
  TargetId id = 0;
  Trajectory trajectory;
};

struct Scenario {
  std::string name;
  std::string source;  // file it was read from
  std::vector<ScenarioSite> sites;
  std::vector<ScenarioTarget> targets;
  double period_s = 1.0;
  int steps = 100;
  std::int64_t start_stamp_ns = 0;
  core::RegistrarConfig registrar;  // estimator, prior, pairing tolerance, workers
  Outliers outliers;
  int runs = 100;
  std::uint64_t seed = 1;
  // The day's atmosphere (a 2d site's default) and the sd of the aircraft's altimeter offsets
  // (plot_generator.hpp: altimeter_offset_m).
  core::Atmosphere atmosphere;
  double sigma_baro_m = 30.0;

  std::int64_t stamp_of_step(int k) const;
  double duration_s() const { return steps * period_s; }
  int site_index(const SiteId& id) const;  // -1 if unknown
  // True ECEF position of a target at step k (t = k * period) or at time t, or nothing when it
  // is not flying then.
  std::optional<Eigen::Vector3d> target_position(const ScenarioTarget& target, int k) const;
  std::optional<Eigen::Vector3d> target_position_at(const ScenarioTarget& target, double t_s) const;
  // Its ECEF velocity at t_s (a waypoint trajectory's: that of the leg it is on).
  Eigen::Vector3d target_velocity_at(const ScenarioTarget& target, double t_s) const;
  // Whether site i sees a target at `polar` (range, azimuth, elevation in its frame).
  bool visible(int site, const Eigen::Vector3d& polar) const;
  Eigen::VectorXd true_bias_vector() const;  // kBiasPerSite per site at t = 0, in site order
  // The engine's prior for the scenario's sites: their bias models' fixed parameters.
  core::Prior prior() const;
  int estimated_dimension() const;  // kBiasPerSite per site less the fixed parameters
  // Whether an adsb site's reports carry this target.
  bool equipped(int site, TargetId target) const;
  // True when every site scans on the sampling grid, without jitter or missed detections, and
  // no bias moves: the setting of the paper, where crlb_sd() is this scenario's bound.
  // Corrupted plots (outliers) leave it true: the bound is then that of the clean plots.
  bool synchronous() const;
  // Every site scans on the sampling grid, without jitter or missed detections: else the
  // bound is aligned_bound_variance()'s, per run.
  bool scans_synchronous() const;
  bool biases_move() const;  // some site drifts or steps
};

// The registrar configuration a scenario implies: its filter section, plus an epoch grid
// centred on the sampling instants so that step k is epoch k.
core::RegistrarConfig registrar_config_for(const Scenario& scenario);

}  // namespace radreg::sim
