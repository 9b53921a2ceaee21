#include "radreg/core/geodesy.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <cmath>
#include <utility>

#include "radreg/core/types.hpp"

namespace radreg::core {
namespace {
constexpr double kRadToDeg = 180.0 / kPi;
}

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g) {
  Eigen::Vector3d x;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg,
                                             g.height_m, x.x(), x.y(), x.z());
  return x;
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& ecef) {
  double lat = 0, lon = 0, h = 0;
  GeographicLib::Geocentric::WGS84().Reverse(ecef.x(), ecef.y(), ecef.z(), lat, lon, h);
  return {lat * kDegToRad, lon * kDegToRad, h};
}

Eigen::Matrix3d enu_to_ecef_rotation(const Geodetic& g) {
  const double sl = std::sin(g.lat_rad), cl = std::cos(g.lat_rad);
  const double so = std::sin(g.lon_rad), co = std::cos(g.lon_rad);
  Eigen::Matrix3d t;
  t << -so, -sl * co, cl * co,  //
      co, -sl * so, cl * so,    //
      0.0, cl, sl;
  return t;
}

SiteFrame::SiteFrame(const Geodetic& origin)
    : origin_(origin),
      origin_ecef_(geodetic_to_ecef(origin)),
      rotation_(enu_to_ecef_rotation(origin)) {}

Eigen::Vector3d SiteFrame::enu_to_ecef(const Eigen::Vector3d& enu) const {
  return origin_ecef_ + rotation_ * enu;
}

Eigen::Vector3d SiteFrame::ecef_to_enu(const Eigen::Vector3d& ecef) const {
  return rotation_.transpose() * (ecef - origin_ecef_);
}

Eigen::Vector3d polar_to_enu(const Eigen::Vector3d& polar) {
  const double r = polar[0];
  const double st = std::sin(polar[1]), ct = std::cos(polar[1]);
  const double se = std::sin(polar[2]), ce = std::cos(polar[2]);
  return {r * st * ce, r * ct * ce, r * se};
}

Eigen::Vector3d enu_to_polar(const Eigen::Vector3d& enu) {
  const double horizontal = std::hypot(enu.x(), enu.y());
  return {enu.norm(), wrap_two_pi(std::atan2(enu.x(), enu.y())), std::atan2(enu.z(), horizontal)};
}

void polar_to_enu_with_jacobian(const Eigen::Vector3d& polar, Eigen::Vector3d& enu,
                                Eigen::Matrix3d& h) {
  const double r = polar[0];
  double st = 0, ct = 0, se = 0, ce = 0;
  ::sincos(polar[1], &st, &ct);
  ::sincos(polar[2], &se, &ce);
  enu << r * st * ce, r * ct * ce, r * se;
  // Eq. 7's H_i, written out as printed.
  h << -st * ce, -r * ct * ce, r * st * se,  //
      -ct * ce, r * st * ce, r * ct * se,    //
      -se, 0.0, -r * ce;
}

Eigen::Matrix3d polar_bias_jacobian(const Eigen::Vector3d& polar) {
  Eigen::Vector3d enu;
  Eigen::Matrix3d h;
  polar_to_enu_with_jacobian(polar, enu, h);
  return h;
}

double wrap_two_pi(double angle_rad) {
  double a = std::fmod(angle_rad, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a;
}

}  // namespace radreg::core
