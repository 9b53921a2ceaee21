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
#include "radreg/asterix/site_feed.hpp"

namespace radreg::site {

// What the input saw, for the site's log.
using AsterixCounts = asterix::FeedCounts;

// Throws config::ConfigError (a recording that cannot be read) or std::runtime_error (a
// socket that cannot be opened), naming the file or address.
std::unique_ptr<PlotSource> open_asterix_source(const AsterixSettings& settings,
                                                const core::SiteDescriptor& site,
                                                const std::atomic<bool>* stop,
                                                std::shared_ptr<AsterixCounts> counts);

// One line per reason that occurred: "3 short_block, 1 no_address".
std::string describe(const AsterixCounts& counts);

}  // namespace radreg::site
