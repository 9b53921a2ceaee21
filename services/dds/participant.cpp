#include "dds/participant.hpp"

#include <unistd.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/flowcontrol/FlowControllerDescriptor.hpp>

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "dds/participant_id.hpp"
#include "dds/reader_directory.hpp"
#include "radregPubSubTypes.h"

namespace radreg::dds {
namespace {

// Fast DDS's own log (its security plugins say there why a peer was refused) into ours, on
// stderr with the rest, rather than on stdout where the monitor's JSON goes.
class FastDdsLog : public fdds::LogConsumer {
 public:
  explicit FastDdsLog(std::shared_ptr<spdlog::logger> log) : log_(std::move(log)) {}

  void Consume(const fdds::Log::Entry& e) override {
    const std::string_view category = e.context.category != nullptr ? e.context.category : "";
    log_->log(level_of(e.kind, category, e.message), "Fast DDS [{}] {}", category, e.message);
  }

 private:
  // Errors stay errors. Of the warnings only the security plugins' say something an operator
  // must see (why a peer was refused); the rest, and the security plugins' chatter while keys
  // are exchanged, is debug.
  static spdlog::level::level_enum level_of(fdds::Log::Kind kind, std::string_view category,
                                            std::string_view message) {
    if (kind == fdds::Log::Error) return spdlog::level::err;
    if (kind == fdds::Log::Warning && category.starts_with("SECURITY") &&
        message.find("No key material yet") == std::string_view::npos) {
      return spdlog::level::warn;
    }
    return spdlog::level::debug;
  }

  std::shared_ptr<spdlog::logger> log_;
};

void forward_fast_dds_log() {
  static std::once_flag once;
  std::call_once(once, [] {
    fdds::Log::ClearConsumers();
    fdds::Log::RegisterConsumer(std::make_unique<FastDdsLog>(spdlog::default_logger()));
    fdds::Log::SetVerbosity(fdds::Log::Warning);
  });
}

template <typename PubSubType>
fdds::Topic* make_topic(fdds::DomainParticipant* participant, const char* name) {
  fdds::TypeSupport type(new PubSubType());
  if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(std::string("cannot register type for ") + name);
  }
  fdds::Topic* topic =
      participant->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw DdsError(std::string("cannot create topic ") + name);
  return topic;
}

// A participant id of our choosing unless the QoS profiles fix one (participant_id.hpp says why).
void take_participant_id(fdds::DomainParticipantQos& pqos, int domain) {
  static std::mutex mutex;
  static std::set<int> taken;
  std::lock_guard lock(mutex);
  int& id = pqos.wire_protocol().participant_id;
  if (id < 0) {
    id = choose_participant_id(domain, static_cast<std::uint32_t>(::getpid()), taken,
                               shared_memory_port_exists);
  }
  taken.insert(id);
  spdlog::info("DDS participant id {} on domain {} (unicast ports {} and {}, or the next free)", id,
               domain, metatraffic_unicast_port(domain, id), user_unicast_port(domain, id));
}

// With whole-message protection (Participant::Participant): at most this much in one RTPS
// message group, 48 MB/s per participant; the transports' messages are 65 500 bytes.
constexpr const char* kProtectedMessagesFlow = "radreg.protected_messages";
constexpr std::int32_t kProtectedMessageBytes = 48'000;

}  // namespace

// The participant's listener: which peers authenticated and which were refused (the one trace
// of a stranger on a secure domain: its discovery data is encrypted, so only its GUID is known),
// and which remote readers are reliable and which our writers matched (reader_directory.hpp).
class Participant::Listener : public fdds::DomainParticipantListener {
 public:
  void onParticipantAuthentication(
      fdds::DomainParticipant* /*participant*/,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    std::ostringstream guid;
    guid << info.guid.guidPrefix;
    if (info.status ==
        eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
      spdlog::info("DDS-Security: participant {} authenticated", guid.str());
    } else {
      spdlog::warn(
          "DDS-Security: participant {} refused: it did not authenticate (no identity, a "
          "certificate our identity CA did not sign or that expired, or permissions our "
          "permissions CA did not sign)",
          guid.str());
    }
  }

