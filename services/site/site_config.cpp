#include "site_config.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dds/dds_config.hpp"
#include "radreg/asterix/capture.hpp"
#include "radreg/config/engine_reader.hpp"
#include "radreg/config/section_table.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::site {

double parse_speed(const std::string& text) {
  if (text == "max") return 0.0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(v > 0.0) || v > 1e9) {
    throw std::invalid_argument("speed must be \"max\" or a positive number, got \"" + text + "\"");
  }
  return v;
}

namespace {

AsterixSettings read_asterix_settings(const config::YamlField& a) {
  a.only_keys({"file", "pcap", "destination", "udp", "interface", "sac", "sic", "date",
               "earth_model", "duplicate_window_s", "cat021_edition"});
  AsterixSettings s;
  if (auto f = a.optional("file")) s.file = f->path_relative_to_file();
  if (auto f = a.optional("pcap")) s.pcap = f->path_relative_to_file();
  if (auto f = a.optional("udp")) s.udp = f->text();
  if (int{!s.file.empty()} + int{!s.pcap.empty()} + int{!s.udp.empty()} != 1)
    a.fail(
        "needs exactly one of 'file' (a recording of data blocks), 'pcap' (a packet capture) and "
        "'udp' (ADDRESS:PORT to listen on)");
  if (auto f = a.optional("destination")) {
    if (s.pcap.empty()) f->fail("only with 'pcap': which of its datagrams to use");
    if (!asterix::parse_udp_destination(f->text()))
      f->fail_value("must be ADDRESS:PORT, ADDRESS or :PORT (IPv4), the datagrams' destination");
    s.destination = f->text();
  }
  if (auto f = a.optional("duplicate_window_s"))
    s.duplicate_window_s = f->number_in(0.0, 60.0, "0 (no filtering) to 60 s");
  if (auto f = a.optional("interface")) s.interface_address = f->text();
  s.sac = static_cast<std::uint8_t>(a["sac"].integer_in(0, 255));
  s.sic = static_cast<std::uint8_t>(a["sic"].integer_in(0, 255));
  if (auto f = a.optional("date")) s.date_ns = f->utc_date_ns();
  if (auto f = a.optional("earth_model"))
    s.earth_model = *asterix::parse_earth_model(f->one_of({"four_thirds", "spherical"}));
  if (auto f = a.optional("cat021_edition"))
    s.cat021_edition = *asterix::parse_cat021_edition(f->one_of({"2", "0.23", "0.26"}));
  return s;
}

using Key = config::SectionKey<SiteConfig>;

}  // namespace

