#include "aligned_unit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>

namespace radreg::core {

namespace {
// Kept per thread: a unit is formed for every knot plot, and its matrices mostly have the sizes
// of the one before.
// K = 2: one row block on two sites, in fixed-size matrices.
template <int K>
struct Scratch {
  static constexpr int kRows = CoObservation<K>::kRows;
  std::vector<detail::SiteTerms> terms;
  std::vector<int> slots, column, previous_column;
  Eigen::MatrixXd weight;
  Eigen::Matrix<double, kRows, CoObservation<K>::kCols> design;
  Eigen::Matrix<double, kRows, kRows> noise;
  Eigen::Matrix<double, kRows, 3> z;
  Eigen::Matrix<double, kRows, 1> pseudo;
  Eigen::Matrix<double, kRows, 1> nuisance;  // the target's altimeter offset's column
  double nuisance_prior_information = 0.0;   // 0: no 2d plot, no such column
  Eigen::VectorXd lever;
  Eigen::LLT<Eigen::Matrix<double, kRows, kRows>> llt;
};

// Phase 1: one column block per site (the plots' sites, then those only the previous unit
// involves), and every plot's terms. Returns the number of columns.
template <int K>
int place_columns(const UnitRecipe& recipe, Scratch<K>& scratch) {
  std::vector<int>& slots = scratch.slots;
  slots.clear();
  const auto column_of = [&](int slot) {
    auto it = std::find(slots.begin(), slots.end(), slot);
    if (it == slots.end()) {
      slots.push_back(slot);
      return static_cast<int>(slots.size()) - 1;
    }
    return static_cast<int>(it - slots.begin());
  };
  std::vector<detail::SiteTerms>& terms = scratch.terms;
  terms.clear();
  std::vector<int>& column = scratch.column;
  column.resize(recipe.plots.size());
  double& prior = scratch.nuisance_prior_information;
  prior = recipe.previous ? recipe.previous->nuisance_prior_information : 0.0;
  for (std::size_t p = 0; p < recipe.plots.size(); ++p) {
    terms.push_back(detail::site_terms(recipe.plots[p]));
    column[p] = column_of(recipe.plots[p].site->slot);
    prior = weaker_offset_prior(prior, recipe.plots[p].site->altimeter_prior_information);
  }
  if (recipe.previous && recipe.shared_knot >= 0) {
    // The shared knot's noise as the previous unit had it: the joint covariance of the two
    // units must be one covariance, or R - C C^T can lose definiteness where the knot's noise
    // dominates (a distant knot site, a near one interpolated).
    terms[static_cast<std::size_t>(recipe.shared_knot)].noise_cov = recipe.previous->knot_noise;
  }
  std::vector<int>& previous_column = scratch.previous_column;
  previous_column.clear();
  if (recipe.previous) {
    for (int s : recipe.previous->slots) previous_column.push_back(column_of(s));
  }
  return kBiasPerSite * static_cast<int>(slots.size());
}

// Phase 2: each row block, its plot minus its knots' interpolation (eq. 8 with the aligned
// reference): the pseudo-measurement, the design, and W(r, p), the coefficient of plot p's
// noise in row block r.
template <int K>
void stack_rows(const UnitRecipe& recipe, int rows, int cols, Scratch<K>& scratch) {
  const int row_blocks = static_cast<int>(recipe.rows.size());
  const auto& terms = scratch.terms;
  const auto& column = scratch.column;
  Eigen::MatrixXd& weight = scratch.weight;
  weight.setZero(row_blocks, static_cast<int>(recipe.plots.size()));
  auto& design = scratch.design;
  design.setZero(rows, cols);
  auto& pseudo = scratch.pseudo;
  pseudo.resize(rows);
  Eigen::VectorXd& lever = scratch.lever;
  lever.resize(row_blocks);
  const bool nuisance = scratch.nuisance_prior_information > 0.0;
  if (nuisance) scratch.nuisance.setZero(rows);
  for (int r = 0; r < row_blocks; ++r) {
    const UnitRow& row = recipe.rows[static_cast<std::size_t>(r)];
    const auto own = static_cast<std::size_t>(row.own);
    const SiteMeasurement& m = recipe.plots[own];
    pseudo.template segment<3>(3 * r) = terms[own].position_ecef - terms[own].a * m.lin_bias;
    design.template block<3, kBiasPerSite>(3 * r, kBiasPerSite * column[own]) -= terms[own].a;
    if (nuisance) scratch.nuisance.template segment<3>(3 * r) -= terms[own].nuisance;
    weight(r, row.own) -= 1.0;
    for (int i = 0; i < row.ref_count; ++i) {
      const auto q = static_cast<std::size_t>(row.ref[static_cast<std::size_t>(i)]);
      const double c = row.coefficient[static_cast<std::size_t>(i)];
      pseudo.template segment<3>(3 * r) -=
          c * (terms[q].position_ecef - terms[q].a * recipe.plots[q].lin_bias);
      design.template block<3, kBiasPerSite>(3 * r, kBiasPerSite * column[q]) += c * terms[q].a;
      if (nuisance) scratch.nuisance.template segment<3>(3 * r) += c * terms[q].nuisance;
      weight(r, static_cast<int>(q)) += c;
    }
    lever[r] = row.lever_s2;
  }
}

// Phase 3: R, the rows' noise covariance: the plots' noise through W, and the manoeuvre term
// through each row's lever.
template <int K>
void row_noise(const UnitRecipe& recipe, int rows, double manoeuvre_variance, Scratch<K>& scratch) {
  const int row_blocks = static_cast<int>(recipe.rows.size());
  const auto& weight = scratch.weight;
  const auto& lever = scratch.lever;
  auto& noise = scratch.noise;
  noise.setZero(rows, rows);
  for (int r = 0; r < row_blocks; ++r) {
    for (int s = r; s < row_blocks; ++s) {
      // The plots both rows involve: among row r's own plot and its knots.
      const UnitRow& row = recipe.rows[static_cast<std::size_t>(r)];
      Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
      for (int i = -1; i < row.ref_count; ++i) {
        const int p = i < 0 ? row.own : row.ref[static_cast<std::size_t>(i)];
        const double w = weight(r, p) * weight(s, p);
        if (w != 0.0) block += w * scratch.terms[static_cast<std::size_t>(p)].noise_cov;
      }
      block.diagonal().array() += manoeuvre_variance * lever[r] * lever[s];
      noise.template block<3, 3>(3 * r, 3 * s) = block;
      if (s != r) noise.template block<3, 3>(3 * s, 3 * r) = block.transpose();
    }
  }
}

// Phase 4, when the unit shares a knot with the previous one: conditioned on it.
// C = Cov(v, v_prev) L_prev^-T = U Z^T, with U = the shared knot's coefficient in each row
// block (times I): R - C C^T, d - C d_prev and H - C H_prev need only Z's projections.
template <int K>
void condition_on_previous(const UnitRecipe& recipe, Scratch<K>& scratch) {
  const WhitenedUnit& prev = *recipe.previous;
  const int row_blocks = static_cast<int>(recipe.rows.size());
  const auto& weight = scratch.weight;
  for (int r = 0; r < row_blocks; ++r) {
    const double ur = weight(r, recipe.shared_knot);
    if (ur == 0.0) continue;
    for (int s = 0; s < row_blocks; ++s) {
      const double us = weight(s, recipe.shared_knot);
      if (us != 0.0) scratch.noise.template block<3, 3>(3 * r, 3 * s) -= (ur * us) * prev.knot_gram;
    }
    scratch.pseudo.template segment<3>(3 * r) -= ur * prev.knot_pseudo;
    if (scratch.nuisance_prior_information > 0.0)
      scratch.nuisance.template segment<3>(3 * r) -= ur * prev.knot_nuisance;
    for (std::size_t i = 0; i < scratch.previous_column.size(); ++i) {
      scratch.design.template block<3, kBiasPerSite>(3 * r,
                                                     kBiasPerSite * scratch.previous_column[i]) -=
          ur * prev.knot_design.middleCols<kBiasPerSite>(kBiasPerSite * static_cast<int>(i));
    }
  }
}

// Phase 5: whitened by R's Cholesky factor L (R = I after it), and what the next unit needs to
// condition on this one's closing knot.
template <int K>
void whiten(const UnitRecipe& recipe, int rows, Scratch<K>& scratch, CoObservation<K>& out,
            WhitenedUnit* whitened) {
  auto& llt = scratch.llt;
  llt.compute(scratch.noise);
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error("aligned co-observation: noise covariance not positive definite");
  }
  const auto lower = llt.matrixL();
  out.design = lower.solve(scratch.design);
  out.pseudo_measurement = lower.solve(scratch.pseudo);
  out.noise_cov.setIdentity(rows, rows);
  out.noise_is_identity = true;
  out.nuisance_prior_information = scratch.nuisance_prior_information;
  if (out.nuisance_prior_information > 0.0) out.nuisance = lower.solve(scratch.nuisance);
  if constexpr (K == Eigen::Dynamic) {
    out.slots = scratch.slots;
  } else {
    std::copy(scratch.slots.begin(), scratch.slots.end(), out.slots.begin());
  }
  if (whitened == nullptr) return;
  // Z = L^-1 V, V's row block r = (the closing knot's coefficient in r) x its noise.
  whitened->slots = scratch.slots;
  whitened->knot_noise =
      recipe.closing_knot >= 0
          ? scratch.terms[static_cast<std::size_t>(recipe.closing_knot)].noise_cov
          : Eigen::Matrix3d::Zero();
  auto& z = scratch.z;
  z.resize(rows, 3);
  for (int r = 0; r < static_cast<int>(recipe.rows.size()); ++r) {
    z.template middleRows<3>(3 * r) =
        (recipe.closing_knot >= 0 ? scratch.weight(r, recipe.closing_knot) : 0.0) *
        whitened->knot_noise;
  }
  lower.solveInPlace(z);
  whitened->knot_design.noalias() = z.transpose() * out.design;
  whitened->knot_pseudo.noalias() = z.transpose() * out.pseudo_measurement;
  whitened->knot_gram.noalias() = z.transpose() * z;
  whitened->nuisance_prior_information = out.nuisance_prior_information;
  if (out.nuisance_prior_information > 0.0) {
    whitened->knot_nuisance.noalias() = z.transpose() * out.nuisance;
  } else {
    whitened->knot_nuisance.setZero();
  }
}
}  // namespace

