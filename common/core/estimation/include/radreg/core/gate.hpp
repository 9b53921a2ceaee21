#pragma once
// The chi-square gate on co-observations (docs/design.md §4): a co-observation whose
// normalised innovation at the current fused estimate is beyond the gate's quantile is not
// applied (a corrupted plot, a mis-associated target id), and is counted as gated. Before the
// estimate is informative no innovation can tell an outlier from the prior's uncertainty, so
// what is applied then is provisional: once the gate acts, each is tested again by its
// residual and taken back if it fails.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "radreg/core/change_evidence.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/observation.hpp"

namespace radreg::core {

struct GateSettings {
  bool enabled = true;
  double probability = 0.999;  // of a good co-observation passing
  // The gate acts once every site of the co-observation has this many co-observations applied,
  // so that a wrong prior cannot gate the truth away before the data have spoken.
  int after_co_observations = 30;
  // A target whose last `consistency_window` gated innovations sum beyond the chi-square
  // quantile of `consistency_probability` (for their summed dimension) carries a wrong
  // identity or a wrong association: it is excluded from the fusion for good and reported.
  // Each co-observation may pass the gate and the sum still tell. 0: no such test.
  int consistency_window = 40;
  double consistency_probability = 1.0 - 1e-6;
};

// The innovation nu = d - G b of a co-observation against the estimate (b, P) it was
// linearised at, and its covariance S = R + G P G^T (+ n n^T sigma_baro^2 with a target's
// altimeter offset: the gate judges against its prior, not the target's own estimate of it).
// offset_prior false: S without the altimeter offset's term (offset_terms below).
template <int K>
void innovation_of(const CoObservation<K>& obs, const Eigen::VectorXd& b, const Eigen::MatrixXd& p,
                   Eigen::Matrix<double, CoObservation<K>::kRows, 1>& innovation,
                   Eigen::Matrix<double, CoObservation<K>::kRows, CoObservation<K>::kRows>& s,
                   bool offset_prior = true) {
  const int k = obs.site_count();
  innovation = obs.pseudo_measurement;
  s = obs.noise_cov;
  if constexpr (K == 2) {
    for (int a = 0; a < k; ++a) {
      const auto ga = obs.design.template middleCols<kBiasPerSite>(kBiasPerSite * a);
      innovation.noalias() -= ga * b.segment<kBiasPerSite>(kBiasPerSite * obs.slots[a]);
      for (int c = 0; c < k; ++c) {
        s.noalias() += ga *
                       p.block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * obs.slots[a],
                                                           kBiasPerSite * obs.slots[c]) *
                       obs.design.template middleCols<kBiasPerSite>(kBiasPerSite * c).transpose();
      }
    }
  } else {
    // G P G^T as two dense products over the involved sites: block by block it would cost
    // k^2 products of the full row height.
    Eigen::MatrixXd p_sites(kBiasPerSite * k, kBiasPerSite * k);
    for (int a = 0; a < k; ++a) {
      innovation.noalias() -= obs.design.middleCols(kBiasPerSite * a, kBiasPerSite) *
                              b.segment<kBiasPerSite>(kBiasPerSite * obs.slots[a]);
      for (int c = 0; c < k; ++c)
        p_sites.block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * a, kBiasPerSite * c) =
            p.block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * obs.slots[a],
                                                kBiasPerSite * obs.slots[c]);
    }
    const Eigen::MatrixXd gp = obs.design * p_sites;
    s.noalias() += gp * obs.design.transpose();
  }
  if (offset_prior && obs.nuisance_prior_information > 0.0)
    s.noalias() += obs.nuisance * obs.nuisance.transpose() / obs.nuisance_prior_information;
}

