#include "radreg/core/publication_policy.hpp"

#include <gtest/gtest.h>

#include "radreg/core/observation.hpp"

namespace radreg::core {
namespace {

// One site: bias (range, az, el) with the given sds.
EpochEstimate estimate(double range_m, double sd_range_m, double sd_angle_rad = 0.001) {
  EpochEstimate e;
  e.sites = {"A"};
  // Range gain and time fixed (0, no variance), as a 3d radar's default model has them.
  e.fused.bias = polar_beta(Eigen::Vector3d(range_m, 0.001, 0.002));
  e.fused.covariance =
      polar_beta(Eigen::Vector3d(sd_range_m * sd_range_m, sd_angle_rad * sd_angle_rad,
                                 sd_angle_rad * sd_angle_rad))
          .asDiagonal();
  e.observability.resize(1);
  e.observability[0].information_ratio = 50.0;
  return e;
}

TEST(PublicationPolicy, TheFirstEstimateIsPublished) {
  const PublicationPolicy policy(PublicationSettings{});
  EXPECT_TRUE(policy.should_publish(estimate(100, 10)));
  EXPECT_TRUE(policy.due(0));
}

TEST(PublicationPolicy, AMoveOfMoreThanTheFractionOfTheSdIsPublishedAtOnce) {
  PublicationSettings s;
  s.change_fraction = 0.25;
  PublicationPolicy policy(s);
  policy.published(estimate(100, 10), 0);
  EXPECT_FALSE(policy.should_publish(estimate(102, 10)));  // 0.2 sd
  EXPECT_TRUE(policy.should_publish(estimate(103, 10)));   // 0.3 sd
  EXPECT_TRUE(policy.should_publish(estimate(97, 10)));    // either direction
  // should_publish() records nothing: the reference stays the last publication.
  EXPECT_FALSE(policy.should_publish(estimate(102, 10)));
  policy.published(estimate(103, 10), 5);
  EXPECT_FALSE(policy.should_publish(estimate(104, 10)));
}

TEST(PublicationPolicy, ZeroFractionPublishesEveryChangeAndANewSiteAlways) {
  PublicationSettings s;
  s.change_fraction = 0.0;
  PublicationPolicy policy(s);
  policy.published(estimate(100, 10), 0);
  EXPECT_TRUE(policy.should_publish(estimate(100.001, 10)));
  EpochEstimate two = estimate(100, 10);
  two.sites.push_back("B");
  two.fused.bias = Eigen::VectorXd::Zero(2 * kBiasPerSite);
  two.fused.covariance = Eigen::MatrixXd::Identity(2 * kBiasPerSite, 2 * kBiasPerSite);
  EXPECT_TRUE(policy.should_publish(two));  // the bias vector grew
}

TEST(PublicationPolicy, ThePeriodIsMeasuredFromTheLastPublication) {
  PublicationSettings s;
  s.period_ns = 1'000;
  PublicationPolicy policy(s);
  policy.published(estimate(100, 10), 5'000);
  EXPECT_FALSE(policy.due(5'999));
  EXPECT_TRUE(policy.due(6'000));
}

TEST(PublicationPolicy, ConvergedWhenEverySdIsAtOrBelowItsLimit) {
  PublicationSettings s;
  s.converged_sd = {100.0, 0.002, 0.002, 1e-4, 0.05};
  const PublicationPolicy policy(s);
  EXPECT_TRUE(policy.converged(estimate(5, 100, 0.002)));
  EXPECT_FALSE(policy.converged(estimate(5, 100.1, 0.002)));
  EXPECT_FALSE(policy.converged(estimate(5, 50, 0.0021)));
  EpochEstimate none;
  none.fused.bias.resize(0);
  none.fused.covariance.resize(0, 0);
  EXPECT_FALSE(policy.converged(none));  // no site: nothing converged
}

TEST(PublicationPolicy, ConvergedOnlyWhenEverySiteIsObservable) {
  PublicationSettings s;
  s.min_information_ratio = 10.0;
  const PublicationPolicy policy(s);
  EpochEstimate e = estimate(5, 50, 0.001);
  EXPECT_TRUE(policy.converged(e));
  e.observability[0].information_ratio = 9.9;  // small sds, but a direction the data barely see
  EXPECT_FALSE(policy.converged(e));
  e.observability.clear();
  EXPECT_FALSE(policy.converged(e));
}

}  // namespace
}  // namespace radreg::core
