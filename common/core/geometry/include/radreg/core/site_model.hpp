#pragma once
// What the engine knows of one registered site: its frame, its noise and its slot in beta.

#include <Eigen/Core>

#include "radreg/core/geodesy.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

struct SiteModel {
  SiteModel(const SiteDescriptor& d, int slot);

  SiteDescriptor descriptor;
  SiteFrame frame;
  // sigma_r^2, sigma_theta^2, sigma_eta^2: the Sigma_i of eq. 8. A 2d radar's third measured
  // coordinate is the target's height from its altitude report: the variance of its
  // quantisation, resolution^2 / 12.
  Eigen::Vector3d noise_variance;
  int slot = 0;  // beta rows [3*slot, 3*slot+3)
  // 2d: 1 / sigma_baro^2, the prior information of a target's altimeter offset; 0 otherwise.
  double altimeter_prior_information = 0.0;

  SiteKind kind() const { return descriptor.kind; }
  bool estimates(int parameter) const { return descriptor.bias_model.estimates(parameter); }
  bool estimates_all() const { return descriptor.bias_model.estimates_all(); }
};

}  // namespace radreg::core
