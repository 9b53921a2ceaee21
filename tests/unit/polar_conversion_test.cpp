#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <random>

#include "radreg/core/observation.hpp"
#include "radreg/core/site_kind.hpp"
#include "radreg/core/site_model.hpp"

namespace radreg::core {
namespace {

SiteDescriptor noisy_radar(SiteKind kind) {
  SiteDescriptor d;
  d.site_id = std::string(1, 'R');  // not a literal: gcc 12 -O3 -Wrestrict false positive
  d.lat_deg = 50.0;
  d.lon_deg = 8.0;
  d.kind = kind;
  d.bias_model = default_bias_model(kind);
  d.sigma_range_m = 0.0;  // the range enters eq. 3 linearly: its noise only adds variance
  d.sigma_azimuth_rad = 0.01;
  d.sigma_elevation_rad = 0.012;
  return d;
}

// The mean over noisy plots of what a plot says along its measured direction, minus its noise:
// -h(m)^-1 (enu(m) - enu(p)) - (m - p), the second-order residual of docs/design.md §4.7.
Eigen::Vector3d mean_residual(const SiteModel& site, const Eigen::Vector3d& truth) {
  std::mt19937_64 rng(20261220);
  std::normal_distribution<double> azimuth(0.0, site.descriptor.sigma_azimuth_rad);
  std::normal_distribution<double> elevation(0.0, site.descriptor.sigma_elevation_rad);
  const Eigen::Vector3d true_enu = polar_to_enu(truth);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  constexpr int kPlots = 200'000;
  for (int i = 0; i < kPlots; ++i) {
    const Eigen::Vector3d noise(0.0, azimuth(rng), elevation(rng));
    Eigen::Vector3d enu;
    Eigen::Matrix3d h;
    detail::convert_plot(site, truth + noise, enu, h);
    sum += -h.inverse() * (enu - true_enu) - noise;
  }
  return sum / kPlots;
}

TEST(PolarConversion, AsPrintedAPlotComesOutShortAlongItsMeasuredDirection) {
  const SiteModel site(noisy_radar(SiteKind::radar_3d), 0, PolarConversion::as_printed);
  const Eigen::Vector3d truth(100e3, 0.7, 0.2);
  const Eigen::Vector3d r = mean_residual(site, truth);
  const double sa2 = site.noise_variance[1], se2 = site.noise_variance[2];
  const double ce = std::cos(truth[2]), se = std::sin(truth[2]);
  // The truth seen along the measured direction: rho (s_az^2 cos^2 el + s_el^2) / 2 = 12 m
  // nearer than the plot, and s_az^2 sin el cos el / 2 above it.
  EXPECT_NEAR(r[0], truth[0] * (sa2 * ce * ce + se2) / 2, 0.02 * std::abs(r[0]));
  EXPECT_NEAR(r[2], -sa2 * se * ce / 2, 0.05 * sa2 * se * ce / 2);
  EXPECT_NEAR(r[1], 0.0, 1e-6);
}

TEST(PolarConversion, DebiasedTheResidualHasMeanZeroToSecondOrder) {
  const Eigen::Vector3d truth(100e3, 0.7, 0.2);
  const Eigen::Vector3d printed = mean_residual(
      SiteModel(noisy_radar(SiteKind::radar_3d), 0, PolarConversion::as_printed), truth);
  const Eigen::Vector3d debiased = mean_residual(
      SiteModel(noisy_radar(SiteKind::radar_3d), 0, PolarConversion::debiased), truth);
  // Left: the fourth-order terms, (0.01 rad)^2 of the second-order one.
  EXPECT_LT(std::abs(debiased[0]), 0.01 * std::abs(printed[0]));
  EXPECT_LT(std::abs(debiased[2]), 0.05 * std::abs(printed[2]));
}

TEST(PolarConversion, A2dRadarIsCorrectedForItsAzimuthAloneAndAdsbNotAtAll) {
  const SiteModel radar_2d(noisy_radar(SiteKind::radar_2d), 0, PolarConversion::debiased);
  const double g = 1.0 - radar_2d.noise_variance[1] / 2;
  EXPECT_EQ(radar_2d.conversion_gain, Eigen::Vector3d(g, g, 1.0));
  const SiteModel radar_3d(noisy_radar(SiteKind::radar_3d), 0, PolarConversion::debiased);
  const double h = 1.0 - (radar_3d.noise_variance[1] + radar_3d.noise_variance[2]) / 2;
  EXPECT_EQ(radar_3d.conversion_gain, Eigen::Vector3d(h, h, 1.0 - radar_3d.noise_variance[2] / 2));
  SiteDescriptor station = noisy_radar(SiteKind::adsb);
  const SiteModel adsb(station, 0, PolarConversion::debiased);
  EXPECT_TRUE(adsb.converts_as_printed);
  EXPECT_EQ(adsb.conversion_gain, Eigen::Vector3d::Ones());
}

}  // namespace
}  // namespace radreg::core
