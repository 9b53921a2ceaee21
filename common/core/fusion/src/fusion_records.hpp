#pragma once
// Checkpoint records of what the fusion holds, shared by the Registrar's checkpoint and the
// fusion node's: an epoch's estimate and a shard's part of an epoch.

#include <optional>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/epoch_estimate.hpp"
#include "radreg/core/fusion.hpp"

namespace radreg::core {

void save_epoch(const EpochEstimate& e, CheckpointWriter& w);
EpochEstimate load_epoch(CheckpointReader& r);
void save_part(const EpochInformation& p, CheckpointWriter& w);
// Throws CheckpointError (r.fail) for a part of another dimension than `expected_dim` (none:
// the part's own, a part of a shard that has fewer sites than the fusion).
EpochInformation load_part(CheckpointReader& r, std::optional<int> expected_dim);

}  // namespace radreg::core
