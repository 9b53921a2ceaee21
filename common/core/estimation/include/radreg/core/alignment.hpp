#pragma once
// Time alignment of asynchronous plots (docs/design.md §4.3). Rotating radars never measure a
// target at the same instant: each target's plots are tied to the plots of one "knot" site
// (the site scanning fastest among those that see it), and every other site's plot taken
// between two knot plots is compared with the knot plots interpolated to its time. The
// alignment's uncertainty (the knot plots' noise through the interpolation weights, and a
// manoeuvre term) is in R, and the correlation between consecutive co-observations that share
// a knot plot is whitened away, so the information of the aligned co-observations is that of
// the plots with each target's positions at the knot times as the nuisance.

#include <cstdint>
#include <limits>

#include "radreg/core/types.hpp"

namespace radreg::core {

struct AlignmentSettings {
  // Off: plots are paired within the pairing tolerance as if simultaneous (the paper's model).
  bool enabled = true;
  // Two consecutive knot plots further apart than this are not interpolated between (the knot
  // site lost the target, or missed it too often); the plots between them are unpaired.
  std::int64_t max_gap_ns = 30'000'000'000;
  // The sd of a target's acceleration, per axis: interpolating between knot plots t1 < t < t2
  // errs by a (t - t1)(t2 - t) / 2, which enters R (0 for targets known to fly straight).
  double manoeuvre_accel_mps2 = 1.0;
};

// The order in which sites are preferred as a target's knot site: the shortest declared scan
// period first, sites that declare none last (the lowest slot decides ties).
inline double knot_preference_of(const SiteDescriptor& site) {
  return site.scan_period_s > 0.0 ? site.scan_period_s : std::numeric_limits<double>::infinity();
}

}  // namespace radreg::core
