#include "source_survey.hpp"

#include <array>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/cat034.hpp"
#include "radreg/asterix/cat048.hpp"

namespace radreg::site {

using namespace asterix;  // NOLINT(google-build-using-namespace): this file reads its records
namespace {

// Items by FRN - 1, as the UAPs (cat048.cpp, cat034.cpp) list them.
constexpr std::array<std::string_view, 28> kCat048Items = {
    "I048/010", "I048/140", "I048/020", "I048/040", "I048/070", "I048/090", "I048/130",
    "I048/220", "I048/240", "I048/250", "I048/161", "I048/042", "I048/200", "I048/170",
    "I048/210", "I048/030", "I048/080", "I048/100", "I048/110", "I048/120", "I048/230",
    "I048/260", "I048/055", "I048/050", "I048/065", "I048/060", "SP",       "RE"};
constexpr std::array<std::string_view, 49> kCat021Items = {
    "I021/010", "I021/040", "I021/161", "I021/015", "I021/071", "I021/130", "I021/131",
    "I021/072", "I021/150", "I021/151", "I021/080", "I021/073", "I021/074", "I021/075",
    "I021/076", "I021/140", "I021/090", "I021/210", "I021/070", "I021/230", "I021/145",
    "I021/152", "I021/200", "I021/155", "I021/157", "I021/160", "I021/165", "I021/077",
    "I021/170", "I021/020", "I021/220", "I021/146", "I021/148", "I021/110", "I021/016",
    "I021/008", "I021/271", "I021/132", "I021/250", "I021/260", "I021/400", "I021/295",
    "FRN 43",   "FRN 44",   "FRN 45",   "FRN 46",   "FRN 47",   "RE",       "SP"};
constexpr std::array<std::string_view, 14> kCat034Items = {
    "I034/010", "I034/000", "I034/030", "I034/020", "I034/041", "I034/050", "I034/060",
    "I034/070", "I034/100", "I034/110", "I034/120", "I034/090", "RE",       "SP"};

// The record's time of day: I048/140, I034/030 or I021/071 (FRN 2, 3 and 5), 1/128 s.
std::optional<double> time_of_day(std::uint8_t category, const Record& r) {
  const Bytes b = r.item(category == kCat048 ? 2 : category == kCat021 ? 5 : 3);
  if (b.size() != 3) return std::nullopt;
  const std::uint32_t counts = (std::uint32_t{b[0]} << 16) | (std::uint32_t{b[1]} << 8) | b[2];
  return static_cast<double>(counts) / 128.0;
}

std::string clock_text(double s) {
  const auto cs = static_cast<long long>(std::llround(s * 1000.0));
  return fmt::format("{:02}:{:02}:{:02}.{:03}", cs / 3'600'000, cs / 60'000 % 60, cs / 1000 % 60,
                     cs % 1000);
}

std::string address_text(std::uint32_t a) {
  return fmt::format("{}.{}.{}.{}", a >> 24, (a >> 16) & 0xff, (a >> 8) & 0xff, a & 0xff);
}

}  // namespace

std::string item_name(std::uint8_t category, std::size_t frn) {
  if (category == kCat048 && frn >= 1 && frn <= kCat048Items.size())
    return std::string(kCat048Items[frn - 1]);
  if (category == kCat021 && frn >= 1 && frn <= kCat021Items.size())
    return std::string(kCat021Items[frn - 1]);
  if (category == kCat034 && frn >= 1 && frn <= kCat034Items.size())
    return std::string(kCat034Items[frn - 1]);
  return fmt::format("FRN {}", frn);
}

void SourceSurvey::datagram(Bytes bytes) {
  // Blocks of categories without a UAP here: counted by their headers.
  for (std::size_t at = 0; at + 3 <= bytes.size();) {
    const std::size_t len = (static_cast<std::size_t>(bytes[at + 1]) << 8) | bytes[at + 2];
    if (len < 3 || at + len > bytes.size()) break;
    const std::uint8_t category = bytes[at];
    if (category != kCat048 && category != kCat034 && category != kCat021) {
      auto& [blocks, octets] = other_blocks_[category];
      ++blocks;
      octets += len;
    }
    at += len;
  }
  decode_datagram(
      bytes, {&cat048_uap(), &cat034_uap(), &cat021_uap()},
      [&](std::uint8_t category, const Record& r) {
        const Bytes id = r.item(1);
        const int key = id.size() == 2 ? (id[0] << 8) | id[1] : -1;
        Source& s = sources_[{category, key}];
        ++s.records;
        if (const auto t = time_of_day(category, r)) {
          if (!s.first_s) s.first_s = t;
          s.last_s = t;
        }
        for (std::size_t frn = 1; frn <= Record::kMaxFrn; ++frn) {
          if (r.has(frn)) ++s.items[frn];
        }
      },
      decode_);
}

void SourceSurvey::datagram(const UdpDatagram& d) {
  ++destinations_[{d.destination_address, d.destination_port}];
  datagram(d.payload);
}

std::string SourceSurvey::report() const {
  std::string out;
  if (!destinations_.empty()) {
    out += "UDP destinations (asterix.destination):\n";
    for (const auto& [to, n] : destinations_)
      out += fmt::format("  {}:{}  {} datagrams\n", address_text(to.first), to.second, n);
  }
  out += fmt::format("{:<4} {:<8} {:>9}  {:<12}  {:<12}  {}\n", "CAT", "SAC/SIC", "records",
                     "first (UTC)", "last (UTC)", "items (records holding each)");
  for (const auto& [key, s] : sources_) {
    const auto& [category, id] = key;
    std::string items;
    for (const auto& [frn, n] : s.items)
      items += fmt::format("{}{} ({})", items.empty() ? "" : " ", item_name(category, frn), n);
    out += fmt::format("{:03}  {:<8} {:>9}  {:<12}  {:<12}  {}\n", category,
                       id < 0 ? std::string("-") : fmt::format("{}/{}", id >> 8, id & 0xff),
                       s.records, s.first_s ? clock_text(*s.first_s) : "-",
                       s.last_s ? clock_text(*s.last_s) : "-", items);
  }
  for (const auto& [category, n] : other_blocks_)
    out += fmt::format("{:03}  {:<8} {:>9}  not decoded here: {} blocks, {} octets\n", category,
                       "?", "-", n.first, n.second);
  std::string errors;
  for (std::size_t i = 0; i < decode_.errors.size(); ++i) {
    // Another category's blocks are listed above, not an error of the recording.
    if (decode_.errors[i] > 0 && static_cast<DecodeError>(i) != DecodeError::unknown_category)
      errors += fmt::format(" {} {}", decode_.errors[i], to_string(static_cast<DecodeError>(i)));
  }
  if (!errors.empty()) out += "not readable:" + errors + "\n";
  return out;
}

}  // namespace radreg::site
