#pragma once
// Information form of the per-target filter. With beta constant (eq. 9) and no process noise the
// Kalman filter is recursive weighted least squares: P^-1 = P0^-1 + sum G^T R^-1 G and
// P^-1 beta = P0^-1 beta0 + sum G^T R^-1 d. Storing only the sums (no prior) makes fusion a sum.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>
#include <vector>

#include "radreg/core/observation.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

struct Information {
  Eigen::MatrixXd matrix;  // sum G^T R^-1 G  (5N x 5N: kBiasPerSite per site)
  Eigen::VectorXd vector;  // sum G^T R^-1 d  (5N)

  explicit Information(int dim = 0)
      : matrix(Eigen::MatrixXd::Zero(dim, dim)), vector(Eigen::VectorXd::Zero(dim)) {}
  int dim() const { return static_cast<int>(vector.size()); }
  // Grows to dim, zero in the new rows and columns (a newly registered site).
  void resize(int dim);
  Information& operator+=(const Information& other);
};

// What a co-observation with a 2d radar adds on the target's altimeter offset a (its column n):
// the information of (beta, a) is [[G^T R^-1 G, cross], [cross^T, information]] and its vector
// [G^T R^-1 d; vector]. Empty `cross`: no such unknown.
struct NuisanceTerm {
  Eigen::VectorXd cross;           // G^T R^-1 n (5k)
  double information = 0.0;        // n^T R^-1 n
  double vector = 0.0;             // n^T R^-1 d
  double prior_information = 0.0;  // 1 / sigma_baro^2 (co-observation's nuisance prior)
  bool empty() const { return cross.size() == 0; }
};

// What one co-observation adds to a target's information, on the sites it touches: kept while
// it is provisional, so that it can be taken back exactly.
struct InformationTerm {
  std::vector<int> slots;  // beta slot of each involved site
  Eigen::MatrixXd matrix;  // G^T R^-1 G on those sites (5k x 5k)
  Eigen::VectorXd vector;  // G^T R^-1 d
  NuisanceTerm nuisance;
};

// One target's information, on the sites it touches only (slots ascending; matrix and vector
// on those, 5k x 5k and 3k). A target seen by k of the network's N sites holds (5k)^2 numbers,
// not (5N)^2, and adds only those to the fusion (eq. 10-11): with 64 sites and 10 000 targets
// the dense form held 3 GB and summed 368 M numbers every epoch. Each entry gets the same
// additions in the same order as in a dense sum, so the estimate is the same to the bit.
//
// A target seen by a 2d radar has one more unknown, its altimeter offset a (docs/design.md
// §4.6), held beside: its cross terms with the sites' rows, its own information and vector.
// What the target adds to the fusion is then its information on beta with a eliminated (the
// Schur complement, a's prior N(0, sigma_baro^2) included): exact, since a is this target's
// alone.
class SiteInformation {
 public:
  // Adds a compact information on the sites `slots` (5k x 5k, 3k), times `sign`.
  template <class Slots, class Matrix, class Vector>
  void add(const Slots& slots, const Matrix& compact, const Vector& compact_vector,
           double sign = 1.0) {
    const int k = static_cast<int>(slots.size());
    // Where each site's rows are, looked up once (co-observations involve a few sites).
    std::array<int, 16> at{};
    std::vector<int> more;
    int* row = at.data();
    if (k > static_cast<int>(at.size())) {
      more.resize(static_cast<std::size_t>(k));
      row = more.data();
    }
    for (int a = 0; a < k; ++a) insert(slots[static_cast<std::size_t>(a)]);
    for (int a = 0; a < k; ++a)
      row[a] = kBiasPerSite * index_of(slots[static_cast<std::size_t>(a)]);
    for (int a = 0; a < k; ++a) {
      vector_.template segment<kBiasPerSite>(row[a]) +=
          sign * compact_vector.template segment<kBiasPerSite>(kBiasPerSite * a);
      for (int b = 0; b < k; ++b) {
        matrix_.template block<kBiasPerSite, kBiasPerSite>(row[a], row[b]) +=
            sign *
            compact.template block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * a, kBiasPerSite * b);
      }
    }
  }
  // Adds a co-observation's terms on the altimeter offset (after add() of its sites' terms),
  // times `sign`.
  template <class Slots>
  void add_nuisance(const Slots& slots, const NuisanceTerm& term, double sign = 1.0) {
    if (term.empty()) return;
    if (nuisance_cross_.size() != vector_.size()) nuisance_cross_.setZero(vector_.size());
    const int k = static_cast<int>(slots.size());
    for (int a = 0; a < k; ++a) {
      nuisance_cross_.segment<kBiasPerSite>(kBiasPerSite *
                                            index_of(slots[static_cast<std::size_t>(a)])) +=
          sign * term.cross.segment<kBiasPerSite>(kBiasPerSite * a);
    }
    nuisance_information_ += sign * term.information;
    nuisance_vector_ += sign * term.vector;
    nuisance_prior_information_ =
        weaker_offset_prior(nuisance_prior_information_, term.prior_information);
  }
  // Adds it to a dense information over every site (whose slots it must hold), the altimeter
  // offset eliminated.
  void add_to(Information& total) const;
  const std::vector<int>& slots() const { return slots_; }
  const Eigen::MatrixXd& matrix() const { return matrix_; }
  const Eigen::VectorXd& vector() const { return vector_; }
  bool has_nuisance() const { return nuisance_prior_information_ > 0.0; }
  const Eigen::VectorXd& nuisance_cross() const { return nuisance_cross_; }
  double nuisance_information() const { return nuisance_information_; }
  double nuisance_vector() const { return nuisance_vector_; }
  double nuisance_prior_information() const { return nuisance_prior_information_; }
  // Replaces the content (a checkpoint); slots ascending, shapes 5k. Throws
  // std::invalid_argument otherwise.
  void assign(std::vector<int> slots, Eigen::MatrixXd matrix, Eigen::VectorXd vector);
  // The same with the altimeter offset's terms (cross of 5k; prior_information 0: none).
  void assign_nuisance(Eigen::VectorXd cross, double information, double vector,
                       double prior_information);

 private:
  int index_of(int slot) const;  // its position in slots_ (it is there)
  void insert(int slot);         // with zero rows and columns, unless it is there
  std::vector<int> slots_;
  Eigen::MatrixXd matrix_;
  Eigen::VectorXd vector_;
  Eigen::VectorXd nuisance_cross_;  // empty until a 2d co-observation
  double nuisance_information_ = 0.0;
  double nuisance_vector_ = 0.0;
  double nuisance_prior_information_ = 0.0;
};

