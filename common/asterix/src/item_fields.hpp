#pragma once
// What every category's code is made of: the UAP's item rules by kind, and the big-endian
// fields items hold (ASTERIX is big-endian throughout). Internal to radreg_asterix.

#include <cstddef>
#include <cstdint>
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

inline std::vector<std::uint8_t> bytes_of(std::uint32_t v, std::size_t n) {
  std::vector<std::uint8_t> out;
  put(out, v, n);
  return out;
}

}  // namespace radreg::asterix::item
