#include "radreg/core/information.hpp"

#include <stdexcept>

namespace radreg::core {

void Information::resize(int dim) {
  const int old = this->dim();
  if (dim == old) return;
  matrix.conservativeResize(dim, dim);
  vector.conservativeResize(dim);
  if (dim > old) {
    matrix.rightCols(dim - old).setZero();
    matrix.bottomRows(dim - old).setZero();
    vector.tail(dim - old).setZero();
  }
}

Information& Information::operator+=(const Information& other) {
  matrix += other.matrix;
  vector += other.vector;
  return *this;
}

Information Prior::information() const {
  Information info(static_cast<int>(mean.size()));
  info.matrix.diagonal() = variance.cwiseInverse();
  info.vector = mean.cwiseQuotient(variance);
  return info;
}

Prior make_prior(const SiteBias& mean, const SiteBias& sd, int sites) {
  Prior p;
  p.mean.resize(kBiasPerSite * sites);
  p.variance.resize(kBiasPerSite * sites);
  for (int i = 0; i < sites; ++i) {
    p.mean.segment<3>(3 * i) << mean.range_m, mean.azimuth_rad, mean.elevation_rad;
    p.variance.segment<3>(3 * i) << sd.range_m * sd.range_m, sd.azimuth_rad * sd.azimuth_rad,
        sd.elevation_rad * sd.elevation_rad;
  }
  return p;
}

Estimate solve_information(const Information& total) {
  Eigen::LLT<Eigen::MatrixXd> llt(total.matrix);
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error("information matrix is not positive definite");
  }
  Estimate e;
  e.bias = llt.solve(total.vector);
  e.covariance = llt.solve(Eigen::MatrixXd::Identity(total.dim(), total.dim()));
  return e;
}

}  // namespace radreg::core
