#include "radreg/asterix/network_feed.hpp"

#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>

namespace radreg::asterix {

NetworkFeed::NetworkFeed(const std::vector<RadarSource>& sites, double duplicate_window_s) {
  std::optional<Cat021Edition> edition;
  for (const RadarSource& s : sites) {
    if (s.kind != core::SiteKind::adsb) continue;
    if (edition && *edition != s.cat021_edition)
      throw std::invalid_argument("ADS-B stations of two CAT021 editions (" + s.site_id +
                                  "'s differs): replay each edition's recording apart");
    edition = s.cat021_edition;
  }
  uaps_ = &feed_uaps(edition.value_or(Cat021Edition::v2));
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const int key = (sites[i].sac << 8) | sites[i].sic;
    if (!site_of_.emplace(key, i).second)
      throw std::invalid_argument("sites " + sites[site_of_.at(key)].site_id + " and " +
                                  sites[i].site_id + " have the same SAC/SIC " +
                                  std::to_string(sites[i].sac) + "/" +
                                  std::to_string(sites[i].sic));
    counts_.push_back(std::make_shared<FeedCounts>());
    feeds_.emplace_back(sites[i], duplicate_window_s, counts_.back());
  }
  plots_.resize(sites.size());
}

void NetworkFeed::datagram(Bytes bytes) {
  decode_datagram(
      bytes, *uaps_,
      [&](std::uint8_t category, const Record& r) {
        // I048/010, I034/010 and I021/010 are each category's first item.
        const Bytes id = r.item(1);
        const int key = id.size() == 2 ? (id[0] << 8) | id[1] : -1;
        const auto site = site_of_.find(key);
        if (site == site_of_.end()) {
          ++unknown_[{category, key}];
          return;
        }
        ++counts_[site->second]->decode.records;
        feeds_[site->second].record(category, r, plots_[site->second]);
      },
      decode_);
}

void NetworkFeed::read_recording(const std::string& path, const UdpDestination& destination) {
  if (is_capture_file(path)) {
    if (!capture_) capture_.emplace();
    read_udp_capture(
        path, destination, [&](const UdpDatagram& d) { datagram(d.payload); }, *capture_);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the ASTERIX recording");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  // Block by block, so that one bad block loses only itself.
  for_each_block(bytes, [&](Bytes block) { datagram(block); });
}

}  // namespace radreg::asterix
