#include "site_config.hpp"

#include <chrono>
#include <cstdlib>
#include <sstream>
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

namespace {

// "YYYY-MM-DD" as the UTC midnight of that day, in ns since the epoch.
std::int64_t read_date(const config::YamlField& f) {
  const std::string text = f.text();
  int y = 0;
  unsigned m = 0, d = 0;
  char dash1 = 0, dash2 = 0;
  std::istringstream in(text);
  in >> y >> dash1 >> m >> dash2 >> d;
  const std::chrono::year_month_day day{std::chrono::year{y}, std::chrono::month{m},
                                        std::chrono::day{d}};
  if (!in || !in.eof() || dash1 != '-' || dash2 != '-' || !day.ok() || y < 1970 || y > 2200)
    f.fail_value("must be a date YYYY-MM-DD (UTC, 1970 to 2200)");
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::sys_days(day).time_since_epoch())
      .count();
}

AsterixSettings read_asterix_settings(const config::YamlField& a) {
  a.only_keys({"file", "udp", "interface", "sac", "sic", "date", "earth_model"});
  AsterixSettings s;
  if (auto f = a.optional("file")) s.file = f->path_relative_to_file();
  if (auto f = a.optional("udp")) s.udp = f->text();
  if (s.file.empty() == s.udp.empty())
    a.fail("needs exactly one of 'file' (a recording) and 'udp' (ADDRESS:PORT to listen on)");
  if (auto f = a.optional("interface")) s.interface_address = f->text();
  s.sac = static_cast<std::uint8_t>(a["sac"].integer_in(0, 255));
  s.sic = static_cast<std::uint8_t>(a["sic"].integer_in(0, 255));
  if (auto f = a.optional("date")) s.date_ns = read_date(*f);
  if (auto f = a.optional("earth_model"))
    s.earth_model = *asterix::parse_earth_model(f->one_of({"four_thirds", "spherical"}));
  return s;
}

}  // namespace

SiteConfig load_site_config(const std::string& path) {
  return parse_site_config(config::YamlField::load_file(path));
}

SiteConfig parse_site_config(const config::YamlField& root) {
  root.only_keys({"version", "dds", "site"});
  root["version"].integer_in(1, 1);
  SiteConfig c;
  c.dds = dds::parse_dds_settings(root);
  const config::YamlField s = root["site"];
  s.only_keys({"id", "source", "scenario", "run", "seed", "csv", "asterix", "descriptor", "speed",
               "history_depth", "linger_s", "batch"});
  c.id = s["id"].text();
  const std::string source = s["source"].one_of({"scenario", "csv", "asterix"});
  c.source = source == "csv"       ? SiteConfig::Source::csv
             : source == "asterix" ? SiteConfig::Source::asterix
                                   : SiteConfig::Source::scenario;
  if (auto a = s.optional("asterix")) c.asterix = read_asterix_settings(*a);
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
  if (auto b = s.optional("batch")) {
    b->only_keys({"max_plots", "max_delay_ms"});
    if (auto f = b->optional("max_plots"))
      c.batch.max_plots = static_cast<int>(f->integer_in(1, BatchSettings::kMaxPlots));
    if (auto f = b->optional("max_delay_ms"))
      c.batch.max_delay_ms = f->number_in(0, 10000, "0 to 10000 ms");
  }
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
  if (c.source == SiteConfig::Source::asterix) {
    if (!s.has("asterix"))
      s.fail("source: asterix needs the key 'asterix' (file or udp, sac, sic)");
    if (c.scenario.empty() && !c.descriptor)
      s.fail("source: asterix needs 'descriptor' or 'scenario' to describe the site");
  }
  return c;
}

}  // namespace radreg::site
