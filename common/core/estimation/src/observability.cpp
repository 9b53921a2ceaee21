#include "radreg/core/observability.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>

namespace radreg::core {

std::vector<SiteObservability> site_observability(const Estimate& fused, const Prior& prior) {
  const int sites = static_cast<int>(fused.bias.size()) / kBiasPerSite;
  std::vector<SiteObservability> out(static_cast<std::size_t>(sites));
  for (int s = 0; s < sites; ++s) {
    const int r = kBiasPerSite * s;
    // The site's estimated parameters: those its bias model leaves free.
    std::vector<int> free;
    for (int k = 0; k < kBiasPerSite; ++k) {
      if (!std::binary_search(prior.fixed.begin(), prior.fixed.end(), r + k)) free.push_back(k);
    }
    SiteObservability& o = out[static_cast<std::size_t>(s)];
    o.estimated_parameters = static_cast<int>(free.size());
    if (free.empty()) continue;
    const auto m = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd marginal(m, m);
    Eigen::VectorXd prior_variance(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      prior_variance[i] = prior.variance[r + free[static_cast<std::size_t>(i)]];
      for (Eigen::Index j = 0; j < m; ++j)
        marginal(i, j) = fused.covariance(r + free[static_cast<std::size_t>(i)],
                                          r + free[static_cast<std::size_t>(j)]);
    }
    const Eigen::VectorXd prior_sd = prior_variance.cwiseSqrt();
    const Eigen::MatrixXd data_information =
        marginal.inverse() - Eigen::MatrixXd(prior_variance.cwiseInverse().asDiagonal());
    const Eigen::MatrixXd normalised =
        prior_sd.asDiagonal() * data_information * prior_sd.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
        0.5 * (normalised + normalised.transpose()));
    // Eigenvalues in increasing order.
    o.information_ratio = std::max(0.0, eigen.eigenvalues()[0]);
    for (Eigen::Index i = 0; i < m; ++i)
      o.weakest_direction[free[static_cast<std::size_t>(i)]] = eigen.eigenvectors()(i, 0);
  }
  return out;
}

}  // namespace radreg::core
