#include "radreg/asterix/cat021.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "item_fields.hpp"

namespace radreg::asterix {
namespace {

using Kind = ItemRule::Kind;
using item::be;
using item::explicit_length;
using item::extended;
using item::fixed;
using item::put;
using item::repetitive;

// FRNs of the items radreg uses, named by item (edition 2.x's UAP).
constexpr std::size_t kI021_010 = 1, kI021_040 = 2, kI021_071 = 5, kI021_130 = 6, kI021_131 = 7,
                      kI021_080 = 11, kI021_073 = 12, kI021_074 = 13, kI021_140 = 16,
                      kI021_090 = 17, kI021_145 = 21;

// The two's complement value of the low `bits` bits of v.
std::int64_t signed_bits(std::uint32_t v, int bits) {
  const std::int64_t x = static_cast<std::int64_t>(v) & ((std::int64_t{1} << bits) - 1);
  return (x & (std::int64_t{1} << (bits - 1))) != 0 ? x - (std::int64_t{1} << bits) : x;
}

std::uint32_t low_bits(long long v, int bits) {
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) &
                                    ((std::uint64_t{1} << bits) - 1));
}

// The whole seconds of I021/073 adjusted by I021/074's FSI, plus its fraction.
std::optional<double> reception_time(Bytes coarse, Bytes fine) {
  if (coarse.empty()) return std::nullopt;
  const double t = static_cast<double>(be(coarse, 0, 3)) * kCat021TimeLsbS;
  if (fine.empty()) return t;
  const std::uint32_t v = be(fine, 0, 4);
  const std::uint32_t fsi = v >> 30;
  if (fsi == 3) return t;  // reserved: the coarse time alone
  double whole = std::floor(t);
  if (fsi == 2) whole -= 1.0;
  if (fsi == 1) whole += 1.0;
  const double time = whole + static_cast<double>(v & 0x3fffffffu) * kCat021FractionLsbS;
  // I021/073 of the day's last moment reads the next day's 0 s: FSI then takes it back.
  return time < 0.0 ? time + 86400.0 : time;
}

}  // namespace

namespace {

const Uap& cat021_uap_2x() {
  static const Uap uap{
      kCat021,
      {
          fixed(2),                                                       // 1  I021/010
          extended(1),                                                    // 2  I021/040
          fixed(2),                                                       // 3  I021/161
          fixed(1),                                                       // 4  I021/015
          fixed(3),                                                       // 5  I021/071
          fixed(6),                                                       // 6  I021/130
          fixed(8),                                                       // 7  I021/131
          fixed(3),                                                       // 8  I021/072
          fixed(2),                                                       // 9  I021/150
          fixed(2),                                                       // 10 I021/151
          fixed(3),                                                       // 11 I021/080
          fixed(3),                                                       // 12 I021/073
          fixed(4),                                                       // 13 I021/074
          fixed(3),                                                       // 14 I021/075
          fixed(4),                                                       // 15 I021/076
          fixed(2),                                                       // 16 I021/140
          extended(1),                                                    // 17 I021/090
          fixed(1),                                                       // 18 I021/210
          fixed(2),                                                       // 19 I021/070
          fixed(2),                                                       // 20 I021/230
          fixed(2),                                                       // 21 I021/145
          fixed(2),                                                       // 22 I021/152
          fixed(1),                                                       // 23 I021/200
          fixed(2),                                                       // 24 I021/155
          fixed(2),                                                       // 25 I021/157
          fixed(4),                                                       // 26 I021/160
          fixed(2),                                                       // 27 I021/165
          fixed(3),                                                       // 28 I021/077
          fixed(6),                                                       // 29 I021/170
          fixed(1),                                                       // 30 I021/020
          {Kind::compound, 0, {fixed(2), fixed(2), fixed(2), fixed(1)}},  // 31 I021/220
          fixed(2),                                                       // 32 I021/146
          fixed(2),                                                       // 33 I021/148
          {Kind::compound, 0, {extended(1), repetitive(15)}},             // 34 I021/110
          fixed(1),                                                       // 35 I021/016
          fixed(1),                                                       // 36 I021/008
          extended(1),                                                    // 37 I021/271
          fixed(1),                                                       // 38 I021/132
          repetitive(8),                                                  // 39 I021/250
          fixed(7),                                                       // 40 I021/260
          fixed(1),                                                       // 41 I021/400
          {Kind::compound, 0, std::vector<ItemRule>(23, fixed(1))},       // 42 I021/295
          {},                                                             // 43 spare
          {},                                                             // 44 spare
          {},                                                             // 45 spare
          {},                                                             // 46 spare
          {},                                                             // 47 spare
          explicit_length(),                                              // 48 RE
          explicit_length(),                                              // 49 SP
      }};
  return uap;
}

}  // namespace

