#pragma once
// The Cramér-Rao bound of a scenario (docs/design.md §5): Fisher information
// J_k = P0^-1 + sum G^T R^-1 G over all co-observations up to step k, with G and R evaluated at
// the true target positions. The bound on each bias component is sqrt(diag(J_k^-1)).

#include <Eigen/Core>

#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

// Row k-1 holds the bound after step k (k = 1..steps); 3 columns per site.
Eigen::MatrixXd crlb_sd(const Scenario& scenario);

}  // namespace radreg::sim
