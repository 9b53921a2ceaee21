#pragma once
// One site's ASTERIX feed as plots: the records of its SAC/SIC (CAT048 reports of a radar,
// CAT021 reports of an ADS-B station, CAT034 north markers) turned into plots, a redundant
// line's copies used once (north markers included), the scan period from the north markers and
// the radar's clock checked against them; what cannot be used counted by reason. radreg-site
// feeds it its datagrams; radreg-sim --replay-asterix hands each site its records of a whole
// network's recording.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "radreg/asterix/capture.hpp"
#include "radreg/asterix/data_block.hpp"
#include "radreg/asterix/duplicates.hpp"
#include "radreg/asterix/radar_plots.hpp"

namespace radreg::asterix {

// What a feed saw.
struct FeedCounts {
  DecodeCounts decode;
  std::array<std::uint64_t, kIgnoredCount> ignored{};
  std::uint64_t plots = 0;
  std::uint64_t duplicates = 0;          // a redundant line's copies of records already used
  std::optional<CaptureCounts> capture;  // pcap: the capture's frames
  std::uint64_t north_markers = 0;
  std::optional<double> scan_period_s;    // from I034/041 or the north markers' spacing
  std::uint64_t clock_disagreements = 0;  // plots not within the scan after their north marker
};

// The UAPs of the categories a feed reads, CAT021's of that edition.
const std::vector<const Uap*>& feed_uaps(Cat021Edition edition = Cat021Edition::v2);

class SiteFeed {
 public:
  SiteFeed(const RadarSource& source, double duplicate_window_s,
           std::shared_ptr<FeedCounts> counts);
  // Every record of the datagram (decoded with feed_uaps(), errors counted).
  void datagram(Bytes bytes, std::vector<core::Plot>& out);
  // One record already decoded: a plot appended to `out`, or counted.
  void record(std::uint8_t category, const Record& record, std::vector<core::Plot>& out);
  const FeedCounts& counts() const { return *counts_; }

 private:
  template <class Report>
  std::optional<core::Plot> plot_of(const Report& report);
  void north_marker(const Record& record);
  void check_clock(double time_of_day_s);

  RadarSource source_;
  PlotReader reader_;
  DuplicateFilter copies_;
  std::shared_ptr<FeedCounts> counts_;
  std::optional<double> last_north_s_;
};

}  // namespace radreg::asterix