std::optional<Cat021Edition> parse_cat021_edition(const std::string& text) {
  if (text == "2") return Cat021Edition::v2;
  if (text == "0.23") return Cat021Edition::v0_23;
  if (text == "0.26") return Cat021Edition::v0_26;
  return std::nullopt;
}

namespace {

// Editions 0.23-0.26 (0.23-0.25 leave FRN 27 and 28 spare); I021/130 of 0.23 has 6 octets.
Uap cat021_uap_0_2x(std::size_t position_octets) {
  return Uap{kCat021,
             {
                 fixed(2),                                                       // 1  I021/010
                 fixed(2),                                                       // 2  I021/040
                 fixed(3),                                                       // 3  I021/030
                 fixed(position_octets),                                         // 4  I021/130
                 fixed(3),                                                       // 5  I021/080
                 fixed(2),                                                       // 6  I021/140
                 fixed(2),                                                       // 7  I021/090
                 fixed(1),                                                       // 8  I021/210
                 fixed(2),                                                       // 9  I021/230
                 fixed(2),                                                       // 10 I021/145
                 fixed(2),                                                       // 11 I021/150
                 fixed(2),                                                       // 12 I021/151
                 fixed(2),                                                       // 13 I021/152
                 fixed(2),                                                       // 14 I021/155
                 fixed(2),                                                       // 15 I021/157
                 fixed(4),                                                       // 16 I021/160
                 extended(1),                                                    // 17 I021/165
                 fixed(6),                                                       // 18 I021/170
                 fixed(1),                                                       // 19 I021/095
                 fixed(1),                                                       // 20 I021/032
                 fixed(1),                                                       // 21 I021/200
                 fixed(1),                                                       // 22 I021/020
                 {Kind::compound, 0, {fixed(2), fixed(2), fixed(2), fixed(1)}},  // 23 I021/220
                 fixed(2),                                                       // 24 I021/146
                 fixed(2),                                                       // 25 I021/148
                 {Kind::compound, 0, {extended(1), repetitive(15)}},             // 26 I021/110
                 fixed(2),           // 27 I021/070 (0.26)
                 fixed(1),           // 28 I021/131 (0.26)
                 {},                 // 29 spare
                 {},                 // 30 spare
                 {},                 // 31 spare
                 {},                 // 32 spare
                 {},                 // 33 spare
                 explicit_length(),  // 34 RE
                 explicit_length(),  // 35 SP
             }};
}

// FRNs of edition 0.2x's items radreg reads.
constexpr std::size_t k02_I021_010 = 1, k02_I021_040 = 2, k02_I021_030 = 3, k02_I021_130 = 4,
                      k02_I021_080 = 5, k02_I021_140 = 6, k02_I021_090 = 7, k02_I021_145 = 10;

Cat021Report read_cat021_0_2x(const Record& record, Cat021Edition edition) {
  Cat021Report r;
  if (Bytes b = record.item(k02_I021_010); !b.empty()) {
    r.sac = b[0];
    r.sic = b[1];
  }
  if (Bytes b = record.item(k02_I021_040); !b.empty()) {
    r.simulated = (b[0] & 0x20) != 0;
    r.test = (b[0] & 0x10) != 0;
  }
  if (Bytes b = record.item(k02_I021_030); !b.empty())
    r.time_of_applicability_s = static_cast<double>(be(b, 0, 3)) * kCat021TimeLsbS;
  if (Bytes b = record.item(k02_I021_130); !b.empty()) {
    r.high_resolution_position = false;
    // 0.23: 24 bits at 2^-23 x 180 deg; 0.24-0.26: 32 bits at 2^-25 x 180 deg.
    const std::size_t n = edition == Cat021Edition::v0_23 ? 3 : 4;
    const double lsb = n == 3 ? kCat021PositionLsbDeg : 180.0 / 33554432.0;
    r.lat_deg = static_cast<double>(signed_bits(be(b, 0, n), static_cast<int>(8 * n))) * lsb;
    r.lon_deg = static_cast<double>(signed_bits(be(b, n, n), static_cast<int>(8 * n))) * lsb;
  }
  if (Bytes b = record.item(k02_I021_080); !b.empty()) r.aircraft_address = be(b, 0, 3);
  if (Bytes b = record.item(k02_I021_140); !b.empty())
    r.geometric_height_m = static_cast<double>(signed_bits(be(b, 0, 2), 16)) * kGeometricHeightLsbM;
  if (Bytes b = record.item(k02_I021_090); !b.empty()) r.nucp = b[1] & 0x0f;
  if (Bytes b = record.item(k02_I021_145); !b.empty())
    r.pressure_altitude_m =
        static_cast<double>(signed_bits(be(b, 0, 2), 16)) * kCat021FlightLevelLsbM;
  return r;
}

}  // namespace

