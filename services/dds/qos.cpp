#include "dds/qos.hpp"

#include <algorithm>

namespace radreg::dds {
namespace {

fdds::DataWriterQos writer(fdds::ReliabilityQosPolicyKind reliability,
                           fdds::DurabilityQosPolicyKind durability, int depth) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  q.reliability().kind = reliability;
  q.durability().kind = durability;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  return q;
}

fdds::DataReaderQos reader(fdds::ReliabilityQosPolicyKind reliability,
                           fdds::DurabilityQosPolicyKind durability, int depth) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind = reliability;
  q.durability().kind = durability;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  return q;
}

// Keyed topics: the default max_instances (10) would refuse the 11th site or target.
template <typename Qos>
Qos many_instances(Qos q, int instances) {
  q.resource_limits().max_instances = instances;
  q.resource_limits().max_samples_per_instance = q.history().depth;
  q.resource_limits().max_samples = instances * q.history().depth;
  return q;
}

}  // namespace

fdds::DataWriterQos plots_writer_qos(int history_depth) {
  auto q =
      writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, history_depth);
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples = history_depth;
  q.resource_limits().max_samples_per_instance = history_depth;
  q.resource_limits().allocated_samples = std::min(history_depth, 4096);
  // Heartbeats every 10 ms: a reader's gaps are repaired, and a writer waiting for
  // acknowledgements is answered, within milliseconds (50 ms measured 20-30 % less throughput
  // in radreg-bench e2e).
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 10'000'000);
  return q;
}

fdds::DataReaderQos plots_reader_qos(int max_samples) {
  auto q = reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1);
  q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples = max_samples;
  q.resource_limits().max_samples_per_instance = max_samples;
  q.resource_limits().allocated_samples = std::min(max_samples, 4096);
  return q;
}

fdds::DataReaderQos plots_display_reader_qos(int depth) {
  auto q = reader(fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, depth);
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples = depth;
  q.resource_limits().max_samples_per_instance = depth;
  return q;
}

fdds::DataWriterQos plot_batches_writer_qos(int history_batches) {
  return plots_writer_qos(history_batches);
}

fdds::DataReaderQos plot_batches_reader_qos(int max_batches) {
  return plots_reader_qos(max_batches);
}

fdds::DataWriterQos sites_writer_qos() {
  return many_instances(
      writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1), 256);
}

fdds::DataReaderQos sites_reader_qos() {
  return many_instances(
      reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1), 256);
}

fdds::DataWriterQos bias_writer_qos() {
  return writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1);
}

fdds::DataReaderQos bias_reader_qos(int depth) {
  return reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, depth);
}

fdds::DataWriterQos target_bias_writer_qos() {
  return many_instances(writer(fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 1),
                        100000);
}

fdds::DataReaderQos target_bias_reader_qos() {
  return many_instances(reader(fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 1),
                        100000);
}

fdds::DataWriterQos status_writer_qos() {
  return many_instances(
      writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1), 64);
}

fdds::DataReaderQos status_reader_qos() {
  return many_instances(
      reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1), 64);
}

fdds::DataWriterQos information_writer_qos(int depth) {
  // One instance per writer: its shard.
  return many_instances(
      writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, depth), 1);
}

fdds::DataReaderQos information_reader_qos(int depth) {
  return many_instances(
      reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, depth), 256);
}

fdds::DataWriterQos fused_state_writer_qos(int depth) {
  return many_instances(
      writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, depth), 1);
}

fdds::DataReaderQos fused_state_reader_qos(int depth) {
  return many_instances(
      reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, depth), 1);
}

}  // namespace radreg::dds
