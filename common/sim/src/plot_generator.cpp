#include "radreg/sim/plot_generator.hpp"

#include <cmath>
#include <cstddef>
#include <optional>

#include "radreg/core/hash.hpp"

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

std::uint64_t run_seed(std::uint64_t seed, int run, int site_index) {
  using core::splitmix64;
  return splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(run)) ^
                    static_cast<std::uint64_t>(site_index));
}

namespace {
core::SiteFrame frame_of(const SiteDescriptor& d) {
  return core::SiteFrame(
      core::Geodetic{d.lat_deg * core::kDegToRad, d.lon_deg * core::kDegToRad, d.height_m});
}
}  // namespace

PlotGenerator::PlotGenerator(const Scenario& scenario, std::uint64_t seed, int run, int site_index)
    : scenario_(scenario),
      site_index_(site_index),
      frame_(frame_of(scenario.sites[static_cast<std::size_t>(site_index)].descriptor)),
      noise_(run_seed(seed, run, site_index)) {}

std::vector<core::Plot> PlotGenerator::step(int k) {
  const ScenarioSite& site = scenario_.sites[static_cast<std::size_t>(site_index_)];
  const SiteDescriptor& d = site.descriptor;
  std::vector<core::Plot> plots;
  for (const ScenarioTarget& target : scenario_.targets) {
    const auto position = scenario_.target_position(target, k);
    if (!position) continue;
    const Eigen::Vector3d truth = core::enu_to_polar(frame_.ecef_to_enu(*position));
    if (site.max_range_m && truth[0] > *site.max_range_m) continue;
    core::Plot p;
    p.site_id = d.site_id;
    p.target_id = target.id;
    p.stamp_ns = scenario_.stamp_of_step(k);
    p.sequence = ++sequence_;
    p.range_m = truth[0] + site.true_bias.range_m + d.sigma_range_m * noise_.normal();
    p.azimuth_rad = core::wrap_two_pi(truth[1] + site.true_bias.azimuth_rad +
                                      d.sigma_azimuth_rad * noise_.normal());
    p.elevation_rad =
        truth[2] + site.true_bias.elevation_rad + d.sigma_elevation_rad * noise_.normal();
    plots.push_back(p);
  }
  return plots;
}

}  // namespace radreg::sim
