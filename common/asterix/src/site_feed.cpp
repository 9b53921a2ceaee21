#include "radreg/asterix/site_feed.hpp"

#include <array>
#include <utility>
#include <variant>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/cat034.hpp"
#include "radreg/asterix/cat048.hpp"

namespace radreg::asterix {

const std::vector<const Uap*>& feed_uaps(Cat021Edition edition) {
  // One list per edition, in the enum's order.
  static const std::array<std::vector<const Uap*>, 3> uaps = [] {
    std::array<std::vector<const Uap*>, 3> out;
    for (Cat021Edition e : {Cat021Edition::v2, Cat021Edition::v0_23, Cat021Edition::v0_26})
      out[static_cast<std::size_t>(e)] = {&cat048_uap(), &cat034_uap(), &cat021_uap(e)};
    return out;
  }();
  return uaps[static_cast<std::size_t>(edition)];
}

SiteFeed::SiteFeed(const RadarSource& source, double duplicate_window_s,
                   std::shared_ptr<FeedCounts> counts)
    : source_(source), reader_(source), copies_(duplicate_window_s), counts_(std::move(counts)) {}

void SiteFeed::datagram(Bytes bytes, std::vector<core::Plot>& out) {
  decode_datagram(
      bytes, feed_uaps(source_.cat021_edition),
      [&](std::uint8_t category, const Record& r) { record(category, r, out); }, counts_->decode);
}

void SiteFeed::record(std::uint8_t category, const Record& record, std::vector<core::Plot>& out) {
  if (category == kCat034) {
    north_marker(record);
    return;
  }
  // A radar's reports are CAT048, a station's CAT021: the other category is not this site's.
  const bool station = source_.kind == core::SiteKind::adsb;
  if ((category == kCat021) != station) {
    ++counts_->ignored[static_cast<std::size_t>(Ignored::other_source)];
    return;
  }
  if (station) {
    if (auto plot = plot_of(read_cat021(record, source_.cat021_edition)))
      out.push_back(std::move(*plot));
    return;
  }
  const Cat048Report report = read_cat048(record);
  if (auto plot = plot_of(report)) {
    check_clock(*report.time_of_day_s);
    out.push_back(std::move(*plot));
  }
}

// A report of this site as a plot: nothing when it is a redundant line's copy or cannot be a
// plot (each counted).
template <class Report>
std::optional<core::Plot> SiteFeed::plot_of(const Report& report) {
  if (report.sac == source_.sac && report.sic == source_.sic && copies_.is_copy(report)) {
    ++counts_->duplicates;
    return std::nullopt;
  }
  auto plot = reader_.plot_of(report);
  if (auto* reason = std::get_if<Ignored>(&plot)) {
    ++counts_->ignored[static_cast<std::size_t>(*reason)];
    return std::nullopt;
  }
  ++counts_->plots;
  return std::get<core::Plot>(std::move(plot));
}

void SiteFeed::north_marker(const Record& record) {
  const Cat034Message m = read_cat034(record);
  if (m.sac != source_.sac || m.sic != source_.sic || !m.time_of_day_s ||
      m.type != static_cast<std::uint8_t>(Cat034Message::Type::north_marker))
    return;
  // The other line's copy of the last north marker: the same time of day again.
  if (last_north_s_ && *m.time_of_day_s == *last_north_s_) {
    ++counts_->duplicates;
    return;
  }
  ++counts_->north_markers;
  if (m.rotation_period_s && *m.rotation_period_s > 0) {
    counts_->scan_period_s = *m.rotation_period_s;
  } else if (last_north_s_) {
    double d = *m.time_of_day_s - *last_north_s_;
    if (d < 0) d += 86'400.0;
    if (d > 0) counts_->scan_period_s = d;
  }
  last_north_s_ = *m.time_of_day_s;
}

// A plot belongs to the turn its north marker started: within one scan period after it (a
// quarter of a period of slack for the marker's and plot's own timing).
void SiteFeed::check_clock(double time_of_day_s) {
  if (!last_north_s_ || !counts_->scan_period_s) return;
  double d = time_of_day_s - *last_north_s_;
  if (d < -43'200.0) d += 86'400.0;
  const double p = *counts_->scan_period_s;
  if (d < -0.25 * p || d > 1.25 * p) ++counts_->clock_disagreements;
}

}  // namespace radreg::asterix
