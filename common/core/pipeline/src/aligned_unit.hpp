#pragma once
// One aligned co-observation (a "unit", docs/design.md §4.3): the plots of one target up to and
// at a knot plot, each compared with the knot plots interpolated to its time, whitened against
// the unit before it, with which it shares a knot plot.
//
// Row block r of a unit is d_r = p_own - sum_q c_q p_q (plus the linearisation terms of
// observation.hpp), with p the ECEF position a plot implies. Its noise is
//   v_r = -A_own w_own + sum_q c_q A_q w_q + a * lever_r   (a: the target's acceleration),
// so R_rs = sum over shared plots of (coefficient_r * coefficient_s) A Sigma A^T, plus
// lever_r lever_s sigma_a^2 I. A unit shares only its first knot plot with the unit before it;
// conditioning on that unit's whitened noise (C = Cov(v, v_prev) L_prev^-T) and whitening with
// the Cholesky factor of R - C C^T gives a co-observation independent of every earlier one, so
// information still adds (sequential block-bidiagonal Cholesky of the block-tridiagonal R).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "radreg/core/observation.hpp"

namespace radreg::core {

struct UnitRow {
  int own = 0;  // index in UnitRecipe::plots
  int ref_count = 0;
  std::array<int, 2> ref{};
  std::array<double, 2> coefficient{};  // the interpolation weights (1 for a simultaneous plot)
  double lever_s2 = 0.0;                // (t - t1)(t2 - t) / 2 of an interpolated row, else 0
};

// A unit as the next one conditions on it. The two share one knot plot only, so the next
// unit's noise is correlated with this unit's whitened noise through that plot's noise alone:
// Cov(v_next, L^-1 v) = U Z^T with U the next unit's knot coefficients and Z = L^-1 V (rows x 3),
// V the covariance of this unit's noise with the knot plot's. Conditioning needs Z only through
// the projections below, so a unit passes on O(k) numbers, not its whitened rows.
struct WhitenedUnit {
  std::vector<int> slots;
  Eigen::MatrixXd knot_design;  // Z^T (whitened design), on slots (3 x kBiasPerSite |slots|)
  Eigen::Vector3d knot_pseudo;  // Z^T (whitened pseudo-measurement)
  Eigen::Matrix3d knot_gram;    // Z^T Z
  Eigen::Matrix3d knot_noise;   // the closing knot's A Sigma A^T, as this unit used it
  // Z^T (whitened altimeter-offset column) and that offset's prior information (0: none).
  Eigen::Vector3d knot_nuisance = Eigen::Vector3d::Zero();
  double nuisance_prior_information = 0.0;
};

struct UnitRecipe {
  std::vector<SiteMeasurement> plots;  // lin_bias: the linearisation it is formed at
  std::vector<UnitRow> rows;
  int closing_knot = -1;  // index in plots of the knot plot that closes the unit
  int shared_knot = -1;   // index in plots of the knot plot shared with `previous`, or -1
  std::shared_ptr<const WhitenedUnit> previous;  // null: independent of what was applied

  void clear() {
    plots.clear();
    rows.clear();
    closing_knot = shared_knot = -1;
    previous.reset();
  }
};

// Forms the unit: `out` is whitened (noise_cov = I) on the slots of its plots and of
// `previous`; `whitened` (optional) receives what the next unit conditions on. K = 2 only for a
// unit of one row block on two sites (unit_sites), else Eigen::Dynamic.
template <int K>
void form_unit(const UnitRecipe& recipe, double manoeuvre_variance, CoObservation<K>& out,
               WhitenedUnit* whitened);

// The number of sites a unit involves: those of its plots and of the unit it is whitened on.
int unit_sites(const UnitRecipe& recipe);

}  // namespace radreg::core
