#pragma once
// A Mode S / SSR radar measures no elevation: a target's height comes from its own altitude
// report, the pressure altitude (flight level, I048/090: the ICAO standard atmosphere's
// altitude of the pressure at the aircraft). Turning it into a height above the WGS-84
// ellipsoid needs the day's atmosphere (docs/design.md §4.5):
//   - the standard atmosphere gives the pressure p of a pressure altitude Hp (ISA: 1013.25 hPa
//     and 288.15 K at sea level, -6.5 K/km to 11 km geopotential, isothermal above);
//   - the day's atmosphere has sea-level pressure QNH and the temperature T(H) = 288.15 K + dT
//     - 0.0065 K/m * H up to 11 km, isothermal above; hydrostatic (g0 = 9.80665 m/s^2,
//     R = 287.05287 J/(kg K)), it gives the geopotential height H where the pressure is p;
//   - geopotential to geometric: H = r0 z / (r0 + z), r0 = 6 356 766 m; and the ellipsoidal
//     height h = z + N, N the geoid undulation.
// Every function is exact for this model (closed forms, no iteration) and strictly increasing.

#include <string>
#include <vector>

#include "radreg/core/types.hpp"

namespace radreg::core {

inline constexpr double kFeetToMetres = 0.3048;
// Flight level (hundreds of feet of pressure altitude) in metres of pressure altitude.
constexpr double flight_level_to_pressure_altitude_m(double flight_level) {
  return flight_level * 100.0 * kFeetToMetres;
}

// A Mode C / Mode S altitude report (I048/090, I021/145) is in quarters of a flight level:
// 25 ft of pressure altitude. Its quantisation alone is uniform over one step: an sd of
// 25 ft / sqrt(12) = 2.2 m.
inline constexpr double kFlightLevelStepM = 25.0 * kFeetToMetres;
double quantised_pressure_altitude(double pressure_altitude_m);

// The pressure altitude a target at this height reports: its altimeter's own offset added
// (one constant per aircraft, docs/design.md §4.5), then quantised.
double reported_pressure_altitude(double height_m, const Atmosphere& atmosphere,
                                  double altimeter_offset_m);

// The height above the WGS-84 ellipsoid of a target reporting this pressure altitude.
double height_of_pressure_altitude(double pressure_altitude_m, const Atmosphere& atmosphere);
// Its inverse: the pressure altitude an (exact) altimeter reports at this height.
double pressure_altitude_of_height(double height_m, const Atmosphere& atmosphere);
// d(height)/d(pressure altitude) at a pressure altitude: how a pressure-altitude error (an
// altimeter's offset, the flight level's quantisation) moves the height.
double height_per_pressure_altitude(double pressure_altitude_m, const Atmosphere& atmosphere);

// The limits of a day's atmosphere on Earth: QNH in [870, 1085] hPa, |dT| <= 60 K,
// |N| <= 120 m. Empty when it is one; else a sentence per broken limit, naming the key.
std::vector<std::string> check(const Atmosphere& atmosphere);

}  // namespace radreg::core
