#pragma once
// radreg-sim --asterix-out: a scenario's plots of one Monte Carlo run as the radars would have
// sent them, one recording per site (concatenated ASTERIX data blocks: a CAT034 north marker
// at the start of each scan, the scan's CAT048 target reports), to be replayed by radreg-site
// (source: asterix) as real radar data.

#include <cstdint>
#include <string>

#include "radreg/asterix/radar_plots.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

struct AsterixExport {
  std::string out_dir;
  int run = 0;
  std::uint64_t seed = 0;
  std::uint8_t sac = 0;  // every site's; its SIC is its position in the scenario, from 1
  asterix::EarthModel earth_model = asterix::EarthModel::four_thirds;
};

struct AsterixExportCounts {
  std::uint64_t written = 0;
  std::uint64_t beyond_format = 0;  // plots CAT048 cannot hold (range beyond 256 NM, ...)
  std::string first_beyond_format;  // why the first of them was left out
  std::uint64_t north_markers = 0;
  std::string not_written;  // why this site has no file (an ADS-B station); empty: written
};

// Writes OUT/<site>.ast for every site; returns the counts per site, in scenario order.
// Throws std::runtime_error when a file cannot be written.
std::vector<AsterixExportCounts> export_asterix(const Scenario& scenario, const AsterixExport& e);

}  // namespace radreg::sim
