#include "radreg/asterix/capture.hpp"

#include <arpa/inet.h>
#include <pcap/pcap.h>

#include <array>
#include <fstream>
#include <memory>
#include <sstream>

namespace radreg::asterix {
namespace {

constexpr std::uint16_t kEtherIpv4 = 0x0800;
constexpr std::uint16_t kEtherVlan = 0x8100;
constexpr std::uint16_t kEtherQinQ = 0x88a8;
constexpr int kBsdInet = 2;  // AF_INET in a DLT_NULL header, on every BSD and Linux
constexpr std::uint8_t kProtocolUdp = 17;

std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }
std::uint32_t be32(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | p[3];
}

// Where the IPv4 packet starts in a frame of `link` type; nothing for other traffic.
std::optional<std::size_t> ipv4_offset(int link, const std::uint8_t* f, std::size_t n) {
  switch (link) {
    case DLT_EN10MB: {
      std::size_t at = 12;
      while (at + 2 <= n) {
        const std::uint16_t type = be16(f + at);
        if (type == kEtherVlan || type == kEtherQinQ) {
          at += 4;  // a VLAN tag, then the type again
          continue;
        }
        if (type == kEtherIpv4) return at + 2;
        return std::nullopt;
      }
      return std::nullopt;
    }
    case DLT_LINUX_SLL:  // 16 octets, the protocol in the last two
      if (n >= 16 && be16(f + 14) == kEtherIpv4) return 16;
      return std::nullopt;
#ifdef DLT_LINUX_SLL2
    case DLT_LINUX_SLL2:  // 20 octets, the protocol in the first two
      if (n >= 20 && be16(f) == kEtherIpv4) return 20;
      return std::nullopt;
#endif
    case DLT_RAW:
#ifdef DLT_IPV4
    case DLT_IPV4:
#endif
      if (n >= 1 && (f[0] >> 4) == 4) return 0;
      return std::nullopt;
    case DLT_NULL: {
      if (n < 4) return std::nullopt;
      // The family in the capturing host's byte order: either is AF_INET's 2.
      const std::uint32_t le =
          f[0] | (f[1] << 8) | (f[2] << 16) | (static_cast<std::uint32_t>(f[3]) << 24);
      if (le == kBsdInet || be32(f) == kBsdInet) return 4;
      return std::nullopt;
    }
    default:
      return std::nullopt;
  }
}

bool known_link(int link) {
  switch (link) {
    case DLT_EN10MB:
    case DLT_LINUX_SLL:
#ifdef DLT_LINUX_SLL2
    case DLT_LINUX_SLL2:
#endif
    case DLT_RAW:
#ifdef DLT_IPV4
    case DLT_IPV4:
#endif
    case DLT_NULL:
      return true;
    default:
      return false;
  }
}

// A message of its parts, streamed (gcc 12's -Wrestrict misreads chains of string +).
template <typename... Parts>
std::string said(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

struct PcapClose {
  void operator()(pcap_t* p) const { pcap_close(p); }
};

}  // namespace

std::optional<UdpDestination> parse_udp_destination(const std::string& text) {
  UdpDestination d;
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? text : text.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = text.substr(colon + 1);
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos)
      return std::nullopt;
    const int p = std::stoi(port);
    if (p < 1 || p > 65535) return std::nullopt;
    d.port = static_cast<std::uint16_t>(p);
  }
  if (!host.empty()) {
    in_addr a{};
    if (::inet_pton(AF_INET, host.c_str(), &a) != 1) return std::nullopt;
    d.address = ntohl(a.s_addr);
  }
  if (!d.address && !d.port) return std::nullopt;
  return d;
}

std::string to_string(const UdpDestination& d) {
  std::string out;
  if (d.address) {
    in_addr a{};
    a.s_addr = htonl(*d.address);
    std::array<char, INET_ADDRSTRLEN> text{};
    ::inet_ntop(AF_INET, &a, text.data(), text.size());
    out = text.data();
  }
  if (d.port) {
    std::ostringstream text;
    text << out << ':' << *d.port;
    out = text.str();
  }
  return out.empty() ? "any" : out;
}

