#pragma once
// One target's estimate of every site's bias, in one of the two estimators:
//  - paper: the Kalman filter of eq. 8-9 in covariance form, Z and H at the measured values;
//    its fusion terms are P_i^-1 and P_i^-1 beta_i, summed as eq. 10-11 print them (M priors).
//  - relinearized: the same filter in information form (no prior inside); the caller
//    linearises every co-observation at the current fused estimate and adds the prior once.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/estimator.hpp"
#include "radreg/core/group_information.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/observation.hpp"

namespace radreg::core {

class TargetFilter {
 public:
  TargetFilter(EstimatorKind kind, const Prior& prior);

  template <int K>
  void apply(const CoObservation<K>& obs);
  // A simultaneous group in position-eliminated form, or a compact term (relinearized only).
  void apply(const GroupInformation& group);
  void apply(const InformationTerm& term);
  // Takes back a co-observation applied before (relinearized only: its information is a sum).
  void revoke(const InformationTerm& term);

  // Adds this target's eq. 10-11 terms (information matrix and vector) to total; nothing once
  // excluded.
  void add_fusion_terms(Information& total) const;
  // The target failed its consistency test (a wrong identity): it no longer counts.
  void exclude() { excluded_ = true; }
  bool excluded() const { return excluded_; }
  // This target's own estimate (with the prior).
  Estimate estimate(const Prior& prior) const;
  // A site was registered: beta grows by kBiasPerSite with the prior on the new rows.
  void resize(const Prior& prior);
  // Co-observations applied (of 2 or more sites each).
  int co_observations_applied() const { return co_observations_applied_; }

  // Checkpoint: the filter's whole state; load throws CheckpointError when what it reads does
  // not fit a filter of this kind on `dim` bias rows.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r, int dim);

 private:
  template <int K>
  void kalman_update(const CoObservation<K>& obs);

  EstimatorKind kind_;
  bool excluded_ = false;
  int co_observations_applied_ = 0;
  // relinearized: on the sites this target touches
  SiteInformation information_;
  // paper
  Eigen::VectorXd bias_;
  Eigen::MatrixXd covariance_;
};

template <int K>
void TargetFilter::apply(const CoObservation<K>& obs) {
  ++co_observations_applied_;
  if (kind_ == EstimatorKind::relinearized) {
    add_co_observation(obs, information_);
  } else {
    kalman_update(obs);
  }
}

inline void TargetFilter::apply(const GroupInformation& group) {
  ++co_observations_applied_;
  information_.add(group.slots, group.matrix, group.vector);
}

inline void TargetFilter::apply(const InformationTerm& term) {
  ++co_observations_applied_;
  add_information_term(term, information_);
}

inline void TargetFilter::revoke(const InformationTerm& term) {
  if (kind_ != EstimatorKind::relinearized) return;
  --co_observations_applied_;
  add_information_term(term, information_, -1.0);
}

// Eq. 9 with the measurement of eq. 8: K = P H'^T (H' P H'^T + R)^-1, beta += K (Z' - H' beta),
// P -= K H' P. H' is nonzero on the involved sites' columns only, so work on those.
template <int K>
void TargetFilter::kalman_update(const CoObservation<K>& obs) {
  constexpr int kRows = CoObservation<K>::kRows;
  const int k = obs.site_count();
  const int n = static_cast<int>(bias_.size());
  const int rows = static_cast<int>(obs.pseudo_measurement.size());
  // P H'^T (n x rows) and H' beta.
  Eigen::MatrixXd pht = Eigen::MatrixXd::Zero(n, rows);
  Eigen::Matrix<double, kRows, 1> predicted = Eigen::Matrix<double, kRows, 1>::Zero(rows);
  for (int a = 0; a < k; ++a) {
    const int ra = kBiasPerSite * obs.slots[a];
    pht.noalias() += covariance_.middleCols<kBiasPerSite>(ra) *
                     obs.design.template middleCols<kBiasPerSite>(kBiasPerSite * a).transpose();
    predicted.noalias() += obs.design.template middleCols<kBiasPerSite>(kBiasPerSite * a) *
                           bias_.segment<kBiasPerSite>(ra);
  }
  Eigen::Matrix<double, kRows, kRows> innovation_cov = obs.noise_cov;
  for (int a = 0; a < k; ++a) {
    innovation_cov.noalias() += obs.design.template middleCols<kBiasPerSite>(kBiasPerSite * a) *
                                pht.middleRows<kBiasPerSite>(kBiasPerSite * obs.slots[a]);
  }
  const Eigen::MatrixXd gain =
      innovation_cov.ldlt().solve(pht.transpose()).transpose();  // P H'^T S^-1
  bias_.noalias() += gain * (obs.pseudo_measurement - predicted);
  covariance_.noalias() -= gain * pht.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
}

}  // namespace radreg::core
