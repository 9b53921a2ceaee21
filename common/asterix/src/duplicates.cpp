#include "radreg/asterix/duplicates.hpp"

#include <cmath>
#include <functional>
#include <optional>

namespace radreg::asterix {

std::size_t DuplicateFilter::KeyHash::operator()(const Key& k) const {
  std::size_t h = std::hash<double>{}(k.time_of_day_s);
  const auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
  mix(std::hash<double>{}(k.position_1));
  mix(std::hash<double>{}(k.position_2));
  mix(k.address);
  mix((static_cast<std::size_t>(k.sac) << 8) | k.sic);
  return h;
}

bool DuplicateFilter::is_copy(const Cat048Report& r) {
  if (window_s_ <= 0.0 || !r.time_of_day_s) return false;
  const Key key{r.sac,
                r.sic,
                *r.time_of_day_s,
                r.range_m.value_or(0.0),
                r.azimuth_rad.value_or(0.0),
                r.height_m.value_or(0.0),
                r.range_m.has_value(),
                r.height_m.has_value(),
                r.aircraft_address.has_value(),
                r.aircraft_address.value_or(0)};
  return seen(key);
}

bool DuplicateFilter::is_copy(const Cat021Report& r) {
  const std::optional<double> tod = r.position_time_s();
  if (window_s_ <= 0.0 || !tod) return false;
  // A key is only ever compared with keys of the same source, which is of one category.
  const Key key{r.sac,
                r.sic,
                *tod,
                r.lat_deg.value_or(0.0),
                r.lon_deg.value_or(0.0),
                r.geometric_height_m.value_or(0.0),
                r.lat_deg.has_value(),
                r.geometric_height_m.has_value(),
                r.aircraft_address.has_value(),
                r.aircraft_address.value_or(0)};
  return seen(key);
}

bool DuplicateFilter::seen(const Key& key) {
  // Forget what is older than the window (a time of day wraps at midnight: ages within half a
  // day either way).
  while (!recent_.empty()) {
    double age = key.time_of_day_s - recent_.front().time_of_day_s;
    age = std::remainder(age, 86'400.0);
    if (age <= window_s_) break;
    keys_.erase(recent_.front());
    recent_.pop_front();
  }
  if (keys_.count(key) != 0) return true;
  keys_.insert(key);
  recent_.push_back(key);
  return false;
}

}  // namespace radreg::asterix
