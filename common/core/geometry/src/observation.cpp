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

void fill_site_design(const SiteModel& site, const Eigen::Matrix3d& a_polar, double range_m,
                      const Eigen::Vector3d& velocity_ecef, SiteDesign& a) {
  a.leftCols<kPolarParameters>() = a_polar;
  a.col(kRangeGainParameter) = a_polar.col(kRangeParameter) * range_m;
  a.col(kTimeParameter) = velocity_ecef;
  for (int p = 0; p < kBiasPerSite; ++p) {
    if (!site.estimates(p)) a.col(p).setZero();
  }
}

SiteTerms adsb_terms(const SiteMeasurement& m) {
  const Geodetic reported{m.polar[0], m.polar[1], m.polar[2]};
  SiteTerms t;
  // An ADS-B report's time is the aircraft's own (GNSS): no time bias, but a lead to the
  // co-observation's time.
  t.position_ecef = geodetic_to_ecef(reported) + m.velocity_ecef * m.lead_s;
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
  const Eigen::Vector3d offset = polar_offset(m.lin_bias, m.polar[0]);
  const double range = m.polar[0] - offset[0];
  const double azimuth = m.polar[1] - offset[1];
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
  t.position_ecef = site.frame.origin_ecef() + rot * enu + motion_of(m);
  const Eigen::Matrix3d a_polar = rot * (h * chain);
  t.noise_cov.noalias() = a_polar * site.noise_variance.asDiagonal() * a_polar.transpose();
  // The height's error is the aircraft's altimeter offset (a nuisance of the target) and the
  // report's quantisation (in noise_cov): it is no bias of the site, and its bias model holds no
  // elevation (site_kind.hpp), which zeroes that column.
  t.nuisance = a_polar.col(2);
  fill_site_design(site, a_polar, range, m.velocity_ecef, t.a);
  return t;
}

}  // namespace detail
}  // namespace radreg::core
