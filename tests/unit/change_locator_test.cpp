// The change locator on evidence built by hand: three sites whose pairs are measured as linear
// differences of their biases plus each site's own absolute term, a step of one or two sites
// from a known epoch. The located sites, the onset and the step's estimate are those of the
// data; a window without a step locates nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "radreg/core/change_locator.hpp"
#include "radreg/core/chi_square.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {
namespace {

constexpr int kSites = 3;
constexpr int kDim = kBiasPerSite * kSites;

// Only range and azimuth estimated: rows 2, 3, 4 of each site fixed.
std::vector<int> fixed_rows() {
  std::vector<int> f;
  for (int s = 0; s < kSites; ++s)
    for (int k = 2; k < kBiasPerSite; ++k) f.push_back(kBiasPerSite * s + k);
  return f;
}

struct Window {
  std::vector<ChangeEvidence> evidence;
  std::vector<Estimate> before;
  std::vector<ChangeWindowEpoch> epochs() const {
    std::vector<ChangeWindowEpoch> out;
    for (std::size_t j = 0; j < evidence.size(); ++j)
      out.push_back({&evidence[j], &before[j], 1.0});
    return out;
  }
};

// `epochs` epochs of measurements of the true bias `truth` (which steps by `step` from epoch
// `onset` on), against an estimate that stays at the old bias with sd `prior_sd`.
Window make_window(int epochs, int onset, const Eigen::VectorXd& step, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::vector<int> fixed = fixed_rows();
  Window w;
  Estimate e;
  e.bias = Eigen::VectorXd::Zero(kDim);
  e.covariance = Eigen::MatrixXd::Identity(kDim, kDim) * 0.01;
  for (int r : fixed) e.covariance(r, r) = 0.0;
  // Each epoch: every pair's difference of each estimated parameter, and each site's own, with
  // unit noise.
  std::vector<Eigen::RowVectorXd> rows;
  for (int k = 0; k < 2; ++k) {
    for (int a = 0; a < kSites; ++a) {
      Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(kDim);
      g[kBiasPerSite * a + k] = 0.3;
      rows.push_back(g);
      for (int b = a + 1; b < kSites; ++b) {
        Eigen::RowVectorXd d = Eigen::RowVectorXd::Zero(kDim);
        d[kBiasPerSite * a + k] = 1.0;
        d[kBiasPerSite * b + k] = -1.0;
        rows.push_back(d);
      }
    }
  }
  for (int j = 0; j < epochs; ++j) {
    const Eigen::VectorXd truth = j >= onset ? step : Eigen::VectorXd::Zero(kDim);
    ChangeEvidence ev;
    ev.reset(kDim);
    for (const auto& g : rows) {
      const double d = g.dot(truth) + noise(rng);
      ev.fisher += g.transpose() * g;
      ev.vector += g.transpose() * d;
    }
    w.evidence.push_back(ev);
    w.before.push_back(e);
  }
  return w;
}

ChangeTest make_test(int epochs) {
  ChangeTest t;
  for (int dof = 0; dof <= kBiasPerSite; ++dof)
    t.threshold.push_back(chi_square_quantile(std::max(dof, 1), 1.0 - 1e-6));
  for (int dof = 0; dof <= kBiasPerSite; ++dof)
    t.add_threshold.push_back(chi_square_quantile(std::max(dof, 1), 0.999));
  t.fixed = fixed_rows();
  t.testable.assign(kSites, true);
  t.window_epochs = static_cast<std::size_t>(epochs);
  return t;
}

TEST(ChangeLocator, NothingWithoutAStep) {
  int located = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const Window w = make_window(40, 1000, Eigen::VectorXd::Zero(kDim), seed);
    const auto epochs = w.epochs();
    if (locate_change(epochs, make_test(40))) ++located;
  }
  EXPECT_EQ(located, 0);
}

TEST(ChangeLocator, AStepOfOneSiteIsBlamedOnItFromItsOnset) {
  Eigen::VectorXd step = Eigen::VectorXd::Zero(kDim);
  step[kBiasPerSite * 1 + 0] = 1.5;   // site 1's range
  step[kBiasPerSite * 1 + 1] = -1.0;  // and azimuth
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Window w = make_window(40, 20, step, seed);
    const auto epochs = w.epochs();
    const auto c = locate_change(epochs, make_test(40));
    ASSERT_TRUE(c) << "seed " << seed;
    EXPECT_EQ(c->slots, std::vector<int>{1}) << "seed " << seed;
    EXPECT_NEAR(static_cast<double>(c->onset), 20.0, 2.0) << "seed " << seed;
    // The step's estimate within 4 sd of the truth, 0 where nothing is estimated.
    for (int r = kBiasPerSite; r < 2 * kBiasPerSite; ++r) {
      if (c->step_sd[r] == 0.0) {
        EXPECT_EQ(c->step[r], 0.0);
        continue;
      }
      EXPECT_NEAR(c->step[r], step[r], 4.0 * c->step_sd[r]) << "seed " << seed << " row " << r;
    }
    EXPECT_EQ(c->step.segment<kBiasPerSite>(0).norm(), 0.0);
  }
}

