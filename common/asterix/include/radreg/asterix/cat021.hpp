#pragma once
// CAT021, ADS-B target reports (EUROCONTROL ASTERIX Part 12, edition 2.x: 2.1 to 2.7 share one
// UAP): every item's length rule, so that any record can be walked, and the items radreg reads
// and writes, in SI units: I021/010 SAC/SIC, I021/040 target report descriptor (simulated,
// test), I021/071 time of applicability for position, I021/073 and I021/074 time of message
// reception for position (and its high-precision fraction), I021/080 target address, I021/090
// quality indicators (NIC, NACp), I021/130 position (or I021/131 at high resolution), I021/140
// geometric height, I021/145 flight level.
//
// Editions 0.23-0.26 have another UAP: I021/030 time of day, I021/130 position (0.23: 3 + 3
// octets, 2^-23 x 180 deg; 0.24-0.26: 4 + 4 octets, 2^-25 x 180 deg), I021/090 figure of merit
// with NUCp (PA). Nothing in a record says which edition it follows: a station's edition is
// configured (docs/asterix.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "radreg/asterix/data_block.hpp"

namespace radreg::asterix {

inline constexpr std::uint8_t kCat021 = 21;
// The resolutions of the items radreg uses (their LSBs).
inline constexpr double kCat021TimeLsbS = 1.0 / 128.0;                     // I021/071, /073
inline constexpr double kCat021FractionLsbS = 1.0 / 1073741824.0;          // I021/074, 2^-30 s
inline constexpr double kCat021PositionLsbDeg = 180.0 / 8388608.0;         // I021/130, 2^-23
inline constexpr double kCat021HighPositionLsbDeg = 180.0 / 1073741824.0;  // I021/131, 2^-30
inline constexpr double kGeometricHeightLsbM = 6.25 * 0.3048;              // I021/140
inline constexpr double kCat021FlightLevelLsbM = 25.0 * 0.3048;            // I021/145, 1/4 FL

// 2.x; 0.23; 0.24-0.26.
enum class Cat021Edition { v2, v0_23, v0_26 };
// "2", "0.23" or "0.26" (the site config's and SITES.yaml's cat021_edition).
std::optional<Cat021Edition> parse_cat021_edition(const std::string& text);

const Uap& cat021_uap(Cat021Edition edition = Cat021Edition::v2);

struct Cat021Report {
  std::uint8_t sac = 0;
  std::uint8_t sic = 0;
  bool simulated = false;  // I021/040 SIM (first extension)
  bool test = false;       // I021/040 TST (first extension)
  // I021/071: the time the position applies to, UTC seconds since midnight, [0, 86400).
  std::optional<double> time_of_applicability_s;
  // I021/073: the time the position's message was received; with I021/074 its fraction of a
  // second to 2^-30 s (the whole seconds from I021/073, FSI adjusting them by one).
  std::optional<double> time_of_reception_s;
  // The time the position is of: of applicability when given, else of reception.
  std::optional<double> position_time_s() const {
    return time_of_applicability_s ? time_of_applicability_s : time_of_reception_s;
  }
  std::optional<std::uint32_t> aircraft_address;  // I021/080, 24 bits
  // I021/090: NUCp or NIC (first octet) and NACp (first extension); nothing when absent.
  std::optional<int> nic;
  std::optional<int> nacp;
  // Editions 0.23-0.26: I021/090's PA, the NUCp (0: unknown); edition 2.x has NACp instead.
  std::optional<int> nucp;
  // I021/131 when present (2^-30 deg), else I021/130 (2^-23 deg): WGS-84 latitude, longitude.
  std::optional<double> lat_deg;
  std::optional<double> lon_deg;
  bool high_resolution_position = true;       // writing: I021/131 (true) or I021/130
  std::optional<double> geometric_height_m;   // I021/140, above the WGS-84 ellipsoid
  std::optional<double> pressure_altitude_m;  // I021/145, the flight level in metres
};

// The items of a record decoded with cat021_uap(edition).
Cat021Report read_cat021(const Record& record, Cat021Edition edition = Cat021Edition::v2);

// One record. Values are rounded to the nearest LSB; throws std::out_of_range for a value the
// format cannot hold (a time outside a day, a latitude beyond +-90 deg, a height beyond
// +-204 800 ft, an address beyond 24 bits, a NACp or NIC beyond 15).
std::vector<std::uint8_t> write_cat021(const Cat021Report& report);

}  // namespace radreg::asterix
