// The engine's rules (core::check) and the readers that report them at the key that was
// written (file, line, key path, value).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "radreg/config/engine_reader.hpp"
#include "radreg/core/registrar.hpp"

namespace radreg::config {
namespace {

bool names(const std::vector<core::ConfigProblem>& problems, const std::string& field) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const core::ConfigProblem& p) { return p.fields.front() == field; });
}

TEST(EngineRules, DefaultsPassAndEveryRuleNamesItsField) {
  EXPECT_TRUE(core::check(core::RegistrarConfig{}).empty());
  core::RegistrarConfig c;
  c.workers = 257;
  c.epoch_ns = 0;
  c.allowed_lateness_ns = -1;
  c.site_timeout_ns = -1;
  c.max_time_jump_ns = 0;
  c.prior_sd.azimuth_rad = 0;
  c.prior_mean.range_m = std::nan("");
  const auto problems = core::check(c);
  for (const char* field :
       {"workers", "epoch_ns", "pairing_tolerance_ns", "allowed_lateness_ns", "site_timeout_ns",
        "max_time_jump_ns", "prior_sd.azimuth_rad", "prior_mean.range_m"}) {
    EXPECT_TRUE(names(problems, field)) << field;
  }
  EXPECT_THROW(core::validate(c), std::invalid_argument);
  EXPECT_THROW(core::Registrar(c, nullptr), std::invalid_argument);
}

TEST(EngineRules, PairingToleranceMustBeShorterThanTheEpoch) {
  core::RegistrarConfig c;
  c.pairing_tolerance_ns = c.epoch_ns - 1;
  EXPECT_TRUE(core::check(c).empty());
  c.pairing_tolerance_ns = c.epoch_ns;
  const auto problems = core::check(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].fields, (std::vector<std::string>{"pairing_tolerance_ns", "epoch_ns"}));
}

TEST(EngineRules, SiteDescriptorRules) {
  core::SiteDescriptor d;
  d.site_id = "A";
  d.lat_deg = 60;
  d.lon_deg = 10;
  d.height_m = 50;
  d.sigma_range_m = 100;
  EXPECT_TRUE(core::check(d).empty());
  d.lat_deg = 90.5;
  d.height_m = -2e4;
  d.sigma_elevation_rad = 0;
  const auto problems = core::check(d);
  EXPECT_TRUE(names(problems, "lat_deg"));
  EXPECT_TRUE(names(problems, "height_m"));
  EXPECT_TRUE(names(problems, "sigma_elevation_rad"));
  try {
    core::validate(d);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("site A: lat_deg"), std::string::npos) << e.what();
  }
}

// Reads `text` as an engine section and checks it as a config reader does.
core::RegistrarConfig read(const std::string& text) {
  const YamlField root = YamlField::from_string(text, "engine.yaml");
  core::RegistrarConfig c;
  FieldMap where;
  read_engine_section(root["engine"], core::engine_sections(), c, where);
  where.raise_first(core::check(c), root["engine"]);
  return c;
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return "";
}