// A co-observation's innovation against S' = S without the target's altimeter offset: q =
// nu^T S'^-1 nu, u = n^T S'^-1 nu, w = n^T S'^-1 n, with the offset's prior information. Its
// normalised innovation is q - u^2 / (prior + w) (Sherman-Morrison); a window of one target's
// innovations shares that offset, so their sum is a chi-square only with it eliminated jointly
// (consistency_statistic).
struct OffsetTerms {
  double q = 0.0, u = 0.0, w = 0.0;
  double prior_information = 0.0;  // 0: no offset
  double nis() const { return q - u * u / (prior_information + w); }
};

template <int K>
OffsetTerms offset_terms(const CoObservation<K>& obs, const Eigen::VectorXd& b,
                         const Eigen::MatrixXd& p) {
  constexpr int kRows = CoObservation<K>::kRows;
  Eigen::Matrix<double, kRows, 1> innovation;
  Eigen::Matrix<double, kRows, kRows> s;
  innovation_of(obs, b, p, innovation, s, false);
  const Eigen::LDLT<Eigen::Matrix<double, kRows, kRows>> ldlt(s);
  const Eigen::Matrix<double, kRows, 1> s_nu = ldlt.solve(innovation);
  const Eigen::Matrix<double, kRows, 1> s_n = ldlt.solve(obs.nuisance);
  return {innovation.dot(s_nu), obs.nuisance.dot(s_nu), obs.nuisance.dot(s_n),
          obs.nuisance_prior_information};
}

// nu^T S^-1 nu: chi-square with d's dimension when the estimate and the co-observation are
// right.
template <int K>
double normalized_innovation(const CoObservation<K>& obs, const Eigen::VectorXd& b,
                             const Eigen::MatrixXd& p) {
  constexpr int kRows = CoObservation<K>::kRows;
  Eigen::Matrix<double, kRows, 1> innovation;
  Eigen::Matrix<double, kRows, kRows> s;
  innovation_of(obs, b, p, innovation, s);
  if constexpr (K == 2) {
    return innovation.dot(s.inverse() * innovation);
  } else {
    return innovation.dot(s.ldlt().solve(innovation));
  }
}

// The inverse of the covariance P on the given sites' rows and columns: what
// whitened_normalized_innovation needs, the same for every co-observation on those sites. A
// parameter its site's model fixes has a zero row and column in P and none in a co-observation's
// design: it gets 1 on the diagonal, which leaves the lemma on the other rows exact. Empty when
// that block is not numerically positive definite.
template <class Slots>
Eigen::MatrixXd site_precision(const Slots& slots, const Eigen::MatrixXd& p) {
  const int k = static_cast<int>(slots.size());
  const int n = kBiasPerSite * k;
  Eigen::MatrixXd sub(n, n);
  for (int a = 0; a < k; ++a)
    for (int c = 0; c < k; ++c)
      sub.block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * a, kBiasPerSite * c) =
          p.block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * slots[static_cast<std::size_t>(a)],
                                              kBiasPerSite * slots[static_cast<std::size_t>(c)]);
  std::vector<int> fixed;
  for (int r = 0; r < n; ++r) {
    if (sub(r, r) == 0.0) fixed.push_back(r);
  }
  isolate_fixed(sub, fixed, 1.0);
  const Eigen::LLT<Eigen::MatrixXd> llt(sub);
  if (llt.info() != Eigen::Success) return {};  // not positive definite: use the direct form
  return llt.solve(Eigen::MatrixXd::Identity(n, n));
}

// The OffsetTerms of a whitened co-observation with an altimeter offset, by the same lemma:
// q = nu^T nu - v^T M^-1 v, u = n^T nu - c^T M^-1 v, w = n^T n - c^T M^-1 c, with M = P^-1 + Y,
// v = G^T nu and c = G^T n (the term's nuisance cross).
inline OffsetTerms whitened_offset_terms(const GroupObservation& obs, const InformationTerm& term,
                                         const Eigen::VectorXd& innovation,
                                         const Eigen::MatrixXd& precision) {
  const Eigen::LLT<Eigen::MatrixXd> llt(precision + term.matrix);
  const Eigen::VectorXd v = obs.design.transpose() * innovation;
  const Eigen::VectorXd m_v = llt.solve(v);
  const Eigen::VectorXd m_c = llt.solve(term.nuisance.cross);
  return {innovation.squaredNorm() - v.dot(m_v),
          obs.nuisance.dot(innovation) - term.nuisance.cross.dot(m_v),
          term.nuisance.information - term.nuisance.cross.dot(m_c),
          term.nuisance.prior_information};
}

