#pragma once
// CAT048, monoradar target reports (EUROCONTROL ASTERIX Part 4, edition 1.27): its UAP (every
// item's length rule, so that any record can be walked) and the items radreg reads and writes,
// in SI units: I048/010 SAC/SIC, I048/140 time of day, I048/020 report descriptor (type,
// simulated, test), I048/040 slant range and azimuth, I048/090 flight level (the aircraft's
// pressure altitude, Mode C / Mode S), I048/110 height measured by a 3D radar, I048/220 Mode S
// address.

#include <cstdint>
#include <optional>
#include <vector>

#include "radreg/asterix/data_block.hpp"

namespace radreg::asterix {

inline constexpr std::uint8_t kCat048 = 48;
inline constexpr double kMetresPerNm = 1852.0;
inline constexpr double kMetresPerFoot = 0.3048;
// The resolutions of the items radreg uses (their LSBs).
inline constexpr double kRangeLsbM = kMetresPerNm / 256.0;             // I048/040 RHO
inline constexpr double kAzimuthLsbRad = 6.283185307179586 / 65536.0;  // I048/040 THETA
inline constexpr double kHeightLsbM = 25.0 * kMetresPerFoot;           // I048/110
inline constexpr double kFlightLevelLsbM = 25.0 * kMetresPerFoot;      // I048/090, 1/4 FL
inline constexpr double kTimeLsbS = 1.0 / 128.0;                       // I048/140
inline constexpr double kMaxRangeM = 65535.0 * kRangeLsbM;             // RHO < 256 NM
inline constexpr double kMaxHeightM = 8191.0 * kHeightLsbM;            // 14 bits signed

// I048/020 TYP: 0 no detection, 1 single PSR, 2 single SSR, 3 SSR + PSR, 4 single Mode S
// All-Call, 5 single Mode S Roll-Call, 6 Mode S All-Call + PSR, 7 Mode S Roll-Call + PSR.
inline constexpr std::uint8_t kTypeModeSRollCall = 5;

const Uap& cat048_uap();

struct Cat048Report {
  std::uint8_t sac = 0;
  std::uint8_t sic = 0;
  std::optional<double> time_of_day_s;  // UTC seconds since midnight, [0, 86400)
  std::uint8_t detection_type = 0;      // I048/020 TYP (0 no detection ... 7)
  bool simulated = false;               // I048/020 SIM
  bool test = false;                    // I048/020 TST (first extension)
  std::optional<double> range_m;        // I048/040 RHO
  std::optional<double> azimuth_rad;    // I048/040 THETA, [0, 2 pi) clockwise from north
  std::optional<double> height_m;       // I048/110, above mean sea level
  // I048/090: the flight level (FL x 100 ft) in metres of pressure altitude, and its flags:
  // V (code not validated) and G (garbled).
  std::optional<double> pressure_altitude_m;
  bool altitude_not_validated = false;
  bool altitude_garbled = false;
  std::optional<std::uint32_t> aircraft_address;  // I048/220, 24 bits
};

// The items of a record decoded with cat048_uap().
Cat048Report read_cat048(const Record& record);

// One record. Values are rounded to the nearest LSB; throws std::out_of_range for a value the
// format cannot hold (range beyond 256 NM, height beyond +-204 775 ft, time outside a day,
// address beyond 24 bits) rather than wrapping it.
std::vector<std::uint8_t> write_cat048(const Cat048Report& report);

}  // namespace radreg::asterix
