#include "radreg/core/observation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <memory>
#include <random>
#include <vector>

#include "radreg/core/information.hpp"

namespace radreg::core {
namespace {

SiteDescriptor site(const char* id, double lat, double lon, double h) {
  SiteDescriptor d;
  d.site_id = id;
  d.lat_deg = lat;
  d.lon_deg = lon;
  d.height_m = h;
  d.sigma_range_m = 400;
  d.sigma_azimuth_rad = 0.1 * kDegToRad;
  d.sigma_elevation_rad = 0.15 * kDegToRad;
  return d;
}

TEST(Observation, JacobianMatchesNumericDerivative) {
  for (const Eigen::Vector3d& m :
       {Eigen::Vector3d(50000, 0.4, 0.1), Eigen::Vector3d(480000, 4.2, -0.3),
        Eigen::Vector3d(1200, 2.9, 1.2)}) {
    const Eigen::Matrix3d h = polar_bias_jacobian(m);
    Eigen::Matrix3d numeric;
    const double steps[] = {1e-3, 1e-8, 1e-8};
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d db = Eigen::Vector3d::Zero();
      db[c] = steps[c];
      // H is the derivative of f(m - b) with respect to b.
      numeric.col(c) = (polar_to_enu(m - db) - polar_to_enu(m + db)) / (2 * steps[c]);
    }
    for (int c = 0; c < 3; ++c) {
      EXPECT_LT((h.col(c) - numeric.col(c)).norm(), 1e-6 * std::max(1.0, h.col(c).norm()))
          << "column " << c << " at " << m.transpose();
    }
  }
}

class ThreeSites : public ::testing::Test {
 protected:
  void SetUp() override {
    sites_.push_back(std::make_unique<SiteModel>(site("A", 57.0, 10.0, 40), 0));
    sites_.push_back(std::make_unique<SiteModel>(site("B", 58.4, 11.3, 120), 1));
    sites_.push_back(std::make_unique<SiteModel>(site("C", 57.6, 12.6, 80), 2));
    target_ = geodetic_to_ecef({57.7 * kDegToRad, 11.2 * kDegToRad, 10000});
    bias_ << 500, 0.004, -0.006, -300, -0.007, 0.005, 800, 0.002, 0.009;
  }
  Eigen::Vector3d measured(int i, bool with_bias) const {
    Eigen::Vector3d p = enu_to_polar(sites_[i]->frame.ecef_to_enu(target_));
    if (with_bias) p += bias_.segment<3>(3 * i);
    return p;
  }
  std::vector<std::unique_ptr<SiteModel>> sites_;
  Eigen::Vector3d target_;
  Eigen::Matrix<double, 9, 1> bias_;
};

TEST_F(ThreeSites, NoiseFreeDifferencesAreDesignTimesBiasWhenLinearisedAtTheTruth) {
  // Linearised at the true bias, the corrected measurements are the true ones and d = H' beta.
  std::vector<SiteMeasurement> m;
  for (int i = 0; i < 3; ++i)
    m.push_back({sites_[i].get(), measured(i, true), polar_bias(bias_.segment<3>(3 * i))});
  GroupObservation obs;
  build_co_observation<Eigen::Dynamic>(m, obs);
  ASSERT_EQ(obs.design.rows(), 6);
  ASSERT_EQ(obs.design.cols(), 3 * kBiasPerSite);
  const Eigen::VectorXd predicted = obs.design * polar_beta(bias_);
  EXPECT_LT((obs.pseudo_measurement - predicted).norm(), 1e-6 * predicted.norm());
}

TEST_F(ThreeSites, StackedCovarianceIsTheDesignTimesSiteNoise) {
  std::vector<SiteMeasurement> m;
  for (int i = 0; i < 3; ++i)
    m.push_back({sites_[i].get(), measured(i, false), BiasVector::Zero()});
  GroupObservation obs;
  build_co_observation<Eigen::Dynamic>(m, obs);
  // Noise enters exactly as the bias does, so R = H' Sigma H'^T with Sigma block-diagonal.
  Eigen::VectorXd sigma(9);
  for (int i = 0; i < 3; ++i) sigma.segment<3>(3 * i) = sites_[i]->noise_variance;
  const Eigen::MatrixXd expected =
      obs.design * polar_beta(sigma).asDiagonal() * obs.design.transpose();
  EXPECT_LT((obs.noise_cov - expected).norm(), 1e-9 * expected.norm());
}

TEST_F(ThreeSites, InformationDoesNotDependOnTheReferenceSite) {
  auto info_with_reference = [&](std::vector<int> order) {
    std::vector<SiteMeasurement> m;
    for (int i : order) m.push_back({sites_[i].get(), measured(i, true), BiasVector::Zero()});
    GroupObservation obs;
    build_co_observation<Eigen::Dynamic>(m, obs);
    Information info(3 * kBiasPerSite);
    add_co_observation(obs, info);
    return info;
  };
  const Information a = info_with_reference({0, 1, 2});
  const Information b = info_with_reference({1, 2, 0});
  EXPECT_LT((a.matrix - b.matrix).norm(), 1e-9 * a.matrix.norm());
  EXPECT_LT((a.vector - b.vector).norm(), 1e-9 * a.vector.norm());
}

TEST_F(ThreeSites, StackedCovarianceMatchesTheSampledDifferences) {
  // Draw noisy measurements, form the differences with the nonlinear model, and compare their
  // sample covariance with R: the reference site's noise is shared by every difference.
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal;
  GroupObservation obs;
  std::vector<SiteMeasurement> m(3);
  const int samples = 20000;
  Eigen::MatrixXd d(6, samples);
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d p = measured(i, false);
      for (int c = 0; c < 3; ++c) p[c] += std::sqrt(sites_[i]->noise_variance[c]) * normal(rng);
      m[i] = {sites_[i].get(), p, BiasVector::Zero()};
    }
    build_co_observation<Eigen::Dynamic>(m, obs);
    d.col(s) = obs.pseudo_measurement;
  }
  const Eigen::VectorXd mean = d.rowwise().mean();
  const Eigen::MatrixXd centred = d.colwise() - mean;
  const Eigen::MatrixXd sample = centred * centred.transpose() / (samples - 1);
  for (int i = 0; i < 3; ++i) m[i] = {sites_[i].get(), measured(i, false), BiasVector::Zero()};
  build_co_observation<Eigen::Dynamic>(m, obs);
  // Compare in the whitened frame: R^-1/2 S R^-1/2 should be the identity within sampling noise.
  const Eigen::LLT<Eigen::MatrixXd> llt(obs.noise_cov);
  const Eigen::MatrixXd l_inv = llt.matrixL().solve(Eigen::MatrixXd::Identity(6, 6));
  const Eigen::MatrixXd whitened = l_inv * sample * l_inv.transpose();
  EXPECT_LT((whitened - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 0.06);
  // Ignoring the correlation would be visibly wrong: the off-diagonal block is large.
  const double off_diagonal = obs.noise_cov.block<3, 3>(0, 3).norm();
  EXPECT_GT(off_diagonal, 0.1 * obs.noise_cov.topLeftCorner(3, 3).norm());
}

TEST_F(ThreeSites, PairFastPathEqualsTheGeneralPath) {
  const SiteMeasurement two[] = {
      {sites_[0].get(), measured(0, true), polar_bias(bias_.segment<3>(0) * 0.5)},
      {sites_[2].get(), measured(2, true), polar_bias(bias_.segment<3>(6) * 0.5)}};
  PairObservation fixed;
  GroupObservation dynamic;
  build_co_observation<2>(two, fixed);
  build_co_observation<Eigen::Dynamic>(two, dynamic);
  Information a(3 * kBiasPerSite), b(3 * kBiasPerSite);
  add_co_observation(fixed, a);
  add_co_observation(dynamic, b);
  EXPECT_LT((a.matrix - b.matrix).norm(), 1e-12 * a.matrix.norm());
  EXPECT_LT((a.vector - b.vector).norm(), 1e-12 * a.vector.norm());
}

}  // namespace
}  // namespace radreg::core
