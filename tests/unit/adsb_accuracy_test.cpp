// NACp to a position sd (adsb_accuracy.hpp), and the 95 % radius it stands for.

#include "radreg/core/adsb_accuracy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace radreg::core {
namespace {

TEST(AdsbAccuracy, NacpCategoriesGiveTheirEpuAndAnSdPerAxis) {
  EXPECT_DOUBLE_EQ(*nacp_epu_m(11), 3.0);
  EXPECT_DOUBLE_EQ(*nacp_epu_m(9), 30.0);
  EXPECT_DOUBLE_EQ(*nacp_epu_m(8), 92.6);
  EXPECT_DOUBLE_EQ(*nacp_epu_m(1), 18520.0);
  EXPECT_NEAR(*nacp_horizontal_sd_m(9), 30.0 / 2.4477, 1e-3);
  for (int n = 1; n < 11; ++n) EXPECT_GT(*nacp_epu_m(n), *nacp_epu_m(n + 1)) << n;
  EXPECT_FALSE(nacp_epu_m(0).has_value());  // unknown: the configured sd applies
  EXPECT_FALSE(nacp_epu_m(12).has_value());
  EXPECT_FALSE(nacp_horizontal_sd_m(-1).has_value());
}

// With that sd per axis, 95 % of circular normal errors fall inside the EPU.
TEST(AdsbAccuracy, TheSdPutsNinetyFivePercentInsideTheEpu) {
  const double sd = *nacp_horizontal_sd_m(9), epu = *nacp_epu_m(9);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, sd);
  int inside = 0;
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) inside += std::hypot(n(rng), n(rng)) < epu;
  EXPECT_NEAR(static_cast<double>(inside) / kDraws, 0.95, 0.003);
}

}  // namespace
}  // namespace radreg::core
