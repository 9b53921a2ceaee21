#pragma once
// Which DDS participant id a process takes, so that a process restarted after a crash does not
// take the shared-memory ports of the one that died.
//
// Fast DDS 2.9 starts every process at participant id 0 and moves up to the first free port, so
// a restarted registrar takes the ports its dead predecessor held. Opening them, Fast DDS finds
// them "zombie" and re-creates them, but does not mark the old ones failed (fixed upstream after
// 2.9: eProsima/Fast-DDS#4728): a peer whose watchdog did not notice the death (the dead listener
// was busy, not waiting, when it was killed) keeps writing into the removed segment, and never
// reaches the new process (the restarted registrar of integration.batches lost every site so
// once in CI and in 1 of 22 runs under CPU load).

#include <cstdint>
#include <functional>
#include <set>

namespace radreg::dds {

// The unicast ports of participant `id` on `domain` (RTPS well-known ports, DDSI-RTPS 9.6.1.1:
// PB 7400, DG 250, PG 2, d1 10, d3 11). Fast DDS's shared-memory transport uses the same numbers.
std::uint32_t metatraffic_unicast_port(int domain, int id);
std::uint32_t user_unicast_port(int domain, int id);

// Ids whose ports stay inside the domain's block of 250 ports and below 65536.
int participant_ids_on(int domain);

// The id to take: start at the process id modulo the ids of the domain (a restarted process has
// a new process id), and take the first id, going up and wrapping, that this process has not
// taken and whose unicast ports `port_exists` does not report. All taken: the start, and Fast DDS
// moves on to a free port as before.
int choose_participant_id(int domain, std::uint32_t process_id, const std::set<int>& taken,
                          const std::function<bool(std::uint32_t port)>& port_exists);

// Whether Fast DDS's shared-memory segment for `port` exists in /dev/shm (held by a live process
// or left by a dead one: either way not to be taken).
bool shared_memory_port_exists(std::uint32_t port);

}  // namespace radreg::dds
