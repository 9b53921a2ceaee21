#include "radreg/core/group_information.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "radreg/core/gate.hpp"
#include "radreg/core/information.hpp"

namespace radreg::core {
namespace {

// k sites around a target at cruise altitude, plots with bias and noise, linearised at a bias
// that is not the truth: the position-eliminated form must give the stacked differences'
// information and normalised innovation.
class GroupForm : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    const int k = GetParam();
    std::mt19937_64 rng(static_cast<unsigned>(k));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::normal_distribution<double> normal;
    const Eigen::Vector3d target = geodetic_to_ecef({50.0 * kDegToRad, 8.0 * kDegToRad, 10000});
    for (int s = 0; s < k; ++s) {
      SiteDescriptor d;
      d.site_id = std::string(1, static_cast<char>('A' + s));
      d.lat_deg = 50.0 + 1.5 * u(rng);
      d.lon_deg = 8.0 + 2.0 * u(rng);
      d.height_m = 100 + 50 * u(rng);
      d.sigma_range_m = 100 + 100 * (s % 3);
      d.sigma_azimuth_rad = (0.05 + 0.05 * (s % 2)) * kDegToRad;
      d.sigma_elevation_rad = 0.1 * kDegToRad;
      sites_.push_back(std::make_unique<SiteModel>(d, s));
      const Eigen::Vector3d bias(300 * u(rng), 0.003 * u(rng), 0.003 * u(rng));
      Eigen::Vector3d polar = enu_to_polar(sites_.back()->frame.ecef_to_enu(target)) + bias;
      for (int c = 0; c < 3; ++c)
        polar[c] += std::sqrt(sites_.back()->noise_variance[c]) * normal(rng);
      const Eigen::Vector3d lin = 0.8 * bias + Eigen::Vector3d(20 * u(rng), 1e-4 * u(rng), 0);
      plots_.push_back(
          {sites_.back().get(), polar, polar_bias(lin), 0.0, Eigen::Vector3d::Zero(), 0.0});
    }
    // A fused covariance with correlations, as after some epochs.
    Eigen::MatrixXd root(3 * k, 3 * k);
    for (int i = 0; i < 3 * k; ++i)
      for (int j = 0; j < 3 * k; ++j) root(i, j) = u(rng) * (i % 3 == 0 ? 20.0 : 2e-4);
    // On beta (kBiasPerSite per site): zero on the range gain and time rows, which these
    // sites' models fix.
    const Eigen::MatrixXd polar = root * root.transpose() / (3.0 * k);
    constexpr int kB = kBiasPerSite;
    covariance_ = Eigen::MatrixXd::Zero(kB * k, kB * k);
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b)
        covariance_.block<3, 3>(kB * a, kB * b) = polar.block<3, 3>(3 * a, 3 * b);
    estimate_.resize(kB * k);
    for (int s = 0; s < k; ++s)
      estimate_.segment<kB>(kB * s) = plots_[static_cast<std::size_t>(s)].lin_bias;
  }
  std::vector<std::unique_ptr<SiteModel>> sites_;
  std::vector<SiteMeasurement> plots_;
  Eigen::MatrixXd covariance_;
  Eigen::VectorXd estimate_;
};

TEST_P(GroupForm, InformationEqualsTheStackedDifferences) {
  const int k = GetParam();
  GroupObservation stacked;
  build_co_observation<Eigen::Dynamic>(plots_, stacked);
  Information expected(kBiasPerSite * k);
  add_co_observation(stacked, expected);
  GroupInformation group;
  build_group_information(plots_, group);
  ASSERT_EQ(group.matrix.rows(), kBiasPerSite * k);
  EXPECT_LT((group.matrix - expected.matrix).norm(), 1e-9 * expected.matrix.norm());
  EXPECT_LT((group.vector - expected.vector).norm(), 1e-9 * expected.vector.norm());
  EXPECT_EQ(group.rows(), stacked.pseudo_measurement.size());
}

TEST_P(GroupForm, NormalisedInnovationEqualsTheStackedDifferences) {
  GroupObservation stacked;
  build_co_observation<Eigen::Dynamic>(plots_, stacked);
  GroupInformation group;
  build_group_information(plots_, group);
  for (double scale : {1e-6, 1e-2, 1.0}) {
    const Eigen::MatrixXd p = scale * covariance_;
    Eigen::VectorXd b = estimate_;
    b.array() *= 1.05;  // not the linearisation point: the innovation has a mean
    const double expected = normalized_innovation(stacked, b, p);
    const double nis = group_normalized_innovation(group, b, group_gain(group, p));
    EXPECT_NEAR(nis, expected, 1e-7 * expected) << "covariance scale " << scale;
  }
}

INSTANTIATE_TEST_SUITE_P(Sites, GroupForm, ::testing::Values(2, 3, 5, 16));

}  // namespace
}  // namespace radreg::core
