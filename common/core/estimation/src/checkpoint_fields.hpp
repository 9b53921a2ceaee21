#pragma once
// Checkpoint records of the engine's small shared types, with their shapes checked on reading.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/information.hpp"

namespace radreg::core {

template <class M>
void read_matrix_of(CheckpointReader& r, const char* what, M& m, Eigen::Index rows,
                    Eigen::Index cols) {
  r.matrix(what, m);
  if (m.rows() != rows || m.cols() != cols)
    r.fail(std::string(what) + ": " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) +
           " where " + std::to_string(rows) + " x " + std::to_string(cols) + " belongs");
}

inline void save_information(const Information& info, CheckpointWriter& w) {
  w.matrix(info.matrix);
  w.matrix(info.vector);
}

inline void load_information(CheckpointReader& r, const char* what, Information& info, int dim) {
  read_matrix_of(r, what, info.matrix, dim, dim);
  read_matrix_of(r, what, info.vector, dim, 1);
}

inline void save_site_information(const SiteInformation& info, CheckpointWriter& w) {
  w.u64(info.slots().size());
  for (int slot : info.slots()) w.u64(static_cast<std::uint64_t>(slot));
  w.matrix(info.matrix());
  w.matrix(info.vector());
  w.f64(info.nuisance_prior_information());
  if (!info.has_nuisance()) return;
  w.matrix(info.nuisance_cross());
  w.f64(info.nuisance_information());
  w.f64(info.nuisance_vector());
}

inline void save_nuisance_term(const NuisanceTerm& t, CheckpointWriter& w) {
  w.matrix(t.cross);
  w.f64(t.information);
  w.f64(t.vector);
  w.f64(t.prior_information);
}

// Of a co-observation on sites of `dim` rows: empty, or a cross of dim and a positive prior.
inline void load_nuisance_term(CheckpointReader& r, const char* what, NuisanceTerm& t,
                               Eigen::Index dim) {
  r.matrix(what, t.cross);
  t.information = r.f64(what);
  t.vector = r.f64(what);
  t.prior_information = r.f64(what);
  if (t.cross.cols() > 1 || (t.cross.size() != 0 && t.cross.size() != dim))
    r.fail(std::string(what) + ": of the wrong shape");
  if (t.cross.size() != 0 && !(t.prior_information > 0.0))
    r.fail(std::string(what) + ": without a positive prior");
}

// On at most dim / kBiasPerSite sites, their slots ascending and below that.
inline void load_site_information(CheckpointReader& r, const char* what, SiteInformation& info,
                                  int dim) {
  const auto sites = static_cast<std::uint64_t>(dim / kBiasPerSite);
  const std::uint64_t k = r.u64(what);
  if (k > sites) r.fail(std::string(what) + ": on more sites than are registered");
  std::vector<int> slots;
  for (std::uint64_t i = 0; i < k; ++i) {
    const std::uint64_t slot = r.u64(what);
    if (slot >= sites || (!slots.empty() && slot <= static_cast<std::uint64_t>(slots.back())))
      r.fail(std::string(what) + ": site slots out of range or not ascending");
    slots.push_back(static_cast<int>(slot));
  }
  Eigen::MatrixXd matrix;
  Eigen::VectorXd vector;
  const auto rows = static_cast<Eigen::Index>(kBiasPerSite * k);
  read_matrix_of(r, what, matrix, rows, rows);
  read_matrix_of(r, what, vector, rows, 1);
  info.assign(std::move(slots), std::move(matrix), std::move(vector));
  const double prior = r.f64(what);
  if (prior == 0.0) return;
  if (!(prior > 0.0)) r.fail(std::string(what) + ": a negative altimeter-offset prior");
  Eigen::VectorXd cross;
  read_matrix_of(r, what, cross, rows, 1);
  const double information = r.f64(what);
  const double vector_part = r.f64(what);
  info.assign_nuisance(std::move(cross), information, vector_part, prior);
}

inline void save_estimate(const Estimate& e, CheckpointWriter& w) {
  w.matrix(e.bias);
  w.matrix(e.covariance);
}

inline void load_estimate(CheckpointReader& r, const char* what, Estimate& e, int dim) {
  read_matrix_of(r, what, e.bias, dim, 1);
  read_matrix_of(r, what, e.covariance, dim, dim);
}

}  // namespace radreg::core
