#include "radreg/core/information.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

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

void SiteInformation::add_to(Information& total) const {
  const int k = static_cast<int>(slots_.size());
  for (int a = 0; a < k; ++a) {
    const int ra = kBiasPerSite * slots_[static_cast<std::size_t>(a)];
    for (int b = 0; b < k; ++b) {
      total.matrix.block<kBiasPerSite, kBiasPerSite>(
          ra, kBiasPerSite * slots_[static_cast<std::size_t>(b)]) +=
          matrix_.block<kBiasPerSite, kBiasPerSite>(kBiasPerSite * a, kBiasPerSite * b);
    }
    total.vector.segment<kBiasPerSite>(ra) += vector_.segment<kBiasPerSite>(kBiasPerSite * a);
  }
  if (!has_nuisance()) return;
  // The altimeter offset eliminated: minus c c^T / s and c u / s, s its information with the
  // prior's (mean 0).
  const double s = nuisance_information_ + nuisance_prior_information_;
  for (int a = 0; a < k; ++a) {
    const int ra = kBiasPerSite * slots_[static_cast<std::size_t>(a)];
    const BiasVector ca = nuisance_cross_.segment<kBiasPerSite>(kBiasPerSite * a) / s;
    for (int b = 0; b < k; ++b) {
      total.matrix
          .block<kBiasPerSite, kBiasPerSite>(ra, kBiasPerSite * slots_[static_cast<std::size_t>(b)])
          .noalias() -= ca * nuisance_cross_.segment<kBiasPerSite>(kBiasPerSite * b).transpose();
    }
    total.vector.segment<kBiasPerSite>(ra) -= ca * nuisance_vector_;
  }
}

void SiteInformation::assign_nuisance(Eigen::VectorXd cross, double information, double vector,
                                      double prior_information) {
  if (prior_information == 0.0) {
    nuisance_cross_.resize(0);
    nuisance_information_ = nuisance_vector_ = nuisance_prior_information_ = 0.0;
    return;
  }
  if (cross.size() != vector_.size() || !(prior_information > 0.0))
    throw std::invalid_argument("altimeter offset terms of another shape than the information's");
  nuisance_cross_ = std::move(cross);
  nuisance_information_ = information;
  nuisance_vector_ = vector;
  nuisance_prior_information_ = prior_information;
}

int SiteInformation::index_of(int slot) const {
  return static_cast<int>(std::lower_bound(slots_.begin(), slots_.end(), slot) - slots_.begin());
}

void SiteInformation::insert(int slot) {
  const auto at = std::lower_bound(slots_.begin(), slots_.end(), slot);
  if (at != slots_.end() && *at == slot) return;
  const int p = kBiasPerSite * static_cast<int>(at - slots_.begin());
  const int n = static_cast<int>(vector_.size());
  slots_.insert(at, slot);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + kBiasPerSite, n + kBiasPerSite);
  m.topLeftCorner(p, p) = matrix_.topLeftCorner(p, p);
  m.topRightCorner(p, n - p) = matrix_.topRightCorner(p, n - p);
  m.bottomLeftCorner(n - p, p) = matrix_.bottomLeftCorner(n - p, p);
  m.bottomRightCorner(n - p, n - p) = matrix_.bottomRightCorner(n - p, n - p);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n + kBiasPerSite);
  v.head(p) = vector_.head(p);
  v.tail(n - p) = vector_.tail(n - p);
  matrix_ = std::move(m);
  vector_ = std::move(v);
  if (nuisance_cross_.size() > 0) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n + kBiasPerSite);
    c.head(p) = nuisance_cross_.head(p);
    c.tail(n - p) = nuisance_cross_.tail(n - p);
    nuisance_cross_ = std::move(c);
  }
}