const Uap& cat021_uap(Cat021Edition edition) {
  static const Uap v0_23 = cat021_uap_0_2x(6);
  static const Uap v0_26 = cat021_uap_0_2x(8);
  if (edition == Cat021Edition::v0_23) return v0_23;
  if (edition == Cat021Edition::v0_26) return v0_26;
  return cat021_uap_2x();
}

Cat021Report read_cat021(const Record& record, Cat021Edition edition) {
  if (edition != Cat021Edition::v2) return read_cat021_0_2x(record, edition);
  Cat021Report r;
  if (Bytes b = record.item(kI021_010); !b.empty()) {
    r.sac = b[0];
    r.sic = b[1];
  }
  if (Bytes b = record.item(kI021_040); b.size() >= 2) {
    r.simulated = (b[1] & 0x20) != 0;
    r.test = (b[1] & 0x10) != 0;
  }
  if (Bytes b = record.item(kI021_071); !b.empty())
    r.time_of_applicability_s = static_cast<double>(be(b, 0, 3)) * kCat021TimeLsbS;
  r.time_of_reception_s = reception_time(record.item(kI021_073), record.item(kI021_074));
  if (Bytes b = record.item(kI021_080); !b.empty()) r.aircraft_address = be(b, 0, 3);
  if (Bytes b = record.item(kI021_090); !b.empty()) {
    r.nic = (b[0] >> 1) & 0x0f;
    if (b.size() >= 2) r.nacp = (b[1] >> 1) & 0x0f;
  }
  if (Bytes b = record.item(kI021_131); !b.empty()) {
    r.lat_deg = static_cast<double>(signed_bits(be(b, 0, 4), 32)) * kCat021HighPositionLsbDeg;
    r.lon_deg = static_cast<double>(signed_bits(be(b, 4, 4), 32)) * kCat021HighPositionLsbDeg;
  } else if (Bytes p = record.item(kI021_130); !p.empty()) {
    r.high_resolution_position = false;
    r.lat_deg = static_cast<double>(signed_bits(be(p, 0, 3), 24)) * kCat021PositionLsbDeg;
    r.lon_deg = static_cast<double>(signed_bits(be(p, 3, 3), 24)) * kCat021PositionLsbDeg;
  }
  if (Bytes b = record.item(kI021_140); !b.empty())
    r.geometric_height_m = static_cast<double>(signed_bits(be(b, 0, 2), 16)) * kGeometricHeightLsbM;
  if (Bytes b = record.item(kI021_145); !b.empty())
    r.pressure_altitude_m =
        static_cast<double>(signed_bits(be(b, 0, 2), 16)) * kCat021FlightLevelLsbM;
  return r;
}

