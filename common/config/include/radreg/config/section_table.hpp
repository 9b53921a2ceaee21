#pragma once
// A config file section as one table: each key (dotted below its section, two levels at most),
// its unit, one line of doc, how it is read and checked, and its value as a file would write
// it. The section's reader, --help, docs (unit-tested to hold the table) and the tests take the
// keys from it, so a key is spelled once. Rules between keys stay with the section's reader.

#include <algorithm>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "radreg/config/yaml_field.hpp"
#include "radreg/core/value_text.hpp"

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

using core::number_text;

// The common kinds of key, read with the range checked (`unit` names it in the message).
template <class Config, class Member = int>
SectionKey<Config> integer_key(std::string key, std::string unit, std::string doc,
                               Member Config::*member, long long lo, long long hi) {
  return {
      std::move(key), std::move(unit), std::move(doc),
      [=](const YamlField& f, Config& c) { c.*member = static_cast<Member>(f.integer_in(lo, hi)); },
      [=](const Config& c) { return std::to_string(c.*member); }};
}
template <class Config>
SectionKey<Config> seconds_key(std::string key, std::string doc, double Config::*member, double lo,
                               double hi) {
  return {std::move(key), "s", std::move(doc),
          [=](const YamlField& f, Config& c) {
            c.*member = f.number_in(lo, hi, number_text(lo) + " to " + number_text(hi) + " s");
          },
          [=](const Config& c) { return number_text(c.*member); }};
}
// A file's path, relative to the config file that names it.
template <class Config>
SectionKey<Config> path_key(std::string key, std::string doc, std::string Config::*member) {
  return {std::move(key), "", std::move(doc),
          [=](const YamlField& f, Config& c) { c.*member = f.path_relative_to_file(); },
          [=](const Config& c) { return c.*member; }};
}

// One row of a key table: "| `key` | `default` | unit | what |" ("—" for no default), and the
// same for --help: "  key  default unit\n      doc", the key padded to `width`.
inline constexpr const char* kKeyTableHeader =
    "| key | default | unit | what |\n|---|---|---|---|\n";
inline std::string key_table_row(std::string_view key, const std::string& value,
                                 std::string_view unit, std::string_view doc) {
  std::string row = "| `";
  row.append(key).append("` | ");
  row.append(value.empty() ? std::string("—") : "`" + value + "`");
  row.append(" | ").append(unit).append(" | ").append(doc).append(" |\n");
  return row;
}
inline std::string key_help_row(std::string_view key, const std::string& value,
                                std::string_view unit, std::string_view doc, std::size_t width) {
  // Appended piece by piece: gcc 12 sees a false overlap in "  " + std::string (-Wrestrict).
  std::string line(2, ' ');
  line.append(key);
  line.resize(std::max(line.size(), width + 4), ' ');
  line.append(value);
  if (!unit.empty()) line.append(" ").append(unit);
  line.append("\n      ").append(doc).append("\n");
  return line;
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

// The table as docs show it, the keys written as `section.key`.
template <class Config>
std::string section_markdown(const std::string& section,
                             const std::vector<SectionKey<Config>>& table) {
  const Config defaults{};
  std::string out = kKeyTableHeader;
  for (const auto& k : table)
    out += key_table_row(section + "." + k.key, k.shown(defaults), k.unit, k.doc);
  return out;
}

// The table as --help shows it.
template <class Config>
std::string section_help(const std::string& section, const std::vector<SectionKey<Config>>& table) {
  const Config defaults{};
  std::size_t width = 0;
  for (const auto& k : table) width = std::max(width, section.size() + 1 + k.key.size());
  std::string out = section + ": section keys (default; unit):\n";
  for (const auto& k : table)
    out += key_help_row(section + "." + k.key, k.shown(defaults), k.unit, k.doc, width);
  return out;
}

}  // namespace radreg::config
