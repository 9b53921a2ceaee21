#pragma once
// Where and when a bias changed (docs/changes.md): a generalised likelihood ratio over the
// epochs of a window of change evidence (change_evidence.hpp), maximised over the onset (the
// first epoch at the new bias) and over the sites that stepped. The evidence since an onset is
// judged against the estimate the filter had then (b, P): it is of a step delta in rows E when
// its score s = vector - fisher b has mean F E delta beyond its spread F + F P F. In
// information form, with A = F + P^-1,
//   u = s - F A^-1 s,   W = F - F A^-1 F,   GLR = u_E^T W_EE^-1 u_E   (chi-square(|E|) if none),
// and the step's estimate is W_EE^-1 u_E with covariance W_EE^-1. Judged against the estimate
// of each epoch instead, the estimate's own pull towards the new bias hid part of the step.
// The single site that best
// explains the window's innovations is blamed first; another site is added only while it
// explains significantly more than the sites already blamed (the GLR's increment against the
// chi-square quantile of its parameters). Comparing hypotheses on the joint evidence, cross
// terms included, is what keeps a step of one site from being blamed on the site its plots are
// compared with.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "radreg/core/change_evidence.hpp"
#include "radreg/core/information.hpp"

namespace radreg::core {

struct LocatedChange {
  std::size_t onset = 0;    // index in the window of the first epoch at the new bias
  std::vector<int> slots;   // the sites that stepped, ascending
  double statistic = 0.0;   // the GLR of that step from that onset
  Eigen::VectorXd step;     // 5N: the step's estimate from the onset (0 elsewhere)
  Eigen::VectorXd step_sd;  // 5N: its sd (0 elsewhere)
  // The onsets the window cannot tell from `onset` (its own included), each with its weight
  // exp(GLR / 2) normalised to a sum of 1: those within 2 ln 1000 of the largest GLR.
  struct Onset {
    std::size_t index = 0;
    double weight = 0.0;
  };
  std::vector<Onset> plausible_onsets;
};

// One epoch of the window: its evidence, the estimate it started from, its length.
struct ChangeWindowEpoch {
  const ChangeEvidence* evidence = nullptr;
  const Estimate* before = nullptr;
  double dt_s = 0.0;
};

struct ChangeTest {
  // threshold[d]: the GLR beyond which a step in d parameters is declared (d = 1..5).
  std::vector<double> threshold;
  // add_threshold[d]: once a change is declared, another site of d parameters is blamed with it
  // when its GLR's increment passes this (a test per change, not per epoch: chi-square 99.9 %).
  std::vector<double> add_threshold;
  std::vector<int> fixed;      // rows the prior fixes (sorted): never tested
  std::vector<bool> testable;  // per site: informed enough to be tested
  // 5N: the random walk's variance per second (empty: none), which spreads the bias over the
  // window under no change as well.
  Eigen::VectorXd walk_variance_per_s;
  std::size_t window_epochs = 1;  // the window's length when full
  // A change is isolated when every set of as many sites with one swapped has a GLR smaller by
  // this.
  double isolation_margin = 10.0;
  // A change is declared when its GLR is this many times its threshold (or its onset would
  // leave the window).
  double confirm = 2.0;
};

// The window's evidence, oldest first. Nothing if no site's step from any onset passes.
std::optional<LocatedChange> locate_change(std::span<const ChangeWindowEpoch> window,
                                           const ChangeTest& test);

// After a change is declared the evidence since its onset keeps growing, and a wrong blame
// shows: the sites blamed (`blamed`) are judged again from the same onset (the window's first
// epoch) against the estimate before their re-inflation (`before`), and every set of as many
// sites with one swapped. A set whose GLR exceeds theirs by the isolation margin is returned
// (onset 0); nothing while the blamed sites still explain the window best.
std::optional<LocatedChange> review_blame(std::span<const ChangeWindowEpoch> window,
                                          const Estimate& before, const std::vector<int>& blamed,
                                          const ChangeTest& test);

}  // namespace radreg::core