std::vector<std::uint8_t> write_cat021(const Cat021Report& r) {
  RecordWriter w;
  w.add(kI021_010, item::bytes_of((std::uint32_t{r.sac} << 8) | r.sic, 2));
  // I021/040: ATP 0 (24-bit ICAO address), ARC 0 (25 ft), RC 0, RAB 0 (from the target
  // transponder); its first extension carries SIM and TST.
  {
    const std::uint8_t first = 0x01;  // FX: the extension follows
    const std::uint8_t second =
        static_cast<std::uint8_t>((r.simulated ? 0x20 : 0) | (r.test ? 0x10 : 0));
    w.add(kI021_040, std::vector<std::uint8_t>{first, second});
  }
  if (r.time_of_applicability_s)
    w.add(kI021_071,
          item::bytes_of(item::time_of_day_counts(*r.time_of_applicability_s, "CAT021"), 3));
  if (r.lat_deg || r.lon_deg) {
    if (!r.lat_deg || !r.lon_deg) throw std::out_of_range("a CAT021 position needs both angles");
    std::vector<std::uint8_t> b;
    if (r.high_resolution_position) {
      const long long lim = 1LL << 29;  // 90 deg
      put(b,
          low_bits(item::quantise(*r.lat_deg, kCat021HighPositionLsbDeg, -lim, lim, "latitude",
                                  "CAT021"),
                   32),
          4);
      const long long lon = item::quantise(*r.lon_deg, kCat021HighPositionLsbDeg, -2 * lim, 2 * lim,
                                           "longitude", "CAT021");
      put(b, low_bits(lon == 2 * lim ? -2 * lim : lon, 32), 4);  // 180 deg is -180 deg
      w.add(kI021_131, b);
    } else {
      const long long lim = 1LL << 22;
      put(b,
          low_bits(
              item::quantise(*r.lat_deg, kCat021PositionLsbDeg, -lim, lim, "latitude", "CAT021"),
              24),
          3);
      const long long lon = item::quantise(*r.lon_deg, kCat021PositionLsbDeg, -2 * lim, 2 * lim,
                                           "longitude", "CAT021");
      put(b, low_bits(lon == 2 * lim ? -2 * lim : lon, 24), 3);
      w.add(kI021_130, b);
    }
  }
  if (r.aircraft_address) {
    if (*r.aircraft_address > 0xffffffu)
      throw std::out_of_range("address " + std::to_string(*r.aircraft_address) +
                              " is beyond 24 bits (CAT021)");
    w.add(kI021_080, item::bytes_of(*r.aircraft_address, 3));
  }
  if (r.time_of_reception_s) {
    const double t = *r.time_of_reception_s;
    w.add(kI021_073, item::bytes_of(item::time_of_day_counts(t, "CAT021"), 3));
    // The fraction of the second to 2^-30 s; FSI 0 when I021/073's whole seconds are its own,
    // 2 when I021/073 rounded up into the next second.
    const double whole = std::floor(t);
    const double coarse_whole = std::floor(std::nearbyint(t * 128.0) / 128.0);
    const std::uint32_t fsi = coarse_whole > whole ? 2u : 0u;
    auto fraction = static_cast<std::uint32_t>(std::nearbyint((t - whole) / kCat021FractionLsbS));
    fraction = std::min(fraction, 0x3fffffffu);
    w.add(kI021_074, item::bytes_of((fsi << 30) | fraction, 4));
  }
  if (r.geometric_height_m)
    w.add(kI021_140,
          item::bytes_of(low_bits(item::quantise(*r.geometric_height_m, kGeometricHeightLsbM,
                                                 -32768, 32767, "geometric height", "CAT021"),
                                  16),
                         2));
  if (r.nic || r.nacp) {
    const int nic = r.nic.value_or(0), nacp = r.nacp.value_or(0);
    if (nic < 0 || nic > 15 || nacp < 0 || nacp > 15)
      throw std::out_of_range("NIC " + std::to_string(nic) + " or NACp " + std::to_string(nacp) +
                              " is beyond 4 bits (CAT021)");
    const auto first = static_cast<std::uint8_t>((nic << 1) | 0x01);  // FX: NACp follows
    const auto second = static_cast<std::uint8_t>(nacp << 1);
    w.add(kI021_090, std::vector<std::uint8_t>{first, second});
  }
  if (r.pressure_altitude_m)
    w.add(kI021_145,
          item::bytes_of(low_bits(item::quantise(*r.pressure_altitude_m, kCat021FlightLevelLsbM,
                                                 -32768, 32767, "flight level", "CAT021"),
                                  16),
                         2));
  return w.finish();
}

}  // namespace radreg::asterix
