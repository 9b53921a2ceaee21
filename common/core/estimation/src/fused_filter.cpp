#include "fused_filter.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <stdexcept>

#include "checkpoint_fields.hpp"
#include "radreg/core/chi_square.hpp"

namespace radreg::core {

FusedFilter::FusedFilter(const DriftSettings& drift, const ChangeDetectionSettings& detection)
    : drift_(drift), detection_(detection), threshold_by_dof_(kBiasPerSite + 1, 0.0) {
  for (int dof = 1; dof <= kBiasPerSite; ++dof)
    threshold_by_dof_[static_cast<std::size_t>(dof)] =
        chi_square_quantile(dof, detection.probability);
}

void FusedFilter::resize(const Prior& prior) {
  const int n = static_cast<int>(prior.mean.size());
  const int old = static_cast<int>(estimate_.bias.size());
  fixed_ = prior.fixed;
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

std::vector<DetectedChange> FusedFilter::update(const Information& target_sum, double dt_s,
                                                const std::vector<SiteFisher>& change_fisher,
                                                const std::vector<BiasVector>& change_score,
                                                const std::vector<bool>& testable) {
  const int n = target_sum.dim();
  const int sites = n / kBiasPerSite;
  const auto is_fixed = [this](int row) {
    return std::binary_search(fixed_.begin(), fixed_.end(), row);
  };
  // Adds per-parameter variances to each estimated parameter of a site.
  const auto inflate = [&](Eigen::MatrixXd& p, int s, const SiteBias& sd, double scale) {
    const BiasVector v = bias_vector_of(sd).cwiseAbs2();
    for (int k = 0; k < kBiasPerSite; ++k) {
      const int r = kBiasPerSite * s + k;
      if (!is_fixed(r)) p(r, r) += v[k] * scale;
    }
  };
  // Predict: P += Q dt (the random walk of every site's bias).
  Eigen::MatrixXd p = estimate_.covariance;
  if (drift_.drifts() && dt_s > 0.0) {
    for (int s = 0; s < sites; ++s) inflate(p, s, drift_.process_noise, dt_s);
  }
  // The epoch's information: what the targets' sums gained (a co-observation formed again or
  // a target excluded makes part of it negative).
  const Eigen::MatrixXd dy = target_sum.matrix - last_sum_.matrix;
  const Eigen::VectorXd dv = target_sum.vector - last_sum_.vector;
  last_sum_ = target_sum;

  std::vector<DetectedChange> changes;
  if (detection_.enabled && static_cast<int>(change_fisher.size()) == sites) {
    window_.push_back({change_fisher, change_score});
    if (static_cast<int>(window_.size()) > detection_.window_epochs) window_.pop_front();
    if (static_cast<int>(window_.size()) == detection_.window_epochs) {
      for (int s = 0; s < sites; ++s) {
        if (!testable[static_cast<std::size_t>(s)]) continue;
        SiteFisher fisher = SiteFisher::Zero();
        BiasVector score = BiasVector::Zero();
        for (const WindowEntry& w : window_) {
          fisher += w.fisher[static_cast<std::size_t>(s)];
          score += w.score[static_cast<std::size_t>(s)];
        }
        // The test is on the parameters the site's model estimates.
        int dof = 0;
        for (int k = 0; k < kBiasPerSite; ++k) {
          if (!is_fixed(kBiasPerSite * s + k)) {
            ++dof;
            continue;
          }
          fisher.row(k).setZero();
          fisher.col(k).setZero();
          fisher(k, k) = 1.0;
          score[k] = 0.0;
        }
        if (dof == 0) continue;
        const Eigen::LLT<SiteFisher> f(fisher);
        if (f.info() != Eigen::Success) continue;
        const double glr = score.dot(f.solve(score));
        if (glr > threshold_by_dof_[static_cast<std::size_t>(dof)]) changes.push_back({s, glr});
      }
    }
    if (!changes.empty()) {
      // The site's covariance grows by the re-inflation: its estimate then follows the new
      // bias at the rate of the data. (Moving the estimate by the window's own estimate of the
      // step, F^-1 score, was tried: the window's innovations were taken against estimates
      // already pulled part way, and the estimate was worse.)
      for (const DetectedChange& c : changes) inflate(p, c.slot, detection_.reinflate_sd, 1.0);
      window_.clear();
    }
  }

  // Update in information form: Y = P^-1 + dY, y = P^-1 b + dv.
  isolate_fixed(p, fixed_, 1.0);
  const Eigen::LLT<Eigen::MatrixXd> predicted(p);
  if (predicted.info() != Eigen::Success)
    throw std::runtime_error("fused covariance lost definiteness");
  Information total(n);
  total.matrix = predicted.solve(Eigen::MatrixXd::Identity(n, n));
  total.vector = total.matrix * estimate_.bias;
  total.matrix += dy;
  total.vector += dv;
  total.matrix = 0.5 * (total.matrix + total.matrix.transpose()).eval();
  estimate_ = solve_information(total, fixed_);
  return changes;
}

void FusedFilter::save(CheckpointWriter& w) const {
  save_information(last_sum_, w);
  save_estimate(estimate_, w);
  w.u64(window_.size());
  for (const WindowEntry& e : window_) {
    w.u64(e.fisher.size());
    for (const auto& f : e.fisher) w.matrix(f);
    for (const auto& s : e.score) w.matrix(s);
  }
}

void FusedFilter::load(CheckpointReader& r, int dim) {
  load_information(r, "the fused filter's information", last_sum_, dim);
  load_estimate(r, "the fused filter's estimate", estimate_, dim);
  window_.clear();
  const std::size_t entries = r.count("the change detection window");
  for (std::size_t i = 0; i < entries; ++i) {
    WindowEntry e;
    const std::size_t sites = r.count("a window entry's sites");
    if (sites != static_cast<std::size_t>(dim / kBiasPerSite))
      r.fail("a window entry of another site count");
    e.fisher.resize(sites);
    e.score.resize(sites);
    for (auto& f : e.fisher) r.matrix("a window entry's Fisher information", f);
    for (auto& s : e.score) r.matrix("a window entry's score", s);
    window_.push_back(std::move(e));
  }
}

}  // namespace radreg::core
