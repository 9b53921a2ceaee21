// UDP datagrams from packet captures (capture.hpp) and a redundant line's copies
// (duplicates.hpp). The captures are written here with libpcap's own writer.

#include <gtest/gtest.h>
#include <pcap/pcap.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "radreg/asterix/capture.hpp"
#include "radreg/asterix/duplicates.hpp"

namespace radreg::asterix {
namespace {

using Frame = std::vector<std::uint8_t>;

void put16(Frame& f, std::size_t at, unsigned v) {
  f[at] = static_cast<std::uint8_t>(v >> 8);
  f[at + 1] = static_cast<std::uint8_t>(v);
}

// An IPv4 + UDP packet from 192.0.2.1:5000 (no traffic: only bytes in a file) to dst:port.
Frame ipv4_udp(std::uint32_t dst, unsigned port, const Frame& payload, unsigned fragment = 0,
               std::uint8_t protocol = 17) {
  Frame f(28 + payload.size(), 0);
  f[0] = 0x45;
  put16(f, 2, static_cast<unsigned>(f.size()));
  put16(f, 6, fragment);
  f[8] = 64;
  f[9] = protocol;
  f[12] = 192, f[13] = 0, f[14] = 2, f[15] = 1;
  for (int i = 0; i < 4; ++i) f[16 + i] = static_cast<std::uint8_t>(dst >> (24 - 8 * i));
  put16(f, 20, 5000);
  put16(f, 22, port);
  put16(f, 24, static_cast<unsigned>(8 + payload.size()));
  std::copy(payload.begin(), payload.end(), f.begin() + 28);
  return f;
}

// Built octet by octet: gcc 12's -Warray-bounds misreads vector::insert at -O3.
void append(Frame& f, const Frame& more) {
  for (const std::uint8_t b : more) f.push_back(b);
}

Frame ethernet(const Frame& ip, bool vlan) {
  Frame f(12, 0x02);
  if (vlan) append(f, {0x81, 0x00, 0x00, 0x64});
  append(f, {0x08, 0x00});
  append(f, ip);
  return f;
}

std::string write_capture(int link, const std::vector<Frame>& frames, std::size_t cut_last = 0) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("radreg-capture-" + std::to_string(link) + "-" + std::to_string(frames.size()) + ".pcap"))
          .string();
  pcap_t* dead = pcap_open_dead_with_tstamp_precision(link, 65535, PCAP_TSTAMP_PRECISION_NANO);
  pcap_dumper_t* out = pcap_dump_open(dead, path.c_str());
  EXPECT_NE(out, nullptr) << pcap_geterr(dead);
  long t = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    pcap_pkthdr h{};
    h.ts.tv_sec = 1'700'000'000;
    h.ts.tv_usec = ++t;  // nanoseconds: the precision the file was opened with
    h.len = static_cast<bpf_u_int32>(frames[i].size());
    h.caplen = h.len - static_cast<bpf_u_int32>(i + 1 == frames.size() ? cut_last : 0);
    pcap_dump(reinterpret_cast<u_char*>(out), &h, frames[i].data());
  }
  pcap_dump_close(out);
  pcap_close(dead);
  return path;
}

constexpr std::uint32_t kLineA = 0xEF010101;  // 239.1.1.1
constexpr std::uint32_t kLineB = 0xEF020202;  // 239.2.2.2

TEST(Capture, DestinationsAreParsedOrRefused) {
  const auto both = parse_udp_destination("239.1.1.1:8600");
  ASSERT_TRUE(both);
  EXPECT_EQ(both->address, kLineA);
  EXPECT_EQ(both->port, 8600);
  EXPECT_EQ(to_string(*both), "239.1.1.1:8600");
  EXPECT_FALSE(parse_udp_destination(":8600")->address);
  EXPECT_FALSE(parse_udp_destination("239.1.1.1")->port);
  for (const char* bad :
       {"", ":", "239.1.1:8600", "239.1.1.1:0", "239.1.1.1:70000", "a:1", "239.1.1.1:86x0"})
    EXPECT_FALSE(parse_udp_destination(bad)) << bad;
}

