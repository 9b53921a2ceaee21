#pragma once
// What the engine knows of one registered site: its frame, its noise and its slot in beta.

#include <Eigen/Core>

#include "radreg/core/geodesy.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

// A radar plot's point (docs/design.md §4.7). as_printed: eq. 3 at the measured polar
// coordinates. debiased: that point minus the second-order mean of eq. 3's residual. The engine
// linearises at the measured point, so what an unbiased reference's point (ADS-B) is compared
// with along the measured direction comes out ρ(σ_az² cos² η + σ_el²)/2 short; no bias
// parameter absorbs that, and against ADS-B it reads as a range bias.
enum class PolarConversion : std::uint8_t { as_printed, debiased };

struct SiteModel {
  SiteModel(const SiteDescriptor& d, int slot,
            PolarConversion conversion = PolarConversion::as_printed);

  SiteDescriptor descriptor;
  SiteFrame frame;
  // sigma_r^2, sigma_theta^2, sigma_eta^2: the Sigma_i of eq. 8. A 2d radar's third measured
  // coordinate is the target's height from its altitude report: the variance of its
  // quantisation, resolution^2 / 12.
  Eigen::Vector3d noise_variance;
  int slot = 0;  // beta rows [kBiasPerSite*slot, kBiasPerSite*(slot+1))
  // 2d: 1 / sigma_baro^2, the prior information of a target's altimeter offset; 0 otherwise.
  double altimeter_prior_information = 0.0;
  // A radar plot's (east, north, up) from eq. 3 times these: ones as printed. Debiased, x +
  // x''[Sigma] / 2 with x'' eq. 3's second derivatives: a 3d radar's 1 - (s_az^2 + s_el^2) / 2 on
  // east and north and 1 - s_el^2 / 2 on up; a 2d radar's 1 - s_az^2 / 2 on east and north (its
  // height is reported, not converted; the range's second derivative at a fixed height is
  // 10^-4 m at 100 km).
  Eigen::Vector3d conversion_gain = Eigen::Vector3d::Ones();
  bool converts_as_printed = true;

  SiteKind kind() const { return descriptor.kind; }
  bool estimates(int parameter) const { return descriptor.bias_model.estimates(parameter); }
  bool polar_only() const { return descriptor.bias_model.polar_only(); }
};

}  // namespace radreg::core
