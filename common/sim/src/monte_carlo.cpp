#include "radreg/sim/monte_carlo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "radreg/core/registrar.hpp"
#include "radreg/sim/aligned_bound.hpp"
#include "radreg/sim/crlb.hpp"
#include "radreg/sim/csv_formats.hpp"
#include "radreg/sim/plot_generator.hpp"
#include "radreg/sim/statistics.hpp"

namespace radreg::sim {
namespace {

using core::EpochEstimate;
using core::Estimate;
using core::Plot;
using core::Registrar;
using core::TargetEstimate;

constexpr int kRunsPerBlock = 10;

struct Block {
  std::vector<EstimateStatistics> stats;
  std::vector<StepReport> steps_seen;
  int false_alarms = 0;
  int runs_with_false_alarm = 0;
  std::string changes_csv;
  Eigen::MatrixXd bound_variance_sum;  // asynchronous scans: the sum of every run's bound
  std::string plots_csv;
  std::string estimates_csv;
};

std::vector<EstimateStatistics> empty_statistics(const Scenario& sc, bool per_target) {
  const int n = core::kBiasPerSite * static_cast<int>(sc.sites.size());
  std::vector<EstimateStatistics> stats;
  auto make = [&](std::string name, std::optional<TargetId> target) {
    EstimateStatistics s;
    s.name = std::move(name);
    s.target = target;
    s.squared_error = Eigen::MatrixXd::Zero(sc.steps, n);
    s.normalized_error = Eigen::MatrixXd::Zero(sc.steps, n);
    s.squared_normalized_error = Eigen::MatrixXd::Zero(sc.steps, n);
    s.within_two_sd = Eigen::MatrixXd::Zero(sc.steps, n);
    s.nees_sum = Eigen::VectorXd::Zero(sc.steps);
    s.count = Eigen::VectorXd::Zero(sc.steps);
    stats.push_back(std::move(s));
  };
  make("fused", std::nullopt);
  if (!per_target) return stats;
  std::vector<TargetId> ids;
  for (const auto& t : sc.targets) ids.push_back(t.id);
  std::sort(ids.begin(), ids.end());
  for (TargetId id : ids) make("target/" + std::to_string(id), id);
  return stats;
}

std::vector<StepReport> empty_steps(const Scenario& sc) {
  std::vector<StepReport> out;
  for (const ScenarioSite& site : sc.sites) {
    for (const BiasStep& step : site.bias_steps)
      out.push_back({site.descriptor.site_id, step.t_s, {}, {}, 0});
  }
  return out;
}

void record(EstimateStatistics& s, int k, const Estimate& e, const Eigen::VectorXd& truth) {
  const Eigen::VectorXd error = e.bias - truth;
  s.squared_error.row(k - 1) += error.cwiseAbs2().transpose();
  for (Eigen::Index c = 0; c < error.size(); ++c) {
    const double variance = e.covariance(c, c);
    if (variance <= 0.0) continue;
    const double z = error[c] / std::sqrt(variance);
    s.normalized_error(k - 1, c) += z;
    s.squared_normalized_error(k - 1, c) += z * z;
    if (std::abs(z) <= 2.0) s.within_two_sd(k - 1, c) += 1.0;
  }
  s.nees_sum[k - 1] += nees(error, e.covariance);
  s.count[k - 1] += 1.0;
}

// Change detection against the scenario's steps: the delay of the first detection of the
// stepped site after each step, and when the stepped components settled within 2 sd.
void record_steps(const Scenario& sc, const std::vector<EpochEstimate>& epochs,
                  const std::vector<PlotGenerator>& generators, Block& block) {
  const double half_epoch_s = 0.5 * sc.period_s;
  std::size_t index = 0;
  // Per epoch and change: whether it is the first detection of its site after a step.
  std::vector<std::vector<bool>> explained;
  for (const EpochEstimate& e : epochs) explained.emplace_back(e.bias_changes.size(), false);
  for (std::size_t i = 0; i < sc.sites.size(); ++i) {
    const ScenarioSite& site = sc.sites[i];
    for (std::size_t n = 0; n < site.bias_steps.size(); ++n, ++index) {
      const BiasStep& step = site.bias_steps[n];
      const double next_t = n + 1 < site.bias_steps.size() ? site.bias_steps[n + 1].t_s : 1e300;
      StepReport& report = block.steps_seen[index];
      std::optional<double> detected;
      for (std::size_t j = 0; j < epochs.size() && !detected; ++j) {
        const double t = static_cast<double>(epochs[j].epoch_index) * sc.period_s;
        if (t < step.t_s - half_epoch_s || t >= next_t) continue;
        for (std::size_t c = 0; c < epochs[j].bias_changes.size(); ++c) {
          if (epochs[j].bias_changes[c].site == site.descriptor.site_id) {
            detected = t - step.t_s;
            explained[j][c] = true;
          }
        }
      }
      if (detected) {
        report.detection_delay_s.push_back(*detected);
      } else {
        ++report.missed;
      }
      // Re-converged: the first epoch after the detection whose stepped components are within
      // 2 sd of the truth, the sd being the estimate's just before the step (its accuracy then).
      std::optional<Eigen::VectorXd> sd_before;
      std::optional<double> back;
      for (const EpochEstimate& e : epochs) {
        const double t = static_cast<double>(e.epoch_index) * sc.period_s;
        if (t < step.t_s) {
          sd_before = e.fused.covariance.diagonal().cwiseSqrt();
          continue;
        }
        if (!detected || !sd_before || t < step.t_s + *detected || t >= next_t) continue;
        const core::BiasVector truth_v = core::bias_vector_of(generators[i].true_bias_at(t));
        const core::BiasVector moved = core::bias_vector_of(step.change);
        bool within = true;
        for (int c = 0; c < core::kBiasPerSite; ++c) {
          if (moved[c] == 0.0) continue;
          const int col = core::kBiasPerSite * static_cast<int>(i) + c;
          if (std::abs(e.fused.bias[col] - truth_v[c]) > 2.0 * (*sd_before)[col]) within = false;
        }
        if (within) {
          back = t - step.t_s;
          break;
        }
      }
      if (back) report.reconverged_after_s.push_back(*back);
    }
  }
  int false_alarms = 0;
  for (const auto& epoch : explained) {
    for (bool ok : epoch) false_alarms += ok ? 0 : 1;
  }
  block.false_alarms += false_alarms;
  if (false_alarms > 0) ++block.runs_with_false_alarm;
}

void run_one(const Scenario& sc, const MonteCarloOptions& opt, int run, Block& block) {
  core::RegistrarConfig cfg = registrar_config_for(sc);
  cfg.estimator = opt.estimator;
  cfg.workers = opt.workers;
  cfg.per_target_estimates = opt.per_target;
  std::vector<EpochEstimate> epochs;
  Registrar registrar(cfg, [&](const EpochEstimate& e) { epochs.push_back(e); });
  std::vector<PlotGenerator> generators;
  for (std::size_t i = 0; i < sc.sites.size(); ++i) {
    registrar.register_site(sc.sites[i].descriptor);
    generators.emplace_back(sc, opt.seed, run, static_cast<int>(i));
  }
  const bool aligned_bound = !sc.scans_synchronous();
  std::vector<Plot> plots;
  for (int k = 1; k <= sc.steps; ++k) {
    for (auto& g : generators) {
      for (const Plot& p : g.step(k)) {
        if (opt.dump) append_plot_row(block.plots_csv, run, k, p);
        if (aligned_bound) plots.push_back(p);
        registrar.submit(p);
      }
    }
  }
  registrar.flush();
  if (aligned_bound) block.bound_variance_sum += aligned_bound_variance(sc, plots);

  // The truth at step k: every site's bias at t = k * period (it moves with drift and steps).
  Eigen::VectorXd truth = sc.true_bias_vector();
  const auto truth_at = [&](int k) {
    for (std::size_t i = 0; i < generators.size(); ++i) {
      truth.segment<core::kBiasPerSite>(core::kBiasPerSite * static_cast<int>(i)) =
          core::bias_vector_of(generators[i].true_bias_at(k * sc.period_s));
    }
  };
  const std::vector<SiteId> sites = registrar.site_ids();
  record_steps(sc, epochs, generators, block);
  for (const EpochEstimate& e : epochs) append_change_rows(block.changes_csv, run, e);
  std::map<TargetId, std::size_t> index;  // target -> position in block.stats
  for (std::size_t i = 1; i < block.stats.size(); ++i) index[*block.stats[i].target] = i;
  std::vector<std::optional<Estimate>> current(block.stats.size());
  std::size_t next = 0;
  for (int k = 1; k <= sc.steps; ++k) {
    // The estimate at step k is the one of the last epoch closed at or before k.
    while (next < epochs.size() && epochs[next].epoch_index <= k) {
      current[0] = epochs[next].fused;
      for (const TargetEstimate& t : epochs[next].targets)
        current[index.at(t.target_id)] = t.estimate;
      ++next;
    }
    if (sc.biases_move()) truth_at(k);
    for (std::size_t i = 0; i < current.size(); ++i) {
      if (!current[i]) continue;
      record(block.stats[i], k, *current[i], truth);
      if (opt.dump)
        append_estimate_rows(block.estimates_csv, run, k, block.stats[i].name, sites, *current[i]);
    }
  }
}

}  // namespace

StepSummary summarize(const StepReport& report) {
  const auto quantile = [](std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const auto at = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
    return v[std::min(at, v.size() - 1)];
  };
  StepSummary out;
  out.detected = static_cast<int>(report.detection_delay_s.size());
  out.missed = report.missed;
  out.delay_median_s = quantile(report.detection_delay_s, 0.5);
  out.delay_p95_s = quantile(report.detection_delay_s, 0.95);
  out.reconverged_median_s = quantile(report.reconverged_after_s, 0.5);
  out.reconverged_p95_s = quantile(report.reconverged_after_s, 0.95);
  return out;
}

std::string describe(const StepReport& step) {
  const StepSummary s = summarize(step);
  return fmt::format(
      "bias step of site {} at {} s: detected in {} of {} runs, {:.1f} s after it (median; 95 %: "
      "{:.1f} s); within 2 sd again {:.1f} s after it (median; 95 %: {:.1f} s)",
      step.site, step.t_s, s.detected, s.detected + s.missed, s.delay_median_s, s.delay_p95_s,
      s.reconverged_median_s, s.reconverged_p95_s);
}

double EstimateStatistics::rmse(int k, int column) const {
  const double n = count[k - 1];
  return n > 0 ? std::sqrt(squared_error(k - 1, column) / n) : std::nan("");
}

double EstimateStatistics::mean_normalized_error(int k, int column) const {
  const double n = count[k - 1];
  return n > 0 ? normalized_error(k - 1, column) / n : std::nan("");
}

double EstimateStatistics::mean_squared_normalized_error(int k, int column) const {
  const double n = count[k - 1];
  return n > 0 ? squared_normalized_error(k - 1, column) / n : std::nan("");
}

double EstimateStatistics::fraction_within_two_sd(int k, int column) const {
  const double n = count[k - 1];
  return n > 0 ? within_two_sd(k - 1, column) / n : std::nan("");
}

double EstimateStatistics::mean_nees(int k) const {
  const double n = count[k - 1];
  return n > 0 ? nees_sum[k - 1] / n : std::nan("");
}

MonteCarloResult run_monte_carlo(const Scenario& sc, const MonteCarloOptions& opt) {
  MonteCarloResult result;
  for (const auto& s : sc.sites) result.sites.push_back(s.descriptor.site_id);
  result.estimated_dimension = sc.estimated_dimension();
  result.steps = sc.steps;
  result.runs = opt.runs;
  result.event_hours = static_cast<double>(opt.runs) * sc.steps * sc.period_s / 3600.0;
  result.estimates = empty_statistics(sc, opt.per_target);
  result.steps_seen = empty_steps(sc);
  const bool aligned_bound = !sc.scans_synchronous();
  if (!aligned_bound) result.crlb = crlb_sd(sc);
  Eigen::MatrixXd bound_variance_sum =
      Eigen::MatrixXd::Zero(sc.steps, core::kBiasPerSite * static_cast<int>(sc.sites.size()));

  const int blocks = (opt.runs + kRunsPerBlock - 1) / kRunsPerBlock;
  std::vector<std::optional<Block>> done(static_cast<std::size_t>(blocks));
  std::mutex merge_mutex;
  int next_merge = 0;
  std::atomic<int> next_block{0};
  std::atomic<int> finished{0};
  std::exception_ptr failure;

  auto worker = [&] {
    try {
      for (int b = next_block++; b < blocks; b = next_block++) {
        Block block;
        block.stats = empty_statistics(sc, opt.per_target);
        block.steps_seen = empty_steps(sc);
        block.bound_variance_sum =
            Eigen::MatrixXd::Zero(sc.steps, core::kBiasPerSite * static_cast<int>(sc.sites.size()));
        const int first = b * kRunsPerBlock;
        const int last = std::min(opt.runs, first + kRunsPerBlock);
        for (int run = first; run < last; ++run) {
          if (opt.cancel != nullptr && opt.cancel->load()) throw Cancelled(0);
          run_one(sc, opt, run, block);
          const int f = ++finished;
          if (opt.progress) opt.progress(f, opt.runs);
        }
        std::lock_guard lock(merge_mutex);
        done[static_cast<std::size_t>(b)] = std::move(block);
        // Merge in block order: the sums then do not depend on which thread ran what.
        while (next_merge < blocks && done[static_cast<std::size_t>(next_merge)]) {
          Block& ready = *done[static_cast<std::size_t>(next_merge)];
          for (std::size_t i = 0; i < result.estimates.size(); ++i) {
            result.estimates[i].squared_error += ready.stats[i].squared_error;
            result.estimates[i].normalized_error += ready.stats[i].normalized_error;
            result.estimates[i].squared_normalized_error += ready.stats[i].squared_normalized_error;
            result.estimates[i].within_two_sd += ready.stats[i].within_two_sd;
            result.estimates[i].nees_sum += ready.stats[i].nees_sum;
            result.estimates[i].count += ready.stats[i].count;
          }
          bound_variance_sum += ready.bound_variance_sum;
          for (std::size_t i = 0; i < result.steps_seen.size(); ++i) {
            auto& to = result.steps_seen[i];
            const auto& from = ready.steps_seen[i];
            to.detection_delay_s.insert(to.detection_delay_s.end(), from.detection_delay_s.begin(),
                                        from.detection_delay_s.end());
            to.reconverged_after_s.insert(to.reconverged_after_s.end(),
                                          from.reconverged_after_s.begin(),
                                          from.reconverged_after_s.end());
            to.missed += from.missed;
          }
          result.false_alarms += ready.false_alarms;
          result.runs_with_false_alarm += ready.runs_with_false_alarm;
          result.changes_csv += ready.changes_csv;
          if (opt.dump && opt.dump_sink) opt.dump_sink(ready.plots_csv, ready.estimates_csv);
          done[static_cast<std::size_t>(next_merge)].reset();
          ++next_merge;
        }
      }
    } catch (...) {
      std::lock_guard lock(merge_mutex);
      if (!failure) failure = std::current_exception();
      next_block = blocks;
    }
  };
  const int threads = std::max(1, std::min(opt.threads, blocks));
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  pool.clear();
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const Cancelled&) {
      throw Cancelled(std::min(opt.runs, next_merge * kRunsPerBlock));
    }
  }
  // The bound of the mean squared error over runs whose plot times differ: the mean of the
  // runs' bound variances.
  if (aligned_bound) result.crlb = (bound_variance_sum / opt.runs).cwiseSqrt();
  return result;
}

}  // namespace radreg::sim
