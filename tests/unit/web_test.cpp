// radreg-web without a browser: its config, and what it serves built from what it was given
// (the history bounded, the Prometheus text escaped and typed).

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "latency_histogram.hpp"
#include "radreg/config/yaml_field.hpp"
#include "web_config.hpp"
#include "web_query.hpp"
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
  EXPECT_FALSE(c.tls);
  EXPECT_TRUE(c.tokens_file.empty());
  // TLS and auth name files that must exist, relative to the config's directory.
  EXPECT_NE(error("version: 1\nweb:\n  tls: {certificate: no-such.pem, key: no-such.key}\n")
                .find("web.yaml:3: web.tls.certificate: value \"no-such.pem\" is not a file"),
            std::string::npos);
  const std::string a_file = std::string(RADREG_SOURCE_DIR) + "/deploy/config/web.yaml";
  EXPECT_NE(error("version: 1\nweb:\n  tls: {certificate: " + a_file + "}\n")
                .find("web.tls: missing required key 'key'"),
            std::string::npos);
  EXPECT_NE(error("version: 1\nweb:\n  auth: {tokens_file: nope.txt}\n")
                .find("web.auth.tokens_file: value \"nope.txt\" is not a file"),
            std::string::npos);
  EXPECT_NE(error("version: 1\nweb:\n  auth: {users: x}\n").find("unknown key 'users'"),
            std::string::npos);
}

TEST(WebConfig, LoopbackAddresses) {
  EXPECT_TRUE(is_loopback("127.0.0.1"));
  EXPECT_TRUE(is_loopback("127.3.2.1"));
  EXPECT_TRUE(is_loopback("::1"));
  EXPECT_TRUE(is_loopback("localhost"));
  EXPECT_FALSE(is_loopback("0.0.0.0"));
  EXPECT_FALSE(is_loopback("198.51.100.7"));
  EXPECT_FALSE(is_loopback("::"));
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
                {"queue_depth", 0},
                {"close_to_publication_histogram",
                 {{"le_s", {0.001, 0.01}}, {"cumulative", {2, 5}}, {"sum_s", 0.25}, {"count", 6}}}},
               1'500'000'000);
  const std::string m = s.metrics({.streams = 2}, "9.9.9");
  EXPECT_NE(m.find("# TYPE radreg_plots_accepted_total counter\n"
                   "radreg_plots_accepted_total{registrar=\"r\"} 9\n"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("radreg_plots_rejected_total{registrar=\"r\",reason=\"late\"} 1\n"),
            std::string::npos);
  EXPECT_NE(m.find("radreg_bias_range_sd_meters{site=\"A\\\"1\"} 3.5\n"), std::string::npos)
      << "a quote in a label value is escaped";
  EXPECT_NE(m.find("radreg_bias_azimuth_radians{site=\"A\\\"1\"} 0.001\n"), std::string::npos);
  EXPECT_EQ(m.find("component="), std::string::npos) << "one unit per family";
  EXPECT_NE(m.find("radreg_bias_received_timestamp_seconds 1\n"), std::string::npos);
  EXPECT_NE(m.find("radreg_registrar_status_timestamp_seconds{registrar=\"r\"} 1.5\n"),
            std::string::npos);
  EXPECT_NE(m.find("radreg_build_info{version=\"9.9.9\"} 1\n"), std::string::npos);
  EXPECT_NE(m.find("# TYPE radreg_close_to_publication_seconds histogram\n"
                   "radreg_close_to_publication_seconds_bucket{registrar=\"r\",le=\"0.001\"} 2\n"
                   "radreg_close_to_publication_seconds_bucket{registrar=\"r\",le=\"0.01\"} 5\n"
                   "radreg_close_to_publication_seconds_bucket{registrar=\"r\",le=\"+Inf\"} 6\n"
                   "radreg_close_to_publication_seconds_sum{registrar=\"r\"} 0.25\n"
                   "radreg_close_to_publication_seconds_count{registrar=\"r\"} 6\n"),
            std::string::npos)
      << m;
  EXPECT_EQ(m.find("microseconds"), std::string::npos) << "base units only";
  EXPECT_EQ(m.find("_age_"), std::string::npos) << "times as _timestamp_seconds, not ages";
  EXPECT_NE(m.find("radreg_web_streams 2\n"), std::string::npos);
  EXPECT_EQ(m.back(), '\n');
}

