#include "radreg/core/observation.hpp"

#include "radreg/core/elevation_of_height.hpp"

namespace radreg::core {

Eigen::Vector3d measurement_of(const SiteModel& site, const Eigen::Vector3d& position_ecef) {
  if (site.kind() == SiteKind::adsb) {
    const Geodetic g = ecef_to_geodetic(position_ecef);
    return {g.lat_rad, g.lon_rad, g.height_m};
  }
  Eigen::Vector3d polar = enu_to_polar(site.frame.ecef_to_enu(position_ecef));
  if (site.kind() == SiteKind::radar_2d) polar[2] = ecef_to_geodetic(position_ecef).height_m;
  return polar;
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

SiteTerms radar_2d_terms(const SiteMeasurement& m) {
  const SiteModel& site = *m.site;
  const double range = m.polar[0] - m.lin_bias[0];
  const double azimuth = m.polar[1] - m.lin_bias[1];
  const double height = m.polar[2];
  // The plot's check (registrar) made sure its height is in reach at its measured range, below
  // kMax2dElevationRad: a linearisation bias cannot take it out of reach unless it is a good
  // part of the range, and then the measured range's elevation serves.
  auto reached = elevation_of_height(site.frame, range, azimuth, height);
  if (!reached) reached = elevation_of_height(site.frame, m.polar[0], m.polar[1], height);
  const double elevation = reached.value_or(0.0);
  Eigen::Vector3d enu;
  Eigen::Matrix3d h;  // -d enu / d (range, azimuth, elevation), eq. 7
  convert_plot(site, Eigen::Vector3d(range, azimuth, elevation), enu, h);
  const ElevationSensitivity e = elevation_sensitivity(site.frame, range, azimuth, elevation);
  // The elevation is the one at which the point has the reported height: d (range, azimuth,
  // elevation) / d (range, azimuth, height).
  Eigen::Matrix3d chain = Eigen::Matrix3d::Identity();
  chain.row(2) << e.per_range, e.per_azimuth, e.per_height;
  const Eigen::Matrix3d& rot = site.frame.rotation();
  SiteTerms t;
  t.position_ecef = site.frame.origin_ecef() + rot * enu;
  t.a.noalias() = rot * (h * chain);
  t.noise_cov.noalias() = t.a * site.noise_variance.asDiagonal() * t.a.transpose();
  // The height's error is the aircraft's altimeter offset (a nuisance of the target) and the
  // report's quantisation (in noise_cov): it is no bias of the site.
  t.nuisance = t.a.col(2);
  t.a.col(2).setZero();
  for (int p = 0; p < 2; ++p) {
    if (!site.estimates(p)) t.a.col(p).setZero();
  }
  return t;
}

}  // namespace detail
}  // namespace radreg::core
