#include "radreg/sim/csv_formats.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <utility>

#include "radreg/config/yaml_field.hpp"

namespace radreg::sim {
namespace {

using config::ConfigError;

constexpr const char* kPlotColumns[] = {"run",      "site",    "target",      "k",
                                        "stamp_ns", "range_m", "azimuth_rad", "elevation_rad"};
constexpr std::size_t kPlotColumnCount = std::size(kPlotColumns);

[[noreturn]] void cell_fail(const std::string& path, std::size_t line, const char* column,
                            const std::string& value, const std::string& why) {
  throw ConfigError(path + ":" + std::to_string(line) + ": column " + column + ": value \"" +
                    visible(value) + "\" " + why);
}

void strip_line_end(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

}  // namespace

std::string_view component_name(int c) {
  static constexpr std::string_view names[] = {"range_m", "azimuth_rad", "elevation_rad"};
  return names[c];
}

std::string visible(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\r') {
      out += "\\r";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (ch == '\n') {
      out += "\\n";
    } else if (u < 0x20 || u >= 0x7f) {
      out += fmt::format("\\x{:02X}", u);
    } else {
      out += ch;
    }
  }
  return out;
}

void append_plot_row(std::string& out, int run, int k, const core::Plot& p) {
  fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{:.17g},{:.17g},{:.17g}\n", run,
                 p.site_id, p.target_id, k, p.stamp_ns, p.range_m, p.azimuth_rad, p.elevation_rad);
}

void append_estimate_rows(std::string& out, int run, int k, std::string_view estimate,
                          const std::vector<core::SiteId>& sites, const core::Estimate& e) {
  for (std::size_t i = 0; i < sites.size(); ++i) {
    for (int c = 0; c < core::kBiasPerSite; ++c) {
      const int row = core::kBiasPerSite * static_cast<int>(i) + c;
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{:.17g},{:.17g}\n", run, k, estimate,
                     sites[i], component_name(c), e.bias[row], std::sqrt(e.covariance(row, row)));
    }
  }
}

std::vector<core::Plot> read_plots_csv(const std::string& path, const core::SiteId& site, int run) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file: " + std::strerror(errno));
  std::string line;
  std::getline(in, line);
  strip_line_end(line);
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a spreadsheet's byte order mark
  if (line != kPlotsCsvHeader) {
    throw ConfigError(path + ":1: expected the header \"" + std::string(kPlotsCsvHeader) +
                      "\", got \"" + visible(line) + "\"");
  }
  std::vector<core::Plot> plots;
  std::size_t number = 1;
  std::uint64_t sequence = 0;
  std::int64_t last_stamp = 0;
  while (std::getline(in, line)) {
    ++number;
    strip_line_end(line);
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != kPlotColumnCount) {
      throw ConfigError(path + ":" + std::to_string(number) + ": expected " +
                        std::to_string(kPlotColumnCount) + " columns, got " +
                        std::to_string(cells.size()));
    }
    const auto integer = [&](std::size_t c) {
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(cells[c].c_str(), &end, 10);
      if (cells[c].empty() || *end != '\0' || errno == ERANGE) {
        cell_fail(path, number, kPlotColumns[c], cells[c], "is not an integer");
      }
      return v;
    };
    const auto real = [&](std::size_t c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0')
        cell_fail(path, number, kPlotColumns[c], cells[c], "is not a number");
      return v;
    };
    if (integer(0) != run || cells[1] != site) continue;
    core::Plot p;
    p.site_id = site;
    const long long target = integer(2);
    if (target < 0) cell_fail(path, number, "target", cells[2], "is negative; ids are unsigned");
    p.target_id = static_cast<core::TargetId>(target);
    p.stamp_ns = integer(4);
    if (!plots.empty() && p.stamp_ns < last_stamp) {
      cell_fail(path, number, "stamp_ns", cells[4],
                "is earlier than the previous row's of this site");
    }
    last_stamp = p.stamp_ns;
    p.sequence = ++sequence;
    // Values are passed on as they are: checking them is the registrar's job, and replaying
    // bad plots is how that is tested.
    p.range_m = real(5);
    p.azimuth_rad = real(6);
    p.elevation_rad = real(7);
    plots.push_back(std::move(p));
  }
  return plots;
}

}  // namespace radreg::sim
