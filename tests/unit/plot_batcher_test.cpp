#include "plot_batcher.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "dds/convert.hpp"

namespace radreg::site {
namespace {

using Clock = PlotBatcher::Clock;
using std::chrono::milliseconds;

core::Plot plot(std::uint64_t sequence, std::uint64_t incarnation = 7) {
  core::Plot p;
  // Constructed, not assigned from a literal: GCC 12 at -O3 warns falsely (-Wrestrict) on that.
  p.site_id = core::SiteId(1, 'A');
  p.target_id = 100 + sequence;
  p.stamp_ns = 1'000'000'000LL * static_cast<std::int64_t>(sequence);
  p.sequence = sequence;
  p.incarnation = incarnation;
  p.range_m = 1000.0 + static_cast<double>(sequence);
  p.azimuth_rad = 0.5;
  p.elevation_rad = 0.01;
  return p;
}

TEST(PlotBatcher, AFullBatchLeavesAtOnce) {
  PlotBatcher b(BatchSettings{3, 50});
  std::vector<std::vector<core::Plot>> ready;
  const auto t = Clock::now();
  for (std::uint64_t s = 1; s <= 7; ++s) b.add(plot(s), t, ready);
  ASSERT_EQ(ready.size(), 2u);
  EXPECT_EQ(ready[0].front().sequence, 1u);
  EXPECT_EQ(ready[1].front().sequence, 4u);
  EXPECT_EQ(ready[1].size(), 3u);
  EXPECT_EQ(b.open_plots(), 1u);
}

TEST(PlotBatcher, TheDeadlineCountsFromTheBatchsFirstPlot) {
  PlotBatcher b(BatchSettings{100, 20});
  std::vector<std::vector<core::Plot>> ready;
  EXPECT_FALSE(b.deadline().has_value());
  const auto t = Clock::now();
  b.add(plot(1), t, ready);
  b.add(plot(2), t + milliseconds(15), ready);
  ASSERT_TRUE(b.deadline().has_value());
  EXPECT_EQ(*b.deadline(), t + milliseconds(20));
  EXPECT_EQ(b.take().size(), 2u);
  EXPECT_FALSE(b.deadline().has_value());
  b.add(plot(3), t + milliseconds(30), ready);
  EXPECT_EQ(*b.deadline(), t + milliseconds(50));
}

// Every batch must be "first sequence number + k": a gap or a new incarnation starts another.
TEST(PlotBatcher, APlotThatDoesNotFollowStartsANewBatch) {
  PlotBatcher b(BatchSettings{100, 20});
  std::vector<std::vector<core::Plot>> ready;
  const auto t = Clock::now();
  b.add(plot(1), t, ready);
  b.add(plot(2), t, ready);
  b.add(plot(5), t, ready);     // gap
  b.add(plot(1, 8), t, ready);  // the site's next incarnation
  ASSERT_EQ(ready.size(), 2u);
  EXPECT_EQ(ready[0].size(), 2u);
  EXPECT_EQ(ready[1].size(), 1u);
  EXPECT_EQ(ready[1].front().sequence, 5u);
  for (const auto& batch : ready) EXPECT_NO_THROW(dds::to_wire_batch(batch));
}

TEST(PlotBatcher, HistoryInBatchesHoldsTheDepthInPlotsWhenFull) {
  EXPECT_EQ(history_batches(100000, BatchSettings{1, 20}), 100000);
  EXPECT_EQ(history_batches(100000, BatchSettings{256, 20}), 391);
  EXPECT_EQ(history_batches(150, BatchSettings{256, 20}), 1);
}

// An ADS-B station's reports go as positions, numbered as plots are.
TEST(PlotBatchWire, AnAdsbStationsReportsRoundTripAsPositions) {
  std::vector<core::Plot> reports;
  for (std::uint64_t s = 7; s <= 9; ++s) {
    core::Plot p = plot(s);
    p.range_m = p.azimuth_rad = p.elevation_rad = 0;
    p.lat_deg = 50.0 + static_cast<double>(s) / 3.0;
    p.lon_deg = 8.0 - static_cast<double>(s) / 7.0;
    p.height_m = 10000.0 + static_cast<double>(s);
    p.horizontal_sd_m = static_cast<double>(s) * 1.5;
    reports.push_back(p);
  }
  const radreg::PlotBatch wire = dds::to_wire_batch(reports, core::SiteKind::adsb);
  EXPECT_TRUE(wire.plots().empty());
  ASSERT_EQ(wire.positions().size(), 3u);
  std::vector<core::Plot> back;
  dds::append_plots(wire, back);
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].sequence, reports[k].sequence);
    EXPECT_EQ(back[k].lat_deg, reports[k].lat_deg);
    EXPECT_EQ(back[k].lon_deg, reports[k].lon_deg);
    EXPECT_EQ(back[k].height_m, reports[k].height_m);
    EXPECT_EQ(back[k].horizontal_sd_m, reports[k].horizontal_sd_m);
    EXPECT_EQ(back[k].incarnation, reports[k].incarnation);
  }
  // And the descriptor says what the station is.
  core::SiteDescriptor d;
  d.site_id = "ADSB";
  d.kind = core::SiteKind::adsb;
  d.bias_model = core::BiasModel{0};
  d.sigma_horizontal_m = 12;
  const core::SiteDescriptor e = dds::to_core(dds::to_wire(d));
  EXPECT_EQ(e.kind, core::SiteKind::adsb);
  EXPECT_EQ(e.bias_model, core::BiasModel{0});
  EXPECT_EQ(e.sigma_horizontal_m, 12);
  // A descriptor from a site before kinds: a 3d radar, every parameter.
  radreg::SiteDescriptor old = dds::to_wire(d);
  old.kind("");
  old.bias_model({});
  EXPECT_EQ(dds::to_core(old).kind, core::SiteKind::radar_3d);
  EXPECT_TRUE(dds::to_core(old).bias_model.polar_only());
  old.kind("4d");
  EXPECT_THROW(dds::to_core(old), std::invalid_argument);
}

