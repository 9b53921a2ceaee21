// radreg-web without a browser: its config, and what it serves built from what it was given
// (the history bounded, the Prometheus text escaped and typed).

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "radreg/config/yaml_field.hpp"
#include "web_config.hpp"
#include "web_state.hpp"

namespace radreg::web {
namespace {

nlohmann::json bias(int epoch, int publication, double range_m) {
  nlohmann::json site = {{"site_id", "A\"1"},        {"range_m", range_m},
                         {"azimuth_rad", 0.001},     {"elevation_rad", -0.002},
                         {"sd_range_m", 3.5},        {"sd_azimuth_rad", 1e-4},
                         {"sd_elevation_rad", 2e-4}, {"information_ratio", 12.0}};
  return {{"epoch_index", epoch},    {"publication", publication}, {"registrar_id", "r"},
          {"sites", {site}},         {"covariance", {1, 2, 3}},    {"converged", false},
          {"stamp_ns", epoch * 1000}};
}

TEST(WebConfig, ListenIsAddressAndPort) {
  EXPECT_EQ(split_listen("127.0.0.1:8080"), (std::pair<std::string, int>{"127.0.0.1", 8080}));
  EXPECT_EQ(split_listen("[::1]:9000"), (std::pair<std::string, int>{"::1", 9000}));
  EXPECT_THROW(split_listen("127.0.0.1"), std::invalid_argument);
  EXPECT_THROW(split_listen("127.0.0.1:0"), std::invalid_argument);
  EXPECT_THROW(split_listen("127.0.0.1:70000"), std::invalid_argument);
  EXPECT_THROW(split_listen("127.0.0.1:8o8o"), std::invalid_argument);
}

TEST(WebConfig, MistakesAreNamedAtTheirKey) {
  const auto error = [](const std::string& text) {
    try {
      parse_web_config(config::YamlField::from_string(text, "web.yaml"));
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("version: 1\nweb:\n  listen: localhost\n").find("web.yaml:3: web.listen"),
            std::string::npos);
  EXPECT_NE(error("version: 1\nweb:\n  history_epochs: 1\n").find("web.history_epochs"),
            std::string::npos);
  EXPECT_NE(error("version: 1\nweb:\n  colour: red\n").find("unknown key 'colour'"),
            std::string::npos);
  const WebConfig c = parse_web_config(config::YamlField::from_string(
      "version: 1\nweb: {listen: \"0.0.0.0:9090\", max_streams: 4}\n", "web.yaml"));
  EXPECT_EQ(c.listen, "0.0.0.0:9090");
  EXPECT_EQ(c.max_streams, 4);
}

TEST(WebState, HistoryIsBoundedAndARepublishedEpochReplacesItsEntry) {
  WebState s(3);
  s.put_bias(bias(1, 1, 10), 100);
  s.put_bias(bias(1, 2, 11), 200);  // the same epoch again (periodic publication)
  for (int e = 2; e <= 5; ++e) s.put_bias(bias(e, e + 1, 10.0 + e), 100 * e);
  const auto h = s.history()["estimates"];
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0]["epoch_index"], 3);
  EXPECT_EQ(h[2]["epoch_index"], 5);
  EXPECT_FALSE(h[0].contains("covariance")) << "the history leaves the covariance out";
  EXPECT_EQ(s.bias()["publication"], 6);
  EXPECT_TRUE(s.bias().contains("covariance")) << "/api/bias is the estimate as published";
}

TEST(WebState, MetricsAreTypedAndTheirLabelsEscaped) {
  WebState s(10);
  s.put_bias(bias(7, 1, 42.5), 1'000'000'000);
  s.put_status({{"registrar_id", "r"},
                {"received", 10},
                {"accepted", 9},
                {"rejected", {{"late", 1}, {"not_finite", 0}}},
                {"publishing", true},
                {"queue_depth", 0}},
               1'000'000'000);
  const std::string m = s.metrics(3'000'000'000, 2);
  EXPECT_NE(m.find("# TYPE radreg_plots_accepted_total counter\n"
                   "radreg_plots_accepted_total{registrar=\"r\"} 9\n"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("radreg_plots_rejected_total{registrar=\"r\",reason=\"late\"} 1\n"),
            std::string::npos);
  EXPECT_NE(m.find("radreg_bias_sd{site=\"A\\\"1\",component=\"range_m\"} 3.5\n"),
            std::string::npos)
      << "a quote in a label value is escaped";
  EXPECT_NE(m.find("radreg_bias_age_seconds 2\n"), std::string::npos);
  EXPECT_NE(m.find("radreg_web_streams 2\n"), std::string::npos);
  EXPECT_EQ(m.back(), '\n');
}

TEST(WebState, AChangeWakesAWaiter) {
  WebState s(10);
  const auto v = s.version();
  EXPECT_EQ(s.wait_change(v, 10), v) << "nothing came: the wait times out";
  s.put_site({{"site_id", "A"}});
  EXPECT_EQ(s.wait_change(v, 1000), v + 1);
}

}  // namespace
}  // namespace radreg::web
