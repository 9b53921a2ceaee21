// libFuzzer target: any datagram through the ASTERIX decoder, every record read as CAT048,
// CAT034 or CAT021 and turned into a plot of a 3d and of a 2d site (CAT048) or of an ADS-B
// station (CAT021), and a CAT021 report written again. Must never crash, read out of bounds or
// hang.

#include <cstddef>
#include <cstdint>
#include <variant>

#include <stdexcept>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/cat034.hpp"
#include "radreg/asterix/cat048.hpp"
#include "radreg/asterix/data_block.hpp"
#include "radreg/asterix/radar_plots.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::asterix;  // NOLINT(google-build-using-namespace)
  static PlotReader reader(
      {0, 1, "A", 100.0, EarthModel::four_thirds, 0, radreg::core::SiteKind::radar_3d});
  static PlotReader reader_2d(
      {0, 1, "B", 100.0, EarthModel::four_thirds, 0, radreg::core::SiteKind::radar_2d});
  static PlotReader station(
      {0, 1, "S", 0.0, EarthModel::four_thirds, 0, radreg::core::SiteKind::adsb});
  DecodeCounts counts;
  decode_datagram(
      Bytes(data, size), {&cat048_uap(), &cat034_uap(), &cat021_uap()},
      [&](std::uint8_t category, const Record& record) {
        if (category == kCat034) {
          (void)read_cat034(record);
          return;
        }
        if (category == kCat021) {
          Cat021Report r = read_cat021(record);
          r.sac = 0;
          r.sic = 1;
          (void)station.plot_of(r);
          try {
            (void)write_cat021(r);  // a value beyond the format is refused, never wrapped
          } catch (const std::out_of_range&) {
          }
          return;
        }
        Cat048Report r = read_cat048(record);
        r.sac = 0;
        r.sic = 1;
        (void)reader.plot_of(r);
        (void)reader_2d.plot_of(r);
      },
      counts);
  return 0;
}
