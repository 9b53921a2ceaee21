#include "asterix_source.hpp"
#include "radreg/app/wall_clock.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/cat034.hpp"
#include "radreg/asterix/cat048.hpp"
#include "radreg/asterix/duplicates.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::site {
namespace {

// The site's feed (site_feed.hpp) for its settings.
class Decoder : public asterix::SiteFeed {
 public:
  Decoder(const AsterixSettings& s, const core::SiteDescriptor& site,
          std::shared_ptr<AsterixCounts> counts, std::int64_t first_day_ns)
      : asterix::SiteFeed({s.sac, s.sic, site.site_id, site.height_m, s.earth_model, first_day_ns,
                           site.kind, s.cat021_edition},
                          s.duplicate_window_s, std::move(counts)) {}
};

std::int64_t today_ns() { return asterix::utc_day_ns(app::wall_clock_ns()); }

// Plots in groups of one stamp, in time order.
std::vector<std::vector<core::Plot>> group_by_stamp(std::vector<core::Plot> plots) {
  std::stable_sort(plots.begin(), plots.end(), [](const core::Plot& a, const core::Plot& b) {
    return a.stamp_ns < b.stamp_ns;
  });
  std::vector<std::vector<core::Plot>> groups;
  for (core::Plot& p : plots) {
    if (groups.empty() || groups.back().front().stamp_ns != p.stamp_ns) groups.emplace_back();
    groups.back().push_back(std::move(p));
  }
  return groups;
}

class RecordingSource : public PlotSource {
 public:
  RecordingSource(const AsterixSettings& s, const core::SiteDescriptor& site,
                  std::shared_ptr<AsterixCounts> counts) {
    Decoder decoder(s, site, counts, s.date_ns.value_or(today_ns()));
    std::vector<core::Plot> plots;
    if (!s.pcap.empty()) {
      read_capture(s, decoder, *counts, plots);
    } else {
      read_blocks(s.file, decoder, plots);
    }
    std::uint64_t sequence = 0;
    for (auto& g : group_by_stamp(std::move(plots))) {
      for (core::Plot& p : g) p.sequence = ++sequence;  // in publication order, from 1
      size_ += g.size();
      groups_.push_back(std::move(g));
    }
  }
  std::optional<std::vector<core::Plot>> next() override {
    if (at_ >= groups_.size()) return std::nullopt;
    return std::move(groups_[at_++]);
  }
  std::size_t size_hint() const override { return size_; }

 private:
  // A recording is a stream of blocks: fed block by block, so one bad block loses itself.
  static void read_blocks(const std::string& file, Decoder& decoder,
                          std::vector<core::Plot>& plots) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw config::ConfigError(file + ": cannot open the ASTERIX recording");
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    asterix::for_each_block(bytes, [&](asterix::Bytes block) { decoder.datagram(block, plots); });
  }
  // A capture: each UDP datagram to the destination as it was received.
  static void read_capture(const AsterixSettings& s, Decoder& decoder, AsterixCounts& counts,
                           std::vector<core::Plot>& plots) {
    asterix::UdpDestination destination;
    if (!s.destination.empty()) destination = *asterix::parse_udp_destination(s.destination);
    counts.capture.emplace();
    try {
      asterix::read_udp_capture(
          s.pcap, destination,
          [&](const asterix::UdpDatagram& d) { decoder.datagram(d.payload, plots); },
          *counts.capture);
    } catch (const asterix::CaptureError& e) {
      throw config::ConfigError(e.what());
    }
  }

  std::vector<std::vector<core::Plot>> groups_;
  std::size_t at_ = 0;
  std::size_t size_ = 0;
};

