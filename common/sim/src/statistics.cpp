#include "radreg/sim/statistics.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <vector>

#include "radreg/core/chi_square.hpp"

namespace radreg::sim {

double nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& covariance) {
  // A parameter fixed by its site's bias model has variance 0: it counts only if it is wrong.
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < error.size(); ++i) {
    if (covariance(i, i) > 0.0) {
      kept.push_back(i);
    } else if (error[i] != 0.0) {
      return std::numeric_limits<double>::infinity();
    }
  }
  if (kept.size() == static_cast<std::size_t>(error.size()))
    return error.dot(covariance.llt().solve(error));
  const auto m = static_cast<Eigen::Index>(kept.size());
  Eigen::VectorXd e(m);
  Eigen::MatrixXd p(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    e[i] = error[kept[static_cast<std::size_t>(i)]];
    for (Eigen::Index j = 0; j < m; ++j)
      p(i, j) = covariance(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(j)]);
  }
  return e.dot(p.llt().solve(e));
}

std::pair<double, double> nees_band(int dim, int runs) {
  const double nu = static_cast<double>(dim) * runs;
  return {core::chi_square_quantile(nu, 0.025) / runs, core::chi_square_quantile(nu, 0.975) / runs};
}

}  // namespace radreg::sim
