#pragma once
// A simulation scenario (YAML schema version 1): sites with their true biases, target
// trajectories, sampling, the filter settings and the Monte Carlo size. The truth and the
// noisy plots of any run are a function of (scenario, seed, run) only, so a site process and
// the offline simulator produce the same plots.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "radreg/geodesy.hpp"
#include "radreg/registrar.hpp"
#include "radreg/types.hpp"

namespace radreg::core {

struct ScenarioSite {
  SiteDescriptor descriptor;
  SiteBias true_bias;
  std::optional<double> max_range_m;  // beyond it the site does not see the target
};

struct Waypoint {
  double t_s = 0.0;
  Geodetic position;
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
  RegistrarConfig registrar;  // estimator, prior, pairing tolerance, workers
  int runs = 100;
  std::uint64_t seed = 1;

  std::int64_t stamp_of_step(int k) const;
  int site_index(const SiteId& id) const;  // -1 if unknown
  // True ECEF position of a target at step k, or nothing when it is not flying then.
  std::optional<Eigen::Vector3d> target_position(const ScenarioTarget& target, int k) const;
  Eigen::VectorXd true_bias_vector() const;  // 3 per site, in site order
};

// Throws ConfigError naming file, key path, line, value and what is allowed.
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& yaml_text, const std::string& name);
class YamlField;
Scenario parse_scenario_field(const YamlField& root);
// {range_m, azimuth_rad, elevation_rad}: each positive (an sd), or within +-100 km / +-0.5 rad
// (a bias). Shared by scenario files and the registrar's configuration.
SiteBias parse_site_bias(const YamlField& field, bool positive);

// The registrar configuration a scenario implies: its filter section, plus an epoch grid
// centred on the sampling instants so that step k is epoch k.
RegistrarConfig registrar_config_for(const Scenario& scenario);

// Standard normal numbers with a generation fully defined here (not by the standard library),
// so that every build draws the same noise from the same seed.
class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed) : engine_(seed) {}
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The plots of one site in one Monte Carlo run, step by step.
class PlotGenerator {
 public:
  PlotGenerator(const Scenario& scenario, std::uint64_t seed, int run, int site_index);
  // The site's plots at step k (k = 1..steps), in target order. Call with k increasing.
  std::vector<Plot> step(int k);

 private:
  const Scenario& scenario_;
  int site_index_;
  SiteFrame frame_;
  NoiseSource noise_;
  std::uint64_t sequence_ = 0;
};

std::uint64_t run_seed(std::uint64_t seed, int run, int site_index);

}  // namespace radreg::core
