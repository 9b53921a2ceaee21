#include "fused_filter.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>

#include "checkpoint_fields.hpp"
#include "radreg/core/chi_square.hpp"

namespace radreg::core {

FusedFilter::FusedFilter(const DriftSettings& drift, const ChangeDetectionSettings& detection)
    : drift_(drift), detection_(detection) {
  for (int dof = 0; dof <= kBiasPerSite; ++dof) {
    test_.threshold.push_back(chi_square_quantile(std::max(dof, 1), detection.probability));
    test_.add_threshold.push_back(chi_square_quantile(std::max(dof, 1), 0.999));
  }
  test_.window_epochs = static_cast<std::size_t>(detection.window_epochs);
}

void FusedFilter::resize(const Prior& prior) {
  const int n = static_cast<int>(prior.mean.size());
  const int old = static_cast<int>(estimate_.bias.size());
  fixed_ = prior.fixed;
  test_.fixed = fixed_;
  if (drift_.drifts()) {
    test_.walk_variance_per_s.resize(n);
    for (int s = 0; s < n / kBiasPerSite; ++s)
      test_.walk_variance_per_s.segment<kBiasPerSite>(kBiasPerSite * s) =
          bias_vector_of(drift_.process_noise).cwiseAbs2();
  }
  last_sum_.resize(n);
  estimate_.bias.conservativeResize(n);
  estimate_.covariance.conservativeResize(n, n);
  if (n > old) {
    estimate_.bias.tail(n - old) = prior.mean.tail(n - old);
    estimate_.covariance.rightCols(n - old).setZero();
    estimate_.covariance.bottomRows(n - old).setZero();
    estimate_.covariance.bottomRightCorner(n - old, n - old) =
        prior.variance.tail(n - old).asDiagonal();
  }
  window_.clear();
}

// Predict over dt_s (P += Q dt, the random walk of every site's bias), then add the epoch's
// information: Y = P^-1 + dY, y = P^-1 b + dy.
Eigen::MatrixXd FusedFilter::reinflation(const std::vector<int>& slots) const {
  const int n = static_cast<int>(estimate_.bias.size());
  Eigen::MatrixXd grow = Eigen::MatrixXd::Zero(n, n);
  const BiasVector v = bias_vector_of(detection_.reinflate_sd).cwiseAbs2();
  for (int s : slots) {
    for (int k = 0; k < kBiasPerSite; ++k) {
      const int r = kBiasPerSite * s + k;
      if (!std::binary_search(fixed_.begin(), fixed_.end(), r)) grow(r, r) = v[k];
    }
  }
  return grow;
}

Estimate FusedFilter::step(const Estimate& from, double dt_s, const Information& gained) const {
  const int n = static_cast<int>(from.bias.size());
  const auto is_fixed = [this](int row) {
    return std::binary_search(fixed_.begin(), fixed_.end(), row);
  };
  const auto inflate = [&](Eigen::MatrixXd& p, int s, const SiteBias& sd, double scale) {
    const BiasVector v = bias_vector_of(sd).cwiseAbs2();
    for (int k = 0; k < kBiasPerSite; ++k) {
      const int r = kBiasPerSite * s + k;
      if (!is_fixed(r)) p(r, r) += v[k] * scale;
    }
  };
  Eigen::MatrixXd p = from.covariance;
  if (drift_.drifts() && dt_s > 0.0) {
    for (int s = 0; s < n / kBiasPerSite; ++s) inflate(p, s, drift_.process_noise, dt_s);
  }
  isolate_fixed(p, fixed_, 1.0);
  const Eigen::LLT<Eigen::MatrixXd> predicted(p);
  if (predicted.info() != Eigen::Success)
    throw std::runtime_error("fused covariance lost definiteness");
  Information total(n);
  total.matrix = predicted.solve(Eigen::MatrixXd::Identity(n, n));
  total.vector = total.matrix * from.bias;
  const Eigen::MatrixXd prior_matrix = total.matrix;
  total.matrix += gained.matrix;
  total.vector += gained.vector;
  total.matrix = 0.5 * (total.matrix + total.matrix.transpose()).eval();
  Eigen::MatrixXd check = total.matrix;
  isolate_fixed(check, fixed_, 1.0);
  if (Eigen::LLT<Eigen::MatrixXd>(check).info() == Eigen::Success)
    return solve_information(total, fixed_);
  // Information taken back (a co-observation formed again, a target excluded) that a
  // re-inflation since had already forgotten: only what the estimate still holds of it can be
  // removed, so the epoch's information is kept to its positive part.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      0.5 * (gained.matrix + gained.matrix.transpose()));
  const Eigen::MatrixXd positive = eig.eigenvectors() *
                                   eig.eigenvalues().cwiseMax(0.0).asDiagonal() *
                                   eig.eigenvectors().transpose();
  total.matrix = prior_matrix + positive;
  total.matrix = 0.5 * (total.matrix + total.matrix.transpose()).eval();
  total.vector = prior_matrix * from.bias + gained.vector;
  return solve_information(total, fixed_);
}

std::optional<DetectedChange> FusedFilter::update(std::int64_t epoch, const Information& target_sum,
                                                  double dt_s, const ChangeEvidence& evidence,
                                                  const std::vector<bool>& testable) {
  // The epoch's information: what the targets' sums gained (a co-observation formed again or
  // a target excluded makes part of it negative).
  Information gained(target_sum.dim());
  gained.matrix = target_sum.matrix - last_sum_.matrix;
  gained.vector = target_sum.vector - last_sum_.vector;
  last_sum_ = target_sum;

  if (!detection_.enabled || evidence.empty()) {
    estimate_ = step(estimate_, dt_s, gained);
    return std::nullopt;
  }
  window_.push_back({epoch, dt_s, estimate_, gained, evidence});
  if (static_cast<int>(window_.size()) > detection_.window_epochs) window_.pop_front();
  std::vector<ChangeWindowEpoch> epochs;
  for (const WindowEpoch& w : window_) epochs.push_back({&w.evidence, &w.before, w.dt_s});
  test_.testable = testable;
  if (review_ && window_.front().epoch != review_->onset_epoch) review_.reset();
  const std::optional<LocatedChange> located = locate_change(epochs, test_);
  if (!located && review_) {
    if (std::optional<LocatedChange> revised =
            review_blame(epochs, review_->before, review_->slots, test_)) {
      // A wrong blame undone: the window run again from the same onset with the sites that
      // explain it re-inflated instead (the sites blamed first keep what they had learnt).
      review_->slots = revised->slots;
      run_window_again(review_->before, review_->slots);
      return DetectedChange{review_->onset_epoch, std::move(*revised)};
    }
  }
  if (!located) {
    estimate_ = step(estimate_, dt_s, gained);
    return std::nullopt;
  }
  // Run again from the onset with the stepped sites' covariance grown there: the plots since
  // then inform the new bias only. (Moving the estimate by the window's own estimate of the
  // step was tried: the window's innovations were taken against estimates already pulled part
  // way, and the estimate was worse.)
  DetectedChange change{window_[located->onset].epoch, *located};
  // The window keeps its epochs from there on, run again: a later change (of another site) may
  // have begun as early as this one. Their start is the estimate with the re-inflation, so that
  // the sites blamed here are not tested again from before it.
  const std::size_t from = located->onset;
  review_ = Review{window_[from].epoch, window_[from].before, located->slots};
  // The estimate is the mixture of the runs from every onset the window cannot tell apart,
  // weighted by its likelihood: its covariance holds the spread between them (the onset's
  // uncertainty), which a run from the located onset alone would leave out. The other onsets'
  // runs first: those before the located one leave the window below.
  const Eigen::MatrixXd grow = reinflation(located->slots);
  std::vector<std::pair<double, Estimate>> runs;
  double located_weight = 1.0;
  for (const LocatedChange::Onset& o : located->plausible_onsets) {
    if (o.index == from) {
      located_weight = o.weight;
      continue;
    }
    Estimate e = window_[o.index].before;
    e.covariance += grow;
    for (std::size_t j = o.index; j < window_.size(); ++j)
      e = step(e, window_[j].dt_s, window_[j].gained);
    runs.emplace_back(o.weight, std::move(e));
  }
  window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(from));
  run_window_again(review_->before, located->slots);
  if (!runs.empty()) {
    runs.emplace_back(located_weight, estimate_);
    Estimate mixture;
    mixture.bias = Eigen::VectorXd::Zero(estimate_.bias.size());
    for (const auto& [w, e] : runs) mixture.bias += w * e.bias;
    mixture.covariance =
        Eigen::MatrixXd::Zero(estimate_.covariance.rows(), estimate_.covariance.cols());
    for (const auto& [w, e] : runs) {
      const Eigen::VectorXd d = e.bias - mixture.bias;
      mixture.covariance += w * (e.covariance + d * d.transpose());
    }
    estimate_ = std::move(mixture);
  }
  return change;
}

