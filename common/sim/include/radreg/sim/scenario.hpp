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
#include "radreg/core/registrar_config.hpp"
#include "radreg/core/types.hpp"

namespace radreg::sim {

using core::SiteBias;
using core::SiteDescriptor;
using core::SiteId;
using core::TargetId;

struct ScenarioSite {
  SiteDescriptor descriptor;
  SiteBias true_bias;
  std::optional<double> max_range_m;  // beyond it the site does not see the target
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
  int runs = 100;
  std::uint64_t seed = 1;

  std::int64_t stamp_of_step(int k) const;
  int site_index(const SiteId& id) const;  // -1 if unknown
  // True ECEF position of a target at step k, or nothing when it is not flying then.
  std::optional<Eigen::Vector3d> target_position(const ScenarioTarget& target, int k) const;
  Eigen::VectorXd true_bias_vector() const;  // 3 per site, in site order
};

// The registrar configuration a scenario implies: its filter section, plus an epoch grid
// centred on the sampling instants so that step k is epoch k.
core::RegistrarConfig registrar_config_for(const Scenario& scenario);

}  // namespace radreg::sim
