#pragma once
// The DDS side of the registrar: listeners that only enqueue, and one engine thread that owns
// the Registrar, the startup hold and every publication. No engine work runs on a DDS thread.

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bias_publisher.hpp"
#include "change_log.hpp"
#include "dds/participant.hpp"
#include "dds/wake_listener.hpp"
#include "engine_schedule.hpp"
#include "failover.hpp"
#include "radreg.h"
#include "radreg/app/program.hpp"
#include "radreg/core/fusion.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/core/startup_hold.hpp"
#include "registrar_service_config.hpp"
#include "shard_link.hpp"

namespace radreg::registrar {

class RegistrarService : public app::Program {
 public:
  // Creates the participant, readers and writers; throws dds::DdsError.
  explicit RegistrarService(const RegistrarServiceConfig& config);
  ~RegistrarService() override;
  // A shard (config.engine.shard_count > 0) publishes its parts on radreg/information and
  // reads radreg/fused_state instead of publishing radreg/bias (docs/design.md §1, registrars in
  // shards). Runs until stop(); returns kOk. Throws dds::DdsError on middleware failures.
  int run() override;
  void stop() override;

 private:
  void on_estimate(const core::EpochEstimate& e);
  std::string health() const;
  void publish_status();
  void submit(const core::Plot& plot);
  void log_adsb_disagreements();  // once per epoch that brought new ones
  void log_rejection(const core::Plot& plot, core::RejectReason reason);

  RegistrarServiceConfig config_;
  std::unique_ptr<dds::Participant> participant_;
  // DDS threads only post a wake-up here; the engine thread takes the samples itself, so one
  // thread takes from each reader (order kept) and a missed callback costs at most one poll.
  moodycamel::BlockingConcurrentQueue<int> wake_;
  std::unique_ptr<dds::WakeListener> listener_;
  void take_sites(std::int64_t now, std::vector<core::Plot>& ready);
  // Takes up to 4096 plots from radreg/plots and as many from radreg/plot_batches; true when a
  // reader may hold more.
  bool take_plots(std::int64_t now, std::vector<core::Plot>& ready, IdleFlush& idle_flush);
  dds::Reader<radreg::Plot> plots_reader_;
  dds::Reader<radreg::PlotBatch> batches_reader_;
  std::vector<core::Plot> batch_plots_;  // one batch's, reused
  dds::Reader<radreg::SiteDescriptor> sites_reader_;
  dds::Writer<radreg::TargetBias> target_writer_;
  dds::Writer<radreg::RegistrarStatus> status_writer_;
  dds::Reader<radreg::RegistrarStatus> status_reader_;

  // A shard: its parts out, the fusion node's states in, kept by epoch (the last
  // state_history) so that a shard going over its epochs again after a restart finds them.
  bool shard() const { return config_.engine.shard_count > 0; }
  void on_part(const core::EpochInformation& part);
  void take_fused_states(std::int64_t now);
  dds::Writer<radreg::EpochInformation> information_writer_;
  dds::Reader<radreg::FusedState> fused_state_reader_;
  ShardLink shard_link_;

  // Failover (docs/design.md §1): the other registrars on the domain, from radreg/status. A
  // shard never publishes radreg/bias: the fusion node does.
  Failover failover_;
  bool publishing() const { return !shard() && failover_.publishing(); }
  void take_peer_status(std::int64_t now);
  void decide_publishing(std::int64_t now);

  // A unique_ptr so that a checkpoint refused half-way is discarded with the registrar it was
  // read into, and a fresh one takes its place.
  std::unique_ptr<core::Registrar> registrar_;
  std::unique_ptr<core::Registrar> make_registrar();
  // Restores registrar.checkpoint.file if there is one; a refused one is moved aside.
  void restore_checkpoint();
  void write_checkpoint();
  CheckpointSchedule checkpoints_;
  core::StartupHold startup_hold_;
  BiasPublisher bias_;  // writes nothing in a shard
  std::uint64_t invalid_sites_ = 0;
  std::int64_t site_timeout_ns_ = 0;                    // wall clock
  std::map<core::SiteId, std::int64_t> last_heard_ns_;  // wall clock, per registered site
  ChangeLog changes_;              // RegistrarStatus.recent_bias_changes and last_bias_change
  std::string last_site_restart_;  // RegistrarStatus.last_site_restart
  std::uint64_t adsb_disagreements_logged_ = 0;
  std::set<core::SiteId> silent_;
  void check_silence(std::int64_t now);
  // Descriptors that came while the hold was closed: registered when it opens, in the order of
  // expected_sites, so the bias vector's site order does not depend on discovery order.
  std::vector<core::SiteDescriptor> pending_sites_;
  void register_site(const core::SiteDescriptor& site, std::int64_t now);
  void register_pending_sites(std::int64_t now);
  // When the current engine pass (the plots taken together, or the idle flush) began, while
  // one runs: an epoch it closes is published from inside it (on_estimate), and the latency
  // is measured from here.
  std::optional<std::int64_t> engine_call_ns_;
  std::array<std::int64_t, core::kRejectReasonCount> last_logged_ns_{};
  std::array<std::uint64_t, core::kRejectReasonCount> unlogged_{};
};

}  // namespace radreg::registrar
