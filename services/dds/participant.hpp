#pragma once
// A DomainParticipant with one publisher and one subscriber, the radreg types registered, and
// the QoS of qos.hpp unless an XML profile overrides it. Everything it created is deleted with it.

#include <atomic>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "dds/qos.hpp"
#include "dds/security.hpp"

namespace radreg::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DdsSettings {
  int domain = 0;
  std::string qos_profiles;  // Fast DDS XML profiles file; empty: code defaults only
  // Shared-memory transport (with UDPv4 beside it). Fast DDS's default segment, 512 KiB, drops
  // bursts of plots that the reliability protocol must then repair: 20 000 plots written at
  // once went 5.7k plots/s with it and 40-67k plots/s with 8-32 MiB (radreg-bench e2e).
  // 0: Fast DDS's default transports.
  std::uint32_t shm_segment_bytes = 16U * 1024U * 1024U;
  std::uint32_t shm_port_queue = 8192;
  // UDPv4 only: for hosts that share no /dev/shm (containers, separate machines).
  bool udp_only = false;
  // DDS-Security with these files; none: an open participant.
  std::optional<SecuritySettings> security;
};

class Participant {
 public:
  // Throws DdsError with the reason (bad profiles file, participant creation failed, ...).
  Participant(const DdsSettings& settings, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  fdds::Topic* sites_topic() const { return sites_; }
  fdds::Topic* plots_topic() const { return plots_; }
  fdds::Topic* bias_topic() const { return bias_; }
  fdds::Topic* target_bias_topic() const { return target_bias_; }
  fdds::Topic* status_topic() const { return status_; }

  fdds::DataWriter* writer(fdds::Topic* topic, fdds::DataWriterQos qos,
                           fdds::DataWriterListener* listener = nullptr);
  fdds::DataReader* reader(fdds::Topic* topic, fdds::DataReaderQos qos,
                           fdds::DataReaderListener* listener = nullptr);
  fdds::DomainParticipant* get() const { return participant_; }

 private:
  class AuthenticationLog;
  std::unique_ptr<AuthenticationLog> authentication_log_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  fdds::Topic* sites_ = nullptr;
  fdds::Topic* plots_ = nullptr;
  fdds::Topic* bias_ = nullptr;
  fdds::Topic* target_bias_ = nullptr;
  fdds::Topic* status_ = nullptr;
  bool profiles_ = false;
  bool security_ = false;
};

// Waits until the writer has at least one matched reader, or the timeout passes.
bool wait_for_reader(fdds::DataWriter* writer, double timeout_s, const std::atomic<bool>* stop);

}  // namespace radreg::dds