TEST(EngineSection, ReadsEveryKey) {
  const auto c = read(
      "engine:\n  estimator: paper\n  workers: 3\n  epoch_s: 2\n  epoch_offset_s: -1\n"
      "  pairing_tolerance_s: 0.2\n  allowed_lateness_s: 4\n  site_timeout_s: 0\n"
      "  target_timeout_s: 600\n"
      "  max_time_jump_s: 60\n  prior:\n    beta0: {range_m: 10, azimuth_rad: 0.001, "
      "elevation_rad: 0}\n    sd: {range_m: 500, azimuth_rad: 0.01, elevation_rad: 0.02}\n");
  EXPECT_EQ(c.estimator, core::EstimatorKind::paper);
  EXPECT_EQ(c.workers, 3);
  EXPECT_EQ(c.epoch_ns, 2'000'000'000);
  EXPECT_EQ(c.epoch_offset_ns, -1'000'000'000);
  EXPECT_EQ(c.pairing_tolerance_ns, 200'000'000);
  EXPECT_EQ(c.allowed_lateness_ns, 4'000'000'000);
  EXPECT_EQ(c.target_timeout_ns, 600'000'000'000);
  EXPECT_EQ(c.site_timeout_ns, 0);
  EXPECT_EQ(c.max_time_jump_ns, 60'000'000'000);
  EXPECT_DOUBLE_EQ(c.prior_mean.range_m, 10);
  EXPECT_DOUBLE_EQ(c.prior_sd.elevation_rad, 0.02);
}

// Before: validate() threw and the reader re-wrapped it, so every rule was reported at the
// section "engine", not at the key.
TEST(EngineSection, ABrokenRuleIsReportedAtItsKeyWithLineAndValue) {
  EXPECT_EQ(error_of("engine:\n  workers: 300\n"),
            "engine.yaml:2: engine.workers: value \"300\" must be in [0, 256] (0: on the calling "
            "thread)");
  EXPECT_EQ(error_of("engine:\n  epoch_s: 1\n  pairing_tolerance_s: 1\n"),
            "engine.yaml:3: engine.pairing_tolerance_s: value \"1\" must be at least 0 and less "
            "than the epoch (1 s)");
  // The tolerance left at its default: the epoch is what the user wrote, so it is named.
  EXPECT_EQ(error_of("engine:\n  epoch_s: 0.02\n"),
            "engine.yaml:2: engine.epoch_s: value \"0.02\" gives a pairing tolerance 0.05 s that "
            "must be at least 0 and less than the epoch (0.02 s)");
  const std::string sd = error_of(
      "engine:\n  prior:\n    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}\n"
      "    sd: {range_m: 500, azimuth_rad: -0.01, elevation_rad: 0.02}\n");
  EXPECT_NE(sd.find("engine.yaml:4: engine.prior.sd.azimuth_rad: value \"-0.01\" must be a "
                    "positive number"),
            std::string::npos)
      << sd;
  EXPECT_NE(error_of("engine:\n  estimator: ekf\n")
                .find("\"ekf\" is not allowed; allowed: paper, "
                      "relinearized"),
            std::string::npos);
  EXPECT_NE(error_of("engine:\n  epoch_s: 1e12\n").find("beyond +-4e9 s"), std::string::npos);
}

TEST(EngineSection, OnlyTheAllowedKeysAreRead) {
  const YamlField root = YamlField::from_string("filter:\n  epoch_s: 2\n", "s.yaml");
  core::RegistrarConfig c;
  FieldMap where;
  try {
    read_engine_section(root["filter"], {"workers"}, c, where);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2: filter.epoch_s: unknown key 'epoch_s'; "
                                         "allowed here: workers"),
              std::string::npos)
        << e.what();
  }
}

TEST(SiteDescriptorReader, ReadsDegreesAndReportsAtTheKey) {
  const YamlField ok = YamlField::from_string(
      "lat_deg: 60\nlon_deg: 10\nheight_m: 5\nsigma_range_m: 100\nsigma_azimuth_deg: 0.1\n"
      "sigma_elevation_deg: 0.2\n",
      "d.yaml");
  const core::SiteDescriptor d = read_site_descriptor(ok, "X");
  EXPECT_EQ(d.site_id, "X");
  EXPECT_DOUBLE_EQ(d.sigma_elevation_rad, 0.2 * core::kDegToRad);
  const YamlField bad = YamlField::from_string(
      "lat_deg: 60\nlon_deg: 181\nheight_m: 5\nsigma_range_m: 100\nsigma_azimuth_deg: 0\n"
      "sigma_elevation_deg: 0.2\n",
      "d.yaml");
  try {
    read_site_descriptor(bad, "X");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "d.yaml:2: lon_deg: value \"181\" must be in [-180, 180] "
              "degrees");
  }
}

}  // namespace
}  // namespace radreg::config
