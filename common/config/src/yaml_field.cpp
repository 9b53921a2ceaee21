#include "radreg/config/yaml_field.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

namespace radreg::config {

YamlField YamlField::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file: " + std::strerror(errno));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_string(buffer.str(), path);
}

YamlField YamlField::from_string(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw ConfigError(name + ": the document must be a mapping of keys");
    return YamlField(root, name, "", 1);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

YamlField::YamlField(YAML::Node node, std::string file, std::string path, int line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), line_(line) {}

void YamlField::fail(const std::string& why) const {
  throw ConfigError(file_ + ":" + std::to_string(line_) + ": " +
                    (path_.empty() ? "<root>" : path_) + ": " + why);
}

void YamlField::fail_value(const std::string& why) const { fail("value " + raw() + " " + why); }

std::string YamlField::raw() const {
  if (node_.IsScalar()) return "\"" + node_.Scalar() + "\"";
  if (node_.IsSequence()) return "a sequence";
  if (node_.IsMap()) return "a mapping";
  return "nothing";
}

bool YamlField::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

YamlField YamlField::operator[](const std::string& key) const {
  auto f = optional(key);
  if (!f) fail("missing required key '" + key + "'");
  return *f;
}

std::optional<YamlField> YamlField::optional(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping, got " + raw());
  YAML::Node child = node_[key];
  if (!child) return std::nullopt;
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  const int child_line = child.Mark().line >= 0 ? child.Mark().line + 1 : line_;
  return YamlField(child, file_, child_path, child_line);
}

std::vector<YamlField> YamlField::sequence() const {
  if (!node_.IsSequence() || node_.size() == 0) fail("expected a non-empty sequence, got " + raw());
  return list();
}

std::vector<YamlField> YamlField::list() const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + raw());
  std::vector<YamlField> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    YAML::Node child = node_[i];
    out.emplace_back(child, file_, path_ + "[" + std::to_string(i) + "]",
                     child.Mark().line >= 0 ? child.Mark().line + 1 : line_);
  }
  return out;
}

void YamlField::only_keys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a mapping, got " + raw());
  // yaml-cpp keeps both entries of a key written twice and reads the first: the second (a
  // section pasted twice, a setting changed below its first spelling) would be ignored silently.
  std::map<std::string, int> seen;  // key -> its line
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      // A mapping or sequence where a key belongs: yaml-cpp's own conversion would throw an
      // error that names no file.
      YamlField(kv.first, file_, path_, kv.first.Mark().line + 1)
          .fail("a key must be a plain name, not " +
                YamlField(kv.first, file_, path_, line_).raw());
    }
    const std::string key = kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    if (const auto [first, fresh] = seen.emplace(key, line); !fresh) {
      YamlField(kv.second, file_, path_.empty() ? key : path_ + "." + key, line)
          .fail("key '" + key + "' is given twice (first at line " + std::to_string(first->second) +
                "): only one may be");
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const int key_line = kv.first.Mark().line + 1;
      YamlField(kv.second, file_, path_.empty() ? key : path_ + "." + key, key_line)
          .fail("unknown key '" + key + "'; allowed here: " + list);
    }
  }
}

double YamlField::number() const {
  if (!node_.IsScalar()) fail("expected a number, got " + raw());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    fail("value " + raw() + " is not a finite number");
  }
  return v;
}

double YamlField::number_in(double lo, double hi, const std::string& allowed) const {
  const double v = number();
  if (v < lo || v > hi) fail("value " + raw() + " is out of range; allowed: " + allowed);
  return v;
}

double YamlField::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("value " + raw() + " must be a positive number");
  return v;
}

long long YamlField::integer_in(long long lo, long long hi) const {
  if (!node_.IsScalar()) fail("expected an integer, got " + raw());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) {
    fail("value " + raw() + " is not an integer");
  }
  if (v < lo || v > hi) {
    fail("value " + raw() + " is out of range; allowed: " + std::to_string(lo) + " to " +
         std::to_string(hi));
  }
  return v;
}

std::int64_t YamlField::seconds_as_ns() const {
  const double s = number();
  if (std::abs(s) > 4e9) fail_value("is beyond +-4e9 s, more than radreg's clocks can hold");
  return std::llround(s * 1e9);
}

std::string YamlField::text() const {
  if (!node_.IsScalar() || node_.Scalar().empty())
    fail("expected a non-empty string, got " + raw());
  return node_.Scalar();
}

std::string YamlField::path_relative_to_file() const {
  const std::filesystem::path p(text());
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(file_).parent_path() / p).lexically_normal().string();
}

std::string YamlField::existing_file_relative_to_file() const {
  const std::string path = path_relative_to_file();
  if (!std::filesystem::is_regular_file(path)) fail_value("is not a file (" + path + ")");
  if (!std::ifstream(path)) fail_value("cannot be read (" + path + ")");
  return path;
}

std::string YamlField::one_of(const std::vector<std::string>& allowed) const {
  const std::string v = text();
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail("value " + raw() + " is not allowed; allowed: " + list);
  }
  return v;
}

bool YamlField::boolean() const {
  if (!node_.IsScalar()) fail("expected true or false, got " + raw());
  const std::string& s = node_.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  fail("value " + raw() + " is not a boolean; allowed: true, false");
}

std::int64_t YamlField::utc_date_ns() const {
  const std::string t = text();
  int y = 0;
  unsigned m = 0, d = 0;
  char dash1 = 0, dash2 = 0;
  std::istringstream in(t);
  in >> y >> dash1 >> m >> dash2 >> d;
  const std::chrono::year_month_day day{std::chrono::year{y}, std::chrono::month{m},
                                        std::chrono::day{d}};
  if (!in || !in.eof() || dash1 != '-' || dash2 != '-' || !day.ok() || y < 1970 || y > 2200)
    fail_value("must be a date YYYY-MM-DD (UTC, 1970 to 2200)");
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::sys_days(day).time_since_epoch())
      .count();
}

}  // namespace radreg::config
