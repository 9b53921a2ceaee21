#pragma once
// Reading YAML with errors a person can act on: every failure names the file, the key path,
// the line, the bad value and what is allowed.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace radreg::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlField {
 public:
  // Loads a file; throws ConfigError if it is missing or not YAML.
  static YamlField load_file(const std::string& path);
  static YamlField from_string(const std::string& text, const std::string& name);

  YamlField(YAML::Node node, std::string file, std::string path, int line);

  bool has(const std::string& key) const;
  YamlField operator[](const std::string& key) const;  // required key
  std::optional<YamlField> optional(const std::string& key) const;
  std::vector<YamlField> sequence() const;  // required to be a non-empty sequence
  std::vector<YamlField> list() const;      // a sequence, possibly empty ([])

  double number() const;
  double number_in(double lo, double hi, const std::string& allowed) const;
  double positive() const;
  long long integer_in(long long lo, long long hi) const;
  // A duration in seconds as nanoseconds; fails if it is not finite or beyond +-4e9 s (the
  // range radreg's int64 nanosecond clocks can hold). Whether it suits its key is for the
  // rules of the thing configured (core::check) to say.
  std::int64_t seconds_as_ns() const;
  std::string text() const;
  // text() as a path: relative to the directory of the file it was read from, unless absolute.
  std::string path_relative_to_file() const;
  // path_relative_to_file() that must name a readable file now: fails with the value and the
  // resolved path when it is missing or cannot be read.
  std::string existing_file_relative_to_file() const;
  std::string one_of(const std::vector<std::string>& allowed) const;
  bool boolean() const;
  // "YYYY-MM-DD" as the UTC midnight of that day, ns since the epoch (1970 to 2200).
  std::int64_t utc_date_ns() const;

  // Rejects keys other than the allowed ones (a typo must not be ignored silently).
  void only_keys(const std::vector<std::string>& allowed) const;

  [[noreturn]] void fail(const std::string& why) const;
  // fail() with the value quoted first: "value \"-4\" <why>".
  [[noreturn]] void fail_value(const std::string& why) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  // The value as written, quoted: "\"12\"", or "a sequence", "a mapping", "nothing".
  std::string raw() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  int line_ = 0;
};

}  // namespace radreg::config
