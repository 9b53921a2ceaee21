#pragma once
// A DomainParticipant with one publisher and one subscriber, the radreg types registered, and
// the QoS of qos.hpp unless an XML profile overrides it. Everything it created is deleted with it.

#include <array>
#include <atomic>
#include <cstddef>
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
#include <span>
#include <stdexcept>
#include <string>

#include "dds/dds_settings.hpp"
#include "dds/endpoints.hpp"
#include "dds/qos.hpp"
#include "dds/wake_listener.hpp"

namespace radreg::dds {

// How many topics idl/topics.txt has.
// clang-format off
#define RADREG_TOPIC(index, type, name) +1
inline constexpr std::size_t kTopicCount = 0
#include "radreg_topics.inc"
    ;
#undef RADREG_TOPIC
// clang-format on

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Participant {
 public:
  // Throws DdsError with the reason (bad profiles file, participant creation failed, ...).
  Participant(const DdsSettings& settings, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The raw topics, by name: for the benchmarks and tests that measure Fast DDS itself.
  fdds::Topic* sites_topic() const;
  fdds::Topic* plots_topic() const;
  fdds::Topic* plot_batches_topic() const;
  fdds::Topic* bias_topic() const;
  fdds::Topic* target_bias_topic() const;
  fdds::Topic* status_topic() const;
  fdds::Topic* information_topic() const;
  fdds::Topic* fused_state_topic() const;

  // The typed reader or writer of T's topic (one topic per IDL type), with `qos` unless an XML
  // profile overrides it; a listener only wakes (the service takes the samples itself). Throws
  // DdsError naming the topic when it cannot be made (permissions, QoS).
  template <class T>
  Reader<T> open_reader(const fdds::DataReaderQos& qos, WakeListener* listener = nullptr);
  template <class T>
  Writer<T> open_writer(const fdds::DataWriterQos& qos);

  // The raw entities: for services/dds/ and the benchmarks that measure Fast DDS itself.
  fdds::DataWriter* writer(fdds::Topic* topic, fdds::DataWriterQos qos,
                           fdds::DataWriterListener* listener = nullptr);
  fdds::DataReader* reader(fdds::Topic* topic, fdds::DataReaderQos qos,
                           fdds::DataReaderListener* listener = nullptr);
  fdds::DomainParticipant* get() const { return participant_; }
  // The topic of IDL type T (idl/topics.txt: one topic per type).
  template <class T>
  fdds::Topic* topic_of() const;
  bool secure() const { return secure_; }
  // Until one remote participant has a reliable reader matched by every writer of `writers`
  // (made by this participant without a listener of their own), `timeout_s` passed or `stop`
  // was set. A site waits so for a registrar: its plots reader and its sites reader. A
  // best-effort reader (radreg-web's map) acknowledges nothing, so a writer whose only match is
  // one would see every sample "acknowledged" and its process could end before a registrar
  // ever got them.
  bool wait_for_reliable_subscriber(std::span<const fdds::DataWriter* const> writers,
                                    double timeout_s, const std::atomic<bool>* stop) const;
  template <class... T>
  bool wait_for_reliable_subscriber(double timeout_s, const std::atomic<bool>* stop,
                                    const Writer<T>&... writers) const {
    const std::array<const fdds::DataWriter*, sizeof...(T)> raw{writers.get()...};
    return wait_for_reliable_subscriber(raw, timeout_s, stop);
  }

 private:
  class Listener;
  std::unique_ptr<Listener> listener_;
  bool secure_ = false;
  bool paced_ = false;  // whole-message protection: writers through a flow controller
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  // In idl/topics.txt's order.
  std::array<fdds::Topic*, kTopicCount> topics_{};
  bool profiles_ = false;
};

// Waits until the writer has at least one matched reader (of any reliability), or the timeout
// passes.
bool wait_for_reader(fdds::DataWriter* writer, double timeout_s, const std::atomic<bool>* stop);

}  // namespace radreg::dds