// Adds a compact (5k x 5k, 3k) information on the sites `slots` to info, times `sign`.
template <class Slots, class Matrix, class Vector>
void scatter_information(const Slots& slots, const Matrix& compact, const Vector& compact_vector,
                         Information& info, double sign = 1.0) {
  const int k = static_cast<int>(slots.size());
  for (int a = 0; a < k; ++a) {
    const int ra = kBiasPerSite * slots[static_cast<std::size_t>(a)];
    info.vector.template segment<kBiasPerSite>(ra) +=
        sign * compact_vector.template segment<kBiasPerSite>(kBiasPerSite * a);
    for (int b = 0; b < k; ++b) {
      info.matrix.template block<kBiasPerSite, kBiasPerSite>(
          ra, kBiasPerSite * slots[static_cast<std::size_t>(b)]) +=
          sign *
          compact.template block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * a, kBiasPerSite * b);
    }
  }
}

inline void add_information_term(const InformationTerm& term, Information& info,
                                 double sign = 1.0) {
  scatter_information(term.slots, term.matrix, term.vector, info, sign);
}

inline void add_information_term(const InformationTerm& term, SiteInformation& info,
                                 double sign = 1.0) {
  info.add(term.slots, term.matrix, term.vector, sign);
  info.add_nuisance(term.slots, term.nuisance, sign);
}

// One co-observation's G^T R^-1 G and G^T R^-1 d on the sites it touches.
template <int K>
void compact_information(
    const CoObservation<K>& obs,
    Eigen::Matrix<double, CoObservation<K>::kCols, CoObservation<K>::kCols>& compact,
    Eigen::Matrix<double, CoObservation<K>::kCols, 1>& compact_vector) {
  constexpr int kRows = CoObservation<K>::kRows;
  constexpr int kCols = CoObservation<K>::kCols;
  Eigen::Matrix<double, kCols, kRows> gtw;
  if constexpr (K == 2) {
    gtw = obs.design.transpose() * obs.noise_cov.inverse();  // closed form for 3x3
  } else if (obs.noise_is_identity) {
    // G^T G, symmetric: half the products.
    const int cols = static_cast<int>(obs.design.cols());
    compact.setZero(cols, cols);
    compact.template selfadjointView<Eigen::Lower>().rankUpdate(obs.design.transpose());
    compact.template triangularView<Eigen::StrictlyUpper>() = compact.transpose();
    compact_vector.noalias() = obs.design.transpose() * obs.pseudo_measurement;
    return;
  } else {
    gtw = obs.design.transpose() *
          obs.noise_cov.ldlt().solve(Eigen::Matrix<double, kRows, kRows>::Identity(
              obs.noise_cov.rows(), obs.noise_cov.cols()));
  }
  if constexpr (K != Eigen::Dynamic) {
    // Coefficient-based: Eigen sends fixed products of 8 or more rows to its blocked GEMM, which
    // for 10 x 3 x 10 costs four times the plain loops. Symmetric: the lower half, mirrored.
    compact.template triangularView<Eigen::Lower>() = gtw.lazyProduct(obs.design);
    compact.template triangularView<Eigen::StrictlyUpper>() = compact.transpose();
  } else {
    compact.noalias() = gtw * obs.design;
  }
  compact_vector.noalias() = gtw * obs.pseudo_measurement;
}

