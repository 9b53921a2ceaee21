// Scenario files: the project's own load, and every kind of mistake is named precisely.

#include <gtest/gtest.h>

#include <filesystem>

#include <fstream>
#include <regex>

#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/scenario.hpp"
#include "test_support.hpp"

namespace radreg::core {
namespace {

// The simulation side drives these tests.
using namespace radreg::sim;  // NOLINT(google-build-using-namespace)

const char* kGood = R"(version: 1
name: tiny
sites:
  - id: A
    lat_deg: 60
    lon_deg: 10
    height_m: 0
    sigma_range_m: 100
    sigma_azimuth_deg: 0.1
    sigma_elevation_deg: 0.1
    bias: {range_m: 100, azimuth_rad: 0.001, elevation_rad: 0.002}
  - id: B
    lat_deg: 61
    lon_deg: 11
    height_m: 10
    sigma_range_m: 100
    sigma_azimuth_deg: 0.1
    sigma_elevation_deg: 0.1
    bias: {range_m: 100, azimuth_rad: 0.001, elevation_rad: 0.002}
targets:
  - id: 1
    trajectory: {type: linear, frame: A, p0_m: [1000, 2000, 3000], velocity_mps: [100, 0, 0]}
sampling:
  period_s: 1
  steps: 10
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Expects parsing to fail with a message holding every one of the parts.
void expect_error(const std::string& text, std::initializer_list<std::string> parts) {
  try {
    parse_scenario(text, "bad.yaml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

TEST(ScenarioConfig, ProjectScenariosLoad) {
  const Scenario paper = load_scenario(test::scenario_path("zhang2013.yaml"));
  EXPECT_EQ(paper.sites.size(), 2u);
  EXPECT_EQ(paper.targets.size(), 4u);
  EXPECT_EQ(paper.steps, 100);
  EXPECT_EQ(paper.runs, 100);
  EXPECT_NEAR(paper.sites[0].descriptor.height_m, 0.0275 * kMetresPerNauticalMile, 1e-9);
  EXPECT_NEAR(paper.sites[1].descriptor.height_m, 0.1182 * kMetresPerNauticalMile, 1e-9);
  EXPECT_NEAR(paper.sites[0].descriptor.sigma_azimuth_rad, 0.1 * kDegToRad, 1e-15);
  EXPECT_DOUBLE_EQ(paper.registrar.prior_sd.range_m, 2000.0);
  const Scenario three = load_scenario(test::scenario_path("three-site.yaml"));
  EXPECT_EQ(three.sites.size(), 3u);
}

// Every scenario the project ships loads: a key given twice or one unknown there fails here
// first, not in a user's hands.
TEST(ScenarioConfig, EveryShippedScenarioLoads) {
  int loaded = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(test::source_path("deploy/scenarios"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    EXPECT_NO_THROW(load_scenario(entry.path().string()));
    ++loaded;
  }
  EXPECT_GE(loaded, 10);
}

TEST(ScenarioConfig, GoodTextParses) {
  const Scenario s = parse_scenario(kGood, "good.yaml");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.registrar.estimator, EstimatorKind::relinearized);
}

TEST(ScenarioConfig, ErrorsNameFileKeyLineValueAndWhatIsAllowed) {
  expect_error(
      replace(kGood,
              "sigma_range_m: 100\n    sigma_azimuth_deg: 0.1\n    sigma_elevation_deg: 0.1\n    "
              "bias: {range_m: 100, azimuth_rad: 0.001, elevation_rad: 0.002}\n  - id: B",
              "sigma_range_m: -4\n    sigma_azimuth_deg: 0.1\n    sigma_elevation_deg: 0.1\n    "
              "bias: {range_m: 100, azimuth_rad: 0.001, elevation_rad: 0.002}\n  - id: B"),
      {"bad.yaml:8:", "sites[0].sigma_range_m", "\"-4\"", "positive"});
  expect_error(replace(kGood, "lat_deg: 61", "lat_deg: 91"),
               {"bad.yaml:13:", "sites[1].lat_deg", "\"91\"", "[-90, 90]"});
  expect_error(replace(kGood, "frame: A", "frame: Q"),
               {"targets[0].trajectory.frame", "\"Q\"", "names no site"});
  expect_error(replace(kGood, "steps: 10", "stepz: 10"),
               {"sampling.stepz", "unknown key", "allowed here"});
  expect_error(replace(kGood, "steps: 10", "steps: 10\n  steps: 20"),
               {"bad.yaml:", "sampling.steps", "given twice", "first at line"});
  expect_error(replace(kGood, "version: 1", "version: 2"),
               {"bad.yaml:1:", "version", "\"2\"", "1 to 1"});
  expect_error(replace(kGood, "type: linear", "type: spiral"),
               {"trajectory.type", "\"spiral\"", "linear, waypoints"});
  expect_error(replace(kGood, "period_s: 1", "period_s: fast"),
               {"sampling.period_s", "\"fast\"", "not a finite number"});
  expect_error(replace(kGood, "  - id: B", "  - id: A"), {"sites[1].id", "duplicate site id"});
  expect_error(replace(kGood, "p0_m: [1000, 2000, 3000]", "p0_m: [1000, 2000]"),
               {"p0_m", "3 numbers"});
  expect_error(replace(kGood, "sampling:\n  period_s: 1\n  steps: 10\n", ""),
               {"missing required key 'sampling'"});
  expect_error(std::string(kGood) + "filter: {estimator: ekf}\n",
               {"filter.estimator", "\"ekf\"", "paper, relinearized"});
  expect_error(std::string(kGood) + "filter: {pairing_tolerance_s: 1.5}\n",
               {"filter.pairing_tolerance_s", "\"1.5\"", "less than the epoch (1 s)"});
  expect_error(std::string(kGood) + "filter: {workers: 300}\n",
               {"filter.workers", "\"300\"", "[0, 256]"});
  expect_error(std::string(kGood) +
                   "filter: {prior: {beta0: {range_m: 0, azimuth_rad: 0, "
                   "elevation_rad: 0}, sd: {range_m: 0, azimuth_rad: 1, "
                   "elevation_rad: 1}}}\n",
               {"filter.prior.sd.range_m", "\"0\"", "positive"});
  expect_error("version: 1\nsites: [\n", {"bad.yaml:", "not valid YAML"});
}

// Before: with no filter section the error named a missing 'filter' key, not the period.
TEST(ScenarioConfig, AShortPeriodIsReportedAtThePeriodNotAtAMissingFilterSection) {
  expect_error(replace(kGood, "period_s: 1", "period_s: 0.04"),
               {"bad.yaml:", "sampling.period_s", "\"0.04\"", "pairing tolerance 0.05 s",
                "less than the epoch (0.04 s)"});
  // The same period with a tolerance that fits is fine.
  EXPECT_NO_THROW(parse_scenario(
      replace(kGood, "period_s: 1", "period_s: 0.04") + "filter: {pairing_tolerance_s: 0.01}\n",
      "ok.yaml"));
}

TEST(ScenarioConfig, MissingFileIsNamed) {
  try {
    load_scenario("/nonexistent/dir/scenario.yaml");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/scenario.yaml"), std::string::npos);
  }
}

TEST(ScenarioConfig, AKeyThatIsNotANameIsNamedAtItsLine) {
  // Found by fuzz.config (tests/fuzz/regressions/config): a tagged sequence as a key made
  // yaml-cpp throw its own conversion error, which names no file.
  try {
    const auto root = config::YamlField::from_string("a: 1\n[x, y]: 2\n", "keys.yaml");
    root.only_keys({"a"});
    FAIL() << "accepted a sequence as a key";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("keys.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a key must be a plain name"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace radreg::core
