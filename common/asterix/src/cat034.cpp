#include "radreg/asterix/cat034.hpp"

#include "item_fields.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace radreg::asterix {
namespace {

using Kind = ItemRule::Kind;
using item::be;
using item::bytes_of;
using item::fixed;

// FRNs of the items radreg uses, named by item.
constexpr std::size_t kI034_010 = 1, kI034_000 = 2, kI034_030 = 3, kI034_020 = 4, kI034_041 = 5;
constexpr double kTurn = 6.283185307179586;

std::uint32_t quantise(double value, double lsb, double max_counts, const char* what) {
  const double q = std::nearbyint(value / lsb);
  if (!std::isfinite(q) || q < 0 || q > max_counts)
    throw std::out_of_range(std::string(what) + " " + std::to_string(value) +
                            " is beyond what CAT034 can hold");
  return static_cast<std::uint32_t>(q);
}

}  // namespace

const Uap& cat034_uap() {
  static const Uap uap{kCat034,
                       {
                           fixed(2),  // 1 I034/010
                           fixed(1),  // 2 I034/000
                           fixed(3),  // 3 I034/030
                           fixed(1),  // 4 I034/020
                           fixed(2),  // 5 I034/041
                           // 6 I034/050: COM, -, -, PSR, SSR, MDS
                           {Kind::compound, 0, {fixed(1), {}, {}, fixed(1), fixed(1), fixed(2)}},
                           // 7 I034/060: COM, -, -, PSR, SSR, MDS
                           {Kind::compound, 0, {fixed(1), {}, {}, fixed(1), fixed(1), fixed(1)}},
                           {Kind::repetitive, 2, {}},       // 8 I034/070
                           fixed(8),                        // 9 I034/100
                           fixed(1),                        // 10 I034/110
                           fixed(8),                        // 11 I034/120
                           fixed(2),                        // 12 I034/090
                           {Kind::explicit_length, 0, {}},  // 13 RE
                           {Kind::explicit_length, 0, {}},  // 14 SP
                       }};
  return uap;
}

Cat034Message read_cat034(const Record& record) {
  Cat034Message m;
  if (Bytes b = record.item(kI034_010); !b.empty()) {
    m.sac = b[0];
    m.sic = b[1];
  }
  if (Bytes b = record.item(kI034_000); !b.empty()) m.type = b[0];
  if (Bytes b = record.item(kI034_030); !b.empty())
    m.time_of_day_s = static_cast<double>(be(b, 0, 3)) / 128.0;
  if (Bytes b = record.item(kI034_020); !b.empty())
    m.sector_rad = static_cast<double>(b[0]) * kTurn / 256.0;
  if (Bytes b = record.item(kI034_041); !b.empty())
    m.rotation_period_s = static_cast<double>(be(b, 0, 2)) / 128.0;
  return m;
}

std::vector<std::uint8_t> write_cat034(const Cat034Message& m) {
  RecordWriter w;
  w.add(kI034_010, bytes_of((static_cast<std::uint32_t>(m.sac) << 8) | m.sic, 2));
  w.add(kI034_000, bytes_of(m.type, 1));
  if (m.time_of_day_s)
    w.add(kI034_030, bytes_of(item::time_of_day_counts(*m.time_of_day_s, "CAT034"), 3));
  if (m.sector_rad) {
    const double s = std::fmod(std::fmod(*m.sector_rad, kTurn) + kTurn, kTurn);
    w.add(kI034_020, bytes_of(quantise(s, kTurn / 256, 256, "sector") & 0xff, 1));
  }
  if (m.rotation_period_s)
    w.add(kI034_041,
          bytes_of(quantise(*m.rotation_period_s, 1.0 / 128, 65535, "rotation period (s)"), 2));
  return w.finish();
}

}  // namespace radreg::asterix
