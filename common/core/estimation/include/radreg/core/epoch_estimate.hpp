#pragma once
// What the engine estimates: per target and fused per closed epoch. The registrar, a shard's
// fusion node and the publication policy all speak in these values (registrar.hpp, fusion.hpp,
// publication_policy.hpp), so they live below all three.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "radreg/core/information.hpp"
#include "radreg/core/observability.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

// A co-observation is one target seen by 2 or more sites within the pairing tolerance: one
// pair measurement of eq. 8 for 2 sites, k - 1 stacked differences for k sites.
struct TargetEstimate {
  TargetId target_id = 0;
  Estimate estimate;
  int co_observations = 0;  // applied to this target since start
};

struct EpochEstimate {
  std::int64_t epoch_index = 0;
  std::int64_t stamp_ns = 0;           // end of the epoch
  std::vector<SiteId> sites;           // slot order: bias rows [3i, 3i+3) belong to sites[i]
  std::vector<BiasModel> bias_models;  // slot order: what each site estimates (the rest is 0)
  Estimate fused;
  std::size_t targets_used = 0;
  std::uint64_t co_observations_used = 0;  // since start
  std::uint64_t co_observations_in_epoch = 0;
  std::vector<TargetEstimate> targets;  // targets with new co-observations in this epoch, by id
  std::vector<SiteObservability> observability;  // per site, in slot order
  std::vector<TargetId> excluded_targets;        // failed their consistency test in this epoch
  // Sites whose bias changed, detected in this epoch (change detection on, change_locator.hpp):
  // one per site that stepped, all of one change sharing its onset and statistic. The estimate
  // was run again from the onset with their covariance re-inflated there.
  struct BiasChange {
    SiteId site;
    double statistic = 0.0;                   // the GLR of the located step (all its sites)
    std::int64_t onset_epoch = 0;             // the first epoch at the new bias
    std::int64_t onset_stamp_ns = 0;          // that epoch's start
    BiasVector step = BiasVector::Zero();     // the step's estimate from the onset
    BiasVector step_sd = BiasVector::Zero();  // its sd; 0 for a parameter the model fixes
    // The parameters that moved: bit k (BiasVector order) where |step| > 3 sd.
    std::uint8_t components = 0;
  };
  std::vector<BiasChange> bias_changes;
};

}  // namespace radreg::core
