#pragma once
// The fused estimate as a Kalman filter in information form (docs/design.md §4.4), used when
// the biases may move: between epochs the covariance grows by the random walk's Q dt; each
// epoch adds the information its co-observations brought (the change of the sum over targets);
// a windowed generalised likelihood ratio per site on the innovations of every co-observation
// formed (those the gate refused too: after a step the gate refuses the very co-observations
// that show it) detects a step, and the site's covariance is re-inflated.

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <vector>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/drift.hpp"
#include "radreg/core/information.hpp"

namespace radreg::core {

struct DetectedChange {
  int slot = 0;
  double statistic = 0.0;  // the GLR, chi-square(the site's estimated parameters) if no change
};

class FusedFilter {
 public:
  FusedFilter(const DriftSettings& drift, const ChangeDetectionSettings& detection);

  // Starts from the prior (and again after a site registration, keeping what it has).
  void resize(const Prior& prior);
  // One epoch: `target_sum` is every target's information so far (without the prior), the
  // epoch ends `dt_s` after the previous one; per site, the epoch's evidence of a step in its
  // bias (gate.hpp: add_change_evidence) and whether the site is informed enough to test.
  // Returns the changes detected in it.
  std::vector<DetectedChange> update(const Information& target_sum, double dt_s,
                                     const std::vector<SiteFisher>& change_fisher,
                                     const std::vector<BiasVector>& change_score,
                                     const std::vector<bool>& testable);
  const Estimate& estimate() const { return estimate_; }

  // Checkpoint: what it learnt (the settings come from the config); load throws
  // CheckpointError.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r, int dim);

 private:
  struct WindowEntry {
    std::vector<SiteFisher> fisher;
    std::vector<BiasVector> score;
  };

  DriftSettings drift_;
  ChangeDetectionSettings detection_;
  Information last_sum_;
  Estimate estimate_;
  std::deque<WindowEntry> window_;
  std::vector<int> fixed_;  // the prior's fixed rows
  std::vector<double> threshold_by_dof_;
};

}  // namespace radreg::core
