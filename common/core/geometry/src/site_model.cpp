#include "radreg/core/site_model.hpp"

namespace radreg::core {

SiteModel::SiteModel(const SiteDescriptor& d, int slot_index, PolarConversion conversion)
    : descriptor(d),
      frame(Geodetic{d.lat_deg * kDegToRad, d.lon_deg * kDegToRad, d.height_m}),
      noise_variance(d.sigma_range_m * d.sigma_range_m, d.sigma_azimuth_rad * d.sigma_azimuth_rad,
                     d.sigma_elevation_rad * d.sigma_elevation_rad),
      slot(slot_index) {
  if (d.kind == SiteKind::radar_2d) {
    noise_variance[2] = d.altitude_resolution_m * d.altitude_resolution_m / 12.0;
    altimeter_prior_information = 1.0 / (d.sigma_baro_m * d.sigma_baro_m);
  }
  if (conversion == PolarConversion::debiased && d.kind != SiteKind::adsb) {
    const double azimuth = noise_variance[1];
    const double elevation = d.kind == SiteKind::radar_3d ? noise_variance[2] : 0.0;
    const double horizontal = 1.0 - 0.5 * (azimuth + elevation);
    conversion_gain << horizontal, horizontal, 1.0 - 0.5 * elevation;
    converts_as_printed = false;
  }
}

}  // namespace radreg::core
