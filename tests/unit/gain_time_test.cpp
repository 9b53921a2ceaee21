// Range gain and time bias (docs/design.md §4.8): the exact range correction, the design's
// columns against numeric derivatives, and the track that gives the time bias its velocity.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <limits>
#include <string>

#include "radreg/core/observation.hpp"
#include "radreg/core/site_kind.hpp"
#include "radreg/core/track_history.hpp"

namespace radreg::core {
namespace {

SiteDescriptor radar() {
  SiteDescriptor d;
  d.site_id = std::string(1, 'R');
  d.lat_deg = 50.0;
  d.lon_deg = 8.6;
  d.height_m = 160;
  d.sigma_range_m = 40;
  d.sigma_azimuth_rad = 7e-4;
  d.sigma_elevation_rad = 1e-3;
  d.bias_model = bias_model_of({"range", "range_gain", "azimuth", "elevation", "time"});
  return d;
}

TEST(GainTime, TheRangeCorrectionInvertsTheGainExactly) {
  BiasVector b = BiasVector::Zero();
  b[kRangeParameter] = 150.0;
  b[kRangeGainParameter] = 2e-4;
  for (double rho : {5e3, 1.2e5, 4e5}) {
    const double reported = (1.0 + 2e-4) * rho + 150.0;
    EXPECT_NEAR(reported - polar_offset(b, reported)[0], rho, 1e-9 * rho);
  }
}

// The design's columns are d (position at the plot's stamp) / d bias: moving the linearisation
// point by a small step in one parameter moves the implied position by minus that column.
TEST(GainTime, TheGainAndTimeColumnsAreTheDerivativesOfThePosition) {
  const SiteModel site(radar(), 0);
  const Eigen::Vector3d target = geodetic_to_ecef({50.8 * kDegToRad, 9.4 * kDegToRad, 10'000.0});
  SiteMeasurement m{&site, measurement_of(site, target),        BiasVector::Zero(),
                    0.0,   Eigen::Vector3d(150.0, -180.0, 3.0), 0.0};
  // The design is first order in the gain: its range and gain columns leave out a factor
  // 1 / (1 + g), 1e-5 here, below the tolerance.
  m.lin_bias << 40.0, 1e-3, -5e-4, 1e-5, 0.2;
  const detail::SiteTerms t = detail::site_terms(m);
  const double steps[kBiasPerSite] = {1e-2, 1e-8, 1e-8, 1e-8, 1e-5};
  for (int p = 0; p < kBiasPerSite; ++p) {
    SiteMeasurement up = m, down = m;
    up.lin_bias[p] += steps[p];
    down.lin_bias[p] -= steps[p];
    // position(b) - A b is what the co-observation holds: its derivative in b is 0 to first
    // order when the column is right, i.e. d position / d b = A.
    const Eigen::Vector3d numeric =
        (detail::site_terms(up).position_ecef - detail::site_terms(down).position_ecef) /
        (2 * steps[p]);
    EXPECT_LT((numeric - t.a.col(p)).norm(), 1e-4 * std::max(1.0, t.a.col(p).norm()))
        << bias_parameter_name(p) << ": numeric " << numeric.transpose() << " design "
        << t.a.col(p).transpose();
  }
}

TEST(GainTime, AParameterTheModelFixesHasNoColumn) {
  SiteDescriptor d = radar();
  d.bias_model = BiasModel{};  // range, azimuth, elevation
  const SiteModel site(d, 0);
  const Eigen::Vector3d target = geodetic_to_ecef({50.8 * kDegToRad, 9.4 * kDegToRad, 9'000.0});
  const SiteMeasurement m{&site, measurement_of(site, target),        BiasVector::Zero(),
                          0.0,   Eigen::Vector3d(150.0, -180.0, 3.0), 0.0};
  const detail::SiteTerms t = detail::site_terms(m);
  EXPECT_EQ(t.a.col(kRangeGainParameter).norm(), 0.0);
  EXPECT_EQ(t.a.col(kTimeParameter).norm(), 0.0);
  EXPECT_GT(t.a.col(kRangeParameter).norm(), 0.0);
}

TEST(GainTime, TheTrackGivesTheVelocityOfItsOlderPointsOnly) {
  TrackHistory track;
  const Eigen::Vector3d v(200.0, -50.0, 1.0);
  const auto at = [&](double t_s) {
    return Eigen::Vector3d(Eigen::Vector3d(1e6, 2e6, 3e6) + v * t_s);
  };
  const auto ns = [](double t_s) { return static_cast<std::int64_t>(t_s * 1e9); };
  for (double t : {0.0, 1.0, 2.0, 3.0, 4.0}) track.add(0, ns(t), at(t));
  // Points at least 2.5 s apart: 0 and 3 were kept, 1, 2 and 4 not.
  ASSERT_EQ(track.count, 2);
  ASSERT_TRUE(track.velocity(ns(5.0)).has_value());
  EXPECT_LT((*track.velocity(ns(5.0)) - v).norm(), 1e-6);
  // A unit whose first plot is at 3 s may not use the point at 3 s: one point left, none.
  EXPECT_FALSE(track.velocity(ns(3.0)).has_value());
  // Another site's plot is not followed while this site's track is fresh...
  track.add(1, ns(6.0), at(6.0) + Eigen::Vector3d(500, 0, 0));
  EXPECT_EQ(track.slot, 0);
  EXPECT_EQ(track.count, 2);
  // ...and restarts it once that is stale.
  track.add(1, ns(100.0), at(100.0));
  EXPECT_EQ(track.slot, 1);
  EXPECT_EQ(track.count, 1);
}

TEST(GainTime, TheTrackKeepsAtMostItsPointsWithinItsSpan) {
  TrackHistory track;
  for (int i = 0; i < 40; ++i)
    track.add(0, static_cast<std::int64_t>(i) * 3'000'000'000, Eigen::Vector3d(i * 600.0, 0, 0));
  EXPECT_EQ(track.count, TrackHistory::kPoints);
  EXPECT_LE(
      track.points[static_cast<std::size_t>(track.count - 1)].stamp_ns - track.points[0].stamp_ns,
      TrackHistory::kMaxSpanNs);
  EXPECT_NEAR(track.velocity(std::numeric_limits<std::int64_t>::max())->x(), 200.0, 1e-9);
}

}  // namespace
}  // namespace radreg::core
