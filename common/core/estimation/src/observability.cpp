#include "radreg/core/observability.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace radreg::core {

std::vector<SiteObservability> site_observability(const Estimate& fused, const Prior& prior) {
  const int sites = static_cast<int>(fused.bias.size()) / kBiasPerSite;
  std::vector<SiteObservability> out(static_cast<std::size_t>(sites));
  for (int s = 0; s < sites; ++s) {
    const int r = kBiasPerSite * s;
    const Eigen::Matrix3d marginal = fused.covariance.block<3, 3>(r, r);
    const Eigen::Vector3d prior_sd = prior.variance.segment<3>(r).cwiseSqrt();
    const Eigen::Matrix3d data_information =
        marginal.inverse() -
        Eigen::Matrix3d(prior.variance.segment<3>(r).cwiseInverse().asDiagonal());
    const Eigen::Matrix3d normalised =
        prior_sd.asDiagonal() * data_information * prior_sd.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(
        0.5 * (normalised + normalised.transpose()));
    // Eigenvalues in increasing order.
    out[static_cast<std::size_t>(s)].information_ratio = std::max(0.0, eigen.eigenvalues()[0]);
    out[static_cast<std::size_t>(s)].weakest_direction = eigen.eigenvectors().col(0);
  }
  return out;
}

}  // namespace radreg::core
