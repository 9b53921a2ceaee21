#include "asterix_export.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/cat034.hpp"
#include "radreg/asterix/data_block.hpp"
#include "radreg/sim/plot_generator.hpp"

namespace radreg::sim {
namespace {

// A block holds what one UDP datagram carries without fragmentation on Ethernet.
constexpr std::size_t kMaxBlock = 1400;

class BlockFile {
 public:
  explicit BlockFile(const std::string& path) : out_(path, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    path_ = path;
  }
  void add(std::uint8_t category, std::vector<std::uint8_t> record) {
    if (category != category_ || size_ + record.size() > kMaxBlock) flush();
    category_ = category;
    size_ += record.size();
    records_.push_back(std::move(record));
  }
  void flush() {
    if (records_.empty()) return;
    std::vector<std::uint8_t> block;
    asterix::append_block(category_, records_, block);
    out_.write(reinterpret_cast<const char*>(block.data()),
               static_cast<std::streamsize>(block.size()));
    if (!out_) throw std::runtime_error("cannot write " + path_);
    records_.clear();
    size_ = 3;
  }

 private:
  std::ofstream out_;
  std::string path_;
  std::uint8_t category_ = 0;
  std::size_t size_ = 3;
  std::vector<std::vector<std::uint8_t>> records_;
};

// An ADS-B station's reports as CAT021 records (edition 2.x), with the scenario's NACp when it
// gives one. A station sends no north markers.
void export_adsb(const Scenario& sc, const AsterixExport& e, std::size_t i,
                 const asterix::RadarSource& source, AsterixExportCounts& n) {
  const ScenarioSite& site = sc.sites[i];
  const std::optional<int> nacp =
      site.nacp > 0 ? std::optional<int>(site.nacp) : std::optional<int>();
  BlockFile file((std::filesystem::path(e.out_dir) / (site.descriptor.site_id + ".ast")).string());
  PlotGenerator generator(sc, e.seed, e.run, static_cast<int>(i));
  for (int k = 1; k <= sc.steps; ++k) {
    for (const core::Plot& p : generator.step(k)) {
      try {
        file.add(asterix::kCat021, asterix::write_cat021(asterix::adsb_report_of(p, source, nacp)));
        ++n.written;
      } catch (const std::out_of_range& what) {
        if (n.beyond_format++ == 0) n.first_beyond_format = what.what();
      }
    }
  }
  file.flush();
}

}  // namespace

std::vector<AsterixExportCounts> export_asterix(const Scenario& sc, const AsterixExport& e) {
  std::filesystem::create_directories(e.out_dir);
  std::vector<AsterixExportCounts> counts(sc.sites.size());
  for (std::size_t i = 0; i < sc.sites.size(); ++i) {
    const core::SiteDescriptor& d = sc.sites[i].descriptor;
    AsterixExportCounts& n = counts[i];
    const asterix::RadarSource source{
        e.sac, static_cast<std::uint8_t>(i + 1), d.site_id, d.height_m, e.earth_model, 0, d.kind};
    if (d.kind == core::SiteKind::adsb) {
      export_adsb(sc, e, i, source, n);
      continue;
    }
    const double period_s = d.scan_period_s > 0 ? d.scan_period_s : sc.period_s;
    const auto period_ns = std::llround(period_s * 1e9);
    BlockFile file((std::filesystem::path(e.out_dir) / (d.site_id + ".ast")).string());
    PlotGenerator generator(sc, e.seed, e.run, static_cast<int>(i));
    std::optional<std::int64_t> scan;
    for (int k = 1; k <= sc.steps; ++k) {
      for (const core::Plot& p : generator.step(k)) {
        // A north marker when the antenna starts a new turn: at the first plot of each scan.
        const std::int64_t this_scan =
            (p.stamp_ns - sc.start_stamp_ns) / std::max<std::int64_t>(period_ns, 1);
        if (!scan || this_scan != *scan) {
          scan = this_scan;
          asterix::Cat034Message north;
          north.sac = source.sac;
          north.sic = source.sic;
          north.type = static_cast<std::uint8_t>(asterix::Cat034Message::Type::north_marker);
          north.time_of_day_s =
              static_cast<double>(p.stamp_ns - asterix::utc_day_ns(p.stamp_ns)) * 1e-9;
          north.rotation_period_s = period_s;
          file.add(asterix::kCat034, asterix::write_cat034(north));
          ++n.north_markers;
        }
        try {
          file.add(asterix::kCat048, asterix::write_cat048(asterix::report_of(p, source)));
          ++n.written;
        } catch (const std::out_of_range& what) {
          if (n.beyond_format++ == 0) n.first_beyond_format = what.what();  // never wrapped
        }
      }
    }
    file.flush();
  }
  return counts;
}

}  // namespace radreg::sim
