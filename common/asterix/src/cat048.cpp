#include "radreg/asterix/cat048.hpp"

#include "item_fields.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace radreg::asterix {
namespace {

using Kind = ItemRule::Kind;
using item::be;
using item::explicit_length;
using item::extended;
using item::fixed;
using item::put;
using item::repetitive;

// FRNs of the items radreg uses, named by item.
constexpr std::size_t kI048_010 = 1, kI048_140 = 2, kI048_020 = 3, kI048_040 = 4, kI048_090 = 6,
                      kI048_220 = 8, kI048_110 = 19;

// A 14-bit two's complement field (I048/090, I048/110).
std::int32_t signed14(std::uint32_t v) {
  std::int32_t x = static_cast<std::int32_t>(v & 0x3fff);
  return (x & 0x2000) != 0 ? x - 0x4000 : x;
}

}  // namespace

const Uap& cat048_uap() {
  static const Uap uap{kCat048,
                       {
                           fixed(2),                                                 // 1  I048/010
                           fixed(3),                                                 // 2  I048/140
                           extended(1),                                              // 3  I048/020
                           fixed(4),                                                 // 4  I048/040
                           fixed(2),                                                 // 5  I048/070
                           fixed(2),                                                 // 6  I048/090
                           {Kind::compound, 0, std::vector<ItemRule>(7, fixed(1))},  // 7  I048/130
                           fixed(3),                                                 // 8  I048/220
                           fixed(6),                                                 // 9  I048/240
                           repetitive(8),                                            // 10 I048/250
                           fixed(2),                                                 // 11 I048/161
                           fixed(4),                                                 // 12 I048/042
                           fixed(4),                                                 // 13 I048/200
                           extended(1),                                              // 14 I048/170
                           fixed(4),                                                 // 15 I048/210
                           extended(1),                                              // 16 I048/030
                           fixed(2),                                                 // 17 I048/080
                           fixed(4),                                                 // 18 I048/100
                           fixed(2),                                                 // 19 I048/110
                           {Kind::compound, 0, {fixed(2), repetitive(6)}},           // 20 I048/120
                           fixed(2),                                                 // 21 I048/230
                           fixed(7),                                                 // 22 I048/260
                           fixed(1),                                                 // 23 I048/055
                           fixed(2),                                                 // 24 I048/050
                           fixed(1),                                                 // 25 I048/065
                           fixed(2),                                                 // 26 I048/060
                           explicit_length(),                                        // 27 SP
                           explicit_length(),                                        // 28 RE
                       }};
  return uap;
}

Cat048Report read_cat048(const Record& record) {
  Cat048Report r;
  if (Bytes b = record.item(kI048_010); !b.empty()) {
    r.sac = b[0];
    r.sic = b[1];
  }
  if (Bytes b = record.item(kI048_140); !b.empty())
    r.time_of_day_s = static_cast<double>(be(b, 0, 3)) * kTimeLsbS;
  if (Bytes b = record.item(kI048_020); !b.empty()) {
    r.detection_type = static_cast<std::uint8_t>(b[0] >> 5);
    r.simulated = (b[0] & 0x10) != 0;
    if (b.size() >= 2) r.test = (b[1] & 0x80) != 0;
  }
  if (Bytes b = record.item(kI048_040); !b.empty()) {
    r.range_m = static_cast<double>(be(b, 0, 2)) * kRangeLsbM;
    r.azimuth_rad = static_cast<double>(be(b, 2, 2)) * kAzimuthLsbRad;
  }
  if (Bytes b = record.item(kI048_220); !b.empty()) r.aircraft_address = be(b, 0, 3);
  if (Bytes b = record.item(kI048_090); !b.empty()) {
    const std::uint32_t v = be(b, 0, 2);
    r.altitude_not_validated = (v & 0x8000) != 0;
    r.altitude_garbled = (v & 0x4000) != 0;
    r.pressure_altitude_m = static_cast<double>(signed14(v)) * kFlightLevelLsbM;
  }
  if (Bytes b = record.item(kI048_110); !b.empty())
    r.height_m = static_cast<double>(signed14(be(b, 0, 2))) * kHeightLsbM;
  return r;
}

std::vector<std::uint8_t> write_cat048(const Cat048Report& r) {
  RecordWriter w;
  std::vector<std::uint8_t> item;
  const auto add = [&](std::size_t frn) {
    w.add(frn, item);
    item.clear();
  };
  put(item, r.sac, 1);
  put(item, r.sic, 1);
  add(kI048_010);
  if (r.time_of_day_s) {
    put(item, item::time_of_day_counts(*r.time_of_day_s, "CAT048"), 3);
    add(kI048_140);
  }
  const bool extension = r.test;
  item.push_back(static_cast<std::uint8_t>(((r.detection_type & 0x07) << 5) |
                                           (r.simulated ? 0x10 : 0) | (extension ? 0x01 : 0)));
  if (extension) item.push_back(0x80);
  add(kI048_020);
  if (r.range_m || r.azimuth_rad) {
    if (!r.range_m || !r.azimuth_rad)
      throw std::invalid_argument("I048/040 needs both range and azimuth");
    put(item,
        static_cast<std::uint32_t>(
            item::quantise(*r.range_m, kRangeLsbM, 0, 65535, "range (m)", "CAT048")),
        2);
    // Azimuth wraps by nature (a full turn is 2^16 LSB); a range beyond the format does not.
    const double turn = 2.0 * 3.141592653589793;
    const double az = std::fmod(std::fmod(*r.azimuth_rad, turn) + turn, turn);
    put(item,
        static_cast<std::uint32_t>(
            item::quantise(az, kAzimuthLsbRad, 0, 65536, "azimuth", "CAT048")) &
            0xffff,
        2);
    add(kI048_040);
  }
  if (r.pressure_altitude_m) {
    const long long fl = item::quantise(*r.pressure_altitude_m, kFlightLevelLsbM, -8192, 8191,
                                        "flight level (m)", "CAT048");
    put(item,
        (static_cast<std::uint32_t>(fl) & 0x3fff) | (r.altitude_not_validated ? 0x8000u : 0u) |
            (r.altitude_garbled ? 0x4000u : 0u),
        2);
    add(kI048_090);
  }
  if (r.aircraft_address) {
    if (*r.aircraft_address > 0xffffff)
      throw std::out_of_range("aircraft address " + std::to_string(*r.aircraft_address) +
                              " is beyond 24 bits");
    put(item, *r.aircraft_address, 3);
    add(kI048_220);
  }
  if (r.height_m) {
    const long long h =
        item::quantise(*r.height_m, kHeightLsbM, -8192, 8191, "height (m)", "CAT048");
    put(item, static_cast<std::uint32_t>(h) & 0x3fff, 2);
    add(kI048_110);
  }
  return w.finish();
}

}  // namespace radreg::asterix
