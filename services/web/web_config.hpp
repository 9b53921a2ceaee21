#pragma once
// radreg-web's configuration file (see deploy/config/web.yaml for every key). Optional, as for
// the monitor: without one, the defaults below on DDS domain 0.

#include <optional>
#include <string>

#include "dds/dds_settings.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::web {

struct WebConfig {
  dds::DdsSettings dds;
  std::string listen = "127.0.0.1:8080";  // ADDRESS:PORT of the HTTP server
  int history_epochs = 3600;              // estimates kept for /api/history and the charts
  double no_data_after_s = 5.0;           // the page says "no data for N s" after this
  double coverage_radius_km = 250.0;      // the circle drawn around each site on the map
  int max_streams = 32;                   // live pages (Server-Sent Events) served at once
  std::string javascript_dir = "/usr/share/javascript";  // Debian's libjs-chart.js, libjs-leaflet
  // HTTPS: the server's certificate (its chain) and key, PEM. None: plain HTTP.
  struct Tls {
    std::string certificate;
    std::string key;
  };
  std::optional<Tls> tls;
  // One token per line (web_auth.hpp): every path but /healthz wants one. Empty: no auth.
  std::string tokens_file;
};

// Throws config::ConfigError (file, key, line, value, what is allowed).
WebConfig load_web_config(const std::string& path);
WebConfig parse_web_config(const config::YamlField& root);
// "ADDRESS:PORT" into its parts; throws std::invalid_argument saying what is wrong.
std::pair<std::string, int> split_listen(const std::string& listen);
// 127.0.0.0/8, ::1 or localhost: reachable from this host only.
bool is_loopback(const std::string& address);

}  // namespace radreg::web
