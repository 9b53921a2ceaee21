// Pressure altitude to WGS-84 height (atmosphere.hpp): the standard day, QNH, temperature, the
// geoid, the tropopause, the inverse and the derivative.

#include "radreg/core/atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace radreg::core {
namespace {

constexpr double kR0 = 6356766.0;
double geometric(double geopotential) { return kR0 * geopotential / (kR0 - geopotential); }
double geopotential(double geometric_m) { return kR0 * geometric_m / (kR0 + geometric_m); }

TEST(Atmosphere, OnTheStandardDayPressureAltitudeIsGeopotentialHeight) {
  const Atmosphere standard;
  EXPECT_NEAR(flight_level_to_pressure_altitude_m(100), 3048.0, 1e-9);
  for (double hp : {0.0, 3048.0, 9144.0, 11000.0, 12496.8, 15000.0}) {
    EXPECT_NEAR(height_of_pressure_altitude(hp, standard), geometric(hp), 1e-6) << hp;
  }
  EXPECT_NEAR(height_of_pressure_altitude(3048.0, standard), 3049.4627, 1e-3);
}

TEST(Atmosphere, AHigherQnhLiftsEveryLevel) {
  Atmosphere a;
  a.qnh_hpa = 1023.25;
  // About 8.3 m per hPa near the ground (27 ft/hPa): 10 hPa lift the 1013.25 hPa level 82.8 m.
  EXPECT_NEAR(height_of_pressure_altitude(0.0, a), 82.76, 0.02);
  EXPECT_GT(height_of_pressure_altitude(9144.0, a), height_of_pressure_altitude(9144.0, {}));
}

TEST(Atmosphere, AWarmDayStretchesTheTroposphereByItsTemperatureRatio) {
  Atmosphere warm;
  warm.temperature_offset_c = 15.0;
  for (double hp : {1000.0, 9144.0, 11000.0 * 288.15 / 303.15}) {
    EXPECT_NEAR(geopotential(height_of_pressure_altitude(hp, warm)), hp * 303.15 / 288.15, 1e-6)
        << hp;
  }
  Atmosphere cold;
  cold.temperature_offset_c = -20.0;
  EXPECT_LT(height_of_pressure_altitude(9144.0, cold), height_of_pressure_altitude(9144.0, {}));
}

TEST(Atmosphere, TheGeoidShiftsEveryHeight) {
  Atmosphere a;
  a.geoid_undulation_m = 47.5;
  EXPECT_NEAR(height_of_pressure_altitude(5000.0, a),
              height_of_pressure_altitude(5000.0, {}) + 47.5, 1e-9);
}

TEST(Atmosphere, TheInverseAndTheDerivativeHoldAcrossTheTropopause) {
  for (const Atmosphere a :
       {Atmosphere{}, Atmosphere{1030.0, 12.0, -30.0}, Atmosphere{985.0, -25.0, 60.0}}) {
    double previous = -1e9;
    for (double hp = -500.0; hp <= 15000.0; hp += 250.0) {
      const double h = height_of_pressure_altitude(hp, a);
      EXPECT_GT(h, previous) << hp;  // strictly increasing
      previous = h;
      EXPECT_NEAR(pressure_altitude_of_height(h, a), hp, 1e-6) << hp;
      const double step = 0.01;
      const double numeric =
          (height_of_pressure_altitude(hp + step, a) - height_of_pressure_altitude(hp - step, a)) /
          (2 * step);
      EXPECT_NEAR(height_per_pressure_altitude(hp, a), numeric, 1e-6) << hp;
    }
    // Continuous at the tropopause (11 km of the day's geopotential).
    const double hp11 = pressure_altitude_of_height(geometric(11000.0) + a.geoid_undulation_m, a);
    EXPECT_NEAR(height_of_pressure_altitude(hp11 - 1e-6, a),
                height_of_pressure_altitude(hp11 + 1e-6, a), 1e-4);
  }
}

TEST(Atmosphere, AReportIsTheAltimetersPressureAltitudeInQuartersOfAFlightLevel) {
  EXPECT_NEAR(kFlightLevelStepM, 7.62, 1e-12);
  EXPECT_DOUBLE_EQ(quantised_pressure_altitude(3048.0 + 3.0), 3048.0);
  EXPECT_DOUBLE_EQ(quantised_pressure_altitude(3048.0 + 4.0), 3048.0 + 7.62);
  const Atmosphere warm{1005.0, 10.0, 30.0};
  const double h = height_of_pressure_altitude(9144.0, warm);
  EXPECT_NEAR(reported_pressure_altitude(h, warm, 0.0), 9144.0, 1e-6);  // FL300 exactly
  // The altimeter's offset goes into the report before the quantisation.
  EXPECT_NEAR(reported_pressure_altitude(h, warm, 30.0), 9144.0 + 4 * 7.62, 1e-6);
  // Quantisation's error is uniform over a step: an sd of step / sqrt(12).
  double sum2 = 0.0;
  int n = 0;
  // Over a whole number of steps, sampled finely.
  for (double hp = 1000.0 * kFlightLevelStepM; hp < 1131.0 * kFlightLevelStepM; hp += 0.001, ++n) {
    const double e = quantised_pressure_altitude(hp) - hp;
    sum2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), kFlightLevelStepM / std::sqrt(12.0), 1e-4);
}

TEST(Atmosphere, OnlyAnEarthlyDayPassesTheCheck) {
  EXPECT_TRUE(check(Atmosphere{}).empty());
  EXPECT_EQ(check(Atmosphere{800.0, 0.0, 0.0}).size(), 1u);
  EXPECT_EQ(check(Atmosphere{1013.25, 80.0, 200.0}).size(), 2u);
  EXPECT_EQ(check(Atmosphere{std::nan(""), 0.0, 0.0}).size(), 1u);
}

}  // namespace
}  // namespace radreg::core