// A whitened co-observation's innovation nu = d - G b.
inline Eigen::VectorXd whitened_innovation(const GroupObservation& obs, const Eigen::VectorXd& b) {
  Eigen::VectorXd innovation = obs.pseudo_measurement;
  for (int a = 0; a < obs.site_count(); ++a)
    innovation.noalias() -= obs.design.middleCols(kBiasPerSite * a, kBiasPerSite) *
                            b.segment<kBiasPerSite>(kBiasPerSite * obs.slots[a]);
  return innovation;
}

// normalized_innovation for a whitened co-observation (R = I) whose compact information
// Y = G^T G is at hand: by the matrix inversion lemma
//   nu^T (I + G P G^T)^-1 nu = nu^T nu - u^T (P^-1 + Y)^-1 u,   u = G^T nu,
// with P^-1 = site_precision of its sites. O((5k)^3) once instead of three dense products
// of the row height.
inline double whitened_normalized_innovation(const GroupObservation& obs,
                                             const InformationTerm& term, const Eigen::VectorXd& b,
                                             const Eigen::MatrixXd& precision) {
  const Eigen::VectorXd innovation = whitened_innovation(obs, b);
  if (term.nuisance.empty()) {
    const Eigen::VectorXd u = obs.design.transpose() * innovation;
    const Eigen::LLT<Eigen::MatrixXd> llt(precision + term.matrix);
    return innovation.squaredNorm() - u.dot(llt.solve(u));
  }
  return whitened_offset_terms(obs, term, innovation, precision).nis();
}

// A co-observation formed, refused or not, as evidence of a step in its sites' biases
// (change_evidence.hpp): G^T S^-1 G into every pair of its sites' blocks, G^T S^-1 d into
// theirs, with S its noise (and its target's altimeter offset, which the evidence does not
// eliminate across the target's co-observations).
template <int K>
void add_change_evidence(const CoObservation<K>& obs, ChangeEvidence& evidence) {
  Eigen::MatrixXd s_g;
  Eigen::VectorXd s_d;
  if (obs.noise_is_identity && obs.nuisance_prior_information <= 0.0) {
    s_g = obs.design;
    s_d = obs.pseudo_measurement;
  } else {
    Eigen::MatrixXd s = obs.noise_is_identity
                            ? Eigen::MatrixXd::Identity(obs.design.rows(), obs.design.rows())
                            : Eigen::MatrixXd(obs.noise_cov);
    if (obs.nuisance_prior_information > 0.0)
      s.noalias() += obs.nuisance * obs.nuisance.transpose() / obs.nuisance_prior_information;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(s);
    s_g = ldlt.solve(Eigen::MatrixXd(obs.design));
    s_d = ldlt.solve(Eigen::VectorXd(obs.pseudo_measurement));
  }
  for (int a = 0; a < obs.site_count(); ++a) {
    const auto ga = obs.design.middleCols(kBiasPerSite * a, kBiasPerSite);
    const int row = kBiasPerSite * obs.slots[a];
    evidence.vector.segment<kBiasPerSite>(row).noalias() += ga.transpose() * s_d;
    for (int c = 0; c < obs.site_count(); ++c) {
      evidence.fisher.block<kBiasPerSite, kBiasPerSite>(row, kBiasPerSite * obs.slots[c])
          .noalias() += ga.transpose() * s_g.middleCols(kBiasPerSite * c, kBiasPerSite);
    }
  }
}

}  // namespace radreg::core
