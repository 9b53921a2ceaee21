#include "radreg/core/target_filter.hpp"

#include <stdexcept>
#include <vector>

#include "checkpoint_fields.hpp"

namespace radreg::core {

TargetFilter::TargetFilter(EstimatorKind kind, const Prior& prior) : kind_(kind) {
  if (kind_ == EstimatorKind::paper) {
    bias_ = prior.mean;
    covariance_ = prior.covariance();
  }
}

void TargetFilter::add_fusion_terms(Information& total) const {
  if (excluded_) return;
  if (kind_ == EstimatorKind::relinearized) {
    information_.add_to(total);
    return;
  }
  // Eq. 10-11: P_i^-1 and P_i^-1 beta_i, on the rows the sites' models estimate (the fixed
  // ones have no variance, and no information to give).
  std::vector<int> fixed;
  for (int r = 0; r < static_cast<int>(covariance_.rows()); ++r) {
    if (covariance_(r, r) == 0.0) fixed.push_back(r);
  }
  Eigen::MatrixXd covariance = covariance_;
  isolate_fixed(covariance, fixed, 1.0);
  Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  if (llt.info() != Eigen::Success) throw std::runtime_error("target covariance lost definiteness");
  Eigen::MatrixXd inverse =
      llt.solve(Eigen::MatrixXd::Identity(covariance_.rows(), covariance_.cols()));
  isolate_fixed(inverse, fixed, 0.0);
  total.matrix += inverse;
  total.vector += inverse * bias_;
}

Estimate TargetFilter::estimate(const Prior& prior) const {
  if (kind_ == EstimatorKind::paper) return {bias_, covariance_};
  Information total = prior.information();
  information_.add_to(total);
  return solve_information(total, prior.fixed);
}

void TargetFilter::resize(const Prior& prior) {
  const int n = static_cast<int>(prior.mean.size());
  // relinearized: the slots of the sites it touches stay what they are.
  if (kind_ == EstimatorKind::relinearized) return;
  const int old = static_cast<int>(bias_.size());
  if (n == old) return;
  bias_.conservativeResize(n);
  bias_.tail(n - old) = prior.mean.tail(n - old);
  covariance_.conservativeResize(n, n);
  covariance_.rightCols(n - old).setZero();
  covariance_.bottomRows(n - old).setZero();
  covariance_.bottomRightCorner(n - old, n - old) = prior.variance.tail(n - old).asDiagonal();
}

void TargetFilter::save(CheckpointWriter& w) const {
  w.u64(static_cast<std::uint64_t>(kind_));
  w.boolean(excluded_);
  w.i64(co_observations_applied_);
  if (kind_ == EstimatorKind::relinearized) {
    save_site_information(information_, w);
  } else {
    w.matrix(bias_);
    w.matrix(covariance_);
  }
}

void TargetFilter::load(CheckpointReader& r, int dim) {
  if (r.u64("the filter's estimator") != static_cast<std::uint64_t>(kind_))
    r.fail("a target filter of another estimator");
  excluded_ = r.boolean("the filter's exclusion");
  const std::int64_t applied = r.i64("the filter's co-observation count");
  if (applied < 0 || applied > 1'000'000'000) r.fail("a negative or absurd co-observation count");
  co_observations_applied_ = static_cast<int>(applied);
  if (kind_ == EstimatorKind::relinearized) {
    load_site_information(r, "the filter's information", information_, dim);
  } else {
    read_matrix_of(r, "the filter's bias", bias_, dim, 1);
    read_matrix_of(r, "the filter's covariance", covariance_, dim, dim);
  }
}

}  // namespace radreg::core
