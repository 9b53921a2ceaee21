#pragma once
// site.asterix in radreg-site's config: where the radar's ASTERIX comes from and how to read it.

#include <cstdint>
#include <optional>
#include <string>

#include "radreg/asterix/radar_plots.hpp"

namespace radreg::site {

struct AsterixSettings {
  std::string file;  // a recording of data blocks, or
  std::string pcap;  // a packet capture (pcap, pcapng) of the feed, or
  std::string udp;   // "ADDRESS:PORT" to listen on (a multicast group is joined)
  // pcap: the datagrams to use, to this address and/or port; empty: every UDP datagram.
  std::string destination;
  std::string interface_address;  // the interface's IPv4 address for a multicast group
  std::uint8_t sac = 0;
  std::uint8_t sic = 0;
  std::optional<std::int64_t> date_ns;  // UTC midnight of the first report's day; else today
  asterix::EarthModel earth_model = asterix::EarthModel::four_thirds;
  // A report equal to one this much earlier (time of day) is a redundant line's copy; 0: off.
  double duplicate_window_s = 2.0;
  // An ADS-B station's CAT021 edition: 2.x (the default), 0.23, or 0.24-0.26 ("0.26").
  asterix::Cat021Edition cat021_edition = asterix::Cat021Edition::v2;
};

}  // namespace radreg::site
