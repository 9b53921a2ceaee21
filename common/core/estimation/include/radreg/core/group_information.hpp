#pragma once
// A target seen by k sites at one time, with its position as the nuisance (docs/design.md §4.2):
// the same information as the k-1 stacked differences of observation.hpp, at O(k^2) per
// co-observation instead of O(k^3).
//
// Site s's plot, corrected by its linearisation bias b_s, implies the target's ECEF position
//   q_s = p_s - A_s b_s = x - A_s beta_s + e_s,   e_s ~ N(0, N_s),  N_s = A_s Sigma_s A_s^T
// (the differences q_j - q_0 are observation.hpp's d_j). Eliminating the unknown x (flat prior)
// from the stacked q_s gives exactly what differencing gives. With G_s = -A_s, the site's own
// term G_s^T N_s^-1 G_s is Sigma_s^-1: diagonal, the same for every plot of the site. Writing
// L_s = G_s^T N_s^-1 = -Sigma_s^-1 A_s^-1 and X = sum_s N_s^-1 (the position's information):
//   Y_st = delta_st Sigma_s^-1 - L_s X^-1 L_t^T,   y_s = L_s (q_s - x^),   x^ = X^-1 sum N_s^-1
//   q_s.
// The gate's normalised innovation follows from the same terms and a k-site gain that depends
// on the fused covariance only, so it is computed once per set of sites and epoch.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <span>
#include <vector>

#include "radreg/core/observation.hpp"

namespace radreg::core {

struct GroupSiteTerms {
  Eigen::Matrix3d a;                // A_s = T_s H_s
  Eigen::Matrix3d weight_design;    // L_s = G_s^T N_s^-1 = -Sigma_s^-1 A_s^-1
  Eigen::Matrix3d weight;           // N_s^-1
  Eigen::Vector3d pseudo_position;  // q_s
  Eigen::Vector3d noise_variance;   // diag Sigma_s
};

struct GroupInformation {
  std::vector<GroupSiteTerms> sites;  // in the order of the measurements (reference first)
  std::vector<int> slots;             // their beta slots, in that order
  Eigen::Matrix3d position_information = Eigen::Matrix3d::Zero();  // X
  // Y and y on the involved sites (kBiasPerSite k square): the polar offsets' rows of each
  // site, zero on its range gain and time rows.
  Eigen::MatrixXd matrix;
  Eigen::VectorXd vector;

  int site_count() const { return static_cast<int>(sites.size()); }
  int rows() const { return 3 * (site_count() - 1); }  // of the equivalent differences
  int slot(int a) const { return slots[static_cast<std::size_t>(a)]; }
};

// Builds the information of one target's simultaneous plots by measurements.size() >= 2 3d
// sites that estimate the polar offsets only (BiasModel::polar_only).
void build_group_information(std::span<const SiteMeasurement> measurements, GroupInformation& out);

// The k-site gain K = (P_sub^-1 + blockdiag(Sigma_s^-1))^-1 of a set of sites, from the fused
// covariance P (its rows and columns of those sites' polar offsets are P_sub; 3k x 3k). Computed as
// P_sub (P_sub + Sigma)^-1 Sigma, which stays accurate however small P_sub is.
Eigen::MatrixXd group_gain(const GroupInformation& group, const Eigen::MatrixXd& p);

// The normalised innovation of the group at the estimate b whose covariance gave `gain`: the
// chi-square with rows() degrees of freedom that normalized_innovation (gate.hpp) gives for the
// stacked differences, here as min over x of the plots' residuals' Mahalanobis norm
// with the estimate's uncertainty (through the gain) included.
double group_normalized_innovation(const GroupInformation& group, const Eigen::VectorXd& b,
                                   const Eigen::MatrixXd& gain);

}  // namespace radreg::core
