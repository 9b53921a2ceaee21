#pragma once
// What a recording holds, before it is configured: each source (category and SAC/SIC) with its
// record count, the time span of its times of day and the items present (CAT048, CAT034); other
// categories by their blocks; for a capture, its UDP destinations (radreg-site --print-sources).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "radreg/asterix/capture.hpp"
#include "radreg/asterix/data_block.hpp"

namespace radreg::site {

class SourceSurvey {
 public:
  void datagram(asterix::Bytes bytes);
  // A capture's datagram: its destination counted, its payload surveyed.
  void datagram(const asterix::UdpDatagram& d);
  // One table: destinations (a capture), then one line per source and category.
  std::string report() const;
  asterix::DecodeCounts& decode_counts() { return decode_; }

 private:
  struct Source {
    std::uint64_t records = 0;
    std::optional<double> first_s, last_s;       // time of day of the first and last record
    std::map<std::size_t, std::uint64_t> items;  // FRN -> records holding it
  };
  // (category, SAC << 8 | SIC); -1: the record has no I0xx/010
  std::map<std::pair<std::uint8_t, int>, Source> sources_;
  std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> other_blocks_;  // blocks, octets
  std::map<std::pair<std::uint32_t, std::uint16_t>, std::uint64_t> destinations_;
  asterix::DecodeCounts decode_;
};

// I048/140 etc. from a category's FRN ("I048/140", "SP"); "FRN n" for one radreg has no name of.
std::string item_name(std::uint8_t category, std::size_t frn);

}  // namespace radreg::site
