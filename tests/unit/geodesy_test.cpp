#include "radreg/core/geodesy.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

#include "radreg/core/types.hpp"

namespace radreg::core {
namespace {

struct Place {
  double lat_deg, lon_deg, height_m;
};
// Arctic (as the paper's sites), equator, southern hemisphere, near a pole, the antimeridian,
// high up.
const Place kPlaces[] = {{69.5, -131.0, 120.0}, {0.0, 0.0, 0.0},        {-33.9, 151.2, 40.0},
                         {89.9, 10.0, 1000.0},  {-60.0, -179.9, -20.0}, {45.0, 90.0, 8000.0}};

TEST(Geodesy, EnuToEcefMatchesGeographicLibLocalCartesianWithinOneMillimetre) {
  const Eigen::Vector3d offsets[] = {
      {10000, -15000, 3500}, {-250000, 400000, -30000}, {0, 0, 0}, {1, 2, 3}, {500000, 0, 12000}};
  for (const Place& p : kPlaces) {
    const SiteFrame frame(Geodetic{p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, p.height_m});
    const GeographicLib::LocalCartesian reference(p.lat_deg, p.lon_deg, p.height_m);
    for (const Eigen::Vector3d& enu : offsets) {
      double lat = 0, lon = 0, h = 0;
      reference.Reverse(enu.x(), enu.y(), enu.z(), lat, lon, h);
      const Eigen::Vector3d expected =
          geodetic_to_ecef(Geodetic{lat * kDegToRad, lon * kDegToRad, h});
      EXPECT_LT((frame.enu_to_ecef(enu) - expected).norm(), 1e-3)
          << "site " << p.lat_deg << "," << p.lon_deg;
      double x = 0, y = 0, z = 0;
      reference.Forward(lat, lon, h, x, y, z);
      EXPECT_LT((frame.ecef_to_enu(expected) - Eigen::Vector3d(x, y, z)).norm(), 1e-3);
    }
  }
}

TEST(Geodesy, Equation1And2AgreeWithGeographicLib) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2 - f);
  for (const Place& p : kPlaces) {
    const double lat = p.lat_deg * kDegToRad, lon = p.lon_deg * kDegToRad;
    const double c = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));  // eq. 2
    const Eigen::Vector3d eq1((c + p.height_m) * std::cos(lat) * std::cos(lon),
                              (c + p.height_m) * std::cos(lat) * std::sin(lon),
                              (c * (1 - e2) + p.height_m) * std::sin(lat));
    EXPECT_LT((geodetic_to_ecef(Geodetic{lat, lon, p.height_m}) - eq1).norm(), 1e-6);
  }
}

TEST(Geodesy, GeodeticEcefRoundTrip) {
  for (const Place& p : kPlaces) {
    const Geodetic g{p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, p.height_m};
    const Geodetic back = ecef_to_geodetic(geodetic_to_ecef(g));
    EXPECT_NEAR(back.lat_rad, g.lat_rad, 1e-12);
    EXPECT_NEAR(std::remainder(back.lon_rad - g.lon_rad, 2 * kPi), 0.0, 1e-12);
    EXPECT_NEAR(back.height_m, g.height_m, 1e-6);
  }
}

TEST(Geodesy, RotationIsOrthonormalWithUpAlongTheNormal) {
  for (const Place& p : kPlaces) {
    const Geodetic g{p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, p.height_m};
    const Eigen::Matrix3d t = enu_to_ecef_rotation(g);
    EXPECT_LT((t.transpose() * t - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(t.determinant(), 1.0, 1e-14);
    // Up is the ellipsoid normal: a point 1 km above lies 1 km along the third column.
    const Eigen::Vector3d up =
        geodetic_to_ecef({g.lat_rad, g.lon_rad, g.height_m + 1000.0}) - geodetic_to_ecef(g);
    EXPECT_LT((up - 1000.0 * t.col(2)).norm(), 1e-6);
  }
}

TEST(Geodesy, PolarEnuRoundTripAndConventions) {
  // Azimuth clockwise from north: due east is pi/2.
  const Eigen::Vector3d east = polar_to_enu({1000.0, kPi / 2, 0.0});
  EXPECT_NEAR(east.x(), 1000.0, 1e-9);
  EXPECT_NEAR(east.y(), 0.0, 1e-9);
  for (double az : {0.0, 0.3, 1.7, 3.2, 4.9, 6.2}) {
    for (double el : {-1.2, -0.1, 0.0, 0.4, 1.4}) {
      const Eigen::Vector3d polar(123456.0, az, el);
      const Eigen::Vector3d back = enu_to_polar(polar_to_enu(polar));
      EXPECT_NEAR(back[0], polar[0], 1e-8);
      EXPECT_NEAR(back[1], polar[1], 1e-12);
      EXPECT_NEAR(back[2], polar[2], 1e-12);
    }
  }
}

TEST(Geodesy, WrapTwoPi) {
  EXPECT_NEAR(wrap_two_pi(-0.1), 2 * kPi - 0.1, 1e-15);
  EXPECT_NEAR(wrap_two_pi(2 * kPi + 0.25), 0.25, 1e-15);
  EXPECT_GE(wrap_two_pi(-1e-18), 0.0);
  EXPECT_LT(wrap_two_pi(-1e-18), 2 * kPi + 1e-15);
}

}  // namespace
}  // namespace radreg::core
