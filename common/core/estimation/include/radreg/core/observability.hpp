#pragma once
// How well the data determine each site's bias (docs/design.md §4): the information the
// co-observations added about the site, beyond its prior, in the directions of the prior's
// sds. A site whose weakest direction the data barely inform is not observable yet (for
// example two sites and targets all on one line of sight), however small its sd looks.

#include <Eigen/Core>
#include <vector>

#include "radreg/core/information.hpp"

namespace radreg::core {

struct SiteObservability {
  // The smallest eigenvalue of D (P_ss^-1 - P0_s^-1) D with D = diag(prior sds): the data's
  // information about the site relative to the prior's, in its least informed direction
  // (0: the data say nothing there; 10: the data know it 10 times better than the prior).
  double information_ratio = 0.0;
  // That direction, a unit vector in beta's order (range_m, azimuth_rad, elevation_rad,
  // range_gain, time_s) scaled by the prior sds.
  BiasVector weakest_direction = BiasVector::Zero();
  // How many parameters the site's bias model estimates (its fixed ones are 0 in the
  // direction); 0: none (an ADS-B reference), nothing to observe, information_ratio 0.
  int estimated_parameters = kBiasPerSite;
};

// Per site, from the fused covariance (marginal blocks P_ss, on the parameters the site
// estimates) and the prior.
std::vector<SiteObservability> site_observability(const Estimate& fused, const Prior& prior);

}  // namespace radreg::core
