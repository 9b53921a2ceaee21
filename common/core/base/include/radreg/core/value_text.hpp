#pragma once
// Values as a config file writes them: what --help, the docs tables and the settings tables
// show as defaults, and what reads back as the same value.

#include <string>

#include "radreg/core/types.hpp"

namespace radreg::core {

// The shortest text that reads back as the same double ("0.05", "3600").
std::string number_text(double v);
// "{range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}".
std::string bias_text(const SiteBias& b);

}  // namespace radreg::core
