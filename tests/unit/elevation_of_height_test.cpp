// A 2D radar's derived elevation (elevation_of_height.hpp): back from a known point, its
// sensitivities against finite differences, and the heights no elevation reaches.

#include "radreg/core/elevation_of_height.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace radreg::core {
namespace {

constexpr double kDeg = M_PI / 180.0;

double height_of(const SiteFrame& f, double r, double a, double e) {
  return ecef_to_geodetic(f.enu_to_ecef(polar_to_enu({r, a, e}))).height_m;
}

TEST(ElevationOfHeight, GivesBackTheElevationOfAKnownPoint) {
  for (const Geodetic site :
       {Geodetic{48.0 * kDeg, 11.0 * kDeg, 520.0}, Geodetic{-33.9 * kDeg, 151.2 * kDeg, 40.0},
        Geodetic{69.0 * kDeg, -20.0 * kDeg, 1500.0}}) {
    const SiteFrame frame(site);
    for (double range : {2'000.0, 30'000.0, 150'000.0, 400'000.0}) {
      for (double azimuth : {0.0, 1.0, 3.5, 6.0}) {
        for (double elevation : {-0.01, 0.0, 0.02, 0.1, 0.5}) {
          const double h = height_of(frame, range, azimuth, elevation);
          const auto e = elevation_of_height(frame, range, azimuth, h);
          ASSERT_TRUE(e.has_value()) << range << " " << azimuth << " " << elevation;
          EXPECT_NEAR(*e, elevation, 1e-9) << range << " " << azimuth << " " << elevation;
        }
      }
    }
  }
}

TEST(ElevationOfHeight, ItsSensitivitiesAreTheFiniteDifferences) {
  const SiteFrame frame(Geodetic{48.0 * kDeg, 11.0 * kDeg, 520.0});
  for (double range : {20'000.0, 200'000.0}) {
    const double azimuth = 0.7, elevation = 0.05;
    const double h = height_of(frame, range, azimuth, elevation);
    const ElevationSensitivity s = elevation_sensitivity(frame, range, azimuth, elevation);
    const double dh = 1.0, dr = 1.0;
    const double per_height = (*elevation_of_height(frame, range, azimuth, h + dh) -
                               *elevation_of_height(frame, range, azimuth, h - dh)) /
                              (2 * dh);
    const double per_range = (*elevation_of_height(frame, range + dr, azimuth, h) -
                              *elevation_of_height(frame, range - dr, azimuth, h)) /
                             (2 * dr);
    EXPECT_NEAR(s.per_height, per_height, 1e-6 * std::abs(per_height)) << range;
    EXPECT_NEAR(s.per_range, per_range, 1e-6 * std::abs(per_range) + 1e-15) << range;
    // Roughly 1/range per metre of height at a low elevation.
    EXPECT_NEAR(s.per_height * range, 1.0, 0.05) << range;
  }
}

TEST(ElevationOfHeight, AHeightNoElevationReachesIsRefused) {
  const SiteFrame frame(Geodetic{48.0 * kDeg, 11.0 * kDeg, 500.0});
  EXPECT_FALSE(elevation_of_height(frame, 1'000.0, 0.0, 10'000.0).has_value());  // too close
  EXPECT_FALSE(elevation_of_height(frame, 0.0, 0.0, 500.0).has_value());
  EXPECT_FALSE(elevation_of_height(frame, 1'000.0, 0.0, -5'000.0).has_value());  // too far below
}

}  // namespace
}  // namespace radreg::core
