#pragma once
// The pair measurement of paper eq. 6-8, generalised to a target seen by k sites at one time:
// k-1 differences against a reference site, with their joint covariance (docs/design.md §4).
//
// With every site's measurement m_s corrected by the linearisation bias b_s, eq. 7 gives
//   X_s + T_s f(m_s - b_s) + A_s (beta_s - b_s + w_s),   A_s = T_s H_s(m_s - b_s),
// for the target's ECEF position, so the difference of site j against the reference site 0 is
//   d_j = A_0 (beta_0 + w_0) - A_j (beta_j + w_j)  with  d_j = Z'_j + A_0 b_0 - A_j b_j.
// With b = 0 this is exactly eq. 8: Z' = H' beta + I' W, H' = [T_A H_A, -T_B H_B].

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <span>
#include <type_traits>
#include <vector>

#include "radreg/core/geodesy.hpp"
#include "radreg/core/site_model.hpp"

namespace radreg::core {

// One site's bias parameters in beta's order (types.hpp), and a design's columns on them.
using BiasVector = Eigen::Matrix<double, kBiasPerSite, 1>;
using SiteDesign = Eigen::Matrix<double, 3, kBiasPerSite>;
using SiteFisher = Eigen::Matrix<double, kBiasPerSite, kBiasPerSite>;  // one site's information

struct SiteMeasurement {
  const SiteModel* site = nullptr;
  // A 3d radar's measured (range_m, azimuth_rad, elevation_rad); a 2d radar's measured
  // (range_m, azimuth_rad) and the height above the WGS-84 ellipsoid of the target's own
  // altitude report; an adsb site's reported (lat_rad, lon_rad, height_m).
  Eigen::Vector3d polar;
  BiasVector lin_bias;           // the bias the model is linearised at (zero for the paper)
  double horizontal_sd_m = 0.0;  // adsb: the report's sd per horizontal axis; 0: the site's
  // The target's ECEF velocity at the plot's time (from its bracketing plots): the time bias's
  // column (docs/design.md §4.8). Zero: not known, the plot says nothing of the time bias.
  Eigen::Vector3d velocity_ecef = Eigen::Vector3d::Zero();
  // How far the co-observation's common time is after the plot's stamp: plots paired within the
  // tolerance are compared at the reference plot's stamp, each moved there along the velocity.
  double lead_s = 0.0;
};

// Where a plot's implied position moves along the target's velocity: by its lead to the
// co-observation's time and by the time bias it is linearised at (a report stamped t + dt is of
// the position at t, so its position at its stamp is dt further on).
inline Eigen::Vector3d motion_of(const SiteMeasurement& m) {
  const double dt = m.lin_bias[kTimeParameter] + m.lead_s;
  return dt == 0.0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(m.velocity_ecef * dt);
}

// A bias of the polar offsets (range_m, azimuth_rad, elevation_rad) only.
inline BiasVector polar_bias(const Eigen::Vector3d& offsets) {
  BiasVector v = BiasVector::Zero();
  v.head<kPolarParameters>() = offsets;
  return v;
}
// Every site's polar offsets (3 per site) as beta (kBiasPerSite per site), zero elsewhere.
inline Eigen::VectorXd polar_beta(const Eigen::VectorXd& offsets) {
  const Eigen::Index sites = offsets.size() / kPolarParameters;
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(sites * kBiasPerSite);
  for (Eigen::Index s = 0; s < sites; ++s)
    beta.segment<kPolarParameters>(s * kBiasPerSite) = offsets.segment<kPolarParameters>(3 * s);
  return beta;
}

inline BiasVector bias_vector_of(const SiteBias& b) {
  BiasVector v;
  v << b.range_m, b.azimuth_rad, b.elevation_rad, b.range_gain, b.time_s;
  return v;
}
inline SiteBias site_bias_of(const BiasVector& v) {
  return {v[kRangeParameter], v[kAzimuthParameter], v[kElevationParameter], v[kRangeGainParameter],
          v[kTimeParameter]};
}

// The polar offsets a bias b implies for a plot measured at range `range_m`: rho_reported =
// (1 + g) rho + b_range, so the range's offset is rho_reported - (rho_reported - b_range) / (1 +
// g), exactly; the angles' are b_azimuth and b_elevation.
inline Eigen::Vector3d polar_offset(const BiasVector& b, double range_m) {
  const double corrected = (range_m - b[kRangeParameter]) / (1.0 + b[kRangeGainParameter]);
  return {range_m - corrected, b[kAzimuthParameter], b[kElevationParameter]};
}

// What a site measures of a target at `position_ecef`, without error: a 3d radar's polar
// coordinates, a 2d radar's range, azimuth and the target's height, an adsb site's (lat_rad,
// lon_rad, height_m) (SiteMeasurement::polar).
Eigen::Vector3d measurement_of(const SiteModel& site, const Eigen::Vector3d& position_ecef);

// K sites known at compile time (K = 2 is the hot path), or Eigen::Dynamic.
template <int K>
struct CoObservation {
  static constexpr int kRows = K == Eigen::Dynamic ? Eigen::Dynamic : 3 * (K - 1);
  static constexpr int kCols = K == Eigen::Dynamic ? Eigen::Dynamic : kBiasPerSite * K;
  using Sites =
      std::conditional_t<K == Eigen::Dynamic, std::vector<int>, std::array<int, (K > 0 ? K : 1)>>;

