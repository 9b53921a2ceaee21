#include "radreg/core/target_filter.hpp"

#include <stdexcept>

namespace radreg::core {

TargetFilter::TargetFilter(EstimatorKind kind, const Prior& prior) : kind_(kind) {
  if (kind_ == EstimatorKind::relinearized) {
    information_ = Information(static_cast<int>(prior.mean.size()));
  } else {
    bias_ = prior.mean;
    covariance_ = prior.covariance();
  }
}

void TargetFilter::add_fusion_terms(Information& total) const {
  if (excluded_) return;
  if (kind_ == EstimatorKind::relinearized) {
    total += information_;
    return;
  }
  // Eq. 10-11: P_i^-1 and P_i^-1 beta_i.
  Eigen::LLT<Eigen::MatrixXd> llt(covariance_);
  if (llt.info() != Eigen::Success) throw std::runtime_error("target covariance lost definiteness");
  const Eigen::MatrixXd inverse =
      llt.solve(Eigen::MatrixXd::Identity(covariance_.rows(), covariance_.cols()));
  total.matrix += inverse;
  total.vector += inverse * bias_;
}

Estimate TargetFilter::estimate(const Prior& prior) const {
  if (kind_ == EstimatorKind::paper) return {bias_, covariance_};
  Information total = prior.information();
  total += information_;
  return solve_information(total);
}

void TargetFilter::resize(const Prior& prior) {
  const int n = static_cast<int>(prior.mean.size());
  if (kind_ == EstimatorKind::relinearized) {
    information_.resize(n);
    return;
  }
  const int old = static_cast<int>(bias_.size());
  if (n == old) return;
  bias_.conservativeResize(n);
  bias_.tail(n - old) = prior.mean.tail(n - old);
  covariance_.conservativeResize(n, n);
  covariance_.rightCols(n - old).setZero();
  covariance_.bottomRows(n - old).setZero();
  covariance_.bottomRightCorner(n - old, n - old) = prior.variance.tail(n - old).asDiagonal();
}

}  // namespace radreg::core
