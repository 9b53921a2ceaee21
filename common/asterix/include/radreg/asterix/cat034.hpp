#pragma once
// CAT034, monoradar service messages (edition 1.27): its UAP, and the north marker and sector
// crossing messages radreg reads and writes (I034/010 SAC/SIC, I034/000 message type, I034/030
// time of day, I034/020 sector number, I034/041 antenna rotation period). A radar's north
// markers give its scan period and a check of its clock against its plots.

#include <cstdint>
#include <optional>
#include <vector>

#include "radreg/asterix/data_block.hpp"

namespace radreg::asterix {

inline constexpr std::uint8_t kCat034 = 34;

const Uap& cat034_uap();

struct Cat034Message {
  enum class Type : std::uint8_t {
    north_marker = 1,
    sector_crossing = 2,
    geographical_filtering = 3,
    jamming_strobe = 4
  };
  std::uint8_t sac = 0;
  std::uint8_t sic = 0;
  std::uint8_t type = 0;                    // Type, or another value as received
  std::optional<double> time_of_day_s;      // I034/030
  std::optional<double> sector_rad;         // I034/020, 2 pi / 256 resolution
  std::optional<double> rotation_period_s;  // I034/041, 1/128 s resolution
};

Cat034Message read_cat034(const Record& record);
// Throws std::out_of_range for a value beyond the format.
std::vector<std::uint8_t> write_cat034(const Cat034Message& message);

}  // namespace radreg::asterix
