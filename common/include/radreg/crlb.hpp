#pragma once
// The Cramér-Rao bound of a scenario: Fisher information J_k = P0^-1 + sum G^T R^-1 G over all
// co-observations up to step k, with G and R evaluated at the true target positions
// (DESIGN §4). The bound on each bias component is sqrt(diag(J_k^-1)).

#include <Eigen/Core>

#include "radreg/scenario.hpp"

namespace radreg::core {

// Row k-1 holds the bound after step k (k = 1..steps); 3 columns per site.
Eigen::MatrixXd crlb_sd(const Scenario& scenario);

// NEES = e^T P^-1 e with e = estimate - truth.
double nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& covariance);

}  // namespace radreg::core