  void on_subscriber_discovery(fdds::DomainParticipant* /*participant*/,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
    switch (info.status) {
      case Status::DISCOVERED_READER:
      case Status::CHANGED_QOS_READER:
        readers.discovered(info.info.guid(),
                           info.info.m_qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS);
        break;
      case Status::REMOVED_READER:
        readers.removed(info.info.guid());
        break;
    }
  }

  // Only for writers made without a listener of their own (Participant::writer's argument).
  void on_publication_matched(fdds::DataWriter* writer,
                              const fdds::PublicationMatchedStatus& status) override {
    readers.matched(writer, status.last_subscription_handle, status.current_count_change);
  }

  ReaderDirectory readers;
};

Participant::Participant(const DdsSettings& settings, const std::string& name) {
  forward_fast_dds_log();
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!settings.qos_profiles.empty()) {
    // A missing file is only logged by Fast DDS: check it here and fail clearly.
    if (!std::filesystem::is_regular_file(settings.qos_profiles)) {
      throw DdsError("QoS profiles file " + settings.qos_profiles + " does not exist");
    }
    if (factory->load_XML_profiles_file(settings.qos_profiles) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("QoS profiles file " + settings.qos_profiles +
                     " could not be loaded (not a valid Fast DDS profiles XML)");
    }
    profiles_ = true;
  }
  if (settings.domain < 0 || settings.domain > 232) {
    throw DdsError("DDS domain id must be in [0, 232], got " + std::to_string(settings.domain));
  }
  fdds::DomainParticipantQos pqos = fdds::PARTICIPANT_QOS_DEFAULT;
  if (profiles_) factory->get_participant_qos_from_profile("radreg.participant", pqos);
  pqos.name(name);
  take_participant_id(pqos, settings.domain);
  if (settings.udp_only) {
    pqos.transport().use_builtin_transports = false;
    pqos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  } else if (settings.shm_segment_bytes > 0) {
    // Bursts of small plots overflow the default 512 KiB shared-memory segment; what overflows
    // is lost and must be repaired by the reliability protocol, which caps the throughput.
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(settings.shm_segment_bytes);
    shm->port_queue_capacity(settings.shm_port_queue);
    pqos.transport().use_builtin_transports = false;
    pqos.transport().user_transports.push_back(shm);
    pqos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  if (settings.security) {
    if (auto why = domain_not_covered(*settings.security, settings.domain)) throw DdsError(*why);
    for (auto& [property, value] : security_properties(*settings.security)) {
      pqos.properties().properties().emplace_back(property, value);
    }
    secure_ = true;
    if (settings.security->rtps_protected) {
      // Fast DDS 2.9.1 fills an RTPS message up to the transport's size, then encrypts it into a
      // buffer of the same size: the encryption's overhead (about 270 bytes, 20 more per remote
      // participant beyond 10) leaves no room for the statistics submessage, and
      // add_statistics_submessage's assertion aborts the process (RTPSMessageGroup::send, whose
      // own comment leaves the size of an encrypted message uncontrolled). A flow controller caps
      // what one message group may hold, so a message never comes near the size: every writer of
      // this participant publishes through it (asynchronously).
      auto pacing = std::make_shared<eprosima::fastdds::rtps::FlowControllerDescriptor>();
      pacing->name = kProtectedMessagesFlow;
      pacing->scheduler = eprosima::fastdds::rtps::FlowControllerSchedulerPolicy::FIFO;
      pacing->max_bytes_per_period = kProtectedMessageBytes;
      pacing->period_ms = 1;
      pqos.flow_controllers().push_back(pacing);
      paced_ = true;
    }
  }
  listener_ = std::make_unique<Listener>();
  participant_ =
      factory->create_participant(static_cast<fdds::DomainId_t>(settings.domain), pqos,
                                  listener_.get(), fdds::StatusMask::publication_matched());
  if (participant_ == nullptr) {
    throw DdsError("cannot create a DomainParticipant on domain " +
                   std::to_string(settings.domain) +
                   (settings.security ? " with DDS-Security (see Fast DDS's reason above)" : ""));
  }
  if (settings.security) {
    spdlog::info("DDS-Security on: {} (grant {}), governance {}", settings.security->subject,
                 settings.security->grant, settings.security->governance);
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr)
    throw DdsError("cannot create publisher/subscriber");
#define RADREG_TOPIC(index, type, name) \
  topics_[index] = make_topic<radreg::type##PubSubType>(participant_, name);
#include "radreg_topics.inc"
#undef RADREG_TOPIC
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  fdds::Log::Flush();
}

