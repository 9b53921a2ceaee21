#include "dds/participant_id.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

namespace radreg::dds {
namespace {

constexpr std::uint32_t kPortBase = 7400;
constexpr std::uint32_t kDomainGain = 250;
constexpr std::uint32_t kParticipantGain = 2;
constexpr std::uint32_t kMetatrafficUnicastOffset = 10;
constexpr std::uint32_t kUserUnicastOffset = 11;

std::uint32_t domain_base(int domain) {
  return kPortBase + kDomainGain * static_cast<std::uint32_t>(domain);
}

}  // namespace

std::uint32_t metatraffic_unicast_port(int domain, int id) {
  return domain_base(domain) + kMetatrafficUnicastOffset +
         kParticipantGain * static_cast<std::uint32_t>(id);
}

std::uint32_t user_unicast_port(int domain, int id) {
  return domain_base(domain) + kUserUnicastOffset +
         kParticipantGain * static_cast<std::uint32_t>(id);
}

int participant_ids_on(int domain) {
  // The last id whose user port is still in the domain's block, and below 65536.
  const std::uint32_t in_block = (kDomainGain - 1 - kUserUnicastOffset) / kParticipantGain + 1;
  const std::uint32_t top = 65535;
  const std::uint32_t first = user_unicast_port(domain, 0);
  const std::uint32_t below_top = first > top ? 0 : (top - first) / kParticipantGain + 1;
  return static_cast<int>(std::min(in_block, below_top));
}

int choose_participant_id(int domain, std::uint32_t process_id, const std::set<int>& taken,
                          const std::function<bool(std::uint32_t port)>& port_exists) {
  const int ids = participant_ids_on(domain);
  if (ids <= 0) return 0;
  const int start = static_cast<int>(process_id % static_cast<std::uint32_t>(ids));
  int first_not_taken = -1;
  for (int k = 0; k < ids; ++k) {
    const int id = (start + k) % ids;
    if (taken.contains(id)) continue;
    if (first_not_taken < 0) first_not_taken = id;
    if (!port_exists(metatraffic_unicast_port(domain, id)) &&
        !port_exists(user_unicast_port(domain, id))) {
      return id;
    }
  }
  return first_not_taken >= 0 ? first_not_taken : start;
}

bool shared_memory_port_exists(std::uint32_t port) {
  // Fast DDS 2.9 names the segment of port P "fastrtps_port<P>"; boost.interprocess puts it in
  // /dev/shm. A later naming only makes this find nothing, which is the behaviour before.
  std::error_code ignored;
  return std::filesystem::exists("/dev/shm/fastrtps_port" + std::to_string(port), ignored);
}

}  // namespace radreg::dds
