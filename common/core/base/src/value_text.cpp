#include "radreg/core/value_text.hpp"

#include <array>
#include <charconv>
#include <system_error>

namespace radreg::core {

std::string number_text(double v) {
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return error == std::errc{} ? std::string(buffer.data(), end) : "?";
}

std::string bias_text(const SiteBias& b) {
  return "{range_m: " + number_text(b.range_m) + ", azimuth_rad: " + number_text(b.azimuth_rad) +
         ", elevation_rad: " + number_text(b.elevation_rad) +
         ", range_gain: " + number_text(b.range_gain) + ", time_s: " + number_text(b.time_s) + "}";
}

}  // namespace radreg::core