TEST(PlotBatchWire, A2dRadarsAltitudeReportsRoundTrip) {
  std::vector<core::Plot> plots;
  for (std::uint64_t s = 3; s <= 5; ++s) {
    core::Plot p = plot(s);
    p.elevation_rad = 0;
    p.pressure_altitude_m = 10000.0 + static_cast<double>(s) * 7.62;
    plots.push_back(p);
  }
  const radreg::PlotBatch wire = dds::to_wire_batch(plots, core::SiteKind::radar_2d);
  ASSERT_EQ(wire.pressure_altitudes_m().size(), 3u);
  std::vector<core::Plot> back;
  dds::append_plots(wire, back);
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].pressure_altitude_m, plots[k].pressure_altitude_m);
    EXPECT_EQ(back[k].range_m, plots[k].range_m);
  }
  EXPECT_EQ(dds::to_core(dds::to_wire(plots[0])).pressure_altitude_m, plots[0].pressure_altitude_m);
  // A batch whose altitudes do not match its plots is refused by name.
  radreg::PlotBatch bad = wire;
  bad.pressure_altitudes_m().pop_back();
  back.clear();
  EXPECT_THROW(dds::append_plots(bad, back), std::invalid_argument);
  // The descriptor carries the day's atmosphere; a writer before it gives the defaults.
  core::SiteDescriptor d;
  d.site_id = "R";
  d.kind = core::SiteKind::radar_2d;
  d.bias_model = core::BiasModel{0b011};
  d.atmosphere.qnh_hpa = 998;
  d.atmosphere.temperature_offset_c = -12;
  d.atmosphere.geoid_undulation_m = 47;
  d.sigma_baro_m = 25;
  d.altitude_resolution_m = 30.48;
  const core::SiteDescriptor e = dds::to_core(dds::to_wire(d));
  EXPECT_EQ(e.atmosphere, d.atmosphere);
  EXPECT_EQ(e.sigma_baro_m, 25);
  EXPECT_EQ(e.altitude_resolution_m, 30.48);
  radreg::SiteDescriptor old = dds::to_wire(d);
  old.qnh_hpa(0);
  old.sigma_baro_m(0);
  old.altitude_resolution_m(0);
  EXPECT_EQ(dds::to_core(old).atmosphere.qnh_hpa, 1013.25);
  EXPECT_EQ(dds::to_core(old).sigma_baro_m, 30);
  EXPECT_EQ(dds::to_core(old).altitude_resolution_m, 7.62);
}

TEST(PlotBatchWire, RoundTripKeepsEveryPlotAndNumbersThemFromTheFirst) {
  std::vector<core::Plot> plots;
  for (std::uint64_t s = 41; s <= 44; ++s) plots.push_back(plot(s));
  const radreg::PlotBatch wire = dds::to_wire_batch(plots);
  EXPECT_EQ(wire.first_sequence_number(), 41u);
  EXPECT_EQ(wire.plots().size(), 4u);
  std::vector<core::Plot> back{plot(1)};  // appended after what is there
  dds::append_plots(wire, back);
  ASSERT_EQ(back.size(), 5u);
  for (std::size_t k = 0; k < plots.size(); ++k) {
    const core::Plot& a = plots[k];
    const core::Plot& b = back[k + 1];
    EXPECT_EQ(a.site_id, b.site_id);
    EXPECT_EQ(a.target_id, b.target_id);
    EXPECT_EQ(a.stamp_ns, b.stamp_ns);
    EXPECT_EQ(a.sequence, b.sequence);
    EXPECT_EQ(a.incarnation, b.incarnation);
    EXPECT_EQ(a.range_m, b.range_m);
    EXPECT_EQ(a.azimuth_rad, b.azimuth_rad);
    EXPECT_EQ(a.elevation_rad, b.elevation_rad);
  }
}

TEST(PlotBatchWire, PlotsThatDoNotFollowAreRefused) {
  EXPECT_THROW(dds::to_wire_batch(std::vector<core::Plot>{}), std::invalid_argument);
  EXPECT_THROW(dds::to_wire_batch(std::vector<core::Plot>{plot(1), plot(3)}),
               std::invalid_argument);
  EXPECT_THROW(dds::to_wire_batch(std::vector<core::Plot>{plot(1), plot(2, 9)}),
               std::invalid_argument);
}

// A hostile first sequence number wraps (unsigned) instead of overflowing: the engine then
// refuses the wrapped plots as stale.
TEST(PlotBatchWire, AFirstSequenceNumberAtTheTopWraps) {
  radreg::PlotBatch wire = dds::to_wire_batch(std::vector<core::Plot>{plot(1), plot(2)});
  wire.first_sequence_number(~0ULL);
  std::vector<core::Plot> back;
  dds::append_plots(wire, back);
  EXPECT_EQ(back[0].sequence, ~0ULL);
  EXPECT_EQ(back[1].sequence, 0u);
}

}  // namespace
}  // namespace radreg::site
