#pragma once
// The simulated network of radreg-bench capacity: N rotating radars on a grid 100 km apart,
// each with its own scan period (4-12 s) and phase, and M aircraft flying straight, each seen
// by its 2-4 nearest radars. A radar's plot of an aircraft is stamped when its beam passes it
// (the scan's start plus azimuth / 2 pi of the period), so the plots of one aircraft from
// different radars are never simultaneous. measured = true + bias + noise. Fixed seed.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "radreg/core/geodesy.hpp"
#include "radreg/core/types.hpp"

namespace radreg::bench {

class CapacityNetwork {
 public:
  // Stamps count from start_ns (wall clock).
  CapacityNetwork(int sites, int targets, std::int64_t start_ns, std::uint64_t seed = 7);

  const std::vector<core::SiteDescriptor>& descriptors() const { return descriptors_; }
  const std::vector<core::SiteBias>& true_biases() const { return biases_; }
  // How many targets are seen by k sites, k = 0..4.
  std::vector<int> sites_per_target() const;
  // Appends to out[s] the plots of site s stamped up to `until_ns` not given before, in stamp
  // order, numbered from 1 per site.
  void plots_until(std::int64_t until_ns, std::vector<std::vector<core::Plot>>& out);
  double plots_per_s() const;

 private:
  struct Radar {
    core::SiteFrame frame;
    double period_s;
    double phase_s;
    std::vector<int> targets;
    std::int64_t next_scan = 0;       // index of the next scan to generate
    std::vector<core::Plot> pending;  // generated, stamped after what was given
    std::uint64_t sequence = 0;
  };
  struct Aircraft {
    core::SiteFrame start;     // its position at start, as a tangent frame
    Eigen::Vector3d velocity;  // in that frame, m/s
    Eigen::Vector3d ecef_at(double t_s) const { return start.enu_to_ecef(velocity * t_s); }
  };
  void generate_scan(std::size_t site);

  std::int64_t start_ns_;
  std::vector<core::SiteDescriptor> descriptors_;
  std::vector<core::SiteBias> biases_;
  std::vector<Radar> radars_;
  std::vector<Aircraft> aircraft_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace radreg::bench
