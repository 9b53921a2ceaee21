#include "radreg/sim/statistics.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace radreg::sim {

double nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& covariance) {
  return error.dot(covariance.llt().solve(error));
}

std::pair<double, double> nees_band(int dim, int runs) {
  const double nu = static_cast<double>(dim) * runs;
  const auto quantile = [nu](double z) {
    const double a = 2.0 / (9.0 * nu);
    return nu * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
  };
  constexpr double kZ975 = 1.959963984540054;  // standard normal 97.5 % quantile
  return {quantile(-kZ975) / runs, quantile(kZ975) / runs};
}

}  // namespace radreg::sim