fdds::DataWriter* Participant::writer(fdds::Topic* topic, fdds::DataWriterQos qos,
                                      fdds::DataWriterListener* listener) {
  if (profiles_ && publisher_->get_datawriter_qos_from_profile(topic->get_name() + ".writer",
                                                               qos) == ReturnCode_t::RETCODE_OK) {
    spdlog::info("QoS of the {} writer from XML profile {}.writer", topic->get_name(),
                 topic->get_name());
  }
  if (paced_) {
    qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
    qos.publish_mode().flow_controller_name = kProtectedMessagesFlow;
  }
  fdds::DataWriter* w = publisher_->create_datawriter(topic, qos, listener);
  if (w == nullptr) {
    throw DdsError("cannot create a writer for " + topic->get_name() +
                   (secure() ? " (do the permissions allow publishing it? else: QoS inconsistent?)"
                             : " (QoS inconsistent?)"));
  }
  return w;
}

fdds::DataReader* Participant::reader(fdds::Topic* topic, fdds::DataReaderQos qos,
                                      fdds::DataReaderListener* listener) {
  if (profiles_ && subscriber_->get_datareader_qos_from_profile(topic->get_name() + ".reader",
                                                                qos) == ReturnCode_t::RETCODE_OK) {
    spdlog::info("QoS of the {} reader from XML profile {}.reader", topic->get_name(),
                 topic->get_name());
  }
  fdds::DataReader* r = subscriber_->create_datareader(topic, qos, listener);
  if (r == nullptr) {
    throw DdsError("cannot create a reader for " + topic->get_name() +
                   (secure() ? " (do the permissions allow subscribing to it? else: QoS "
                               "inconsistent?)"
                             : " (QoS inconsistent?)"));
  }
  return r;
}

template <class T>
Reader<T> Participant::open_reader(const fdds::DataReaderQos& qos, WakeListener* listener) {
  return Reader<T>(reader(topic_of<T>(), qos, listener));
}

template <class T>
Writer<T> Participant::open_writer(const fdds::DataWriterQos& qos) {
  return Writer<T>(writer(topic_of<T>(), qos));
}

// The topic of each IDL type (idl/topics.txt), and its reader and writer.
#define RADREG_TOPIC(index, type, name)                                                            \
  template <>                                                                                      \
  fdds::Topic* Participant::topic_of<radreg::type>() const {                                       \
    return topics_[index];                                                                         \
  }                                                                                                \
  template Reader<radreg::type> Participant::open_reader<radreg::type>(const fdds::DataReaderQos&, \
                                                                       WakeListener*);             \
  template Writer<radreg::type> Participant::open_writer<radreg::type>(const fdds::DataWriterQos&);
#include "radreg_topics.inc"
#undef RADREG_TOPIC

fdds::Topic* Participant::sites_topic() const { return topic_of<radreg::SiteDescriptor>(); }
fdds::Topic* Participant::plots_topic() const { return topic_of<radreg::Plot>(); }
fdds::Topic* Participant::plot_batches_topic() const { return topic_of<radreg::PlotBatch>(); }
fdds::Topic* Participant::bias_topic() const { return topic_of<radreg::BiasEstimate>(); }
fdds::Topic* Participant::target_bias_topic() const { return topic_of<radreg::TargetBias>(); }
fdds::Topic* Participant::status_topic() const { return topic_of<radreg::RegistrarStatus>(); }
fdds::Topic* Participant::information_topic() const { return topic_of<radreg::EpochInformation>(); }
fdds::Topic* Participant::fused_state_topic() const { return topic_of<radreg::FusedState>(); }

bool Participant::wait_for_reliable_subscriber(std::span<const fdds::DataWriter* const> writers,
                                               double timeout_s,
                                               const std::atomic<bool>* stop) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (listener_->readers.one_participant_reliably_matched(writers)) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    if (stop != nullptr && stop->load()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool wait_for_reader(fdds::DataWriter* writer, double timeout_s, const std::atomic<bool>* stop) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    fdds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    if (status.current_count > 0) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    if (stop != nullptr && stop->load()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace radreg::dds
