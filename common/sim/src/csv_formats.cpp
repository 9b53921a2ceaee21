#include "radreg/sim/csv_formats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>

#include "radreg/config/yaml_field.hpp"

namespace radreg::sim {
namespace {

using config::ConfigError;

constexpr const char* kPlotColumns[] = {"run",
                                        "site",
                                        "target",
                                        "k",
                                        "stamp_ns",
                                        "range_m",
                                        "azimuth_rad",
                                        "elevation_rad",
                                        "lat_deg",
                                        "lon_deg",
                                        "height_m",
                                        "horizontal_sd_m",
                                        "pressure_altitude_m"};
constexpr std::size_t kRadarColumnCount = 8;
constexpr std::size_t kAdsbColumnCount = 12;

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

std::string_view component_name(int c) { return core::bias_field_name(c); }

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
  fmt::format_to(std::back_inserter(out),
                 "{},{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                 run, p.site_id, p.target_id, k, p.stamp_ns, p.range_m, p.azimuth_rad,
                 p.elevation_rad, p.lat_deg, p.lon_deg, p.height_m, p.horizontal_sd_m,
                 p.pressure_altitude_m);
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

std::string components_text(std::uint8_t components) {
  std::string out;
  for (int c = 0; c < core::kBiasPerSite; ++c) {
    if ((components & (1u << c)) == 0) continue;
    if (!out.empty()) out += '+';
    out += component_name(c);
  }
  return out.empty() ? "none" : out;
}

void append_change_rows(std::string& out, int run, const core::EpochEstimate& e) {
  for (const auto& c : e.bias_changes) {
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{:.17g}", run, e.epoch_index,
                   e.stamp_ns, c.onset_epoch, c.onset_stamp_ns, c.site,
                   components_text(c.components), c.statistic);
    for (int k = 0; k < core::kBiasPerSite; ++k)
      fmt::format_to(std::back_inserter(out), ",{:.17g}", c.step[k]);
    for (int k = 0; k < core::kBiasPerSite; ++k)
      fmt::format_to(std::back_inserter(out), ",{:.17g}", c.step_sd[k]);
    out += '\n';
  }
}

namespace {

// A plots.csv, row by row: calls row(run, plot) with the plot's sequence left 0.
template <typename Row>
void for_each_plot_row(const std::string& path, Row&& row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file: " + std::strerror(errno));
  std::string line;
  std::getline(in, line);
  strip_line_end(line);
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a spreadsheet's byte order mark
  if (line != kPlotsCsvHeader && line != kPlotsCsvAdsbHeader && line != kPlotsCsvRadarHeader) {
    throw ConfigError(path + ":1: expected the header \"" + std::string(kPlotsCsvHeader) +
                      "\" (or its first 12 or 8 columns alone), got \"" + visible(line) + "\"");
  }
  const std::size_t columns = line == kPlotsCsvHeader       ? std::size(kPlotColumns)
                              : line == kPlotsCsvAdsbHeader ? kAdsbColumnCount
                                                            : kRadarColumnCount;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    strip_line_end(line);
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != columns) {
      throw ConfigError(path + ":" + std::to_string(number) + ": expected " +
                        std::to_string(columns) + " columns, got " + std::to_string(cells.size()));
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
    const long long run = integer(0);
    if (run < 0 || run > 2'000'000'000) cell_fail(path, number, "run", cells[0], "is not a run");
    if (cells[1].empty()) cell_fail(path, number, "site", cells[1], "is empty");
    core::Plot p;
    p.site_id = cells[1];
    const long long target = integer(2);
    if (target < 0) cell_fail(path, number, "target", cells[2], "is negative; ids are unsigned");
    p.target_id = static_cast<core::TargetId>(target);
    p.stamp_ns = integer(4);
    // Values are passed on as they are: checking them is the registrar's job, and replaying
    // bad plots is how that is tested.
    p.range_m = real(5);
    p.azimuth_rad = real(6);
    p.elevation_rad = real(7);
    if (columns > kRadarColumnCount) {
      p.lat_deg = real(8);
      p.lon_deg = real(9);
      p.height_m = real(10);
      p.horizontal_sd_m = real(11);
    }
    if (columns > kAdsbColumnCount) p.pressure_altitude_m = real(12);
    row(static_cast<int>(run), std::move(p), number, cells[4]);
  }
}

}  // namespace

std::vector<core::Plot> read_plots_csv(const std::string& path, const core::SiteId& site, int run) {
  std::vector<core::Plot> plots;
  std::uint64_t sequence = 0;
  for_each_plot_row(path, [&](int r, core::Plot p, std::size_t number, const std::string& stamp) {
    if (r != run || p.site_id != site) return;
    if (!plots.empty() && p.stamp_ns < plots.back().stamp_ns) {
      cell_fail(path, number, "stamp_ns", stamp, "is earlier than the previous row's of this site");
    }
    p.sequence = ++sequence;
    plots.push_back(std::move(p));
  });
  return plots;
}

std::map<int, std::vector<core::Plot>> read_all_plots_csv(const std::string& path) {
  std::map<int, std::vector<core::Plot>> runs;
  for_each_plot_row(path, [&](int r, core::Plot p, std::size_t, const std::string&) {
    runs[r].push_back(std::move(p));
  });
  for (auto& [run, plots] : runs) {
    std::stable_sort(plots.begin(), plots.end(), [](const core::Plot& a, const core::Plot& b) {
      return a.stamp_ns < b.stamp_ns;
    });
    std::map<core::SiteId, std::uint64_t> sequence;
    for (core::Plot& p : plots) p.sequence = ++sequence[p.site_id];
  }
  return runs;
}

}  // namespace radreg::sim