namespace {

void read_opened(pcap_t* opened, const char* error, const std::string& path,
                 const UdpDestination& destination,
                 const std::function<void(const UdpDatagram&)>& on_datagram,
                 CaptureCounts& counts) {
  std::unique_ptr<pcap_t, PcapClose> pcap(opened);
  if (!pcap) throw CaptureError(said(path, ": not a capture libpcap can read (", error, ")"));
  const int link = pcap_datalink(pcap.get());
  if (!known_link(link)) {
    const char* name = pcap_datalink_val_to_name(link);
    throw CaptureError(said(path, ": link type ", link, " (", name != nullptr ? name : "unknown",
                            ") is not Ethernet, Linux cooked, raw IPv4 or loopback"));
  }
  pcap_pkthdr* header = nullptr;
  const std::uint8_t* frame = nullptr;
  int got = 0;
  while ((got = pcap_next_ex(pcap.get(), &header, &frame)) == 1) {
    ++counts.frames;
    const std::size_t n = header->caplen;
    const auto ip = ipv4_offset(link, frame, n);
    if (!ip) {
      ++counts.other_traffic;
      continue;
    }
    const std::uint8_t* p = frame + *ip;
    const std::size_t left = n - *ip;
    if (left < 20) {
      ++counts.truncated;
      continue;
    }
    if ((p[0] >> 4) != 4) {
      ++counts.other_traffic;
      continue;
    }
    const std::size_t header_length = static_cast<std::size_t>(p[0] & 0x0f) * 4;
    const std::size_t total = be16(p + 2);
    if (header_length < 20 || total < header_length) {
      ++counts.malformed;
      continue;
    }
    if (p[9] != kProtocolUdp) {
      ++counts.other_traffic;
      continue;
    }
    // More fragments, or an offset: one piece of a datagram larger than the link carries.
    if ((be16(p + 6) & 0x3fff) != 0) {
      ++counts.fragments;
      continue;
    }
    if (left < total || total < header_length + 8) {
      ++(left < total ? counts.truncated : counts.malformed);
      continue;
    }
    const std::uint8_t* udp = p + header_length;
    const std::size_t udp_length = be16(udp + 4);
    if (udp_length < 8 || udp_length > total - header_length) {
      ++counts.malformed;
      continue;
    }
    UdpDatagram d;
    d.capture_ns = static_cast<std::int64_t>(header->ts.tv_sec) * 1'000'000'000 +
                   static_cast<std::int64_t>(header->ts.tv_usec);  // ns: the precision asked
    d.source_address = be32(p + 12);
    d.destination_address = be32(p + 16);
    d.source_port = be16(udp);
    d.destination_port = be16(udp + 2);
    if ((destination.address && *destination.address != d.destination_address) ||
        (destination.port && *destination.port != d.destination_port)) {
      ++counts.other_destination;
      continue;
    }
    d.payload = Bytes(udp + 8, udp_length - 8);
    ++counts.datagrams;
    on_datagram(d);
  }
  if (got == PCAP_ERROR)
    throw CaptureError(
        said(path, ": ", pcap_geterr(pcap.get()), " after ", counts.frames, " frames"));
}

}  // namespace

void read_udp_capture(const std::string& path, const UdpDestination& destination,
                      const std::function<void(const UdpDatagram&)>& on_datagram,
                      CaptureCounts& counts) {
  std::array<char, PCAP_ERRBUF_SIZE> error{};
  // Nanosecond stamps where the file has them; microseconds are scaled.
  pcap_t* pcap = pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO,
                                                         error.data());
  read_opened(pcap, error.data(), path, destination, on_datagram, counts);
}

void read_udp_capture(std::FILE* stream, const std::string& name, const UdpDestination& destination,
                      const std::function<void(const UdpDatagram&)>& on_datagram,
                      CaptureCounts& counts) {
  std::array<char, PCAP_ERRBUF_SIZE> error{};
  pcap_t* pcap =
      pcap_fopen_offline_with_tstamp_precision(stream, PCAP_TSTAMP_PRECISION_NANO, error.data());
  if (pcap == nullptr) std::fclose(stream);  // libpcap owns it only once it is open
  read_opened(pcap, error.data(), name, destination, on_datagram, counts);
}

bool is_capture_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 4> m{};
  if (!in.read(reinterpret_cast<char*>(m.data()), 4)) return false;
  const std::uint32_t be =
      (std::uint32_t{m[0]} << 24) | (std::uint32_t{m[1]} << 16) | (std::uint32_t{m[2]} << 8) | m[3];
  for (const std::uint32_t magic : {0xa1b2c3d4u, 0xa1b23c4du, 0x0a0d0d0au}) {
    const std::uint32_t swapped =
        ((magic & 0xff) << 24) | ((magic & 0xff00) << 8) | ((magic >> 8) & 0xff00) | (magic >> 24);
    if (be == magic || be == swapped) return true;
  }
  return false;
}

}  // namespace radreg::asterix
