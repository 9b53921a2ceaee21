#pragma once
// The fused estimate as a Kalman filter in information form (docs/design.md §4.4), used when
// the biases may move: between epochs the covariance grows by the random walk's Q dt; each
// epoch adds the information its co-observations brought (the change of the sum over targets).
// With change detection, the last epochs are kept: their evidence of a step (every co-observation
// formed, those the gate refused too: after a step the gate refuses the very co-observations
// that show it) locates a change (change_locator.hpp), and the filter is run again from its
// onset with the stepped sites' covariance re-inflated there, so that what was learnt from
// plots at the new bias is not taken for the old one.

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "radreg/core/change_evidence.hpp"
#include "radreg/core/change_locator.hpp"
#include "radreg/core/checkpoint.hpp"
#include "radreg/core/drift.hpp"
#include "radreg/core/information.hpp"

namespace radreg::core {

struct DetectedChange {
  std::int64_t onset_epoch = 0;  // the first epoch at the new bias
  LocatedChange located;
};

class FusedFilter {
 public:
  FusedFilter(const DriftSettings& drift, const ChangeDetectionSettings& detection);

  // Starts from the prior (and again after a site registration, keeping what it has).
  void resize(const Prior& prior);
  // One epoch: `target_sum` is every target's information so far (without the prior), the
  // epoch ends `dt_s` after the previous one; the epoch's evidence of a step (empty: none) and
  // per site whether it is informed enough to test. Returns the change located in it, if any.
  std::optional<DetectedChange> update(std::int64_t epoch, const Information& target_sum,
                                       double dt_s, const ChangeEvidence& evidence,
                                       const std::vector<bool>& testable);
  const Estimate& estimate() const { return estimate_; }

  // Checkpoint: what it learnt (the settings come from the config); load throws
  // CheckpointError.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r, int dim);

 private:
  // One epoch of the window: enough to run it again (memory: 3 (5N)^2 doubles per epoch).
  struct WindowEpoch {
    std::int64_t epoch = 0;
    double dt_s = 0.0;
    Estimate before;  // the estimate it started from, with the re-inflation of a change there
    Information gained;
    ChangeEvidence evidence;
  };

  Estimate step(const Estimate& from, double dt_s, const Information& gained) const;
  // The re-inflation of the sites that stepped, as a covariance to add.
  Eigen::MatrixXd reinflation(const std::vector<int>& slots) const;

  // The latest change while its onset is the window's first epoch: reviewed every epoch
  // (review_blame) from the estimate it had before the re-inflation.
  struct Review {
    std::int64_t onset_epoch = 0;
    Estimate before;
    std::vector<int> slots;
  };
  // Runs the window again from its first epoch, `before` with these sites re-inflated.
  void run_window_again(const Estimate& before, const std::vector<int>& slots);

  DriftSettings drift_;
  ChangeDetectionSettings detection_;
  Information last_sum_;
  Estimate estimate_;
  std::deque<WindowEpoch> window_;
  std::optional<Review> review_;
  std::vector<int> fixed_;  // the prior's fixed rows
  ChangeTest test_;         // thresholds from the settings, rows and walk from the prior
};

}  // namespace radreg::core
