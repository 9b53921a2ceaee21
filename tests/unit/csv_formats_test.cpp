// plots.csv: what radreg-sim writes, radreg-site reads back exactly; files from other tools
// (CRLF line endings, a byte order mark) are read too; every error names file, line, column.

#include "radreg/sim/csv_formats.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "radreg/config/yaml_field.hpp"

namespace radreg::sim {
namespace {

class PlotsCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("radreg-csv-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  // Expects read_plots_csv to fail with a message holding every part.
  void expect_error(const std::string& path, std::initializer_list<std::string> parts) const {
    try {
      read_plots_csv(path, "A", 0);
      ADD_FAILURE() << "no error for " << path;
    } catch (const config::ConfigError& e) {
      for (const auto& part : parts)
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
            << e.what() << "\n  lacks: " << part;
    }
  }

  static core::Plot plot(core::TargetId target, std::int64_t stamp, double range) {
    core::Plot p;
    p.site_id = "A";
    p.target_id = target;
    p.stamp_ns = stamp;
    p.range_m = range;
    p.azimuth_rad = 0.1 + 1.0 / 3.0;  // not representable in few digits
    p.elevation_rad = -std::numeric_limits<double>::denorm_min();
    return p;
  }

  std::filesystem::path dir_;
};

TEST_F(PlotsCsv, WhatIsWrittenIsReadBackBitForBit) {
  std::string text = std::string(kPlotsCsvHeader) + "\n";
  const core::Plot a = plot(7, 1'000'000'000, 123456.78901234567);
  const core::Plot b = plot(8, 2'000'000'000, 1e-300);
  append_plot_row(text, 0, 1, a);
  append_plot_row(text, 1, 1, plot(9, 5, 1.0));  // another run: not read
  append_plot_row(text, 0, 2, b);
  const auto plots = read_plots_csv(write("plots.csv", text), "A", 0);
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[0].target_id, 7u);
  EXPECT_EQ(plots[0].range_m, a.range_m);
  EXPECT_EQ(plots[0].azimuth_rad, a.azimuth_rad);
  EXPECT_EQ(plots[0].elevation_rad, a.elevation_rad);
  EXPECT_EQ(plots[1].range_m, b.range_m);
  EXPECT_EQ(plots[0].sequence, 1u);
  EXPECT_EQ(plots[1].sequence, 2u);
}

// An ADS-B report's columns round-trip as a radar's do.
TEST_F(PlotsCsv, AnAdsbReportsPositionIsReadBackBitForBit) {
  std::string text = std::string(kPlotsCsvHeader) + "\n";
  core::Plot a;
  a.site_id = "ADSB";
  a.target_id = 3;
  a.stamp_ns = 7;
  a.lat_deg = 50.0 + 1.0 / 3.0;
  a.lon_deg = -8.0 - 1.0 / 7.0;
  a.height_m = 10668.000000000002;
  a.horizontal_sd_m = 37.8;
  append_plot_row(text, 0, 1, a);
  const auto plots = read_plots_csv(write("adsb.csv", text), "ADSB", 0);
  ASSERT_EQ(plots.size(), 1u);
  EXPECT_EQ(plots[0].lat_deg, a.lat_deg);
  EXPECT_EQ(plots[0].lon_deg, a.lon_deg);
  EXPECT_EQ(plots[0].height_m, a.height_m);
  EXPECT_EQ(plots[0].horizontal_sd_m, a.horizontal_sd_m);
}

// A 2d radar's altitude report too; a file written before 2d radars (12 columns) still reads.
TEST_F(PlotsCsv, A2dPlotsAltitudeIsReadBackBitForBit) {
  std::string text = std::string(kPlotsCsvHeader) + "\n";
  core::Plot a = plot(4, 9, 98765.4321);
  a.elevation_rad = 0.0;
  a.pressure_altitude_m = 10668.000000000002;
  append_plot_row(text, 0, 1, a);
  const auto plots = read_plots_csv(write("2d.csv", text), "A", 0);
  ASSERT_EQ(plots.size(), 1u);
  EXPECT_EQ(plots[0].pressure_altitude_m, a.pressure_altitude_m);
  EXPECT_EQ(plots[0].range_m, a.range_m);
  const std::string old =
      std::string(kPlotsCsvAdsbHeader) + "\n0,A,1,1,1000,5000,0.5,0.1,0,0,0,0\n";
  const auto read_old = read_plots_csv(write("12.csv", old), "A", 0);
  ASSERT_EQ(read_old.size(), 1u);
  EXPECT_EQ(read_old[0].pressure_altitude_m, 0.0);
}

// Before: a file from Python's csv module or a spreadsheet was refused with
// 'expected the header "run,site,…", got "run,site,…"' (the \r was invisible).
TEST_F(PlotsCsv, CrlfLineEndingsAndAByteOrderMarkAreAccepted) {
  const std::string lf = std::string(kPlotsCsvRadarHeader) + "\n0,A,1,1,1000,5000,0.5,0.1\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto from_lf = read_plots_csv(write("lf.csv", lf), "A", 0);
  const auto from_crlf = read_plots_csv(write("crlf.csv", crlf), "A", 0);
  const auto from_bom = read_plots_csv(write("bom.csv", "\xEF\xBB\xBF" + crlf), "A", 0);
  ASSERT_EQ(from_lf.size(), 1u);
  ASSERT_EQ(from_crlf.size(), 1u);
  ASSERT_EQ(from_bom.size(), 1u);
  EXPECT_EQ(from_crlf[0].elevation_rad, from_lf[0].elevation_rad);
  EXPECT_EQ(from_bom[0].stamp_ns, 1000);
}

TEST_F(PlotsCsv, AHeaderThatDiffersInvisiblyIsShownWithItsInvisibleCharacters) {
  const std::string header = "run,site,target,k,stamp_ns,range_m,azimuth_rad,elevation_rad \t";
  expect_error(write("h.csv", header + "\n"),
               {"h.csv:1: expected the header", "elevation_rad \\t\""});
  expect_error(write("nul.csv", std::string("run,site\0", 9) + "\n"), {"run,site\\x00"});
}

TEST_F(PlotsCsv, BadRowsNameFileLineColumnAndValue) {
  const std::string h = std::string(kPlotsCsvRadarHeader) + "\n";
  expect_error(write("a.csv", h + "0,A,1,1,1000,5000,0.5\n"),
               {"a.csv:2: expected 8 columns, got 7"});
  expect_error(write("f.csv", std::string(kPlotsCsvHeader) + "\n0,A,1,1,1000,5000,0.5,0.1\n"),
               {"f.csv:2: expected 13 columns, got 8"});
  expect_error(write("g.csv", std::string(kPlotsCsvAdsbHeader) +
                                  "\n0,A,1,1,1000,0,0,0,50.1,8.2,10000,north\n"),
               {"g.csv:2: column horizontal_sd_m: value \"north\" is not a number"});
  expect_error(
      write("p.csv", std::string(kPlotsCsvHeader) + "\n0,A,1,1,1000,9e4,1,0,0,0,0,0,FL350\n"),
      {"p.csv:2: column pressure_altitude_m: value \"FL350\" is not a number"});
  expect_error(write("b.csv", h + "0,A,1,1,10x0,5000,0.5,0.1\n"),
               {"b.csv:2: column stamp_ns: value \"10x0\" is not an integer"});
  expect_error(write("c.csv", h + "0,A,1,1,1000,far,0.5,0.1\r\n"),
               {"c.csv:2: column range_m: value \"far\" is not a number"});
  expect_error(write("d.csv", h + "0,A,-3,1,1000,5000,0.5,0.1\n"),
               {"d.csv:2: column target: value \"-3\" is negative"});
  expect_error(write("e.csv", h + "0,A,1,1,2000,5000,0.5,0.1\n0,A,1,2,1000,5000,0.5,0.1\n"),
               {"e.csv:3: column stamp_ns", "earlier than the previous row"});
  expect_error((dir_ / "missing.csv").string(), {"missing.csv: cannot open file"});
}

TEST(Visible, ShowsWhatCannotBeSeen) {
  EXPECT_EQ(visible("a\r\n\tb"), "a\\r\\n\\tb");
  EXPECT_EQ(visible("\xEF\xBB\xBF"), "\\xEF\\xBB\\xBF");
  EXPECT_EQ(visible("plain"), "plain");
}

}  // namespace
}  // namespace radreg::sim