  Sites slots{};                                       // beta slot of each site, reference first
  Eigen::Matrix<double, kRows, kCols> design;          // H' on the involved sites' columns
  Eigen::Matrix<double, kRows, kRows> noise_cov;       // R = H' Sigma H'^T
  Eigen::Matrix<double, kRows, 1> pseudo_measurement;  // d, such that d = H' beta + noise
  bool noise_is_identity = false;  // whitened (an aligned unit): R = I, no weight to compute
  // With a 2d radar among the sites: d = H' beta + n a + noise, a the target's altimeter
  // offset (one unknown per target, prior N(0, 1 / nuisance_prior_information)) and n its
  // column. nuisance_prior_information 0: no such unknown, n is not used.
  Eigen::Matrix<double, kRows, 1> nuisance;
  double nuisance_prior_information = 0.0;

  int site_count() const { return static_cast<int>(slots.size()); }
};

using PairObservation = CoObservation<2>;
using GroupObservation = CoObservation<Eigen::Dynamic>;

// The prior information of a target's altimeter offset when one more 2d site's (`candidate`)
// joins what is held (`current`; 0: none yet): the least informative, the largest sigma_baro,
// where sites disagree. A candidate of 0 (no 2d site) changes nothing.
inline double weaker_offset_prior(double current, double candidate) {
  if (candidate <= 0.0) return current;
  return current == 0.0 || candidate < current ? candidate : current;
}

namespace detail {
// A radar plot's local point as the site converts (SiteModel::conversion_gain) and h = -d enu /
// d polar of eq. 3 (eq. 7). The correction moves the point only: the linearisation is eq. 7's at
// the measured coordinates, which is what the correction is the second-order mean of.
inline void convert_plot(const SiteModel& site, const Eigen::Vector3d& polar, Eigen::Vector3d& enu,
                         Eigen::Matrix3d& h) {
  polar_to_enu_with_jacobian(polar, enu, h);
  if (!site.converts_as_printed) enu.array() *= site.conversion_gain.array();
}

// Per site: ECEF position implied by the corrected measurement, A_s = T_s H_s on the site's
// estimated parameters (zero columns for those its bias model fixes), and the noise in ECEF.
struct SiteTerms {
  Eigen::Vector3d position_ecef;
  SiteDesign a;
  Eigen::Matrix3d noise_cov;  // A_s Sigma_s A_s^T over every measured coordinate
  // 2d: the column of the target's altimeter offset (how the position moves with the height,
  // in A's sign); zero for the other kinds.
  Eigen::Vector3d nuisance = Eigen::Vector3d::Zero();
};

// A's columns from the polar part a_polar (d position / d polar offset, eq. 7) at a plot whose
// corrected range is `range_m`: the polar offsets' own, the range gain's (rho times the range's:
// the range's offset is b_range + g rho) and the time
// bias's (the target's velocity: a report stamped t + dt is of the position at t); zero for what
// the site's model fixes.
void fill_site_design(const SiteModel& site, const Eigen::Matrix3d& a_polar, double range_m,
                      const Eigen::Vector3d& velocity_ecef, SiteDesign& a);

// An ADS-B report: the position itself, no bias (a = 0), the noise of its axes in ECEF.
SiteTerms adsb_terms(const SiteMeasurement& m);
// A 2d plot: the point at its slant range and azimuth whose height is the reported one
// (elevation_of_height.hpp), A on (range, azimuth, height) at that height.
SiteTerms radar_2d_terms(const SiteMeasurement& m);

inline SiteTerms site_terms(const SiteMeasurement& m) {
  if (m.site->kind() == SiteKind::adsb) return adsb_terms(m);
  if (m.site->kind() == SiteKind::radar_2d) return radar_2d_terms(m);
  Eigen::Vector3d enu;
  Eigen::Matrix3d h;
  const Eigen::Vector3d corrected = m.polar - polar_offset(m.lin_bias, m.polar[0]);
  convert_plot(*m.site, corrected, enu, h);
  SiteTerms t;
  const Eigen::Matrix3d& rot = m.site->frame.rotation();
  t.position_ecef = m.site->frame.origin_ecef() + rot * enu + motion_of(m);
  const Eigen::Matrix3d a_polar = rot * h;
  t.noise_cov.noalias() = a_polar * m.site->noise_variance.asDiagonal() * a_polar.transpose();
  fill_site_design(*m.site, a_polar, corrected[0], m.velocity_ecef, t.a);
  return t;
}
}  // namespace detail

// Builds the co-observation of one target by measurements.size() sites, the first being the
// reference. For K fixed, measurements.size() must equal K.
template <int K>
void build_co_observation(std::span<const SiteMeasurement> measurements, CoObservation<K>& out) {
  const int k = static_cast<int>(measurements.size());
  out.noise_is_identity = false;
  if constexpr (K == Eigen::Dynamic) {
    out.slots.resize(k);
    out.design.setZero(3 * (k - 1), kBiasPerSite * k);
    out.noise_cov.resize(3 * (k - 1), 3 * (k - 1));
    out.pseudo_measurement.resize(3 * (k - 1));
  } else {
    out.design.setZero();
  }
  out.nuisance_prior_information = 0.0;
  for (const SiteMeasurement& m : measurements) {
    out.nuisance_prior_information =
        weaker_offset_prior(out.nuisance_prior_information, m.site->altimeter_prior_information);
  }
  if (out.nuisance_prior_information > 0.0) out.nuisance.setZero(3 * (k - 1));
  const detail::SiteTerms ref = detail::site_terms(measurements[0]);
  const Eigen::Vector3d ref_pseudo = ref.position_ecef - ref.a * measurements[0].lin_bias;
  out.slots[0] = measurements[0].site->slot;
  for (int j = 1; j < k; ++j) {
    const detail::SiteTerms other = detail::site_terms(measurements[j]);
    out.slots[j] = measurements[j].site->slot;
    const int row = 3 * (j - 1);
    out.design.template block<3, kBiasPerSite>(row, 0) = ref.a;
    out.design.template block<3, kBiasPerSite>(row, kBiasPerSite * j) = -other.a;
    out.pseudo_measurement.template segment<3>(row) =
        other.position_ecef - ref_pseudo - other.a * measurements[j].lin_bias;
    if (out.nuisance_prior_information > 0.0)
      out.nuisance.template segment<3>(row) = ref.nuisance - other.nuisance;
    for (int l = 1; l < k; ++l) {
      // The reference site's noise is common to every difference: that is the correlation.
      out.noise_cov.template block<3, 3>(row, 3 * (l - 1)) = ref.noise_cov;
    }
    out.noise_cov.template block<3, 3>(row, row) += other.noise_cov;
  }
}

}  // namespace radreg::core
