// The engine settings table (core/engine_settings.hpp) against everything that takes its keys
// from it: the engine: section reader, the checkpoint's comparison, docs/engine.md and the
// example registrar config.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "radreg/config/engine_reader.hpp"
#include "radreg/config/engine_settings_text.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/core/engine_settings.hpp"

namespace radreg::config {
namespace {

using core::EngineSetting;
using core::SettingKind;

// `config` with setting `s` moved away from its value there.
core::RegistrarConfig changed(const EngineSetting& s, core::RegistrarConfig config) {
  const core::SettingRef ref = s.ref(config);
  switch (s.kind) {
    case SettingKind::choice: {
      auto& e = *std::get<core::EstimatorKind*>(ref);
      e = e == core::EstimatorKind::paper ? core::EstimatorKind::relinearized
                                          : core::EstimatorKind::paper;
      break;
    }
    case SettingKind::integer:
      *std::get<int*>(ref) += 3;
      break;
    case SettingKind::seconds:
      *std::get<std::int64_t*>(ref) += 250'000'000;
      break;
    case SettingKind::number:
      *std::get<double*>(ref) = *std::get<double*>(ref) * 0.5 + 0.125;
      break;
    case SettingKind::flag:
      *std::get<bool*>(ref) = !*std::get<bool*>(ref);
      break;
    case SettingKind::bias: {
      auto& b = *std::get<core::SiteBias*>(ref);
      b = {b.range_m + 12.5, b.azimuth_rad + 0.001, b.elevation_rad + 0.002};
      break;
    }
  }
  return config;
}

// An engine: section that writes every file key of `config` as setting_text gives it.
std::string engine_yaml(const core::RegistrarConfig& config) {
  std::map<std::string, std::vector<std::string>> nested;
  std::vector<std::string> order;
  std::string out = "engine:\n";
  for (const EngineSetting& s : core::engine_settings()) {
    if (s.key.empty()) continue;
    const std::string section(core::section_of(s));
    if (s.key == section) {
      out += "  " + section + ": " + core::setting_text(s, config) + "\n";
      continue;
    }
    if (!nested.contains(section)) order.push_back(section);
    nested[section].push_back("    " + std::string(core::name_in_section(s)) + ": " +
                              core::setting_text(s, config));
  }
  for (const std::string& section : order) {
    out += "  " + section + ":\n";
    for (const std::string& line : nested[section]) out += line + "\n";
  }
  return out;
}

core::RegistrarConfig read_back(const std::string& yaml) {
  const YamlField root = YamlField::from_string(yaml, "engine.yaml");
  core::RegistrarConfig c;
  FieldMap where;
  read_engine_section(root["engine"], core::engine_sections(), c, where);
  return c;
}

std::string file(const std::string& relative) {
  std::ifstream in(std::string(RADREG_SOURCE_DIR) + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EngineSettings, KeysFieldsAndSectionsAreUniqueAndComplete) {
  std::set<std::string_view> keys, fields;
  for (const EngineSetting& s : core::engine_settings()) {
    EXPECT_TRUE(fields.insert(s.field).second) << s.field;
    if (!s.key.empty()) {
      EXPECT_TRUE(keys.insert(s.key).second) << s.key;
    }
    EXPECT_FALSE(s.doc.empty()) << s.field;
    EXPECT_NE(s.ref, nullptr) << s.field;
  }
  const std::vector<std::string> sections = core::engine_sections();
  EXPECT_EQ(std::set<std::string>(sections.begin(), sections.end()).size(), sections.size());
  EXPECT_EQ(sections.front(), "estimator");
}

// Every file key, moved from its default one at a time, is read back into its own field and
// no other; and the defaults written out read back as the defaults.
TEST(EngineSettings, EveryKeyReadsBackIntoItsFieldAlone) {
  const core::RegistrarConfig defaults;
  EXPECT_EQ(core::checkpointed_values(read_back(engine_yaml(defaults))),
            core::checkpointed_values(defaults));
  for (const EngineSetting& s : core::engine_settings()) {
    if (s.key.empty()) continue;
    const core::RegistrarConfig want = changed(s, defaults);
    const core::RegistrarConfig got = read_back(engine_yaml(want));
    EXPECT_EQ(core::setting_text(s, got), core::setting_text(s, want)) << s.key;
    EXPECT_NE(core::setting_text(s, got), core::setting_text(s, defaults)) << s.key;
    for (const EngineSetting& other : core::engine_settings()) {
      EXPECT_EQ(core::setting_text(other, got), core::setting_text(other, want))
          << other.field << " after " << s.key;
    }
  }
}

// A checkpoint compares every setting the state depends on: all but the worker count.
TEST(EngineSettings, TheCheckpointComparesEverySettingButTheWorkers) {
  const core::RegistrarConfig defaults;
  const auto values = core::checkpointed_values(defaults);
  for (const EngineSetting& s : core::engine_settings()) {
    const std::string field(s.field);
    const std::string first = s.kind == SettingKind::bias ? field + ".range_m" : field;
    const bool listed =
        std::any_of(values.begin(), values.end(), [&](const auto& v) { return v.first == first; });
    EXPECT_EQ(listed, field != "workers") << field;
    if (!listed) continue;
    EXPECT_NE(core::checkpointed_values(changed(s, defaults)), values)
        << field << " changed, and the checkpoint would not see it";
  }
}

TEST(EngineSettings, DocsEngineMdHoldsTheTable) {
  const std::string docs = file("docs/engine.md");
  EXPECT_NE(docs.find(engine_settings_markdown()), std::string::npos)
      << "docs/engine.md must hold exactly this table:\n"
      << engine_settings_markdown();
}

TEST(EngineSettings, TheExampleRegistrarConfigSetsEveryKey) {
  const YamlField root =
      YamlField::load_file(std::string(RADREG_SOURCE_DIR) + "/deploy/config/registrar.yaml");
  const YamlField engine = root["engine"];
  for (const EngineSetting& s : core::engine_settings()) {
    if (s.key.empty()) continue;
    const std::string section(core::section_of(s));
    const auto top = engine.optional(section);
    ASSERT_TRUE(top.has_value()) << s.key;
    if (s.key != section) {
      EXPECT_TRUE(top->optional(std::string(core::name_in_section(s))).has_value()) << s.key;
    }
  }
}

TEST(EngineSettings, HelpNamesEveryKeyWithItsDefault) {
  const std::string help = engine_settings_help();
  const core::RegistrarConfig defaults;
  for (const EngineSetting& s : core::engine_settings()) {
    if (s.key.empty()) continue;
    EXPECT_NE(help.find("  " + std::string(s.key) + " "), std::string::npos) << s.key;
    EXPECT_NE(help.find(core::setting_text(s, defaults)), std::string::npos) << s.key;
  }
}

}  // namespace
}  // namespace radreg::config
