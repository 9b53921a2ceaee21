#pragma once
// Consistency statistics of an estimate with a covariance.

#include <Eigen/Core>
#include <utility>

namespace radreg::sim {

// NEES = e^T P^-1 e with e = estimate - truth: chi-square with dim(e) degrees of freedom when
// the covariance is honest.
double nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& covariance);

// The two-sided 95 % band of the mean of `runs` independent NEES values of dimension `dim`
// (the mean times runs is chi-square with dim * runs degrees of freedom; Wilson-Hilferty).
std::pair<double, double> nees_band(int dim, int runs);

}  // namespace radreg::sim
