// The service sections' key tables (config/section_table.hpp) against what takes its keys from
// them: the readers (every default written out reads back as itself) and docs/service.md.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "radreg/config/section_table.hpp"
#include "radreg/config/yaml_field.hpp"
#include "registrar_service_config.hpp"
#include "site_config.hpp"

namespace radreg {
namespace {

std::string file(const std::string& relative) {
  std::ifstream in(std::string(RADREG_SOURCE_DIR) + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The keys with a default, written as a file would write them: "  key: value" or a group.
template <class Config>
std::string section_yaml(const std::string& section,
                         const std::vector<config::SectionKey<Config>>& table,
                         const Config& config) {
  std::string out = section + ":\n";
  std::string group;
  for (const auto& k : table) {
    const std::string value = k.shown(config);
    if (value.empty()) continue;
    const auto dot = k.key.find('.');
    if (dot == std::string::npos) {
      out += "  " + k.key + ": " + value + "\n";
      continue;
    }
    if (k.key.substr(0, dot) != group) {
      group = k.key.substr(0, dot);
      out += "  " + group + ":\n";
    }
    out += "    " + k.key.substr(dot + 1) + ": " + value + "\n";
  }
  return out;
}

// Paths are read relative to the file, so they come back changed; every other value the same.
template <class Config>
void expect_same_values(const std::vector<config::SectionKey<Config>>& table, const Config& want,
                        const Config& got) {
  for (const auto& k : table) {
    if (k.key == "checkpoint.file" || k.key == "scenario" || k.key == "csv") continue;
    EXPECT_EQ(k.shown(got), k.shown(want)) << k.key;
  }
}

TEST(ServiceSections, RegistrarDefaultsWrittenOutReadBackAsThemselves) {
  registrar::RegistrarServiceConfig defaults;
  defaults.checkpoint_file = "checkpoint.bin";  // a period alone is refused
  defaults.expected_sites = {"A", "B"};
  const std::string yaml =
      "version: 1\n" + section_yaml("registrar", registrar::registrar_section_keys(), defaults) +
      section_yaml("publish", registrar::publish_section_keys(), defaults);
  const auto got =
      registrar::parse_registrar_config(config::YamlField::from_string(yaml, "r.yaml"));
  expect_same_values(registrar::registrar_section_keys(), defaults, got);
  expect_same_values(registrar::publish_section_keys(), defaults, got);
}

TEST(ServiceSections, SiteDefaultsWrittenOutReadBackAsThemselves) {
  site::SiteConfig want;
  want.id = "A";
  want.source = site::SiteConfig::Source::scenario;
  want.scenario = "zhang2013.yaml";
  want.seed = 7;
  const std::string yaml = "version: 1\n" + section_yaml("site", site::site_section_keys(), want);
  const auto got = site::parse_site_config(config::YamlField::from_string(yaml, "s.yaml"));
  expect_same_values(site::site_section_keys(), want, got);
}

TEST(ServiceSections, ARequiredKeyMissingIsNamed) {
  try {
    site::parse_site_config(
        config::YamlField::from_string("version: 1\nsite:\n  source: csv\n", "s.yaml"));
    FAIL() << "a site without an id was read";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("id"), std::string::npos) << e.what();
  }
  try {
    registrar::parse_registrar_config(config::YamlField::from_string(
        "version: 1\nregistrar:\n  checkpoint: {period_s: 1}\n", "r.yaml"));
    FAIL() << "a checkpoint without its file was read";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("file"), std::string::npos) << e.what();
  }
}

TEST(ServiceSections, DocsServiceMdHoldsTheTables) {
  const std::string docs = file("docs/service.md");
  const std::string tables[] = {
      config::section_markdown("registrar", registrar::registrar_section_keys()),
      config::section_markdown("publish", registrar::publish_section_keys()),
      config::section_markdown("site", site::site_section_keys())};
  for (const std::string& table : tables) {
    EXPECT_NE(docs.find(table), std::string::npos)
        << "docs/service.md must hold exactly this table:\n"
        << table;
  }
}

}  // namespace
}  // namespace radreg
