#pragma once
// A whole network's recording: every record decoded once and handed to the site of its
// category and SAC/SIC (site_feed.hpp); records of sources no site has are counted by category
// and SAC/SIC. The recording is a packet capture (pcap, pcapng) or a file of data blocks, told
// apart by its first octets. radreg-sim --replay-asterix.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "radreg/asterix/capture.hpp"
#include "radreg/asterix/site_feed.hpp"

namespace radreg::asterix {

class NetworkFeed {
 public:
  // sites[i]'s SAC/SIC must differ from every other's, and its ADS-B stations' CAT021 be of
  // one edition (a record's items are walked before its source is known).
  NetworkFeed(const std::vector<RadarSource>& sites, double duplicate_window_s);
  void datagram(Bytes bytes);
  // Every datagram of a recording, pcap/pcapng (only those to `destination`) or data blocks.
  // Throws CaptureError (a capture libpcap cannot read) or std::runtime_error (a file that
  // cannot be opened), naming the file.
  void read_recording(const std::string& path, const UdpDestination& destination = {});

  // Site i's plots so far, in arrival order (no sequence numbers).
  const std::vector<core::Plot>& plots(std::size_t i) const { return plots_[i]; }
  const FeedCounts& counts(std::size_t i) const { return *counts_[i]; }
  const DecodeCounts& decode() const { return decode_; }
  const std::optional<CaptureCounts>& capture() const { return capture_; }
  // Records of no site's source: (category, SAC << 8 | SIC; -1 without I0xx/010) -> records.
  const std::map<std::pair<int, int>, std::uint64_t>& unknown_sources() const { return unknown_; }

 private:
  std::vector<SiteFeed> feeds_;
  std::vector<std::shared_ptr<FeedCounts>> counts_;
  std::vector<std::vector<core::Plot>> plots_;
  std::map<int, std::size_t> site_of_;  // SAC << 8 | SIC -> site
  const std::vector<const Uap*>* uaps_ = nullptr;
  DecodeCounts decode_;
  std::optional<CaptureCounts> capture_;
  std::map<std::pair<int, int>, std::uint64_t> unknown_;
};

}  // namespace radreg::asterix
