#include "dds/participant.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include "radregPubSubTypes.h"

namespace radreg::dds {
namespace {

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

}  // namespace

Participant::Participant(const DdsSettings& settings, const std::string& name) {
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
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(settings.domain), pqos);
  if (participant_ == nullptr) {
    throw DdsError("cannot create a DomainParticipant on domain " +
                   std::to_string(settings.domain));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr)
    throw DdsError("cannot create publisher/subscriber");
  sites_ = make_topic<radreg::SiteDescriptorPubSubType>(participant_, topic::kSites);
  plots_ = make_topic<radreg::PlotPubSubType>(participant_, topic::kPlots);
  bias_ = make_topic<radreg::BiasEstimatePubSubType>(participant_, topic::kBias);
  target_bias_ = make_topic<radreg::TargetBiasPubSubType>(participant_, topic::kTargetBias);
  status_ = make_topic<radreg::RegistrarStatusPubSubType>(participant_, topic::kStatus);
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::DataWriter* Participant::writer(fdds::Topic* topic, fdds::DataWriterQos qos,
                                      fdds::DataWriterListener* listener) {
  if (profiles_ && publisher_->get_datawriter_qos_from_profile(topic->get_name() + ".writer",
                                                               qos) == ReturnCode_t::RETCODE_OK) {
    spdlog::info("QoS of the {} writer from XML profile {}.writer", topic->get_name(),
                 topic->get_name());
  }
  fdds::DataWriter* w = publisher_->create_datawriter(topic, qos, listener);
  if (w == nullptr)
    throw DdsError("cannot create a writer for " + topic->get_name() + " (QoS inconsistent?)");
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
  if (r == nullptr)
    throw DdsError("cannot create a reader for " + topic->get_name() + " (QoS inconsistent?)");
  return r;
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