// Ethernet with and without a VLAN tag; other traffic, a fragment, another port and a frame the
// capture cut short are counted, not handed on.
TEST(Capture, UdpDatagramsOfAnEthernetCaptureAreHandedOnAndTheRestCounted) {
  const Frame one{0x30, 0x00, 0x04, 0x01};
  const Frame two{0x30, 0x00, 0x05, 0x02, 0x03};
  const std::string path =
      write_capture(DLT_EN10MB,
                    {ethernet(ipv4_udp(kLineA, 8600, one), false),
                     ethernet(ipv4_udp(kLineB, 8600, two), true),
                     ethernet(ipv4_udp(kLineA, 8600, one, 0, 6), false),    // TCP
                     ethernet(ipv4_udp(kLineA, 8600, one, 0x2000), false),  // more fragments
                     ethernet(ipv4_udp(kLineA, 9999, one), false),          // another port
                     {0x02, 0x02, 0x02, 0x02, 0x02, 0x02, 0x02, 0x02, 0x02, 0x02, 0x02, 0x02, 0x08,
                      0x06, 0x00},  // ARP
                     ethernet(ipv4_udp(kLineA, 8600, two), false)},
                    3);  // the last one cut short
  std::vector<Frame> got;
  std::vector<std::uint32_t> to;
  CaptureCounts counts;
  read_udp_capture(
      path, *parse_udp_destination(":8600"),
      [&](const UdpDatagram& d) {
        got.emplace_back(d.payload.begin(), d.payload.end());
        to.push_back(d.destination_address);
      },
      counts);
  std::filesystem::remove(path);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], one);
  EXPECT_EQ(got[1], two);
  EXPECT_EQ(to, (std::vector<std::uint32_t>{kLineA, kLineB}));
  EXPECT_EQ(counts.frames, 7u);
  EXPECT_EQ(counts.datagrams, 2u);
  EXPECT_EQ(counts.other_traffic, 2u);
  EXPECT_EQ(counts.fragments, 1u);
  EXPECT_EQ(counts.other_destination, 1u);
  EXPECT_EQ(counts.truncated, 1u);
}

TEST(Capture, LinuxCookedAndRawCapturesAreRead) {
  const Frame payload{0x30, 0x00, 0x03};
  Frame cooked(16, 0);
  cooked[14] = 0x08;
  const Frame ip = ipv4_udp(kLineA, 8600, payload);
  append(cooked, ip);
  for (const auto& [link, frame] : {std::pair{DLT_LINUX_SLL, cooked}, std::pair{DLT_RAW, ip}}) {
    const std::string path = write_capture(link, {frame});
    CaptureCounts counts;
    int n = 0;
    read_udp_capture(
        path, {}, [&](const UdpDatagram& d) { n += d.payload.size() == 3; }, counts);
    std::filesystem::remove(path);
    EXPECT_EQ(n, 1) << "link " << link;
  }
}

TEST(Capture, WhatIsNoCaptureIsRefusedByName) {
  const std::string path = (std::filesystem::temp_directory_path() / "radreg-not-a.pcap").string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("these are no packets\n", f);
  std::fclose(f);
  CaptureCounts counts;
  try {
    read_udp_capture(
        path, {}, [](const UdpDatagram&) {}, counts);
    ADD_FAILURE() << "no error";
  } catch (const CaptureError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  const std::string usb = write_capture(DLT_USB_LINUX, {Frame(40, 0)});
  EXPECT_THROW(read_udp_capture(
                   usb, {}, [](const UdpDatagram&) {}, counts),
               CaptureError);
  std::filesystem::remove(usb);
}

Cat048Report report(double tod, double range_m) {
  Cat048Report r;
  r.sac = 1;
  r.sic = 2;
  r.time_of_day_s = tod;
  r.detection_type = 5;
  r.range_m = range_m;
  r.azimuth_rad = 1.0;
  r.aircraft_address = 0x4ca1f3;
  return r;
}

TEST(DuplicateFilter, TheSameRecordAgainWithinTheWindowIsACopy) {
  DuplicateFilter copies(2.0);
  EXPECT_FALSE(copies.is_copy(report(100.0, 5e4)));
  EXPECT_TRUE(copies.is_copy(report(100.0, 5e4)));   // the other line
  EXPECT_FALSE(copies.is_copy(report(100.0, 6e4)));  // another position: another plot
  Cat048Report other_target = report(100.0, 5e4);
  other_target.aircraft_address = 0x4ca1f4;
  EXPECT_FALSE(copies.is_copy(other_target));
  EXPECT_FALSE(copies.is_copy(report(104.0, 7e4)));  // later: 100 s forgotten
  EXPECT_FALSE(copies.is_copy(report(100.0, 5e4)));
  // Across midnight: 86399.5 s and 0.5 s are a second apart.
  EXPECT_FALSE(copies.is_copy(report(86'399.5, 5e4)));
  EXPECT_FALSE(copies.is_copy(report(0.5, 5e4)));
  EXPECT_TRUE(copies.is_copy(report(86'399.5, 5e4)));
  DuplicateFilter off(0.0);
  EXPECT_FALSE(off.is_copy(report(100.0, 5e4)));
  EXPECT_FALSE(off.is_copy(report(100.0, 5e4)));
}

}  // namespace
}  // namespace radreg::asterix
