#pragma once
// What an epoch's co-observations say of the sites' biases, kept to test for a step in them
// (docs/changes.md): the information of every co-observation formed, those the gate
// refused included (after a step the gate refuses the very co-observations that show it),
//   fisher = sum G^T R^-1 G,   vector = sum G^T R^-1 d,
// over all sites at once: a step of one site and a step of the site it is compared with are
// told apart only by the cross terms. Against an estimate b the window's score is
// vector - fisher b.

#include <Eigen/Core>

namespace radreg::core {

struct ChangeEvidence {
  Eigen::MatrixXd fisher;  // 5N x 5N
  Eigen::VectorXd vector;  // 5N

  bool empty() const { return vector.size() == 0; }
  void reset(int dim) {
    fisher.setZero(dim, dim);
    vector.setZero(dim);
  }
  // Adds evidence of the same or fewer sites (a shard that has not seen the newest site).
  ChangeEvidence& operator+=(const ChangeEvidence& other) {
    if (other.empty()) return *this;
    const Eigen::Index n = other.vector.size();
    fisher.topLeftCorner(n, n) += other.fisher;
    vector.head(n) += other.vector;
    return *this;
  }
};

}  // namespace radreg::core
