#pragma once
// UDP datagrams from a packet capture (pcap or pcapng, read with libpcap): a recording of an
// ASTERIX feed as it went over the network, both redundant lines included. Ethernet (with
// VLAN tags), Linux cooked (v1, v2), raw IPv4 and BSD loopback frames; IPv4 and UDP headers
// checked and stripped. What is not a whole UDP datagram is counted by reason, not used.

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "radreg/asterix/data_block.hpp"

namespace radreg::asterix {

struct CaptureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Which datagrams to use: those to this IPv4 address and/or UDP port (host order); nothing
// given: every UDP datagram.
struct UdpDestination {
  std::optional<std::uint32_t> address;
  std::optional<std::uint16_t> port;
};
// "239.1.2.3:8600", "239.1.2.3" or ":8600"; nothing when the text is none of these.
std::optional<UdpDestination> parse_udp_destination(const std::string& text);
std::string to_string(const UdpDestination& d);

struct UdpDatagram {
  std::int64_t capture_ns = 0;  // when the capture saw it (the capture's clock)
  std::uint32_t source_address = 0, destination_address = 0;  // host order
  std::uint16_t source_port = 0, destination_port = 0;
  Bytes payload;  // valid during the callback only
};

struct CaptureCounts {
  std::uint64_t frames = 0;
  std::uint64_t datagrams = 0;      // UDP datagrams to the destination, handed on
  std::uint64_t other_traffic = 0;  // not IPv4 + UDP (ARP, IPv6, TCP, ...)
  std::uint64_t other_destination = 0;
  std::uint64_t fragments = 0;  // IPv4 fragments: not reassembled
  std::uint64_t truncated = 0;  // captured shorter than its headers say (a snap length)
  std::uint64_t malformed = 0;  // headers that contradict themselves
};

// A capture begins with the pcap magic (either byte order, micro- or nanoseconds) or a pcapng
// section header block; anything else (or a file that cannot be read) is not one.
bool is_capture_file(const std::string& path);

// Calls on_datagram for every UDP datagram of the capture to `destination`, in capture order.
// Throws CaptureError naming the file: it cannot be opened or is no capture libpcap reads, its
// link type is none of the above, or it ends in the middle of a frame.
void read_udp_capture(const std::string& path, const UdpDestination& destination,
                      const std::function<void(const UdpDatagram&)>& on_datagram,
                      CaptureCounts& counts);
// The same from an open stream, which it closes; `name` for the errors (the fuzzer's entry).
void read_udp_capture(std::FILE* stream, const std::string& name, const UdpDestination& destination,
                      const std::function<void(const UdpDatagram&)>& on_datagram,
                      CaptureCounts& counts);

}  // namespace radreg::asterix
