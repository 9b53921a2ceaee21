#pragma once
// Wire types (generated from idl/radreg.idl) <-> engine types.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "radreg.h"
#include "radreg/core/registrar.hpp"
#include "radreg/core/types.hpp"

namespace radreg::dds {

// A matrix as the wire's row-major sequence<double>.
std::vector<double> row_major(const Eigen::MatrixXd& m);

core::Plot to_core(const radreg::Plot& p);
radreg::Plot to_wire(const core::Plot& p);
// A batch's plots appended to `out`, plot k with sequence first_sequence_number + k.
void append_plots(const radreg::PlotBatch& batch, std::vector<core::Plot>& out);
// Plots of one site and incarnation with consecutive sequence numbers as one batch (the site's
// PlotBatcher makes them so); throws std::invalid_argument for any other.
// An adsb site's plots go as `positions`, a radar's as `plots`.
radreg::PlotBatch to_wire_batch(std::span<const core::Plot> plots,
                                core::SiteKind kind = core::SiteKind::radar_3d);
core::SiteDescriptor to_core(const radreg::SiteDescriptor& s);
radreg::SiteDescriptor to_wire(const core::SiteDescriptor& s);

// The fused estimate as published on radreg/bias (publication fields left for the caller).
radreg::BiasEstimate to_wire(const core::EpochEstimate& e, const std::string& estimator);
radreg::TargetBias to_wire(const core::TargetEstimate& t, const std::vector<core::SiteId>& sites,
                           std::int64_t stamp_ns, const std::vector<core::BiasModel>& models = {});

}  // namespace radreg::dds