const std::vector<config::SectionKey<SiteConfig>>& site_section_keys() {
  static const std::vector<Key> keys = {
      {"id", "", "the site's id (radreg/sites, every plot)",
       [](const config::YamlField& f, SiteConfig& c) { c.id = f.text(); },
       [](const SiteConfig& c) { return c.id; }, true},
      {"source", "", "where the plots come from: scenario, csv or asterix",
       [](const config::YamlField& f, SiteConfig& c) {
         const std::string source = f.one_of({"scenario", "csv", "asterix"});
         c.source = source == "csv"       ? SiteConfig::Source::csv
                    : source == "asterix" ? SiteConfig::Source::asterix
                                          : SiteConfig::Source::scenario;
       },
       [](const SiteConfig& c) {
         return std::string(c.source == SiteConfig::Source::csv       ? "csv"
                            : c.source == SiteConfig::Source::asterix ? "asterix"
                                                                      : "scenario");
       },
       true},
      config::path_key<SiteConfig>(
          "scenario",
          "scenario file (source: scenario; for csv and asterix it may describe the site)",
          &SiteConfig::scenario),
      config::integer_key<SiteConfig>("run", "",
                                      "the Monte Carlo run whose plots this site publishes",
                                      &SiteConfig::run, 0, 10000000),
      {"seed", "", "the scenario's random seed, overridden",
       [](const config::YamlField& f, SiteConfig& c) {
         c.seed = static_cast<std::uint64_t>(f.integer_in(0, 0x7FFFFFFFFFFFFFFFLL));
       },
       [](const SiteConfig& c) { return c.seed ? std::to_string(*c.seed) : std::string(); }},
      config::path_key<SiteConfig>("csv", "a plots.csv of radreg-sim --dump (source: csv)",
                                   &SiteConfig::csv),
      {"asterix", "",
       "source: asterix: {file, pcap (+ destination) or udp (+ interface), sac, sic, date, "
       "earth_model, duplicate_window_s, cat021_edition} (docs/asterix.md)",
       [](const config::YamlField& f, SiteConfig& c) { c.asterix = read_asterix_settings(f); },
       [](const SiteConfig&) { return std::string(); }},
      {"descriptor", "",
       "the site as a SiteDescriptor (lat_deg, lon_deg, height_m, sigma_range_m, "
       "sigma_azimuth_deg, sigma_elevation_deg, scan_period_s, kind, bias_model, "
       "sigma_horizontal_m, sigma_vertical_m (adsb), atmosphere, altitude_resolution_m (2d)); "
       "overrides the scenario's",
       [](const config::YamlField& f, SiteConfig& c) {
         f.only_keys(config::site_descriptor_keys());
         c.descriptor = config::read_site_descriptor(f, c.id);
       },
       [](const SiteConfig&) { return std::string(); }},
      {"speed", "x real time", "max: as fast as the transport allows",
       [](const config::YamlField& f, SiteConfig& c) {
         try {
           c.speed = parse_speed(f.text());
         } catch (const std::invalid_argument& e) {
           f.fail(e.what());
         }
       },
       [](const SiteConfig& c) {
         return c.speed == 0.0 ? std::string("max") : config::number_text(c.speed);
       }},
      config::integer_key<SiteConfig>(
          "history_depth", "plots",
          "what the site keeps for a registrar that starts or reconnects late (also with "
          "batches)",
          &SiteConfig::history_depth, 1, 10000000),
      {"linger_s", "s", "after the source ends: wait this long for delivery",
       [](const config::YamlField& f, SiteConfig& c) {
         c.linger_s = f.number_in(0, 86400, "0 to 86400 s");
       },
       [](const SiteConfig& c) { return config::number_text(c.linger_s); }},
      {"batch.max_plots", "plots",
       "plots per sample on radreg/plot_batches; 1: each plot a Plot on radreg/plots",
       [](const config::YamlField& f, SiteConfig& c) {
         c.batch.max_plots = static_cast<int>(f.integer_in(1, BatchSettings::kMaxPlots));
       },
       [](const SiteConfig& c) { return std::to_string(c.batch.max_plots); }},
      {"batch.max_delay_ms", "ms", "a batch leaves this long after its first plot at the latest",
       [](const config::YamlField& f, SiteConfig& c) {
         c.batch.max_delay_ms = f.number_in(0, 10000, "0 to 10000 ms");
       },
       [](const SiteConfig& c) { return config::number_text(c.batch.max_delay_ms); }},
  };
  return keys;
}

SiteConfig load_site_config(const std::string& path) {
  return parse_site_config(config::YamlField::load_file(path));
}

SiteConfig parse_site_config(const config::YamlField& root) {
  root.only_keys({"version", "dds", "site"});
  root["version"].integer_in(1, 1);
  SiteConfig c;
  c.dds = dds::parse_dds_settings(root);
  const config::YamlField s = root["site"];
  config::read_section(s, site_section_keys(), c);
  if (c.source == SiteConfig::Source::scenario && c.scenario.empty()) {
    s.fail("source: scenario needs the key 'scenario' (a scenario file)");
  }
  if (c.source == SiteConfig::Source::csv && c.csv.empty()) {
    s.fail("source: csv needs the key 'csv' (a plots.csv file)");
  }
  if (c.source == SiteConfig::Source::csv && c.scenario.empty() && !c.descriptor) {
    s.fail("source: csv needs 'descriptor' or 'scenario' to describe the site");
  }
  if (c.source == SiteConfig::Source::asterix) {
    if (!s.has("asterix"))
      s.fail("source: asterix needs the key 'asterix' (file or udp, sac, sic)");
    if (c.scenario.empty() && !c.descriptor)
      s.fail("source: asterix needs 'descriptor' or 'scenario' to describe the site");
  }
  return c;
}

}  // namespace radreg::site
