#pragma once
// WGS-84 geodetic -> ECEF (paper eq. 1-2), the ENU -> ECEF rotation T (eq. 4-5) and
// polar <-> ENU (eq. 3) with its Jacobian (the H_i of eq. 7).

#include <Eigen/Core>

namespace radreg::core {

struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double height_m = 0.0;
};

// Eq. 1-2 on the WGS-84 ellipsoid.
Eigen::Vector3d geodetic_to_ecef(const Geodetic& g);
Geodetic ecef_to_geodetic(const Eigen::Vector3d& ecef);

// Eq. 5: columns are the east, north and up unit vectors of the site in ECEF.
Eigen::Matrix3d enu_to_ecef_rotation(const Geodetic& g);

// A site's local tangent frame: ECEF = origin + T * ENU (eq. 4).
class SiteFrame {
 public:
  explicit SiteFrame(const Geodetic& origin);
  const Eigen::Vector3d& origin_ecef() const { return origin_ecef_; }
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  const Geodetic& origin() const { return origin_; }
  Eigen::Vector3d enu_to_ecef(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d ecef_to_enu(const Eigen::Vector3d& ecef) const;

 private:
  Geodetic origin_;
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d rotation_;
};

// Polar measurement (range_m, azimuth_rad, elevation_rad) -> ENU metres (eq. 3).
Eigen::Vector3d polar_to_enu(const Eigen::Vector3d& polar);
// Inverse of eq. 3; azimuth in [0, 2*pi).
Eigen::Vector3d enu_to_polar(const Eigen::Vector3d& enu);
// The paper's H_i (eq. 7): minus the Jacobian of eq. 3 with respect to (r, theta, eta), so that
// polar_to_enu(m - b) ~= polar_to_enu(m) + H(m) * b.
Eigen::Matrix3d polar_bias_jacobian(const Eigen::Vector3d& polar);

// Both at once, sharing the trigonometry (the hot path of every pair update).
void polar_to_enu_with_jacobian(const Eigen::Vector3d& polar, Eigen::Vector3d& enu,
                                Eigen::Matrix3d& jacobian);

// Wraps an angle to [0, 2*pi).
double wrap_two_pi(double angle_rad);

}  // namespace radreg::core
