#pragma once
// Checkpoint records of the engine's small shared types, with their shapes checked on reading.

#include <Eigen/Core>
#include <string>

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

inline void save_estimate(const Estimate& e, CheckpointWriter& w) {
  w.matrix(e.bias);
  w.matrix(e.covariance);
}

inline void load_estimate(CheckpointReader& r, const char* what, Estimate& e, int dim) {
  read_matrix_of(r, what, e.bias, dim, 1);
  read_matrix_of(r, what, e.covariance, dim, dim);
}

}  // namespace radreg::core
