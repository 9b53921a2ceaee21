#pragma once
// A config file section as one table: each key (dotted below its section, two levels at most),
// its unit, one line of doc, how it is read and checked, and its value as a file would write
// it. The section's reader, --help, docs (unit-tested to hold the table) and the tests take the
// keys from it, so a key is spelled once. Rules between keys stay with the section's reader.

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "radreg/config/yaml_field.hpp"

namespace radreg::config {

template <class Config>
struct SectionKey {
  std::string key;  // below the section: "id", "checkpoint.period_s"
  std::string unit;
  std::string doc;
  // Reads and checks the value written for the key into the config (throws ConfigError).
  std::function<void(const YamlField& value, Config& config)> read;
  // The key's value in a config, as a file writes it ("" for one that has none by default).
  std::function<std::string(const Config& config)> shown;
  // The key must be there: in its section (site.id), or once its group is (checkpoint.file).
  bool required = false;
};

// The shortest text that reads back as the same double.
inline std::string number_text(double v) {
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return error == std::errc{} ? std::string(buffer.data(), end) : "?";
}

namespace section_detail {
inline std::string top_of(const std::string& key) { return key.substr(0, key.find('.')); }
inline std::string rest_of(const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}
}  // namespace section_detail

// Reads the keys of `section` that the table has; any other is an error that names the ones
// allowed there. A key absent keeps the config's value.
template <class Config>
void read_section(const YamlField& section, const std::vector<SectionKey<Config>>& table,
                  Config& config) {
  using section_detail::rest_of;
  using section_detail::top_of;
  std::vector<std::string> tops;
  for (const auto& k : table) {
    if (std::find(tops.begin(), tops.end(), top_of(k.key)) == tops.end())
      tops.push_back(top_of(k.key));
  }
  section.only_keys(tops);
  for (const std::string& top : tops) {
    const std::optional<YamlField> value = section.optional(top);
    if (!value) {
      for (const auto& k : table) {
        if (k.key == top && k.required) (void)section[top];  // throws: the key is missing
      }
      continue;
    }
    std::vector<const SectionKey<Config>*> nested;
    for (const auto& k : table) {
      if (k.key == top) {
        k.read(*value, config);
      } else if (top_of(k.key) == top) {
        nested.push_back(&k);
      }
    }
    if (nested.empty()) continue;
    std::vector<std::string> names;
    for (const auto* k : nested) names.push_back(rest_of(k->key));
    value->only_keys(names);
    for (const auto* k : nested) {
      if (k->required) {
        k->read((*value)[rest_of(k->key)], config);
      } else if (auto f = value->optional(rest_of(k->key))) {
        k->read(*f, config);
      }
    }
  }
}

// | key | default | unit | what |, the keys written as `section.key`.
template <class Config>
std::string section_markdown(const std::string& section,
                             const std::vector<SectionKey<Config>>& table) {
  const Config defaults{};
  std::string out = "| key | default | unit | what |\n|---|---|---|---|\n";
  for (const auto& k : table) {
    const std::string value = k.shown(defaults);
    out.append("| `").append(section).append(".").append(k.key).append("` | ");
    out.append(value.empty() ? std::string("—") : "`" + value + "`");
    out.append(" | ").append(k.unit).append(" | ").append(k.doc).append(" |\n");
  }
  return out;
}

// For --help: "  section.key  default unit\n      doc".
template <class Config>
std::string section_help(const std::string& section, const std::vector<SectionKey<Config>>& table) {
  const Config defaults{};
  std::size_t width = 0;
  for (const auto& k : table) width = std::max(width, section.size() + 1 + k.key.size());
  std::string out = section + ": section keys (default; unit):\n";
  for (const auto& k : table) {
    std::string line(2, ' ');
    line.append(section).append(".").append(k.key);
    line.resize(width + 4, ' ');
    line.append(k.shown(defaults));
    if (!k.unit.empty()) line.append(" ").append(k.unit);
    out.append(line).append("\n      ").append(k.doc).append("\n");
  }
  return out;
}

}  // namespace radreg::config
