// The most sites the engine is built for, of every kind at once (docs/design.md §4.6, §4.8): 64
// sites on an 8 x 8 grid 110 km apart, of which 4 are ADS-B stations, 16 are 2d Mode S radars
// estimating range, azimuth and time, 8 are 3d radars with a range gain and the rest 3d radars
// with the paper's model. 49 aircraft at 10 km, each plotted by every radar it is above the
// horizon of and within 250 km of, and reported by every station within 400 km. From
// noise-free biased plots the estimate reaches the truth in every estimated parameter of every
// site, the fixed ones stay 0, and every radar is registered (its sd far below its prior's).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "radreg/core/atmosphere.hpp"
#include "radreg/core/observation.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/core/site_kind.hpp"
#include "radreg/core/site_model.hpp"

namespace radreg::core {
namespace {

constexpr int kMixedGrid = 8;
constexpr int kMixedSites = kMixedGrid * kMixedGrid;
constexpr int kMixedAircraft = 49;
constexpr int kMixedScans = 40;
constexpr double kMixedScanS = 4.0;

SiteKind mixed_kind_of(int i) {
  if (i == 9 || i == 14 || i == 49 || i == 54) return SiteKind::adsb;
  return i % 4 == 1 ? SiteKind::radar_2d : SiteKind::radar_3d;
}

BiasModel mixed_model_of(int i) {
  const SiteKind kind = mixed_kind_of(i);
  BiasModel m = default_bias_model(kind);
  if (kind == SiteKind::radar_3d && i % 8 == 3)
    m.estimated = static_cast<std::uint8_t>(m.estimated | (1u << kRangeGainParameter));
  return m;
}

// Every site's true bias, 0 where its model fixes it.
BiasVector mixed_truth_of(int i) {
  const BiasModel m = mixed_model_of(i);
  const BiasVector all{200.0 * std::sin(i), 0.004 * std::cos(3.0 * i), 0.003 * std::sin(5.0 * i),
                       2e-4 * std::cos(7.0 * i), 0.3 * std::sin(11.0 * i)};
  BiasVector b = BiasVector::Zero();
  for (int c = 0; c < kBiasPerSite; ++c) {
    if (m.estimates(c)) b[c] = all[c];
  }
  return b;
}

// Aircraft t at time t_s: flying east at 250 m/s from a point of a 7 x 7 grid inside the sites'.
Eigen::Vector3d mixed_aircraft_at(int t, double t_s) {
  const double lat = 45.5 + (t / 7);
  const double lon = 5.7 + 1.4 * (t % 7);
  const Eigen::Vector3d start = geodetic_to_ecef({lat * kDegToRad, lon * kDegToRad, 10000});
  const Eigen::Vector3d east(-std::sin(lon * kDegToRad), std::cos(lon * kDegToRad), 0.0);
  return start + east * (250.0 * t_s);
}

TEST(MixedNetwork, SixtyFourSitesOfEveryKindAreRegisteredAndEstimated) {
  std::vector<SiteDescriptor> sites;
  std::vector<std::unique_ptr<SiteModel>> models;
  for (int i = 0; i < kMixedSites; ++i) {
    SiteDescriptor d;
    d.site_id = fmt::format("S{:02d}", i);
    d.kind = mixed_kind_of(i);
    d.bias_model = mixed_model_of(i);
    d.lat_deg = 45.0 + (i / kMixedGrid);
    d.lon_deg = 5.0 + 1.4 * (i % kMixedGrid);
    d.height_m = 100.0 + 10 * (i % 5);
    d.sigma_range_m = 100;
    d.sigma_azimuth_rad = 0.002;
    d.sigma_elevation_rad = 0.002;
    d.sigma_horizontal_m = 40;
    d.sigma_vertical_m = 20;
    d.scan_period_s = kMixedScanS;
    sites.push_back(d);
    models.push_back(std::make_unique<SiteModel>(d, i));
  }
  std::vector<Plot> plots;
  std::array<std::uint64_t, kMixedSites> seq{};
  std::array<int, 3> of_kind{};
  for (int k = 1; k <= kMixedScans; ++k) {
    for (int t = 0; t < kMixedAircraft; ++t) {
      for (int s = 0; s < kMixedSites; ++s) {
        const SiteDescriptor& d = sites[static_cast<std::size_t>(s)];
        const BiasVector b = mixed_truth_of(s);
        const double t_s = kMixedScanS * k;  // every site looks at scan k at this instant...
        const Eigen::Vector3d where = mixed_aircraft_at(t, t_s);
        const Eigen::Vector3d polar =
            enu_to_polar(models[static_cast<std::size_t>(s)]->frame.ecef_to_enu(where));
        Plot p;
        p.site_id = d.site_id;
        p.target_id = static_cast<TargetId>(t + 1);
        // ...and a radar stamps it time_s late (docs/design.md §4.8).
        p.stamp_ns = std::llround((t_s + b[kTimeParameter]) * 1e9);
        if (d.kind == SiteKind::adsb) {
          if (polar[0] > 400e3) continue;
          const Geodetic g = ecef_to_geodetic(where);
          p.lat_deg = g.lat_rad / kDegToRad;
          p.lon_deg = g.lon_rad / kDegToRad;
          p.height_m = g.height_m;
        } else {
          if (polar[0] > 250e3 || polar[2] < 0.0) continue;
          p.range_m = (1.0 + b[kRangeGainParameter]) * polar[0] + b[kRangeParameter];
          p.azimuth_rad = wrap_two_pi(polar[1] + b[kAzimuthParameter]);
          if (d.kind == SiteKind::radar_2d) {
            p.pressure_altitude_m =
                pressure_altitude_of_height(ecef_to_geodetic(where).height_m, d.atmosphere);
          } else {
            p.elevation_rad = polar[2] + b[kElevationParameter];
          }
        }
        p.sequence = ++seq[static_cast<std::size_t>(s)];
        ++of_kind[static_cast<std::size_t>(d.kind)];
        plots.push_back(p);
      }
    }
  }
  std::stable_sort(plots.begin(), plots.end(),
                   [](const Plot& a, const Plot& b) { return a.stamp_ns < b.stamp_ns; });
  for (int n : of_kind) ASSERT_GT(n, 1000);
  RegistrarConfig cfg;
  cfg.epoch_ns = 4'000'000'000;
  cfg.epoch_offset_ns = -2'000'000'000;
  cfg.prior_sd = {500.0, 0.01, 0.01, 0.01, 10.0};
  cfg.per_target_estimates = false;  // 320 x 320 per target and epoch: not what is tested
  cfg.debias_conversion = false;     // a noise-free plot's point is eq. 3 as printed
  cfg.alignment.manoeuvre_accel_mps2 = 0.0;
  Registrar reg(cfg, nullptr);
  for (const SiteDescriptor& d : sites) ASSERT_EQ(reg.register_site(d), SiteRegistration::added);
  for (const Plot& p : plots) ASSERT_FALSE(reg.submit(p).has_value()) << p.site_id;
  reg.flush();
  ASSERT_TRUE(reg.latest().has_value());
  const Estimate& fused = reg.latest()->fused;
  ASSERT_EQ(fused.bias.size(), kBiasPerSite * kMixedSites);
  const std::array<double, kBiasPerSite> prior{500.0, 0.01, 0.01, 0.01, 10.0};
  for (int i = 0; i < kMixedSites; ++i) {
    const BiasVector b = mixed_truth_of(i);
    const BiasModel m = mixed_model_of(i);
    for (int c = 0; c < kBiasPerSite; ++c) {
      const int col = kBiasPerSite * i + c;
      const double sd = std::sqrt(fused.covariance(col, col));
      const std::string what =
          fmt::format("{} {}", sites[static_cast<std::size_t>(i)].site_id, bias_parameter_name(c));
      if (!m.estimates(c)) {
        EXPECT_EQ(fused.bias[col], 0.0) << what;
        EXPECT_EQ(sd, 0.0) << what;
        continue;
      }
      EXPECT_LT(sd, 0.1 * prior[static_cast<std::size_t>(c)]) << what << ": not registered";
      EXPECT_LT(std::abs(fused.bias[col] - b[c]), 0.02 * sd)
          << what << ": " << fused.bias[col] << " for " << b[c] << " (sd " << sd << ")";
    }
  }
  EXPECT_EQ(reg.counters().gated, 0u);
  EXPECT_EQ(reg.counters().rejected_total(), 0u);
}

}  // namespace
}  // namespace radreg::core
