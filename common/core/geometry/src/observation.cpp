#include "radreg/core/observation.hpp"

namespace radreg::core {

Eigen::Vector3d measurement_of(const SiteModel& site, const Eigen::Vector3d& position_ecef) {
  if (site.kind() == SiteKind::adsb) {
    const Geodetic g = ecef_to_geodetic(position_ecef);
    return {g.lat_rad, g.lon_rad, g.height_m};
  }
  return enu_to_polar(site.frame.ecef_to_enu(position_ecef));
}

namespace detail {

SiteTerms adsb_terms(const SiteMeasurement& m) {
  const Geodetic reported{m.polar[0], m.polar[1], m.polar[2]};
  SiteTerms t;
  t.position_ecef = geodetic_to_ecef(reported);
  t.a.setZero();
  const double horizontal =
      m.horizontal_sd_m > 0.0 ? m.horizontal_sd_m : m.site->descriptor.sigma_horizontal_m;
  const double vertical = m.site->descriptor.sigma_vertical_m;
  // The report's axes are its own east, north and up, not the ground station's.
  const Eigen::Matrix3d rot = enu_to_ecef_rotation(reported);
  const Eigen::Vector3d variance(horizontal * horizontal, horizontal * horizontal,
                                 vertical * vertical);
  t.noise_cov.noalias() = rot * variance.asDiagonal() * rot.transpose();
  return t;
}

}  // namespace detail
}  // namespace radreg::core
