#pragma once
// Redundant lines: a radar's feed sent twice (two multicast groups, two networks) delivers
// every record twice, and using both would count that radar's information double (its sd
// sqrt(2) too small). A report equal to one seen shortly before, in every field that makes it
// a measurement (source, time of day, position, height, address), is the same record again.

#include <cstdint>
#include <deque>
#include <unordered_set>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/cat048.hpp"

namespace radreg::asterix {

class DuplicateFilter {
 public:
  // window_s: how long after a record its copy may arrive (time of day); 0: no filtering.
  explicit DuplicateFilter(double window_s) : window_s_(window_s) {}

  // True when `r` is a copy of a report seen within the window (not to be used again); the
  // first of a kind is remembered. A report without a time of day is never a copy.
  bool is_copy(const Cat048Report& r);
  // The same for an ADS-B report: source, time of applicability (else of reception), position,
  // geometric height, address.
  bool is_copy(const Cat021Report& r);

 private:
  struct Key {
    std::uint8_t sac, sic;
    // CAT048: slant range, azimuth, height; CAT021: latitude, longitude, geometric height.
    double time_of_day_s, position_1, position_2, height;
    bool has_position, has_height, has_address;
    std::uint32_t address;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  bool seen(const Key& key);
  double window_s_;
  std::deque<Key> recent_;  // arrival order
  std::unordered_set<Key, KeyHash> keys_;
};

}  // namespace radreg::asterix
