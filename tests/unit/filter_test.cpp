#include "radreg/core/target_filter.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/statistics.hpp"
#include "test_support.hpp"

namespace radreg::core {
namespace {

// The two sites of the paper (deploy/scenarios/zhang2013.yaml), its prior, and random noisy
// pair observations of a few targets with the paper's bias.
class PaperSites : public ::testing::Test {
 protected:
  void SetUp() override {
    const sim::Scenario& paper = test::paper_scenario();
    for (int i = 0; i < 2; ++i)
      sites_.push_back(
          std::make_unique<SiteModel>(paper.sites[static_cast<std::size_t>(i)].descriptor, i));
    prior_ = make_prior(paper.registrar.prior_mean, paper.registrar.prior_sd, 2);
    const SiteBias& b = paper.sites[0].true_bias;
    bias_ = Eigen::Vector3d(b.range_m, b.azimuth_rad, b.elevation_rad);
  }

  PairObservation observe(int target, int k) {
    const Eigen::Vector3d enu(10000.0 + 900.0 * target * k, 200.0 * k - 15000 + 3000 * target,
                              3500.0 + 10 * k);
    const Eigen::Vector3d ecef = sites_[0]->frame.enu_to_ecef(enu);
    SiteMeasurement m[2];
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector3d p = enu_to_polar(sites_[i]->frame.ecef_to_enu(ecef));
      p += bias_;
      for (int c = 0; c < 3; ++c) p[c] += std::sqrt(sites_[i]->noise_variance[c]) * normal_(rng_);
      m[i] = {sites_[i].get(), p, BiasVector::Zero()};
    }
    PairObservation obs;
    build_co_observation<2>(m, obs);
    return obs;
  }

  std::vector<std::unique_ptr<SiteModel>> sites_;
  Prior prior_;
  Eigen::Vector3d bias_;
  std::mt19937_64 rng_{42};
  std::normal_distribution<double> normal_;
};

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

TEST_F(PaperSites, KalmanFilterEqualsTheInformationFormSum) {
  TargetFilter kalman(EstimatorKind::paper, prior_);
  TargetFilter information(EstimatorKind::relinearized, prior_);
  for (int k = 1; k <= 100; ++k) {
    const PairObservation obs = observe(1, k);
    kalman.apply(obs);
    information.apply(obs);
  }
  const Estimate a = kalman.estimate(prior_);
  const Estimate b = information.estimate(prior_);
  EXPECT_LT(relative(a.covariance, b.covariance), 1e-6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.bias[i], b.bias[i], 1e-6 * std::sqrt(b.covariance(i, i))) << "component " << i;
  }
  EXPECT_EQ(kalman.co_observations_applied(), 100);
}

TEST_F(PaperSites, FusionWithThePriorOnceEqualsOneCentralFilter) {
  const int targets = 4;
  std::vector<TargetFilter> per_target(targets, TargetFilter(EstimatorKind::relinearized, prior_));
  std::vector<TargetFilter> paper(targets, TargetFilter(EstimatorKind::paper, prior_));
  TargetFilter central(EstimatorKind::relinearized, prior_);
  for (int k = 1; k <= 50; ++k) {
    for (int t = 0; t < targets; ++t) {
      const PairObservation obs = observe(t, k);
      per_target[t].apply(obs);
      paper[t].apply(obs);
      central.apply(obs);
    }
  }
  Information fused = prior_.information();
  for (const auto& f : per_target) f.add_fusion_terms(fused);
  const Estimate a = solve_information(fused, prior_.fixed);
  const Estimate c = central.estimate(prior_);
  EXPECT_LT(relative(a.covariance, c.covariance), 1e-9);
  EXPECT_LT((a.bias - c.bias).norm() / c.bias.norm(), 1e-9);

  // Eq. 10-11 as printed hold M priors: removing M-1 of them gives the central filter again.
  Information printed(2 * kBiasPerSite);
  for (const auto& f : paper) f.add_fusion_terms(printed);
  const Information one_prior = prior_.information();
  printed.matrix -= (targets - 1) * one_prior.matrix;
  printed.vector -= (targets - 1) * one_prior.vector;
  const Estimate p = solve_information(printed, prior_.fixed);
  EXPECT_LT(relative(p.covariance, c.covariance), 1e-6);
  EXPECT_LT((p.bias - c.bias).norm() / c.bias.norm(), 1e-6);
}

// The paper's fusion (eq. 10-11 as printed) sums every target's P_i^-1, each holding the
// prior, and linearises at the biased measurements: its covariance claims more than it knows.
// Over a Monte Carlo its NEES lies far above the dimension of beta (measured 25.5 vs 6 with
// 4000 runs), while the relinearized estimator's is inside the band of the mean.
TEST(PaperFusion, ItsCovarianceIsOverconfidentWhereRelinearizedIsHonest) {
  const sim::Scenario& paper = test::paper_scenario();
  sim::MonteCarloOptions opt;
  opt.runs = 200;
  opt.seed = paper.seed;
  opt.threads = 2;
  opt.estimator = EstimatorKind::paper;
  const double paper_nees = sim::run_monte_carlo(paper, opt).fused().mean_nees(paper.steps);
  opt.estimator = EstimatorKind::relinearized;
  const double relinearized_nees = sim::run_monte_carlo(paper, opt).fused().mean_nees(paper.steps);
  const auto [lo, hi] = sim::nees_band(6, opt.runs);
  EXPECT_GT(paper_nees, 2.0 * hi) << "paper NEES " << paper_nees;
  EXPECT_GE(relinearized_nees, lo);
  EXPECT_LE(relinearized_nees, hi);
}

TEST_F(PaperSites, ResizeKeepsEstimatesAndAddsThePriorForTheNewSite) {
  TargetFilter kalman(EstimatorKind::paper, prior_);
  kalman.apply(observe(0, 1));
  const Estimate before = kalman.estimate(prior_);
  Prior bigger = prior_;
  constexpr int kB = kBiasPerSite;
  bigger.mean.conservativeResize(3 * kB);
  bigger.variance.conservativeResize(3 * kB);
  bigger.mean.tail(kB).setZero();
  bigger.variance.tail(kB) = prior_.variance.head(kB);
  kalman.resize(bigger);
  const Estimate after = kalman.estimate(bigger);
  EXPECT_EQ(after.bias.size(), 3 * kB);
  EXPECT_LT((after.bias.head(2 * kB) - before.bias).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(after.covariance(2 * kB, 2 * kB), prior_.variance[0]);
  EXPECT_DOUBLE_EQ(after.covariance(0, 2 * kB), 0.0);
}

TEST(Estimator, ParsesNames) {
  EXPECT_EQ(parse_estimator("paper"), EstimatorKind::paper);
  EXPECT_EQ(parse_estimator("relinearized"), EstimatorKind::relinearized);
  EXPECT_FALSE(parse_estimator("ekf").has_value());
  for (std::string_view name : kEstimatorNames) EXPECT_EQ(to_string(*parse_estimator(name)), name);
}

}  // namespace
}  // namespace radreg::core
