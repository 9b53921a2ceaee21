#pragma once
// Registrars in shards: EpochInformation and FusedState, wire <-> engine (fusion.hpp).

#include <string>

#include "radreg.h"
#include "radreg/core/fusion.hpp"

namespace radreg::dds {

radreg::EpochInformation to_wire(const core::EpochInformation& part, const std::string& registrar);
// Throws std::invalid_argument naming the field whose shape does not fit the sites.
core::EpochInformation to_core(const radreg::EpochInformation& wire);
radreg::FusedState to_wire(const core::FusedState& state, const std::string& registrar);
core::FusedState to_core(const radreg::FusedState& wire);

}  // namespace radreg::dds