// A co-observation's terms on the target's altimeter offset (empty without a 2d radar).
template <int K>
NuisanceTerm nuisance_term_of(const CoObservation<K>& obs) {
  NuisanceTerm t;
  if (obs.nuisance_prior_information == 0.0) return t;
  Eigen::VectorXd weighted;  // R^-1 n
  if (obs.noise_is_identity) {
    weighted = obs.nuisance;
  } else {
    weighted = obs.noise_cov.ldlt().solve(Eigen::VectorXd(obs.nuisance));
  }
  t.cross = obs.design.transpose() * weighted;
  t.information = obs.nuisance.dot(weighted);
  t.vector = obs.pseudo_measurement.dot(weighted);
  t.prior_information = obs.nuisance_prior_information;
  return t;
}

// Adds one co-observation's G^T R^-1 G and G^T R^-1 d to the site blocks it touches, times
// `sign` (-1 takes back what was added). A dense information has no room for a target's
// altimeter offset: a co-observation with one goes to a SiteInformation.
template <int K>
void add_co_observation(const CoObservation<K>& obs, Information& info, double sign = 1.0) {
  if (obs.nuisance_prior_information > 0.0)
    throw std::logic_error("a co-observation with an altimeter offset added to a dense sum");
  Eigen::Matrix<double, CoObservation<K>::kCols, CoObservation<K>::kCols> compact;
  Eigen::Matrix<double, CoObservation<K>::kCols, 1> compact_vector;
  compact_information(obs, compact, compact_vector);
  scatter_information(obs.slots, compact, compact_vector, info, sign);
}

template <int K>
void add_co_observation(const CoObservation<K>& obs, SiteInformation& info, double sign = 1.0) {
  Eigen::Matrix<double, CoObservation<K>::kCols, CoObservation<K>::kCols> compact;
  Eigen::Matrix<double, CoObservation<K>::kCols, 1> compact_vector;
  compact_information(obs, compact, compact_vector);
  info.add(obs.slots, compact, compact_vector, sign);
  if (obs.nuisance_prior_information > 0.0)
    info.add_nuisance(obs.slots, nuisance_term_of(obs), sign);
}

template <int K>
InformationTerm information_term_of(const CoObservation<K>& obs) {
  Eigen::Matrix<double, CoObservation<K>::kCols, CoObservation<K>::kCols> compact;
  Eigen::Matrix<double, CoObservation<K>::kCols, 1> compact_vector;
  compact_information(obs, compact, compact_vector);
  return {std::vector<int>(obs.slots.begin(), obs.slots.end()), compact, compact_vector,
          nuisance_term_of(obs)};
}

// The Gaussian prior beta ~ N(beta0, P0) with P0 diagonal, in information form. A parameter a
// site's bias model leaves out is fixed: mean and variance 0, no information, in `fixed`.
struct Prior {
  Eigen::VectorXd mean;             // beta0
  Eigen::VectorXd variance;         // diag(P0)
  std::vector<int> fixed;           // rows of beta fixed at 0, ascending
  Information information() const;  // P0^-1, P0^-1 beta0 (0 on the fixed rows)
  Eigen::MatrixXd covariance() const { return variance.asDiagonal(); }
};

// The same beta0 and sd for each of `sites` sites, every parameter estimated.
Prior make_prior(const SiteBias& mean, const SiteBias& sd, int sites);
// The same, each site's parameters as its bias model says (one model per site, slot order).
Prior make_prior(const SiteBias& mean, const SiteBias& sd, const std::vector<BiasModel>& models);

// An estimate (mean, covariance) grown to the prior's dimension: a newly registered site knows
// only its prior, uncorrelated with the others.
void grow_with_prior(Eigen::VectorXd& mean, Eigen::MatrixXd& covariance, const Prior& prior);

// Solves (info + prior) for the estimate and its covariance. Throws if not positive definite.
// The `fixed` rows are conditioned on at 0: their rows and columns of `total` are ignored, and
// they come out as 0 with 0 variance, uncorrelated: the solve on the other rows alone (to
// rounding), since Cholesky adds only zeros across a row that is 1 on the diagonal and 0
// elsewhere.
struct Estimate {
  Eigen::VectorXd bias;
  Eigen::MatrixXd covariance;
};
Estimate solve_information(const Information& total, std::span<const int> fixed = {});
// Sets the fixed rows and columns of a symmetric matrix to those of the identity (to factor it
// on the other rows), or back to zero.
void isolate_fixed(Eigen::MatrixXd& matrix, std::span<const int> fixed, double diagonal);

}  // namespace radreg::core