class UdpSource : public PlotSource {
 public:
  UdpSource(const AsterixSettings& s, const core::SiteDescriptor& site,
            const std::atomic<bool>* stop, std::shared_ptr<AsterixCounts> counts)
      : decoder_(s, site, counts, s.date_ns.value_or(today_ns())), stop_(stop) {
    const auto colon = s.udp.rfind(':');
    const std::string host = s.udp.substr(0, colon);
    const int port = colon == std::string::npos ? -1 : std::atoi(s.udp.c_str() + colon + 1);
    in_addr address{};
    if (colon == std::string::npos || port <= 0 || port > 65535 ||
        ::inet_pton(AF_INET, host.c_str(), &address) != 1)
      throw config::ConfigError("site.asterix.udp: \"" + s.udp + "\" is not an IPv4 ADDRESS:PORT");
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(fmt::format("socket: {}", std::strerror(errno)));
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    const int buffer = 8 << 20;  // a burst of a whole scan
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
    sockaddr_in bind_to{};
    bind_to.sin_family = AF_INET;
    bind_to.sin_port = htons(static_cast<std::uint16_t>(port));
    bind_to.sin_addr = address;
    const bool multicast = (ntohl(address.s_addr) >> 28) == 0xe;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&bind_to), sizeof bind_to) != 0) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      throw std::runtime_error(fmt::format("cannot listen on {}: {}", s.udp, why));
    }
    if (multicast) {
      ip_mreq join{};
      join.imr_multiaddr = address;
      join.imr_interface.s_addr = htonl(INADDR_ANY);
      if (!s.interface_address.empty() &&
          ::inet_pton(AF_INET, s.interface_address.c_str(), &join.imr_interface) != 1) {
        ::close(fd_);
        throw config::ConfigError("site.asterix.interface: \"" + s.interface_address +
                                  "\" is not an IPv4 address");
      }
      if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd_);
        throw std::runtime_error(
            fmt::format("cannot join {} on {}: {}", host,
                        s.interface_address.empty() ? "any interface" : s.interface_address, why));
      }
    }
  }
  ~UdpSource() override { ::close(fd_); }
  UdpSource(const UdpSource&) = delete;
  UdpSource& operator=(const UdpSource&) = delete;

  // The next datagram's plots as they came (live: the radar paces them).
  // Empty when no plot came within the wake period.
  std::optional<std::vector<core::Plot>> next() override {
    std::vector<core::Plot> plots;
    const auto until = std::chrono::steady_clock::now() + wake_period_;
    while (plots.empty()) {
      if (stop_ != nullptr && stop_->load()) return std::nullopt;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          until - std::chrono::steady_clock::now());
      if (left.count() <= 0) return plots;
      pollfd p{fd_, POLLIN, 0};
      const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 100)));
      if (ready <= 0) continue;
      const ssize_t n = ::recv(fd_, buffer_.data(), buffer_.size(), 0);
      if (n <= 0) continue;
      decoder_.datagram(asterix::Bytes(buffer_.data(), static_cast<std::size_t>(n)), plots);
    }
    for (core::Plot& p : plots) p.sequence = ++sequence_;  // in publication order, from 1
    return plots;
  }
  std::size_t size_hint() const override { return 0; }
  bool live() const override { return true; }
  void set_wake_period(std::chrono::milliseconds period) override {
    wake_period_ = std::max(period, std::chrono::milliseconds(1));
  }

 private:
  Decoder decoder_;
  std::vector<std::uint8_t> buffer_ = std::vector<std::uint8_t>(65536);
  std::chrono::milliseconds wake_period_{100};
  const std::atomic<bool>* stop_;
  int fd_ = -1;
  std::uint64_t sequence_ = 0;
};

}  // namespace

std::unique_ptr<PlotSource> open_asterix_source(const AsterixSettings& settings,
                                                const core::SiteDescriptor& site,
                                                const std::atomic<bool>* stop,
                                                std::shared_ptr<AsterixCounts> counts) {
  if (!settings.file.empty() || !settings.pcap.empty())
    return std::make_unique<RecordingSource>(settings, site, counts);
  return std::make_unique<UdpSource>(settings, site, stop, counts);
}

std::string describe(const AsterixCounts& c) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < c.decode.errors.size(); ++i) {
    if (c.decode.errors[i] > 0)
      parts.push_back(fmt::format("{} {}", c.decode.errors[i],
                                  asterix::to_string(static_cast<asterix::DecodeError>(i))));
  }
  for (std::size_t i = 0; i < c.ignored.size(); ++i) {
    if (c.ignored[i] > 0)
      parts.push_back(
          fmt::format("{} {}", c.ignored[i], asterix::to_string(static_cast<asterix::Ignored>(i))));
  }
  if (c.duplicates > 0)
    parts.push_back(fmt::format("{} duplicate (a redundant line's copy, used once)", c.duplicates));
  if (c.capture) {
    const asterix::CaptureCounts& k = *c.capture;
    const std::pair<std::uint64_t, const char*> frames[] = {
        {k.other_traffic, "frames not IPv4 UDP"},
        {k.other_destination, "datagrams to another destination"},
        {k.fragments, "IPv4 fragments (not reassembled)"},
        {k.truncated, "frames cut short by the capture"},
        {k.malformed, "frames with malformed headers"}};
    for (const auto& [n, what] : frames) {
      if (n > 0) parts.push_back(fmt::format("{} {}", n, what));
    }
  }
  if (c.clock_disagreements > 0)
    parts.push_back(
        fmt::format("{} plots outside the scan of their north marker (the radar's "
                    "clock disagrees with its north markers)",
                    c.clock_disagreements));
  return parts.empty() ? "none" : fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace radreg::site
