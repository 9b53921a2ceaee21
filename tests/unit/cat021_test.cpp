// CAT021 (ADS-B target reports, edition 2.x): records built octet by octet from the
// specification decode to what they say; every item of the UAP can be walked, the ones radreg
// does not read included; writing and reading again is within half an LSB; what the format
// cannot hold is refused by name.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/data_block.hpp"
#include "radreg/asterix/duplicates.hpp"
#include "radreg/asterix/radar_plots.hpp"
#include "radreg/asterix/site_feed.hpp"

namespace radreg::asterix {
namespace {

// Every CAT021 record of a datagram, decoded; the decoder's counts in `counts`.
std::vector<Cat021Report> decode(const std::vector<std::uint8_t>& datagram, DecodeCounts& counts) {
  std::vector<Cat021Report> out;
  decode_datagram(
      datagram, {&cat021_uap()},
      [&](std::uint8_t category, const Record& r) {
        if (category == kCat021) out.push_back(read_cat021(r));
      },
      counts);
  return out;
}

std::vector<std::uint8_t> block_of(std::vector<std::uint8_t> record) {
  std::vector<std::uint8_t> out;
  append_block(kCat021, {record}, out);
  return out;
}

// A record written by hand from the specification: FRN 1 (I021/010), 2 (I021/040 with its first
// extension: SIM set), 5 (I021/071), 7 (I021/131), 11 (I021/080), 12 (I021/073), 13 (I021/074),
// 16 (I021/140), 17 (I021/090), 21 (I021/145).
const std::vector<std::uint8_t> kHandWritten{
    0xcb, 0x1d, 0x62,        // FSPEC: 1100 1011, 0001 1101, 0110 0010
    0x19, 0x2a,              // I021/010 SAC 25, SIC 42
    0x09, 0x20,              // I021/040 ARC 25 ft, FX; SIM
    0x58, 0x78, 0x40,        // I021/071 45296.5 s (12:34:56.5)
    0x11, 0xc7, 0x1c, 0x72,  // I021/131 latitude 50 deg (2^-30 * 180 deg)
    0xfc, 0xfa, 0x4f, 0xa5,  //          longitude -8.5 deg
    0x4c, 0xa1, 0xf3,        // I021/080 address 4CA1F3
    0x58, 0x78, 0x66,        // I021/073 45296.796875 s
    0x33, 0x33, 0x33, 0x33,  // I021/074 FSI 0, fraction 0.8 s
    0x16, 0x8e,              // I021/140 5774 x 6.25 ft
    0x51, 0xf2,              // I021/090 NACv 2, NIC 8, FX; NICbaro 1, SIL 3, NACp 9
    0x05, 0x78,              // I021/145 FL 350 (1400 quarter FL)
};

TEST(Cat021, AHandWrittenRecordSaysWhatTheSpecificationSays) {
  DecodeCounts counts;
  const auto reports = decode(block_of(kHandWritten), counts);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(counts.errors_total(), 0u);
  const Cat021Report& r = reports[0];
  EXPECT_EQ(r.sac, 25);
  EXPECT_EQ(r.sic, 42);
  EXPECT_TRUE(r.simulated);
  EXPECT_FALSE(r.test);
  EXPECT_DOUBLE_EQ(*r.time_of_applicability_s, 45296.5);
  EXPECT_NEAR(*r.lat_deg, 50.0, 1e-7);
  EXPECT_NEAR(*r.lon_deg, -8.5, 1e-7);
  EXPECT_TRUE(r.high_resolution_position);
  EXPECT_EQ(*r.aircraft_address, 0x4ca1f3u);
  EXPECT_NEAR(*r.time_of_reception_s, 45296.8, 1e-9);  // the whole seconds of /073, /074's fraction
  EXPECT_NEAR(*r.geometric_height_m, 5774 * 6.25 * 0.3048, 1e-9);
  EXPECT_EQ(*r.nic, 8);
  EXPECT_EQ(*r.nacp, 9);
  EXPECT_NEAR(*r.pressure_altitude_m, 35000 * 0.3048, 1e-9);
}

// Every kind of item the UAP has, the ones radreg does not read included (I021/161, the
// compounds I021/220, I021/110 with its repetitive subfield, I021/295 with a four-octet
// primary subfield, the repetitive I021/250 and SP): walked to the record's end, so that the
// record after it decodes.
TEST(Cat021, ItemsRadregDoesNotReadAreWalked) {
  std::vector<std::uint8_t> other{
      0xa1, 0x01, 0x03, 0x01, 0x25, 0x13, 0x02,  // FSPEC: FRN 1, 3, 21, 31, 34, 39, 42, 49
      0x01, 0x02,                                // I021/010
      0x0f, 0xff,                                // I021/161 track number
      0xff, 0xfc,                                // I021/145 FL -1 (-4 quarter FL)
      0x90, 0x00, 0x10, 0x07,                    // I021/220 wind speed and turbulence
      0xc0, 0x00, 0x02,                          // I021/110 TIS (one octet), TID: 2 of 15
  };
  other.insert(other.end(), 30, 0x00);
  const std::vector<std::uint8_t> tail{
      0x01, 1,    2,    3,    4, 5, 6, 7, 8,  // I021/250: one Mode S MB message
      0x81, 0x01, 0x01, 0x40, 9, 9,           // I021/295: subfields 1 and 23 (4-octet primary)
      0x03, 0xaa, 0xbb,                       // SP: length 3
  };
  other.insert(other.end(), tail.begin(), tail.end());
  std::vector<std::uint8_t> block;
  append_block(kCat021, {other, kHandWritten}, block);
  DecodeCounts counts;
  const auto reports = decode(block, counts);
  ASSERT_EQ(reports.size(), 2u) << counts.errors_total();
  EXPECT_EQ(counts.errors_total(), 0u);
  EXPECT_EQ(reports[0].sic, 2);
  EXPECT_NEAR(*reports[0].pressure_altitude_m, -100 * 0.3048, 1e-9);
  EXPECT_FALSE(reports[0].lat_deg.has_value());
  EXPECT_EQ(*reports[1].aircraft_address, 0x4ca1f3u);  // the next record, where it should be
}

// Written and read again: within half an LSB, every item radreg writes; the low-resolution
// position (I021/130) and both signs.
TEST(Cat021, WrittenAndReadAgainWithinHalfAnLsb) {
  for (bool high : {true, false}) {
    for (double sign : {1.0, -1.0}) {
      Cat021Report w;
      w.sac = 7;
      w.sic = 200;
      w.test = true;
      w.time_of_applicability_s = 3600.123456;
      w.time_of_reception_s = 3600.3333333;
      w.aircraft_address = 0xabcdef;
      w.nic = 7;
      w.nacp = 8;
      w.lat_deg = sign * 51.987654321;
      w.lon_deg = sign * 179.99999999;
      w.high_resolution_position = high;
      w.geometric_height_m = sign * 432.1;
      w.pressure_altitude_m = sign * 321.0;
      DecodeCounts counts;
      const auto reports = decode(block_of(write_cat021(w)), counts);
      ASSERT_EQ(reports.size(), 1u);
      const Cat021Report& r = reports[0];
      const double lsb = high ? kCat021HighPositionLsbDeg : kCat021PositionLsbDeg;
      EXPECT_EQ(r.sac, 7);
      EXPECT_EQ(r.sic, 200);
      EXPECT_TRUE(r.test);
      EXPECT_FALSE(r.simulated);
      EXPECT_NEAR(*r.time_of_applicability_s, 3600.123456, kCat021TimeLsbS / 2);
      EXPECT_NEAR(*r.time_of_reception_s, 3600.3333333, kCat021FractionLsbS);
      EXPECT_EQ(*r.aircraft_address, 0xabcdefu);
      EXPECT_EQ(*r.nic, 7);
      EXPECT_EQ(*r.nacp, 8);
      EXPECT_EQ(r.high_resolution_position, high);
      EXPECT_NEAR(*r.lat_deg, sign * 51.987654321, lsb / 2);
      // +180 deg is written as -180 deg, the same meridian.
      const double lon = std::remainder(*r.lon_deg - sign * 179.99999999, 360.0);
      EXPECT_LE(std::abs(lon), lsb / 2 + 1e-12);
      EXPECT_NEAR(*r.geometric_height_m, sign * 432.1, kGeometricHeightLsbM / 2);
      EXPECT_NEAR(*r.pressure_altitude_m, sign * 321.0, kCat021FlightLevelLsbM / 2);
    }
  }
}

// The time of message reception to 2^-30 s across a whole second and across midnight: where
// I021/073 rounds up into the next second, FSI says so.
TEST(Cat021, TheReceptionTimesFullSecondIndication) {
  for (double t : {100.999, 101.0, 101.001, 86399.999, 0.0005}) {
    Cat021Report w;
    w.time_of_reception_s = t;
    DecodeCounts counts;
    const auto reports = decode(block_of(write_cat021(w)), counts);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_NEAR(*reports[0].time_of_reception_s, t, 2 * kCat021FractionLsbS) << t;
  }
}

TEST(Cat021, WhatTheFormatCannotHoldIsRefusedByName) {
  const auto refused = [](const Cat021Report& r, const char* what) {
    try {
      (void)write_cat021(r);
      ADD_FAILURE() << what << " was written";
    } catch (const std::out_of_range& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  Cat021Report r;
  r.lat_deg = 90.5;
  r.lon_deg = 0.0;
  refused(r, "latitude");
  r = {};
  r.aircraft_address = 0x1000000;
  refused(r, "address");
  r = {};
  r.nacp = 16;
  refused(r, "NACp");
  r = {};
  r.geometric_height_m = 70000.0;
  refused(r, "geometric height");
  r = {};
  r.time_of_applicability_s = 86400.0;
  refused(r, "time of day");
  r = {};
  r.lat_deg = 10.0;
  refused(r, "both angles");
}

// An ADS-B station's report as a plot: the position at its time of applicability with the sd
// of its NACp; what cannot be a reference is counted by reason; a redundant line's copy is one.
TEST(Cat021, AStationsReportIsAPlotOrAReason) {
  const RadarSource station{25, 42, "ADSB", 0.0, EarthModel::four_thirds, 0, core::SiteKind::adsb};
  DecodeCounts counts;
  const Cat021Report hand = decode(block_of(kHandWritten), counts).at(0);
  Cat021Report good = hand;
  good.simulated = false;
  PlotReader reader(station);
  const auto plot = reader.plot_of(good);
  ASSERT_TRUE(std::holds_alternative<core::Plot>(plot));
  const core::Plot& p = std::get<core::Plot>(plot);
  EXPECT_EQ(p.site_id, "ADSB");
  EXPECT_EQ(p.target_id, 0x4ca1f3u);
  EXPECT_EQ(p.stamp_ns, 45'296'500'000'000);  // I021/071, not the time of reception
  EXPECT_NEAR(p.lat_deg, 50.0, 1e-7);
  EXPECT_NEAR(p.height_m, 5774 * 6.25 * 0.3048, 1e-9);
  // NACp 9: EPU < 30 m, the 95 % radius of a circular normal error, sqrt(-2 ln 0.05) sd
  EXPECT_NEAR(p.horizontal_sd_m, 30.0 / std::sqrt(-2.0 * std::log(0.05)), 1e-9);
  const auto reason = [&](Cat021Report r) {
    PlotReader fresh(station);
    const auto got = fresh.plot_of(r);
    return std::holds_alternative<Ignored>(got) ? to_string(std::get<Ignored>(got)) : "plot";
  };
  EXPECT_EQ(reason(hand), "test_or_simulated");  // SIM set
  Cat021Report r = good;
  r.sic = 1;
  EXPECT_EQ(reason(r), "other_source");
  r = good;
  r.nacp = 0;
  EXPECT_EQ(reason(r), "accuracy_unknown");
  r = good;
  r.nacp.reset();
  r.nic.reset();
  EXPECT_EQ(reason(r), "plot");  // no I021/090: the station's configured sd
  r = good;
  r.geometric_height_m.reset();
  EXPECT_EQ(reason(r), "no_geometric_height");
  r = good;
  r.aircraft_address.reset();
  EXPECT_EQ(reason(r), "no_address");
  r = good;
  r.time_of_applicability_s.reset();
  EXPECT_EQ(reason(r), "plot");  // the time of reception then
  r.time_of_reception_s.reset();
  EXPECT_EQ(reason(r), "no_time");
  r = good;
  r.lat_deg.reset();
  EXPECT_EQ(reason(r), "no_position");
  DuplicateFilter copies(2.0);
  EXPECT_FALSE(copies.is_copy(good));
  EXPECT_TRUE(copies.is_copy(good));  // the other line's copy
  r = good;
  r.lat_deg = *r.lat_deg + 1e-6;
  EXPECT_FALSE(copies.is_copy(r));  // another position: another report
}

// Editions 0.23 and 0.24-0.26, written by hand from their specifications: FRN 1 (I021/010),
// 2 (I021/040, SIM set), 3 (I021/030), 4 (I021/130), 5 (I021/080), 6 (I021/140), 7 (I021/090, PA
// = NUCp 7), 10 (I021/145). Wireshark's dissector (Version 0.23) reads the 0.23 record alike.
// Read as edition 2.x the same octets are other items: the edition must be configured.
TEST(Cat021, OlderEditionsAreReadWhereTheyDiffer) {
  const std::vector<std::uint8_t> head{0xff, 0x20, 0x19, 0x2a, 0x20, 0x00, 0x58, 0x78, 0x40};
  const std::vector<std::uint8_t> tail{0x4c, 0xa1, 0xf3, 0x16, 0x8e, 0x00, 0x07, 0x05, 0x78};
  // I021/130: 0.23 3 + 3 octets at 2^-23 x 180 deg; 0.24-0.26 4 + 4 at 2^-25 x 180 deg.
  const std::vector<std::uint8_t> position_23{0x23, 0x8e, 0x39, 0xf9, 0xf4, 0x9f};
  const std::vector<std::uint8_t> position_26{0x00, 0x8e, 0x38, 0xe4, 0xff, 0xe7, 0xd2, 0x7d};
  for (const auto& [edition, position, lsb] :
       {std::tuple{Cat021Edition::v0_23, position_23, 180.0 / 8388608.0},
        std::tuple{Cat021Edition::v0_26, position_26, 180.0 / 33554432.0}}) {
    std::vector<std::uint8_t> record = head;
    record.insert(record.end(), position.begin(), position.end());
    record.insert(record.end(), tail.begin(), tail.end());
    std::vector<Cat021Report> reports;
    DecodeCounts counts;
    const Cat021Edition e = edition;  // a structured binding cannot be captured (clang 14)
    decode_datagram(
        block_of(record), {&cat021_uap(e)},
        [&](std::uint8_t, const Record& r) { reports.push_back(read_cat021(r, e)); }, counts);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(counts.errors_total(), 0u);
    const Cat021Report& r = reports[0];
    EXPECT_EQ(r.sac, 25);
    EXPECT_EQ(r.sic, 42);
    EXPECT_TRUE(r.simulated);
    EXPECT_FALSE(r.test);
    EXPECT_DOUBLE_EQ(*r.time_of_applicability_s, 45296.5);
    EXPECT_NEAR(*r.lat_deg, 50.0, lsb / 2);
    EXPECT_NEAR(*r.lon_deg, -8.5, lsb / 2);
    EXPECT_EQ(*r.aircraft_address, 0x4ca1f3u);
    EXPECT_NEAR(*r.geometric_height_m, 5774 * 6.25 * 0.3048, 1e-9);
    EXPECT_EQ(*r.nucp, 7);
    EXPECT_FALSE(r.nacp.has_value());
    EXPECT_NEAR(*r.pressure_altitude_m, 35000 * 0.3048, 1e-9);
    // As a station's report: its configured sd (NUCp bounds no sd radreg uses); NUCp 0 unknown.
    const RadarSource station{
        25, 42, "ADSB", 0.0, EarthModel::four_thirds, 0, core::SiteKind::adsb, edition};
    Cat021Report good = r;
    good.simulated = false;
    PlotReader reader(station);
    const auto plot = reader.plot_of(good);
    ASSERT_TRUE(std::holds_alternative<core::Plot>(plot));
    EXPECT_EQ(std::get<core::Plot>(plot).horizontal_sd_m, 0.0);  // 0: the station's own
    good.nucp = 0;
    PlotReader again(station);
    EXPECT_EQ(std::get<Ignored>(again.plot_of(good)), Ignored::accuracy_unknown);
    // A site feed of that edition reads the block; one of edition 2.x reads other items.
    auto feed_counts = std::make_shared<FeedCounts>();
    std::vector<core::Plot> out;
    std::vector<std::uint8_t> unsimulated = record;
    unsimulated[4] = 0x00;  // SIM clear
    SiteFeed(station, 2.0, feed_counts).datagram(block_of(unsimulated), out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR(out[0].lat_deg, 50.0, lsb / 2);
    RadarSource v2 = station;
    v2.cat021_edition = Cat021Edition::v2;
    out.clear();
    SiteFeed(v2, 2.0, std::make_shared<FeedCounts>()).datagram(block_of(unsimulated), out);
    EXPECT_TRUE(out.empty() || std::abs(out[0].lat_deg - 50.0) > 1.0);
  }
  EXPECT_EQ(parse_cat021_edition("0.23"), Cat021Edition::v0_23);
  EXPECT_EQ(parse_cat021_edition("0.26"), Cat021Edition::v0_26);
  EXPECT_EQ(parse_cat021_edition("2"), Cat021Edition::v2);
  EXPECT_FALSE(parse_cat021_edition("1.0").has_value());
}

}  // namespace
}  // namespace radreg::asterix