TEST(ChangeLocator, StepsOfTwoSitesAreBlamedOnBoth) {
  Eigen::VectorXd step = Eigen::VectorXd::Zero(kDim);
  step[0] = 2.0;                      // site 0's range
  step[kBiasPerSite * 2 + 1] = -2.0;  // site 2's azimuth
  int both = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Window w = make_window(40, 10, step, seed);
    const auto epochs = w.epochs();
    const auto c = locate_change(epochs, make_test(40));
    if (c && c->slots == std::vector<int>{0, 2}) ++both;
    if (c) {
      EXPECT_EQ(std::count(c->slots.begin(), c->slots.end(), 1), 0) << "seed " << seed;
    }
  }
  EXPECT_GE(both, 18);
}

TEST(ChangeLocator, AnUntestableSiteIsNotBlamed) {
  Eigen::VectorXd step = Eigen::VectorXd::Zero(kDim);
  step[kBiasPerSite * 1] = 2.0;
  const Window w = make_window(40, 20, step, 7);
  ChangeTest t = make_test(40);
  t.testable[1] = false;
  const auto epochs = w.epochs();
  const auto c = locate_change(epochs, t);
  if (c) {
    EXPECT_EQ(std::count(c->slots.begin(), c->slots.end(), 1), 0);
  }
}

// The onsets reported as plausible hold the located one, have weights that sum to 1, and the
// located onset (the GLR's largest for the blamed sites) has the largest weight.
TEST(ChangeLocator, ThePlausibleOnsetsHoldTheLocatedOneWithTheLargestWeight) {
  Eigen::VectorXd step = Eigen::VectorXd::Zero(kDim);
  step[kBiasPerSite * 1 + 0] = 1.5;
  step[kBiasPerSite * 1 + 1] = -1.0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Window w = make_window(40, 20, step, seed);
    const auto epochs = w.epochs();
    const auto c = locate_change(epochs, make_test(40));
    ASSERT_TRUE(c) << "seed " << seed;
    double total = 0.0, largest = 0.0, at_onset = -1.0;
    for (const LocatedChange::Onset& o : c->plausible_onsets) {
      total += o.weight;
      largest = std::max(largest, o.weight);
      if (o.index == c->onset) at_onset = o.weight;
    }
    EXPECT_NEAR(total, 1.0, 1e-12) << "seed " << seed;
    EXPECT_EQ(at_onset, largest) << "seed " << seed;
  }
}

// A change blamed on the wrong site is put right by the review once the window says so: site 1
// stepped, site 2 was blamed; the evidence since the onset names site 1. Blamed on site 1, the
// review leaves it.
TEST(ChangeLocator, TheReviewPutsAWrongBlameRight) {
  Eigen::VectorXd step = Eigen::VectorXd::Zero(kDim);
  step[kBiasPerSite * 1 + 0] = 1.5;
  step[kBiasPerSite * 1 + 1] = -1.0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Window w = make_window(30, 0, step, seed);  // the window begins at the onset
    const auto epochs = w.epochs();
    const ChangeTest t = make_test(30);
    const auto revised = review_blame(epochs, w.before.front(), {2}, t);
    ASSERT_TRUE(revised) << "seed " << seed;
    EXPECT_EQ(revised->slots, std::vector<int>{1}) << "seed " << seed;
    EXPECT_EQ(revised->onset, 0u);
    EXPECT_GT(revised->statistic, 0.0);
    EXPECT_FALSE(review_blame(epochs, w.before.front(), {1}, t)) << "seed " << seed;
  }
}

// Without a step there is nothing to put right: a blamed site is not swapped for another on
// noise alone (the isolation margin).
TEST(ChangeLocator, TheReviewDoesNotSwapOnNoise) {
  int swapped = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const Window w = make_window(30, 1000, Eigen::VectorXd::Zero(kDim), seed);
    const auto epochs = w.epochs();
    if (review_blame(epochs, w.before.front(), {0}, make_test(30))) ++swapped;
  }
  EXPECT_LE(swapped, 1);
}

}  // namespace
}  // namespace radreg::core
