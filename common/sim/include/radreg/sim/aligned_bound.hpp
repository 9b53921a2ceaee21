#pragma once
// The Cramér-Rao bound of asynchronous plots (docs/design.md §5.2). Each target's trajectory is
// taken as unknown but straight between the plots of its knot site (the fastest scanning site
// that sees it, as the engine chooses it): the nuisance parameters are the target's positions at
// the knot plots' times, and every other site's plot between two knot plots measures the
// position interpolated between them. The bias information is the Schur complement of the
// joint Fisher information of (bias, knot positions), eliminated knot by knot. This is computed
// from the plot model directly (polar = position seen from the site + bias + noise), not from
// the engine's co-observations, so it checks them.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "radreg/core/alignment.hpp"
#include "radreg/core/types.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

// The bound's variances (steps x 3N, row k-1 after step k) for the plots of one run, the
// estimate at step k holding the plots whose closing knot is stamped before the end of the
// epoch of step k.
Eigen::MatrixXd aligned_bound_variance(const Scenario& scenario,
                                       const std::vector<core::Plot>& plots);

}  // namespace radreg::sim