void SiteInformation::assign(std::vector<int> slots, Eigen::MatrixXd matrix,
                             Eigen::VectorXd vector) {
  const auto k = static_cast<Eigen::Index>(kBiasPerSite * slots.size());
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (slots[i] < 0 || (i > 0 && slots[i] <= slots[i - 1]))
      throw std::invalid_argument("site slots not ascending and non-negative");
  }
  if (matrix.rows() != k || matrix.cols() != k || vector.size() != k)
    throw std::invalid_argument("information of another shape than its slots'");
  slots_ = std::move(slots);
  matrix_ = std::move(matrix);
  vector_ = std::move(vector);
  assign_nuisance({}, 0.0, 0.0, 0.0);
}

Information Prior::information() const {
  Information info(static_cast<int>(mean.size()));
  info.matrix.diagonal() = variance.cwiseInverse();
  info.vector = mean.cwiseQuotient(variance);
  for (int r : fixed) {
    info.matrix(r, r) = 0.0;
    info.vector[r] = 0.0;
  }
  return info;
}

Prior make_prior(const SiteBias& mean, const SiteBias& sd, int sites) {
  return make_prior(mean, sd, std::vector<BiasModel>(static_cast<std::size_t>(sites)));
}

Prior make_prior(const SiteBias& mean, const SiteBias& sd, const std::vector<BiasModel>& models) {
  const int sites = static_cast<int>(models.size());
  Prior p;
  p.mean.resize(kBiasPerSite * sites);
  p.variance.resize(kBiasPerSite * sites);
  for (int i = 0; i < sites; ++i) {
    p.mean.segment<kBiasPerSite>(kBiasPerSite * i) = bias_vector_of(mean);
    p.variance.segment<kBiasPerSite>(kBiasPerSite * i) = bias_vector_of(sd).cwiseAbs2();
    for (int k = 0; k < kBiasPerSite; ++k) {
      if (models[static_cast<std::size_t>(i)].estimates(k)) continue;
      p.mean[kBiasPerSite * i + k] = 0.0;
      p.variance[kBiasPerSite * i + k] = 0.0;
      p.fixed.push_back(kBiasPerSite * i + k);
    }
  }
  return p;
}

void isolate_fixed(Eigen::MatrixXd& matrix, std::span<const int> fixed, double diagonal) {
  for (int r : fixed) {
    matrix.row(r).setZero();
    matrix.col(r).setZero();
    matrix(r, r) = diagonal;
  }
}

Estimate solve_information(const Information& total, std::span<const int> fixed) {
  Estimate e;
  const auto solve = [&e](const Eigen::MatrixXd& matrix, const Eigen::VectorXd& vector) {
    Eigen::LLT<Eigen::MatrixXd> llt(matrix);
    if (llt.info() != Eigen::Success) {
      throw std::runtime_error("information matrix is not positive definite");
    }
    e.bias = llt.solve(vector);
    e.covariance = llt.solve(Eigen::MatrixXd::Identity(matrix.rows(), matrix.cols()));
  };
  if (fixed.empty()) {
    solve(total.matrix, total.vector);
    return e;
  }
  Eigen::MatrixXd matrix = total.matrix;
  Eigen::VectorXd vector = total.vector;
  isolate_fixed(matrix, fixed, 1.0);
  for (int r : fixed) vector[r] = 0.0;
  solve(matrix, vector);
  isolate_fixed(e.covariance, fixed, 0.0);
  return e;
}

void grow_with_prior(Eigen::VectorXd& mean, Eigen::MatrixXd& covariance, const Prior& prior) {
  const auto n = prior.mean.size();
  const auto old = mean.size();
  mean.conservativeResize(n);
  covariance.conservativeResize(n, n);
  if (n <= old) return;
  mean.tail(n - old) = prior.mean.tail(n - old);
  covariance.rightCols(n - old).setZero();
  covariance.bottomRows(n - old).setZero();
  covariance.bottomRightCorner(n - old, n - old) = prior.variance.tail(n - old).asDiagonal();
}

}  // namespace radreg::core
