// The registrar's and the site's configuration files: the shipped examples load with the values
// they document, and mistakes are named by file, line, key path and value.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "radreg/config/yaml_field.hpp"
#include "registrar_service_config.hpp"
#include "site_config.hpp"

namespace radreg {
namespace {

std::string source(const std::string& relative) {
  return std::string(RADREG_SOURCE_DIR) + "/" + relative;
}

class ConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("radreg-service-config-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  template <typename Load>
  std::string error_of(Load load, const std::string& path) const {
    try {
      load(path);
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for " << path;
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(ConfigFiles, ShippedRegistrarConfigHoldsWhatItDocuments) {
  const auto c = registrar::load_registrar_config(source("deploy/config/registrar.yaml"));
  // Its header says the values shown are the defaults unless marked "(example)".
  const registrar::RegistrarServiceConfig defaults;
  const core::RegistrarConfig engine_defaults;
  EXPECT_EQ(c.engine.workers, engine_defaults.workers);
  EXPECT_EQ(c.engine.estimator, engine_defaults.estimator);
  EXPECT_EQ(c.engine.epoch_ns, engine_defaults.epoch_ns);
  EXPECT_EQ(c.engine.allowed_lateness_ns, engine_defaults.allowed_lateness_ns);
  EXPECT_EQ(c.engine.site_timeout_ns, engine_defaults.site_timeout_ns);
  EXPECT_EQ(c.engine.max_time_jump_ns, engine_defaults.max_time_jump_ns);
  EXPECT_EQ(c.engine.target_timeout_ns, engine_defaults.target_timeout_ns);
  EXPECT_EQ(c.rank, defaults.rank);
  EXPECT_EQ(c.failover_timeout_s, defaults.failover_timeout_s);
  EXPECT_EQ(c.startup_wait_s, defaults.startup_wait_s);
  EXPECT_EQ(c.idle_flush_s, defaults.idle_flush_s);
  EXPECT_EQ(c.state_history, defaults.state_history);
  EXPECT_EQ(c.missing_report_s, defaults.missing_report_s);
  EXPECT_EQ(c.publication.change_fraction, defaults.publication.change_fraction);
  EXPECT_EQ(c.publication.period_ns, defaults.publication.period_ns);
  EXPECT_DOUBLE_EQ(c.engine.prior_sd.range_m, engine_defaults.prior_sd.range_m);
  EXPECT_EQ(c.engine.alignment.enabled, engine_defaults.alignment.enabled);
  EXPECT_EQ(c.engine.alignment.max_gap_ns, engine_defaults.alignment.max_gap_ns);
  EXPECT_EQ(c.engine.alignment.manoeuvre_accel_mps2,
            engine_defaults.alignment.manoeuvre_accel_mps2);
  EXPECT_EQ(c.engine.gate.probability, engine_defaults.gate.probability);
  EXPECT_FALSE(c.engine.drift.drifts());
  EXPECT_EQ(c.engine.change_detection.enabled, engine_defaults.change_detection.enabled);
  EXPECT_EQ(c.engine.change_detection.window_epochs,
            engine_defaults.change_detection.window_epochs);
  EXPECT_EQ(c.engine.change_detection.probability, engine_defaults.change_detection.probability);
  EXPECT_EQ(c.engine.change_detection.reinflate_sd.range_m,
            engine_defaults.change_detection.reinflate_sd.range_m);
  // The examples.
  EXPECT_EQ(c.expected_sites, (std::vector<core::SiteId>{"A", "B"}));
  EXPECT_EQ(c.engine.pairing_tolerance_ns, 100'000'000);
  EXPECT_EQ(c.engine.epoch_offset_ns, -500'000'000);
  EXPECT_EQ(c.checkpoint_file, "");  // off unless configured
  EXPECT_EQ(c.checkpoint_period_s, defaults.checkpoint_period_s);
  const auto three =
      registrar::load_registrar_config(source("deploy/config/three-site-registrar.yaml"));
  EXPECT_EQ(three.expected_sites, (std::vector<core::SiteId>{"A", "B", "C"}));
}

TEST_F(ConfigFiles, RegistrarMistakesAreNamedAtTheirKey) {
  const auto load = [](const std::string& p) { registrar::load_registrar_config(p); };
  EXPECT_NE(error_of(load, write("r1.yaml",
                                 "version: 1\nengine:\n  epoch_s: 0.5\n  "
                                 "pairing_tolerance_s: 0.6\n"))
                .find("r1.yaml:4: engine.pairing_tolerance_s: value \"0.6\""),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r2.yaml", "version: 1\nregistrar:\n  startup_wait_s: -1\n"))
                .find("r2.yaml:3: registrar.startup_wait_s: value \"-1\" is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r3.yaml",
                                 "version: 1\npublish:\n  converged_sd: {range_m: 1, "
                                 "azimuth_rad: 0, elevation_rad: 1}\n"))
                .find("r3.yaml:3: publish.converged_sd.azimuth_rad: value \"0\" must be a "
                      "positive number"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r5.yaml", "version: 1\nengine:\n  alignment: {max_gap_s: 0}\n"))
                .find("r5.yaml:3: engine.alignment.max_gap_s: value \"0\""),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r6.yaml",
                                 "version: 1\nengine:\n  process_noise: {range_m: -1, "
                                 "azimuth_rad: 0, elevation_rad: 0}\n"))
                .find("r6.yaml:3: engine.process_noise.range_m: value \"-1\""),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r7.yaml",
                                 "version: 1\nengine:\n  change_detection:\n    "
                                 "window_epochs: 0\n"))
                .find("r7.yaml:4: engine.change_detection.window_epochs: value \"0\""),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r8.yaml", "version: 1\nregistrar:\n  failover_timeout_s: 1\n"))
                .find("r8.yaml:3: registrar.failover_timeout_s: value \"1\" must be longer "
                      "than the status period"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r9.yaml", "version: 1\nengine:\n  target_timeout_s: 1\n"))
                .find("r9.yaml:3: engine.target_timeout_s: value \"1\""),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r10.yaml",
                                 "version: 1\nregistrar:\n  checkpoint: {file: cp, period_s: 0}\n"))
                .find("r10.yaml:3: registrar.checkpoint.period_s: value \"0\" is out of range"),
            std::string::npos);
  EXPECT_NE(
      error_of(load, write("r11.yaml", "version: 1\nregistrar:\n  checkpoint: {period_s: 5}\n"))
          .find("r11.yaml:3: registrar.checkpoint: missing required key 'file'"),
      std::string::npos);
  EXPECT_NE(
      error_of(load, write("r12.yaml", "version: 1\nregistrar:\n  shards: {state_history: 1}\n"))
          .find("r12.yaml:3: registrar.shards.state_history: value \"1\" is out of range"),
      std::string::npos);
  EXPECT_NE(error_of(load, write("r13.yaml", "version: 1\nregistrar:\n  shards: {missing: 1}\n"))
                .find("unknown key 'missing'"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("r4.yaml", "version: 1\nengin: {}\n"))
                .find("r4.yaml:2: engin: unknown key 'engin'"),
            std::string::npos);
  EXPECT_NE(error_of(load, (dir_ / "none.yaml").string()).find("none.yaml: cannot open file"),
            std::string::npos);
}

