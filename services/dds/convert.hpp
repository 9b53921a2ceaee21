#pragma once
// Wire types (generated from idl/radreg.idl) <-> engine types.

#include <cstdint>
#include <string>
#include <vector>

#include "radreg.h"
#include "radreg/core/registrar.hpp"
#include "radreg/core/types.hpp"

namespace radreg::dds {

core::Plot to_core(const radreg::Plot& p);
radreg::Plot to_wire(const core::Plot& p);
core::SiteDescriptor to_core(const radreg::SiteDescriptor& s);
radreg::SiteDescriptor to_wire(const core::SiteDescriptor& s);

// The fused estimate as published on radreg/bias (publication fields left for the caller).
radreg::BiasEstimate to_wire(const core::EpochEstimate& e, const std::string& estimator);
radreg::TargetBias to_wire(const core::TargetEstimate& t, const std::vector<core::SiteId>& sites,
                           std::int64_t stamp_ns);

}  // namespace radreg::dds
