#pragma once
// A 64-bit mixing function whose output is fixed by this file, not by a standard library:
// used wherever the same input must give the same number in every build (noise seeds, shard
// choice).

#include <cstdint>

namespace radreg::core {

// The finaliser of splitmix64 (Steele, Lea, Flood 2014): consecutive inputs give outputs that
// look independent, so sequential target ids spread evenly over shards.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace radreg::core
