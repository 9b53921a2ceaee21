#include "radreg/core/target_filter.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

namespace radreg::core {
namespace {

// Two sites of the paper and random noisy pair observations of a few targets.
class PaperSites : public ::testing::Test {
 protected:
  void SetUp() override {
    SiteDescriptor a{"A", 68.92, -137.25, 50.93, 400, 0.1 * kDegToRad, 0.1 * kDegToRad};
    SiteDescriptor b{"B", 70.17, -124.72, 218.9, 400, 0.1 * kDegToRad, 0.1 * kDegToRad};
    sites_.push_back(std::make_unique<SiteModel>(a, 0));
    sites_.push_back(std::make_unique<SiteModel>(b, 1));
    prior_.mean = Eigen::VectorXd::Zero(6);
    prior_.variance.resize(6);
    prior_.variance << 2000. * 2000, 0.02 * 0.02, 0.03 * 0.03, 2000. * 2000, 0.02 * 0.02,
        0.03 * 0.03;
  }

  PairObservation observe(int target, int k) {
    const Eigen::Vector3d enu(10000.0 + 900.0 * target * k, 200.0 * k - 15000 + 3000 * target,
                              3500.0 + 10 * k);
    const Eigen::Vector3d ecef = sites_[0]->frame.enu_to_ecef(enu);
    SiteMeasurement m[2];
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector3d p = enu_to_polar(sites_[i]->frame.ecef_to_enu(ecef));
      p += Eigen::Vector3d(1842, 0.0087, 0.0175);
      for (int c = 0; c < 3; ++c) p[c] += std::sqrt(sites_[i]->noise_variance[c]) * normal_(rng_);
      m[i] = {sites_[i].get(), p, Eigen::Vector3d::Zero()};
    }
    PairObservation obs;
    build_co_observation<2>(m, obs);
    return obs;
  }

  std::vector<std::unique_ptr<SiteModel>> sites_;
  Prior prior_;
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
  const Estimate a = solve_information(fused);
  const Estimate c = central.estimate(prior_);
  EXPECT_LT(relative(a.covariance, c.covariance), 1e-9);
  EXPECT_LT((a.bias - c.bias).norm() / c.bias.norm(), 1e-9);

  // Eq. 10-11 as printed hold M priors: removing M-1 of them gives the central filter again.
  Information printed(6);
  for (const auto& f : paper) f.add_fusion_terms(printed);
  const Information one_prior = prior_.information();
  printed.matrix -= (targets - 1) * one_prior.matrix;
  printed.vector -= (targets - 1) * one_prior.vector;
  const Estimate p = solve_information(printed);
  EXPECT_LT(relative(p.covariance, c.covariance), 1e-6);
  EXPECT_LT((p.bias - c.bias).norm() / c.bias.norm(), 1e-6);
}

TEST_F(PaperSites, PaperFusionIsOverconfidentByCountingThePriorMTimes) {
  const int targets = 4;
  std::vector<TargetFilter> paper(targets, TargetFilter(EstimatorKind::paper, prior_));
  for (int t = 0; t < targets; ++t) paper[t].apply(observe(t, 1));
  Information printed(6);
  for (const auto& f : paper) f.add_fusion_terms(printed);
  Information once = prior_.information();
  for (const auto& f : paper) {
    // Each target's P_i^-1 minus its prior is its measurement information.
    Information own(6);
    f.add_fusion_terms(own);
    once.matrix += own.matrix - prior_.information().matrix;
  }
  EXPECT_GT((printed.matrix - once.matrix).trace(), 0.0);
}

TEST_F(PaperSites, ResizeKeepsEstimatesAndAddsThePriorForTheNewSite) {
  TargetFilter kalman(EstimatorKind::paper, prior_);
  kalman.apply(observe(0, 1));
  const Estimate before = kalman.estimate(prior_);
  Prior bigger = prior_;
  bigger.mean.conservativeResize(9);
  bigger.variance.conservativeResize(9);
  bigger.mean.tail(3).setZero();
  bigger.variance.tail(3) = prior_.variance.head(3);
  kalman.resize(bigger);
  const Estimate after = kalman.estimate(bigger);
  EXPECT_EQ(after.bias.size(), 9);
  EXPECT_LT((after.bias.head(6) - before.bias).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(after.covariance(6, 6), prior_.variance[0]);
  EXPECT_DOUBLE_EQ(after.covariance(0, 6), 0.0);
}

TEST(Estimator, ParsesNames) {
  EXPECT_EQ(parse_estimator("paper"), EstimatorKind::paper);
  EXPECT_EQ(parse_estimator("relinearized"), EstimatorKind::relinearized);
  EXPECT_FALSE(parse_estimator("ekf").has_value());
  for (std::string_view name : kEstimatorNames) EXPECT_EQ(to_string(*parse_estimator(name)), name);
}

}  // namespace
}  // namespace radreg::core