template <int K>
void form_unit(const UnitRecipe& recipe, double manoeuvre_variance, CoObservation<K>& out,
               WhitenedUnit* whitened) {
  thread_local Scratch<K> scratch;
  const int rows = 3 * static_cast<int>(recipe.rows.size());
  const int cols = place_columns(recipe, scratch);
  if (K != Eigen::Dynamic && (cols != CoObservation<K>::kCols || rows != CoObservation<K>::kRows))
    throw std::logic_error("aligned co-observation: not of the fixed size asked for");
  stack_rows(recipe, rows, cols, scratch);
  row_noise(recipe, rows, manoeuvre_variance, scratch);
  if (recipe.previous && recipe.shared_knot >= 0) condition_on_previous(recipe, scratch);
  whiten(recipe, rows, scratch, out, whitened);
}

int unit_sites(const UnitRecipe& recipe) {
  std::array<int, 4> seen{};
  int n = 0;
  const auto add = [&](int slot) {
    if (std::find(seen.begin(), seen.begin() + std::min(n, 4), slot) !=
        seen.begin() + std::min(n, 4))
      return;
    if (n < 4) seen[static_cast<std::size_t>(n)] = slot;
    ++n;
  };
  for (const SiteMeasurement& m : recipe.plots) add(m.site->slot);
  if (recipe.previous) {
    for (int s : recipe.previous->slots) add(s);
  }
  return n;  // exact up to 4, then "more"
}

template void form_unit<2>(const UnitRecipe&, double, CoObservation<2>&, WhitenedUnit*);
template void form_unit<Eigen::Dynamic>(const UnitRecipe&, double, CoObservation<Eigen::Dynamic>&,
                                        WhitenedUnit*);

}  // namespace radreg::core