void FusedFilter::run_window_again(const Estimate& before, const std::vector<int>& slots) {
  window_.front().before = before;
  window_.front().before.covariance += reinflation(slots);
  Estimate e = window_.front().before;
  for (std::size_t j = 0; j < window_.size(); ++j) {
    if (j > 0) window_[j].before = e;
    e = step(e, window_[j].dt_s, window_[j].gained);
  }
  estimate_ = std::move(e);
}

void FusedFilter::save(CheckpointWriter& w) const {
  save_information(last_sum_, w);
  save_estimate(estimate_, w);
  w.u64(window_.size());
  for (const WindowEpoch& e : window_) {
    w.i64(e.epoch);
    w.f64(e.dt_s);
    save_estimate(e.before, w);
    save_information(e.gained, w);
    w.matrix(e.evidence.fisher);
    w.matrix(e.evidence.vector);
  }
  w.boolean(review_.has_value());
  if (review_) {
    w.i64(review_->onset_epoch);
    save_estimate(review_->before, w);
    w.u64(review_->slots.size());
    for (int s : review_->slots) w.i64(s);
  }
}

void FusedFilter::load(CheckpointReader& r, int dim) {
  load_information(r, "the fused filter's information", last_sum_, dim);
  load_estimate(r, "the fused filter's estimate", estimate_, dim);
  window_.clear();
  const std::size_t entries = r.count("the change detection window");
  for (std::size_t i = 0; i < entries; ++i) {
    WindowEpoch e;
    e.epoch = r.i64("a window epoch's index");
    e.dt_s = r.f64("a window epoch's length");
    load_estimate(r, "a window epoch's estimate", e.before, dim);
    load_information(r, "a window epoch's information", e.gained, dim);
    read_matrix_of(r, "a window epoch's Fisher information", e.evidence.fisher, dim, dim);
    read_matrix_of(r, "a window epoch's evidence vector", e.evidence.vector, dim, 1);
    window_.push_back(std::move(e));
  }
  review_.reset();
  if (r.boolean("whether the latest change is under review")) {
    Review v;
    v.onset_epoch = r.i64("the reviewed change's onset");
    load_estimate(r, "the reviewed change's estimate", v.before, dim);
    v.slots.resize(r.count("the reviewed change's sites"));
    for (int& s : v.slots) {
      const std::int64_t slot = r.i64("a reviewed change's site");
      if (slot < 0 || slot >= dim / kBiasPerSite)
        throw CheckpointError("a reviewed change's site " + std::to_string(slot) +
                              " is not one of the " + std::to_string(dim / kBiasPerSite));
      s = static_cast<int>(slot);
    }
    review_ = std::move(v);
  }
}

}  // namespace radreg::core
