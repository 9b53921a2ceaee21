#include "site_config.hpp"

#include <cstdlib>
#include <stdexcept>

#include "dds/dds_config.hpp"
#include "radreg/config/engine_reader.hpp"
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

SiteConfig load_site_config(const std::string& path) {
  const config::YamlField root = config::YamlField::load_file(path);
  root.only_keys({"version", "dds", "site"});
  root["version"].integer_in(1, 1);
  SiteConfig c;
  c.dds = dds::parse_dds_settings(root);
  const config::YamlField s = root["site"];
  s.only_keys({"id", "source", "scenario", "run", "seed", "csv", "descriptor", "speed",
               "history_depth", "linger_s"});
  c.id = s["id"].text();
  const std::string source = s["source"].one_of({"scenario", "csv"});
  c.source = source == "csv" ? SiteConfig::Source::csv : SiteConfig::Source::scenario;
  if (auto f = s.optional("scenario")) c.scenario = f->path_relative_to_file();
  if (auto f = s.optional("run")) c.run = static_cast<int>(f->integer_in(0, 10000000));
  if (auto f = s.optional("seed"))
    c.seed = static_cast<std::uint64_t>(f->integer_in(0, 0x7FFFFFFFFFFFFFFFLL));
  if (auto f = s.optional("csv")) c.csv = f->path_relative_to_file();
  if (auto f = s.optional("speed")) {
    try {
      c.speed = parse_speed(f->text());
    } catch (const std::invalid_argument& e) {
      f->fail(e.what());
    }
  }
  if (auto f = s.optional("history_depth"))
    c.history_depth = static_cast<int>(f->integer_in(1, 10000000));
  if (auto f = s.optional("linger_s")) c.linger_s = f->number_in(0, 86400, "0 to 86400 s");
  if (auto d = s.optional("descriptor")) {
    d->only_keys(config::site_descriptor_keys());
    c.descriptor = config::read_site_descriptor(*d, c.id);
  }
  if (c.source == SiteConfig::Source::scenario && c.scenario.empty()) {
    s.fail("source: scenario needs the key 'scenario' (a scenario file)");
  }
  if (c.source == SiteConfig::Source::csv && c.csv.empty()) {
    s.fail("source: csv needs the key 'csv' (a plots.csv file)");
  }
  if (c.source == SiteConfig::Source::csv && c.scenario.empty() && !c.descriptor) {
    s.fail("source: csv needs 'descriptor' or 'scenario' to describe the site");
  }
  return c;
}

}  // namespace radreg::site
