#include "radreg/sim/statistics.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "radreg/core/chi_square.hpp"

namespace radreg::sim {

double nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& covariance) {
  return error.dot(covariance.llt().solve(error));
}

std::pair<double, double> nees_band(int dim, int runs) {
  const double nu = static_cast<double>(dim) * runs;
  return {core::chi_square_quantile(nu, 0.025) / runs, core::chi_square_quantile(nu, 0.975) / runs};
}

}  // namespace radreg::sim
