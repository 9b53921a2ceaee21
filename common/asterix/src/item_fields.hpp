#pragma once
// What every category's code is made of: the UAP's item rules by kind, and the big-endian
// fields items hold (ASTERIX is big-endian throughout). Internal to radreg_asterix.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "radreg/asterix/data_block.hpp"

namespace radreg::asterix::item {

inline ItemRule fixed(std::size_t n) { return {ItemRule::Kind::fixed, n, {}}; }
inline ItemRule extended(std::size_t n) { return {ItemRule::Kind::extended, n, {}}; }
inline ItemRule repetitive(std::size_t n) { return {ItemRule::Kind::repetitive, n, {}}; }
inline ItemRule explicit_length() { return {ItemRule::Kind::explicit_length, 0, {}}; }

// The unsigned big-endian number of `n` octets at `at`.
inline std::uint32_t be(Bytes b, std::size_t at, std::size_t n) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v = (v << 8) | b[at + i];
  return v;
}

// `v` as `n` big-endian octets, appended to `out`.
inline void put(std::vector<std::uint8_t>& out, std::uint32_t v, std::size_t n) {
  for (std::size_t i = n; i-- > 0;) out.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xff));
}

// A time of day in [0, 86400) s as the 1/128 s counts of I034/030 and I048/140. The last
// 1/256 s of a day rounds to the next day's 0, as the clock then reads: a time of day wraps, so
// a plot 2 ms before midnight is not refused (readers roll the day over, radar_plots.hpp).
inline std::uint32_t time_of_day_counts(double time_of_day_s, const char* category) {
  constexpr long long kCountsPerDay = 86400LL * 128;
  if (!(time_of_day_s >= 0.0 && time_of_day_s < 86400.0))
    throw std::out_of_range(std::string("time of day ") + std::to_string(time_of_day_s) +
                            " s is not in [0, 86400) (" + category + ")");
  return static_cast<std::uint32_t>(std::llround(time_of_day_s * 128.0) % kCountsPerDay);
}

// value / lsb rounded, refused (std::out_of_range, naming what and the category) outside
// [lo, hi] rather than wrapped.
inline long long quantise(double value, double lsb, long long lo, long long hi, const char* what,
                          const char* category) {
  const double q = std::nearbyint(value / lsb);
  if (!std::isfinite(q) || q < static_cast<double>(lo) || q > static_cast<double>(hi))
    throw std::out_of_range(std::string(what) + " " + std::to_string(value) + " is beyond what " +
                            category + " can hold");
  return static_cast<long long>(q);
}

inline std::vector<std::uint8_t> bytes_of(std::uint32_t v, std::size_t n) {
  std::vector<std::uint8_t> out;
  put(out, v, n);
  return out;
}

}  // namespace radreg::asterix::item
