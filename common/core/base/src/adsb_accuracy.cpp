#include "radreg/core/adsb_accuracy.hpp"

#include <array>
#include <cmath>

namespace radreg::core {
namespace {

constexpr double kNauticalMileM = 1852.0;
// DO-260B Table 2-71 (NACp), index = NACp; 0: unknown.
constexpr std::array<double, 12> kEpuM = {
    0.0,                    // 0: EPU >= 10 NM or unknown
    10.0 * kNauticalMileM,  // 1: < 10 NM
    4.0 * kNauticalMileM,   // 2: < 4 NM
    2.0 * kNauticalMileM,   // 3: < 2 NM
    1.0 * kNauticalMileM,   // 4: < 1 NM
    0.5 * kNauticalMileM,   // 5: < 0.5 NM
    0.3 * kNauticalMileM,   // 6: < 0.3 NM
    0.1 * kNauticalMileM,   // 7: < 0.1 NM
    0.05 * kNauticalMileM,  // 8: < 0.05 NM
    30.0,                   // 9: < 30 m
    10.0,                   // 10: < 10 m
    3.0,                    // 11: < 3 m
};

}  // namespace

std::optional<double> nacp_epu_m(int nacp) {
  if (nacp < 1 || nacp > 11) return std::nullopt;
  return kEpuM[static_cast<std::size_t>(nacp)];
}

std::optional<double> nacp_horizontal_sd_m(int nacp) {
  const auto epu = nacp_epu_m(nacp);
  if (!epu) return std::nullopt;
  return *epu / std::sqrt(-2.0 * std::log(0.05));
}

}  // namespace radreg::core
