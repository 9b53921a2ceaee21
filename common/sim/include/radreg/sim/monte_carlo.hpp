#pragma once
// Monte Carlo over a scenario: every run feeds its plots through a Registrar (the same engine as
// the live service) and the errors of the fused and per-target estimates are accumulated per
// step. Runs are spread over threads but summed in a fixed order, so the statistics do not
// depend on the thread count.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "radreg/core/estimator.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

struct MonteCarloOptions {
  int runs = 100;
  std::uint64_t seed = 1;
  core::EstimatorKind estimator = core::EstimatorKind::relinearized;
  int workers = 0;  // Registrar worker threads inside each run
  int threads = 1;  // runs executed in parallel
  bool dump = false;
  // Also every target's own estimate (the paper's per-target filters, eq. 6-9): its statistics
  // in MonteCarloResult::estimates and its rows in estimates.csv. Off, only "fused" is reported
  // and a run of a network of many targets costs far less (network-16: 3.5x faster).
  bool per_target = true;
  // Called in run order with the plots.csv and estimates.csv rows (no header, csv_formats.hpp)
  // of a block of runs.
  std::function<void(const std::string& plots_csv, const std::string& estimates_csv)> dump_sink;
  // Checked between runs: when it turns true the Monte Carlo stops and throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  // Called from worker threads with the number of runs finished.
  std::function<void(int finished, int total)> progress;
};

struct EstimateStatistics {
  std::string name;                // "fused" or "target/<id>"
  std::optional<TargetId> target;  // nothing for the fused estimate
  Eigen::MatrixXd squared_error;   // steps x 3N: sum over runs of (estimate - truth)^2
  // steps x 3N: sum over runs of (estimate - truth) / sd, 0 for a component fixed at 0
  Eigen::MatrixXd normalized_error;
  // steps x 5N: sum over runs of ((estimate - truth) / sd)^2, and the runs within 2 sd
  Eigen::MatrixXd squared_normalized_error;
  Eigen::MatrixXd within_two_sd;
  Eigen::VectorXd nees_sum;  // steps
  Eigen::VectorXd count;     // steps: runs that had this estimate at that step

  double rmse(int k, int column) const;  // k = 1..steps
  double mean_nees(int k) const;
  // The mean of (estimate - truth) / sd over the runs: 0 for an unbiased estimator, whose
  // standard error is 1 / sqrt(runs).
  double mean_normalized_error(int k, int column) const;
  // The mean of ((estimate - truth) / sd)^2 (1 for an honest sd), and the fraction of runs
  // within 2 sd (0.954 for an honest Gaussian estimate).
  double mean_squared_normalized_error(int k, int column) const;
  double fraction_within_two_sd(int k, int column) const;
};

// A bias step of the scenario as the runs saw it (change detection on).
struct StepReport {
  SiteId site;
  double t_s = 0.0;
  std::vector<double> detection_delay_s;  // per run that detected it: first detection - t_s
  // per run that detected it: when the stepped components were first back within 2 sd of the
  // truth (the estimate's sd just before the step), after t_s
  std::vector<double> reconverged_after_s;
  int missed = 0;  // runs without a detection of this site after the step
};

// Medians and 95th percentiles over the runs (NaN when no run has the value).
struct StepSummary {
  int detected = 0;
  int missed = 0;
  double delay_median_s = 0.0, delay_p95_s = 0.0;
  double reconverged_median_s = 0.0, reconverged_p95_s = 0.0;
};
StepSummary summarize(const StepReport& report);
// One line: in how many runs it was detected, the delay and the re-convergence.
std::string describe(const StepReport& report);

struct MonteCarloResult {
  std::vector<SiteId> sites;
  int estimated_dimension = 0;  // kBiasPerSite per site less the parameters their models fix
  int steps = 0;
  int runs = 0;
  std::vector<EstimateStatistics> estimates;  // fused first, then targets by id
  Eigen::MatrixXd crlb;                       // steps x 3N, sqrt(diag(J^-1))
  std::vector<StepReport> steps_seen;         // one per bias step of the scenario
  // Detected changes not following a step of their site, and the runs with one.
  int false_alarms = 0;
  int runs_with_false_alarm = 0;
  double event_hours = 0.0;  // runs x steps x period
  // False alarms per site per 24 h of event time.
  double false_alarms_per_site_day() const {
    return event_hours > 0.0
               ? false_alarms / (event_hours / 24.0 * static_cast<double>(sites.size()))
               : 0.0;
  }
  std::string changes_csv;  // every change detected (csv_formats.hpp), in run order
  const EstimateStatistics& fused() const { return estimates.front(); }
};

// Thrown when options.cancel turned true; `runs_done` runs had been merged (and dumped) by then.
struct Cancelled : std::runtime_error {
  explicit Cancelled(int done) : std::runtime_error("cancelled"), runs_done(done) {}
  int runs_done;
};

MonteCarloResult run_monte_carlo(const Scenario& scenario, const MonteCarloOptions& options);

}  // namespace radreg::sim
