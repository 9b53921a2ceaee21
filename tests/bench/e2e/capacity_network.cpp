#include "capacity_network.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radreg::bench {
namespace {

constexpr double kSpacing_m = 100e3;
constexpr double kSigmaRange_m = 50.0;
constexpr double kSigmaAngle_rad = 1e-3;

}  // namespace

CapacityNetwork::CapacityNetwork(int sites, int targets, std::int64_t start_ns, std::uint64_t seed)
    : start_ns_(start_ns), rng_(seed) {
  const core::SiteFrame centre(core::Geodetic{50.0 * core::kDegToRad, 10.0 * core::kDegToRad, 0});
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(sites))));
  const int rows = (sites + columns - 1) / columns;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> where;  // sites in the centre's tangent plane
  for (int s = 0; s < sites; ++s) {
    const Eigen::Vector3d enu((s % columns - (columns - 1) / 2.0) * kSpacing_m,
                              (s / columns - (rows - 1) / 2.0) * kSpacing_m, 0.0);
    core::Geodetic g = core::ecef_to_geodetic(centre.enu_to_ecef(enu));
    g.height_m = 300.0;
    where.push_back(enu);
    core::SiteDescriptor d;
    d.site_id = fmt::format("R{:02d}", s);
    d.lat_deg = g.lat_rad / core::kDegToRad;
    d.lon_deg = g.lon_rad / core::kDegToRad;
    d.height_m = g.height_m;
    d.sigma_range_m = kSigmaRange_m;
    d.sigma_azimuth_rad = kSigmaAngle_rad;
    d.sigma_elevation_rad = kSigmaAngle_rad;
    const double period = std::round((4.0 + 8.0 * unit(rng_)) * 10.0) / 10.0;
    d.scan_period_s = period;
    descriptors_.push_back(d);
    biases_.push_back(
        {400.0 * (unit(rng_) - 0.5), 0.006 * (unit(rng_) - 0.5), 0.006 * (unit(rng_) - 0.5)});
    radars_.push_back(Radar{core::SiteFrame(g), period, period * unit(rng_), {}, 0, {}, 0});
  }
  std::uniform_int_distribution<int> seen_by(2, 4);
  for (int t = 0; t < targets; ++t) {
    // Anywhere over the grid, at cruise.
    const Eigen::Vector3d enu((unit(rng_) - 0.5) * columns * kSpacing_m,
                              (unit(rng_) - 0.5) * rows * kSpacing_m, 0.0);
    core::Geodetic g = core::ecef_to_geodetic(centre.enu_to_ecef(enu));
    g.height_m = 9000.0 + 3000.0 * unit(rng_);
    const double heading = 2.0 * std::numbers::pi * unit(rng_);
    const double speed = 200.0 + 60.0 * unit(rng_);
    aircraft_.push_back(
        Aircraft{core::SiteFrame(g),
                 Eigen::Vector3d(speed * std::sin(heading), speed * std::cos(heading), 0.0)});
    // Its 2-4 nearest radars see it.
    std::vector<int> order(static_cast<std::size_t>(sites));
    for (int s = 0; s < sites; ++s) order[static_cast<std::size_t>(s)] = s;
    const auto distance = [&](int s) { return (where[static_cast<std::size_t>(s)] - enu).norm(); };
    const int k = std::min(seen_by(rng_), sites);
    std::partial_sort(order.begin(), order.begin() + k, order.end(),
                      [&](int a, int b) { return distance(a) < distance(b); });
    for (int i = 0; i < k; ++i)
      radars_[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])].targets.push_back(t);
  }
}

std::vector<int> CapacityNetwork::sites_per_target() const {
  std::vector<int> seen(aircraft_.size(), 0);
  for (const Radar& r : radars_) {
    for (int t : r.targets) ++seen[static_cast<std::size_t>(t)];
  }
  std::vector<int> histogram(5, 0);
  for (int n : seen) ++histogram[static_cast<std::size_t>(std::min(n, 4))];
  return histogram;
}

double CapacityNetwork::plots_per_s() const {
  double rate = 0;
  for (const Radar& r : radars_) rate += static_cast<double>(r.targets.size()) / r.period_s;
  return rate;
}

void CapacityNetwork::generate_scan(std::size_t site) {
  Radar& r = radars_[site];
  const core::SiteBias& b = biases_[site];
  const double scan_start = r.phase_s + static_cast<double>(r.next_scan) * r.period_s;
  ++r.next_scan;
  std::vector<core::Plot> scan;
  for (int t : r.targets) {
    const Aircraft& a = aircraft_[static_cast<std::size_t>(t)];
    // The beam passes the aircraft's azimuth at the scan's start (it moves little in a scan).
    const Eigen::Vector3d at_start = core::enu_to_polar(r.frame.ecef_to_enu(a.ecef_at(scan_start)));
    const double when = scan_start + at_start[1] / (2.0 * std::numbers::pi) * r.period_s;
    const Eigen::Vector3d truth = core::enu_to_polar(r.frame.ecef_to_enu(a.ecef_at(when)));
    core::Plot p;
    p.site_id = descriptors_[site].site_id;
    p.target_id = static_cast<core::TargetId>(t + 1);
    p.stamp_ns = start_ns_ + std::llround(when * 1e9);
    p.range_m = truth[0] + b.range_m + kSigmaRange_m * normal_(rng_);
    p.azimuth_rad = std::fmod(
        truth[1] + b.azimuth_rad + kSigmaAngle_rad * normal_(rng_) + 2.0 * std::numbers::pi,
        2.0 * std::numbers::pi);
    p.elevation_rad = truth[2] + b.elevation_rad + kSigmaAngle_rad * normal_(rng_);
    p.incarnation = 1;
    scan.push_back(p);
  }
  std::sort(scan.begin(), scan.end(),
            [](const core::Plot& x, const core::Plot& y) { return x.stamp_ns < y.stamp_ns; });
  r.pending.insert(r.pending.end(), scan.begin(), scan.end());
}

void CapacityNetwork::plots_until(std::int64_t until_ns,
                                  std::vector<std::vector<core::Plot>>& out) {
  out.resize(radars_.size());
  for (std::size_t s = 0; s < radars_.size(); ++s) {
    Radar& r = radars_[s];
    // A scan is generated when it begins; its plots are given as their stamps come.
    while (start_ns_ +
               std::llround((r.phase_s + static_cast<double>(r.next_scan) * r.period_s) * 1e9) <=
           until_ns)
      generate_scan(s);
    std::size_t given = 0;
    while (given < r.pending.size() && r.pending[given].stamp_ns <= until_ns) {
      core::Plot& p = r.pending[given++];
      p.sequence = ++r.sequence;
      out[s].push_back(p);
    }
    r.pending.erase(r.pending.begin(), r.pending.begin() + static_cast<std::ptrdiff_t>(given));
  }
}

}  // namespace radreg::bench
