// libFuzzer target: any file as a packet capture (libpcap's pcap and pcapng readers, then
// radreg's link, IPv4 and UDP parsing), every datagram through the ASTERIX decoder into plots
// of a 2d and a 3d site. Must never crash, read out of bounds or hang; a file that is no
// capture is an error (CaptureError), nothing else.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <variant>

#include "radreg/asterix/capture.hpp"
#include "radreg/asterix/cat048.hpp"
#include "radreg/asterix/data_block.hpp"
#include "radreg/asterix/radar_plots.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::asterix;  // NOLINT(google-build-using-namespace)
  static PlotReader radar_3d(
      {0, 1, "A", 100.0, EarthModel::four_thirds, 0, radreg::core::SiteKind::radar_3d});
  static PlotReader radar_2d(
      {0, 1, "B", 100.0, EarthModel::four_thirds, 0, radreg::core::SiteKind::radar_2d});
  if (size == 0) return 0;
  std::FILE* stream = ::fmemopen(const_cast<std::uint8_t*>(data), size, "rb");
  if (stream == nullptr) return 0;
  CaptureCounts counts;
  try {
    read_udp_capture(
        stream, "input", {},
        [](const UdpDatagram& d) {
          DecodeCounts decoded;
          decode_datagram(
              d.payload, {&cat048_uap()},
              [](std::uint8_t, const Record& record) {
                Cat048Report r = read_cat048(record);
                r.sac = 0;
                r.sic = 1;
                (void)radar_3d.plot_of(r);
                (void)radar_2d.plot_of(r);
              },
              decoded);
        },
        counts);
  } catch (const CaptureError&) {
    // no capture, or one that ends inside a frame: refused, as a user's file would be
  }
  return 0;
}
