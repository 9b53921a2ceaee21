#pragma once
// What an ADS-B report says of its own accuracy: NACp (DO-260B, in I021/090) bounds the
// horizontal position error with 95 % probability (EPU). Taken as a circular normal error, the
// sd per horizontal axis is EPU / 2.448 (the 95 % radius of a circular bivariate normal is
// sqrt(-2 ln 0.05) sd = 2.448 sd). NACp 0 (unknown) or out of range gives nothing: the
// caller's configured sd applies.

#include <optional>

namespace radreg::core {

// The EPU of a NACp category, metres (11: < 3 m ... 1: < 10 NM).
std::optional<double> nacp_epu_m(int nacp);
// The sd per horizontal axis, metres.
std::optional<double> nacp_horizontal_sd_m(int nacp);

}  // namespace radreg::core
