#pragma once
// radreg-registrar --fuse N: the fusion node of N registrar shards (docs/design.md §1, registrars
// in shards). It reads the shards' parts on radreg/information, fuses each epoch once every shard's
// part of it is in (core::FusionNode), publishes the FusedState the shards linearise at on
// radreg/fused_state and the estimate on radreg/bias, as one whole registrar does. Fusion nodes
// fail over by rank as whole registrars do (docs/operations.md): every one fuses, the alive one
// of lowest rank publishes; a standby that takes over writes the fused states it holds, so the
// shards awaiting one go on. A node that starts stands by for failover_timeout_s first, hearing
// who else is alive. Its state is checkpointed like a registrar's. One engine thread; DDS
// threads only wake it.

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "bias_publisher.hpp"
#include "change_log.hpp"
#include "dds/participant.hpp"
#include "dds/wake_listener.hpp"
#include "engine_schedule.hpp"
#include "failover.hpp"
#include "radreg.h"
#include "radreg/app/program.hpp"
#include "radreg/core/fusion_node.hpp"
#include "registrar_service_config.hpp"

namespace radreg::registrar {

class FusionService : public app::Program {
 public:
  // Throws dds::DdsError, or std::invalid_argument for a bad shard count.
  explicit FusionService(const RegistrarServiceConfig& config);
  ~FusionService() override;
  int run() override;
  void stop() override;

 private:
  void take_parts();
  void report_waiting(std::int64_t now);
  void on_estimate(const core::EpochEstimate& e);
  void on_state(const core::FusedState& s);
  void write_state(const core::FusedState& s);
  // A fusion node as at the start, its sinks this service's.
  core::FusionNode make_node();
  void publish_status();
  std::string health() const;
  void take_peer_status(std::int64_t now);
  void decide_publishing(std::int64_t now);
  bool publishing() const { return failover_.publishing(); }
  void restore_checkpoint();
  void write_checkpoint();

  RegistrarServiceConfig config_;
  std::unique_ptr<dds::Participant> participant_;
  moodycamel::BlockingConcurrentQueue<int> wake_;
  std::unique_ptr<dds::WakeListener> listener_;
  dds::Reader<radreg::EpochInformation> information_reader_;
  dds::Writer<radreg::FusedState> state_writer_;
  dds::Writer<radreg::RegistrarStatus> status_writer_;
  dds::Reader<radreg::RegistrarStatus> status_reader_;  // the other fusion nodes'
  core::FusionNode node_;
  BiasPublisher bias_;
  ChangeLog changes_;
  Failover failover_;
  CheckpointSchedule checkpoints_;
  // The latest fused states (state_history of them): written when this node takes over.
  std::deque<core::FusedState> recent_states_;
  std::uint64_t invalid_parts_ = 0;
  std::string problem_;  // the last part refused, for health
  // The oldest epoch held for a missing shard: since when (wall clock), and whether reported.
  std::optional<std::int64_t> waiting_epoch_;
  std::int64_t waiting_since_ns_ = 0;
  bool waiting_reported_ = false;
  std::string waiting_text_;
  std::uint64_t reported_lost_ = 0;
  std::optional<std::int64_t> pass_ns_;  // the current pass began (latency of a publication)
};

}  // namespace radreg::registrar
