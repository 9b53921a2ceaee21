// ASTERIX CAT048/CAT034: what is written is read back within one LSB; items radreg does not use
// are skipped by their length rules; malformed input is counted by reason and never read past
// its end; reports become plots with the date, the midnight roll-over and the earth model.

#include <gtest/gtest.h>

#include <cmath>
#include <variant>
#include <vector>

#include "radreg/asterix/cat034.hpp"
#include "radreg/asterix/cat048.hpp"
#include "radreg/asterix/data_block.hpp"
#include "radreg/asterix/radar_plots.hpp"

namespace radreg::asterix {
namespace {

using Datagram = std::vector<std::uint8_t>;

struct Decoded {
  std::vector<Cat048Report> reports;
  std::vector<Cat034Message> messages;
  DecodeCounts counts;
};

Decoded decode(const Datagram& d) {
  Decoded out;
  decode_datagram(
      d, {&cat048_uap(), &cat034_uap()},
      [&](std::uint8_t cat, const Record& r) {
        if (cat == kCat048) out.reports.push_back(read_cat048(r));
        if (cat == kCat034) out.messages.push_back(read_cat034(r));
      },
      out.counts);
  return out;
}

std::uint64_t errors(const Decoded& d, DecodeError e) {
  return d.counts.errors[static_cast<std::size_t>(e)];
}

Cat048Report sample_report() {
  Cat048Report r;
  r.sac = 7;
  r.sic = 42;
  r.time_of_day_s = 45296.5;
  r.detection_type = 5;
  r.range_m = 187'654.3;
  r.azimuth_rad = 4.1;
  r.height_m = 10'670.0;
  r.aircraft_address = 0x4ca1f3;
  return r;
}

// A plot of site A's aircraft 0x4ca1f3 at `range_m`; a test sets what else it looks at.
core::Plot sample_plot(double range_m) {
  core::Plot p;
  p.site_id = "A";
  p.target_id = 0x4ca1f3;
  p.range_m = range_m;
  p.elevation_rad = 0.05;
  return p;
}

TEST(Cat048, WrittenAndReadBackWithinHalfAnLsb) {
  Datagram d;
  append_block(kCat048, {write_cat048(sample_report())}, d);
  const Decoded got = decode(d);
  ASSERT_EQ(got.reports.size(), 1u);
  EXPECT_EQ(got.counts.errors_total(), 0u);
  const Cat048Report& r = got.reports[0];
  const Cat048Report want = sample_report();
  EXPECT_EQ(r.sac, 7);
  EXPECT_EQ(r.sic, 42);
  EXPECT_EQ(r.detection_type, 5);
  EXPECT_FALSE(r.simulated);
  EXPECT_FALSE(r.test);
  EXPECT_NEAR(*r.time_of_day_s, *want.time_of_day_s, kTimeLsbS / 2);
  EXPECT_NEAR(*r.range_m, *want.range_m, kRangeLsbM / 2);
  EXPECT_NEAR(*r.azimuth_rad, *want.azimuth_rad, kAzimuthLsbRad / 2);
  EXPECT_NEAR(*r.height_m, *want.height_m, kHeightLsbM / 2);
  EXPECT_EQ(*r.aircraft_address, 0x4ca1f3u);
}

TEST(Cat048, NegativeHeightsAndFlagsSurvive) {
  Cat048Report r = sample_report();
  r.height_m = -150.0;
  r.test = true;
  r.simulated = true;
  Datagram d;
  append_block(kCat048, {write_cat048(r)}, d);
  const Cat048Report got = decode(d).reports.at(0);
  EXPECT_NEAR(*got.height_m, -150.0, kHeightLsbM / 2);
  EXPECT_TRUE(got.test);
  EXPECT_TRUE(got.simulated);
}

TEST(Cat048, ValuesBeyondTheFormatAreRefusedNotWrapped) {
  Cat048Report r = sample_report();
  r.range_m = 256.0 * kMetresPerNm + 10.0;  // beyond RHO's 256 NM
  EXPECT_THROW(write_cat048(r), std::out_of_range);
  r = sample_report();
  r.height_m = 70'000.0;
  EXPECT_THROW(write_cat048(r), std::out_of_range);
  r = sample_report();
  r.aircraft_address = 0x1000000;
  EXPECT_THROW(write_cat048(r), std::out_of_range);
}

TEST(Cat048, ItemsRadregDoesNotUseAreSkippedByTheirLength) {
  // A record with the other kinds of item before the ones read: I048/130 (compound, 3
  // subfields), I048/250 (repetitive, 2 x 8), I048/170 (extended, 2 parts), I048/120 (compound
  // with a repetitive subfield) and SP (explicit).
  RecordWriter w;
  const std::vector<std::uint8_t> i010{7, 42}, i140{0x58, 0x7a, 0x40}, i020{0xa0},
      i040{0xbb, 0x80, 0x40, 0x00}, i130{0xe0, 1, 2, 3}, i220{0x4c, 0xa1, 0xf3}, i250(1 + 16, 0x55),
      i170{0x41, 0x20}, i110{0x05, 0xa0}, i120{0x40, 2, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12},
      sp{4, 9, 9, 9};
  std::vector<std::uint8_t> rep = i250;
  rep[0] = 2;
  w.add(1, i010);
  w.add(2, i140);
  w.add(3, i020);
  w.add(4, i040);
  w.add(7, i130);
  w.add(8, i220);
  w.add(10, rep);
  w.add(14, i170);
  w.add(19, i110);
  w.add(20, i120);
  w.add(27, sp);
  Datagram d;
  append_block(kCat048, {w.finish(), write_cat048(sample_report())}, d);
  const Decoded got = decode(d);
  ASSERT_EQ(got.reports.size(), 2u) << got.counts.errors_total();
  EXPECT_EQ(got.counts.errors_total(), 0u);
  EXPECT_EQ(*got.reports[0].aircraft_address, 0x4ca1f3u);
  EXPECT_NEAR(*got.reports[0].height_m, 0x5a0 * kHeightLsbM, 1e-9);
  EXPECT_EQ(*got.reports[1].aircraft_address, 0x4ca1f3u);
}

TEST(Cat034, NorthMarkersAndSectorsRoundTrip) {
  Cat034Message north;
  north.sac = 7;
  north.sic = 42;
  north.type = static_cast<std::uint8_t>(Cat034Message::Type::north_marker);
  north.time_of_day_s = 100.25;
  north.rotation_period_s = 4.0;
  Cat034Message sector = north;
  sector.type = static_cast<std::uint8_t>(Cat034Message::Type::sector_crossing);
  sector.sector_rad = 1.5;
  sector.rotation_period_s.reset();
  Datagram d;
  append_block(kCat034, {write_cat034(north), write_cat034(sector)}, d);
  append_block(kCat048, {write_cat048(sample_report())}, d);  // several blocks per datagram
  const Decoded got = decode(d);
  ASSERT_EQ(got.messages.size(), 2u);
  ASSERT_EQ(got.reports.size(), 1u);
  EXPECT_EQ(got.counts.blocks, 2u);
  EXPECT_EQ(got.messages[0].type, 1);
  EXPECT_NEAR(*got.messages[0].time_of_day_s, 100.25, 1e-12);
  EXPECT_NEAR(*got.messages[0].rotation_period_s, 4.0, 1e-12);
  EXPECT_FALSE(got.messages[0].sector_rad);
  EXPECT_NEAR(*got.messages[1].sector_rad, 1.5, 6.283185307179586 / 512);
}

class Malformed : public ::testing::Test {
 protected:
  void SetUp() override { append_block(kCat048, {write_cat048(sample_report())}, good_); }
  Datagram good_;
};

TEST_F(Malformed, ShortAndOverlongBlocksAreCounted) {
  EXPECT_EQ(errors(decode({48, 0}), DecodeError::short_block), 1u);
  Datagram too_long = good_;
  too_long[2] = static_cast<std::uint8_t>(too_long[2] + 5);
  EXPECT_EQ(errors(decode(too_long), DecodeError::block_length_beyond_datagram), 1u);
  EXPECT_EQ(errors(decode({48, 0, 2, 0xff}), DecodeError::block_length_too_small), 1u);
}

TEST_F(Malformed, AnUnknownCategoryIsSkippedAndTheNextBlockRead) {
  Datagram d{21, 0, 5, 0x80, 1};
  d.insert(d.end(), good_.begin(), good_.end());
  const Decoded got = decode(d);
  EXPECT_EQ(errors(got, DecodeError::unknown_category), 1u);
  EXPECT_EQ(got.reports.size(), 1u);
}

TEST_F(Malformed, AnFspecOrItemRunningPastTheBlockEndsIt) {
  // FSPEC octets all with FX set, to the end.
  EXPECT_EQ(errors(decode({48, 0, 6, 0x01, 0x01, 0x01}), DecodeError::fspec_past_end), 1u);
  // I048/010 announced, one octet of it there.
  EXPECT_EQ(errors(decode({48, 0, 5, 0x80, 7}), DecodeError::item_past_end), 1u);
  // A repetitive item whose count runs beyond.
  EXPECT_EQ(errors(decode({48, 0, 8, 0x01, 0x40, 9, 0, 0}), DecodeError::item_past_end), 1u);
}

TEST_F(Malformed, BitsTheUapDoesNotDefineAreCounted) {
  // FRN 29+: the fifth FSPEC octet.
  EXPECT_EQ(errors(decode({48, 0, 8, 0x01, 0x01, 0x01, 0x01, 0x80}), DecodeError::item_beyond_uap),
            1u);
  // I048/120 (FRN 20) with its undefined third subfield bit.
  EXPECT_EQ(errors(decode({48, 0, 8, 0x01, 0x01, 0x04, 0x20, 0}), DecodeError::undefined_subfield),
            1u);
  // SP (FRN 27) with length 0.
  EXPECT_EQ(errors(decode({48, 0, 8, 0x01, 0x01, 0x01, 0x04, 0}), DecodeError::bad_explicit_length),
            1u);
}

TEST(RadarPlots, HeightAndElevationAreInverse) {
  for (EarthModel m : {EarthModel::four_thirds, EarthModel::spherical}) {
    for (double r : {5'000.0, 80'000.0, 300'000.0}) {
      for (double el : {-0.01, 0.0, 0.02, 0.3}) {
        const double h = height_from_elevation(r, el, 120.0, m);
        EXPECT_NEAR(*elevation_from_height(r, h, 120.0, m), el, 1e-12) << r << " " << el;
      }
    }
  }
  EXPECT_FALSE(elevation_from_height(1000.0, 50'000.0, 0.0, EarthModel::four_thirds));
}

TEST(RadarPlots, APlotBecomesAReportAndBackWithinTheQuantisation) {
  RadarSource src{7, 42, "A", 218.9, EarthModel::four_thirds, 0, core::SiteKind::radar_3d};
  const std::int64_t day = 20'000LL * 86'400'000'000'000;  // a UTC midnight in 2024
  src.first_day_ns = day;
  core::Plot p;
  p.site_id = "A";
  p.target_id = 0x123456;
  p.stamp_ns = day + 3'600'123'000'000;
  p.range_m = 150'000.0;
  p.azimuth_rad = -2.0;
  p.elevation_rad = 0.05;
  Datagram d;
  append_block(kCat048, {write_cat048(report_of(p, src))}, d);
  PlotReader reader(src);
  const auto got = reader.plot_of(decode(d).reports.at(0));
  ASSERT_TRUE(std::holds_alternative<core::Plot>(got));
  const core::Plot& q = std::get<core::Plot>(got);
  EXPECT_EQ(q.target_id, p.target_id);
  EXPECT_NEAR(static_cast<double>(q.stamp_ns - p.stamp_ns) * 1e-9, 0.0, kTimeLsbS / 2);
  EXPECT_NEAR(q.range_m, p.range_m, kRangeLsbM / 2);
  EXPECT_NEAR(q.azimuth_rad, p.azimuth_rad, kAzimuthLsbRad / 2);
  // Half a height LSB, seen from 150 km.
  EXPECT_NEAR(q.elevation_rad, p.elevation_rad,
              kHeightLsbM / 2 / (p.range_m * std::cos(0.05)) * 1.01);
}

TEST(RadarPlots, TimesOfDayRollOverAtMidnight) {
  const std::int64_t day = 20'000LL * 86'400'000'000'000;
  PlotReader reader({7, 42, "A", 0.0, EarthModel::four_thirds, day, core::SiteKind::radar_3d});
  Cat048Report r = sample_report();
  r.time_of_day_s = 86'399.0;
  const auto before = std::get<core::Plot>(reader.plot_of(r));
  r.time_of_day_s = 1.0;
  const auto after = std::get<core::Plot>(reader.plot_of(r));
  EXPECT_EQ(after.stamp_ns - before.stamp_ns, 2'000'000'000);
  r.time_of_day_s = 86'399.5;  // a late report from before midnight
  const auto late = std::get<core::Plot>(reader.plot_of(r));
  EXPECT_EQ(late.stamp_ns - before.stamp_ns, 500'000'000);
}

// 2 ms before midnight rounds to the next day's 0 (1/128 s counts), in CAT048 and CAT034 alike,
// and the reader rolls the day over: the plot is 2 ms later, within half an LSB, not refused
// and not a day earlier.
TEST(RadarPlots, APlotJustBeforeMidnightIsWrittenAsTheNextDaysStart) {
  RadarSource src{7, 42, "A", 218.9, EarthModel::four_thirds, 0, core::SiteKind::radar_3d};
  const std::int64_t day = 20'000LL * 86'400'000'000'000;
  src.first_day_ns = day;
  core::Plot p;
  p.site_id = "A";
  p.target_id = 0x123456;
  p.range_m = 150'000.0;
  p.azimuth_rad = 1.0;
  p.elevation_rad = 0.05;
  PlotReader reader(src);
  for (const std::int64_t before_midnight_ns : {10'000'000'000LL, 2'000'000LL}) {
    p.stamp_ns = day + 86'400'000'000'000 - before_midnight_ns;
    Datagram d;
    ASSERT_NO_THROW(append_block(kCat048, {write_cat048(report_of(p, src))}, d));
    const auto got = reader.plot_of(decode(d).reports.at(0));
    ASSERT_TRUE(std::holds_alternative<core::Plot>(got));
    EXPECT_NEAR(static_cast<double>(std::get<core::Plot>(got).stamp_ns - p.stamp_ns) * 1e-9, 0.0,
                kTimeLsbS / 2);
  }
  Cat034Message north;
  north.type = static_cast<std::uint8_t>(Cat034Message::Type::north_marker);
  north.time_of_day_s = 86'399.998;
  Datagram d;
  ASSERT_NO_THROW(append_block(kCat034, {write_cat034(north)}, d));
  EXPECT_EQ(*decode(d).messages.at(0).time_of_day_s, 0.0);
  north.time_of_day_s = 86'400.0;  // not a time of day
  EXPECT_THROW(write_cat034(north), std::out_of_range);
  Cat048Report r = sample_report();
  r.time_of_day_s = -0.5;
  EXPECT_THROW(write_cat048(r), std::out_of_range);
}

// Every plot carries the aircraft's Mode S address, so its report is a Mode S detection.
TEST(RadarPlots, AnAddressedReportIsAModeSRollCall) {
  const RadarSource src{7, 42, "A", 218.9, EarthModel::four_thirds, 0, core::SiteKind::radar_3d};
  const core::Plot p = sample_plot(90'000.0);
  EXPECT_EQ(report_of(p, src).detection_type, kTypeModeSRollCall);
  Datagram d;
  append_block(kCat048, {write_cat048(report_of(p, src))}, d);
  EXPECT_EQ(decode(d).reports.at(0).detection_type, 5);
}

TEST(Cat048, FlightLevelsAndTheirFlagsRoundTrip) {
  Cat048Report r = sample_report();
  r.height_m.reset();
  for (const double pa : {10'972.8, -304.8, 3.0}) {  // FL 360, FL -10, and between two LSBs
    r.pressure_altitude_m = pa;
    Datagram d;
    append_block(kCat048, {write_cat048(r)}, d);
    const Cat048Report got = decode(d).reports.at(0);
    ASSERT_TRUE(got.pressure_altitude_m);
    EXPECT_NEAR(*got.pressure_altitude_m, pa, kFlightLevelLsbM / 2) << pa;
    EXPECT_FALSE(got.height_m);
    EXPECT_FALSE(got.altitude_not_validated);
    EXPECT_FALSE(got.altitude_garbled);
  }
  r.altitude_not_validated = true;
  r.altitude_garbled = true;
  Datagram d;
  append_block(kCat048, {write_cat048(r)}, d);
  const Cat048Report got = decode(d).reports.at(0);
  EXPECT_TRUE(got.altitude_not_validated);
  EXPECT_TRUE(got.altitude_garbled);
  r.pressure_altitude_m = 70'000.0;  // beyond FL 2047.75
  EXPECT_THROW(write_cat048(r), std::out_of_range);
}

// A 2d radar's report gives the aircraft's flight level, no height: the plot carries it as its
// pressure altitude. Reports without a usable one are counted by reason.
TEST(RadarPlots, A2dSitesPlotCarriesTheFlightLevel) {
  const RadarSource src{7, 42, "A", 218.9, EarthModel::four_thirds, 0, core::SiteKind::radar_2d};
  core::Plot p = sample_plot(120'000.0);  // its elevation a 2d site does not look at
  p.stamp_ns = 3'600'000'000'000;
  p.azimuth_rad = 0.4;
  p.pressure_altitude_m = 11'277.6;  // FL 370
  const Cat048Report report = report_of(p, src);
  EXPECT_FALSE(report.height_m);
  Datagram d;
  append_block(kCat048, {write_cat048(report)}, d);
  const Cat048Report got = decode(d).reports.at(0);
  PlotReader reader(src);
  const auto plot = reader.plot_of(got);
  ASSERT_TRUE(std::holds_alternative<core::Plot>(plot));
  EXPECT_NEAR(std::get<core::Plot>(plot).pressure_altitude_m, 11'277.6, kFlightLevelLsbM / 2);
  EXPECT_NEAR(std::get<core::Plot>(plot).range_m, p.range_m, kRangeLsbM / 2);

  Cat048Report psr = got;
  psr.pressure_altitude_m.reset();
  psr.detection_type = 1;
  EXPECT_EQ(std::get<Ignored>(reader.plot_of(psr)), Ignored::psr_only);
  psr.detection_type = 5;
  EXPECT_EQ(std::get<Ignored>(reader.plot_of(psr)), Ignored::no_altitude);
  Cat048Report garbled = got;
  garbled.altitude_garbled = true;
  EXPECT_EQ(std::get<Ignored>(reader.plot_of(garbled)), Ignored::altitude_not_valid);
  // A 3d site's reader refuses the same report: it has no height.
  PlotReader reader_3d({7, 42, "A", 218.9, EarthModel::four_thirds, 0, core::SiteKind::radar_3d});
  EXPECT_EQ(std::get<Ignored>(reader_3d.plot_of(got)), Ignored::no_height);
  EXPECT_EQ(to_string(Ignored::altitude_not_valid), "altitude_not_valid");
}

TEST(RadarPlots, WhatCannotBeAPlotIsIgnoredByReason) {
  PlotReader reader({7, 42, "A", 0.0, EarthModel::four_thirds, 0, core::SiteKind::radar_3d});
  const auto reason = [&](Cat048Report r) { return std::get<Ignored>(reader.plot_of(r)); };
  Cat048Report r = sample_report();
  r.sic = 43;
  EXPECT_EQ(reason(r), Ignored::other_source);
  r = sample_report();
  r.aircraft_address.reset();
  EXPECT_EQ(reason(r), Ignored::no_address);
  r = sample_report();
  r.test = true;
  EXPECT_EQ(reason(r), Ignored::test_or_simulated);
  r = sample_report();
  r.height_m.reset();
  EXPECT_EQ(reason(r), Ignored::no_height);
  r = sample_report();
  r.detection_type = 0;
  EXPECT_EQ(reason(r), Ignored::no_detection);
  r = sample_report();
  r.range_m = 1000.0;  // 10 km high at 1 km slant range
  EXPECT_EQ(reason(r), Ignored::height_unreachable);
}

}  // namespace
}  // namespace radreg::asterix
