#pragma once
// radreg-site's ASTERIX input (source: asterix): CAT048 target reports of the site's radar,
// from a recording (a file of concatenated data blocks, or a packet capture) or live over UDP
// (unicast, or a multicast group joined on an interface), turned into plots; CAT034 north markers
// give the scan period and check the radar's clock. A redundant line's copy of a record is used
// once. What cannot be used is counted by reason.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "asterix_settings.hpp"
#include "plot_source.hpp"
#include "radreg/asterix/capture.hpp"
#include "radreg/asterix/data_block.hpp"
#include "radreg/asterix/radar_plots.hpp"

namespace radreg::site {

// What the input saw, for the site's log.
struct AsterixCounts {
  asterix::DecodeCounts decode;
  std::array<std::uint64_t, asterix::kIgnoredCount> ignored{};
  std::uint64_t plots = 0;
  std::uint64_t duplicates = 0;  // a redundant line's copies of records already used
  std::optional<asterix::CaptureCounts> capture;  // pcap: the capture's frames
  std::uint64_t north_markers = 0;
  std::optional<double> scan_period_s;    // from I034/041 or the north markers' spacing
  std::uint64_t clock_disagreements = 0;  // plots not within the scan after their north marker
};

// Throws config::ConfigError (a recording that cannot be read) or std::runtime_error (a
// socket that cannot be opened), naming the file or address.
std::unique_ptr<PlotSource> open_asterix_source(const AsterixSettings& settings,
                                                const core::SiteDescriptor& site,
                                                const std::atomic<bool>* stop,
                                                std::shared_ptr<AsterixCounts> counts);

// One line per reason that occurred: "3 short_block, 1 no_address".
std::string describe(const AsterixCounts& counts);

}  // namespace radreg::site