TEST(WebState, HistoryBySiteAndLimit) {
  WebState s(10);
  for (int e = 1; e <= 4; ++e) s.put_bias(bias(e, e, 10.0 + e), 100 * e);
  nlohmann::json other = bias(5, 5, 15.0);
  other["sites"][0]["site_id"] = "B";
  s.put_bias(other, 500);
  EXPECT_EQ(s.history()["estimates"].size(), 5u);
  const auto a = s.history(std::string("A\"1"))["estimates"];
  ASSERT_EQ(a.size(), 4u) << "the estimate without site A\"1 is left out";
  EXPECT_EQ(a[3]["sites"].size(), 1u);
  const auto last2 = s.history(std::nullopt, 2)["estimates"];
  ASSERT_EQ(last2.size(), 2u);
  EXPECT_EQ(last2[0]["epoch_index"], 4);
  EXPECT_EQ(last2[1]["epoch_index"], 5);
  EXPECT_EQ(s.history(std::string("A\"1"), 1)["estimates"][0]["epoch_index"], 4);
  EXPECT_EQ(s.site_ids(), (std::vector<std::string>{"B"})) << "the latest estimate's sites";
  s.put_site({{"site_id", "C"}});
  EXPECT_EQ(s.site_ids(), (std::vector<std::string>{"B", "C"}));
}

TEST(WebQuery, ParametersAreCheckedAndNamed) {
  const auto error = [](const QueryParameters& p) {
    try {
      parse_history_query(p);
    } catch (const QueryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({}), "no error");
  EXPECT_EQ(error({{"site", "A"}, {"limit", "10"}}), "no error");
  EXPECT_NE(error({{"x", "1"}}).find("no parameter 'x'"), std::string::npos) << error({{"x", "1"}});
  EXPECT_NE(error({{"limit", "abc"}}).find("'limit' is 'abc'"), std::string::npos);
  EXPECT_NE(error({{"limit", "0"}}).find("'limit' is '0'"), std::string::npos);
  EXPECT_NE(error({{"limit", "-3"}}).find("'limit'"), std::string::npos);
  EXPECT_NE(error({{"limit", "5x"}}).find("'limit'"), std::string::npos);
  EXPECT_NE(error({{"limit", ""}}).find("'limit'"), std::string::npos);
  EXPECT_NE(error({{"site", ""}}).find("'site' is empty"), std::string::npos);
  EXPECT_NE(error({{"site", "A"}, {"site", "B"}}).find("given 2 times"), std::string::npos);
  const HistoryQuery q = parse_history_query({{"site", "%zz"}, {"limit", "7"}});
  EXPECT_EQ(q.site, "%zz");
  EXPECT_EQ(q.limit, 7u);
  try {
    check_parameters({{"x", "1"}}, "/api/bias", {});
    FAIL() << "a parameter on a path that takes none";
  } catch (const QueryError& e) {
    EXPECT_NE(std::string(e.what()).find("/api/bias takes no parameter 'x' (it takes none)"),
              std::string::npos)
        << e.what();
  }
}

TEST(LatencyHistogram, CountsAreCumulativePerBound) {
  registrar::LatencyHistogram h;
  h.add(0.0005);
  h.add(0.003);
  h.add(7.0);  // beyond every bound: in +Inf (the count) only
  const auto& c = h.cumulative_counts();
  EXPECT_EQ(c[0], 1u);  // <= 1 ms
  EXPECT_EQ(c[1], 1u);  // <= 2.5 ms
  EXPECT_EQ(c[2], 2u);  // <= 5 ms
  EXPECT_EQ(c.back(), 2u);
  EXPECT_EQ(h.count(), 3u);
  EXPECT_DOUBLE_EQ(h.sum_s(), 7.0035);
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
