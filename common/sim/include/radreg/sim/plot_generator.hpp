#pragma once
// The noisy plots of a scenario: measured = true + bias + noise (docs/design.md §3), drawn
// from a stream seeded by (seed, run, site) so that any process regenerates one site's plots of
// one run.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "radreg/core/geodesy.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

// Standard normal numbers from a generator and a transformation both fixed by this code (the
// standard library's distributions may differ between builds), so every build draws the same
// noise from the same seed.
class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed) : engine_(seed) {}
  double normal();
  double uniform();  // in [0, 1), 53 bits

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The plots of one site in one Monte Carlo run, step by step. Three streams, each seeded by
// (seed, run, site): the measurement noise, the site's events (jitter, missed detections,
// corrupted plots) and its bias random walk, so that switching one on leaves the others' draws
// as they were (a scenario without events gives the same plots as before they existed).
class PlotGenerator {
 public:
  PlotGenerator(const Scenario& scenario, std::uint64_t seed, int run, int site_index);
  // The site's plots of the scans whose nominal time falls in step k, ((k-1), k] * period
  // (k = 1..steps), in scan and target order. Call with k increasing.
  std::vector<core::Plot> step(int k);
  // The site's true bias at time t: the initial bias, the steps up to t and the random walk.
  SiteBias true_bias_at(double t_s) const;

 private:
  // An adsb site's report of a target at this position: its navigation error added.
  void adsb_report(const Eigen::Vector3d& position_ecef, core::Plot& p);
  // A 2d radar's altitude report of a target at this position: its altimeter's offset added,
  // in the site's atmosphere, quantised to the site's resolution.
  double altitude_report(const Eigen::Vector3d& position_ecef, TargetId target);

  const Scenario& scenario_;
  int site_index_;
  core::SiteFrame frame_;
  NoiseSource noise_;
  NoiseSource events_;
  std::vector<core::BiasVector> walk_;  // random walk at j * period, j = 0..steps (if drifting)
  std::uint64_t seed_ = 0;
  int run_ = 0;
  int next_scan_ = 1;
  std::uint64_t sequence_ = 0;
};

std::uint64_t run_seed(std::uint64_t seed, int run, int site_index);

// A target's altimeter offset in a run, in metres of height: N(0, sigma_baro_m^2), drawn from
// (seed, run, target) alone, so that every 2d site sees the same aircraft's altimeter.
double altimeter_offset_m(const Scenario& scenario, std::uint64_t seed, int run, TargetId target);

}  // namespace radreg::sim