TEST_F(ConfigFiles, TheCheckpointFileIsRelativeToTheConfig) {
  const auto c = registrar::load_registrar_config(write(
      "cp.yaml", "version: 1\nregistrar:\n  checkpoint: {file: state/reg.ckpt, period_s: 2.5}\n"));
  EXPECT_EQ(c.checkpoint_file, (dir_ / "state/reg.ckpt").string());
  EXPECT_EQ(c.checkpoint_period_s, 2.5);
}

TEST_F(ConfigFiles, ShippedSiteConfigsLoad) {
  for (const char* name : {"site-a.yaml", "site-b.yaml", "three-site-a.yaml", "three-site-b.yaml",
                           "three-site-c.yaml"}) {
    const auto c = site::load_site_config(source(std::string("deploy/config/") + name));
    EXPECT_EQ(c.source, site::SiteConfig::Source::scenario) << name;
    EXPECT_TRUE(std::filesystem::is_regular_file(c.scenario)) << name << ": " << c.scenario;
    EXPECT_EQ(c.speed, 1.0) << name;
  }
  const auto a = site::load_site_config(source("deploy/config/site-asterix.yaml"));
  EXPECT_EQ(a.source, site::SiteConfig::Source::asterix);
  EXPECT_EQ(a.asterix.udp, "239.255.48.1:8600");
  EXPECT_EQ(a.asterix.interface_address, "127.0.0.1");
  EXPECT_EQ(a.asterix.sic, 1);
  EXPECT_FALSE(a.asterix.date_ns);
  EXPECT_EQ(a.asterix.earth_model, asterix::EarthModel::four_thirds);
  ASSERT_TRUE(a.descriptor);
  EXPECT_EQ(a.descriptor->scan_period_s, 4.0);
}

