#pragma once
// Biases that move (docs/design.md §4.4): a random walk of each site's bias, and a detector of
// sudden changes (a bias that jumped after maintenance).

#include <cstdint>

#include "radreg/core/types.hpp"

namespace radreg::core {

struct DriftSettings {
  // Each site's bias as a random walk of this sd per sqrt(s), per component (the same for every
  // site). Any component above 0 makes the fused estimate a Kalman filter with prediction
  // between epochs instead of a sum of information; all 0 (the default) keeps the bias constant.
  SiteBias process_noise{0.0, 0.0, 0.0, 0.0, 0.0};
  bool drifts() const {
    return process_noise.range_m > 0.0 || process_noise.azimuth_rad > 0.0 ||
           process_noise.elevation_rad > 0.0 || process_noise.range_gain > 0.0 ||
           process_noise.time_s > 0.0;
  }
};

struct ChangeDetectionSettings {
  // Off by default: it needs the fused estimate as a filter (as process noise does), which is
  // the sum of information only up to rounding.
  bool enabled = false;
  // A site's bias changed when the generalised likelihood ratio of a step in its parameters
  // (all of them, or one alone) from some onset among the last `window_epochs` fused epochs,
  // judged against the estimate at that onset, exceeds the chi-square quantile of `probability`
  // for that many degrees of freedom twice over (change_locator.hpp; docs/changes.md, where
  // 1 - 1e-6 gives about 0.2 false alarms per site per 24 h).
  int window_epochs = 60;
  double probability = 1.0 - 1e-6;
  // Then the estimate is run again from the onset with the site's covariance grown there by
  // these variances (sd^2): the plots since the onset inform the new bias only.
  SiteBias reinflate_sd{500.0, 0.005, 0.005, 1e-3, 1.0};
};

}  // namespace radreg::core