TEST_F(ConfigFiles, AsterixMistakesAreNamedAtTheirKey) {
  const auto load = [](const std::string& p) { site::load_site_config(p); };
  const std::string head = "version: 1\nsite:\n  id: A\n  source: asterix\n  scenario: x.yaml\n";
  EXPECT_NE(error_of(load, write("a1.yaml", head + "  asterix: {sac: 0, sic: 1}\n"))
                .find("a1.yaml:6: site.asterix: needs exactly one of 'file'"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("a2.yaml", head + "  asterix: {udp: \"h:1\", sac: 0, sic: 300}\n"))
                .find("a2.yaml:6: site.asterix.sic: value \"300\" is out of range"),
            std::string::npos);
  EXPECT_NE(
      error_of(load, write("a3.yaml", head + "  asterix: {udp: \"h:1\", sac: 0, sic: 1, date: "
                                             "2026-02-30}\n"))
          .find("a3.yaml:6: site.asterix.date: value \"2026-02-30\" must be a date"),
      std::string::npos);
  EXPECT_NE(error_of(load, write("a4.yaml", head)).find("source: asterix needs the key 'asterix'"),
            std::string::npos);
}

TEST_F(ConfigFiles, SiteMistakesAreNamedAtTheirKey) {
  const auto load = [](const std::string& p) { site::load_site_config(p); };
  EXPECT_NE(error_of(load, write("s1.yaml", "version: 1\nsite:\n  id: A\n  source: csv\n"))
                .find("s1.yaml:3: site: source: csv needs the key 'csv'"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("s2.yaml",
                                 "version: 1\nsite:\n  id: A\n  source: csv\n  csv: "
                                 "p.csv\n  descriptor: {lat_deg: 95, lon_deg: 0, "
                                 "height_m: 0, sigma_range_m: 1,\n    "
                                 "sigma_azimuth_deg: 1, sigma_elevation_deg: 1}\n"))
                .find("s2.yaml:6: site.descriptor.lat_deg: value \"95\" must be in [-90, 90]"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("s3.yaml", "version: 1\nsite:\n  id: A\n  source: radar\n"))
                .find("s3.yaml:4: site.source: value \"radar\" is not allowed"),
            std::string::npos);
}

TEST_F(ConfigFiles, SiteBatchesAreReadAndTheirMistakesNamed) {
  const std::string head = "version: 1\nsite:\n  id: A\n  source: scenario\n  scenario: x.yaml\n";
  const auto c = site::load_site_config(
      write("b0.yaml", head + "  batch: {max_plots: 256, max_delay_ms: 5}\n"));
  EXPECT_EQ(c.batch.max_plots, 256);
  EXPECT_EQ(c.batch.max_delay_ms, 5.0);
  const auto d = site::load_site_config(write("b1.yaml", head));
  EXPECT_EQ(d.batch.max_plots, 1);  // a plot per sample on radreg/plots, as before batches
  const auto load = [](const std::string& p) { site::load_site_config(p); };
  EXPECT_NE(error_of(load, write("b2.yaml", head + "  batch: {max_plots: 5000}\n"))
                .find("b2.yaml:6: site.batch.max_plots: value \"5000\" is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("b3.yaml", head + "  batch: {max_plots: 0}\n"))
                .find("site.batch.max_plots: value \"0\" is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(load, write("b4.yaml", head + "  batch: {max_delay_ms: -1}\n"))
                .find("site.batch.max_delay_ms: value \"-1\""),
            std::string::npos);
  EXPECT_NE(error_of(load, write("b5.yaml", head + "  batch: {size: 3}\n")).find("size"),
            std::string::npos);
}

TEST(SiteSpeed, MaxOrAPositiveNumber) {
  EXPECT_EQ(site::parse_speed("max"), 0.0);
  EXPECT_EQ(site::parse_speed("3.5"), 3.5);
  EXPECT_THROW(site::parse_speed("0"), std::invalid_argument);
  EXPECT_THROW(site::parse_speed("fast"), std::invalid_argument);
  EXPECT_THROW(site::parse_speed(""), std::invalid_argument);
}

}  // namespace
}  // namespace radreg
