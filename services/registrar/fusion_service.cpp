#include "fusion_service.hpp"
#include "radreg/app/wall_clock.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "checkpoint_file.hpp"
#include "dds/convert.hpp"
#include "dds/fusion_convert.hpp"
#include "radreg/app/version.hpp"

namespace radreg::registrar {

FusionService::FusionService(const RegistrarServiceConfig& config)
    : config_(config),
      node_(make_node()),
      bias_(config.publication, config.id, std::string(core::to_string(config.engine.estimator))),
      failover_(config.id, static_cast<std::uint32_t>(config.rank),
                std::llround(config.failover_timeout_s * 1e9)),
      checkpoints_(!config.checkpoint_file.empty(), std::llround(config.checkpoint_period_s * 1e9),
                   app::wall_clock_ns()) {
  restore_checkpoint();
  participant_ = std::make_unique<dds::Participant>(config_.dds, "radreg-registrar " + config_.id);
  state_writer_ = participant_->open_writer<radreg::FusedState>(
      dds::fused_state_writer_qos(config_.state_history));
  bias_.set_writer(participant_->open_writer<radreg::BiasEstimate>(dds::bias_writer_qos()));
  status_writer_ = participant_->open_writer<radreg::RegistrarStatus>(dds::status_writer_qos());
  listener_ = std::make_unique<dds::WakeListener>(wake_);
  information_reader_ = participant_->open_reader<radreg::EpochInformation>(
      dds::information_reader_qos(config_.state_history), listener_.get());
  status_reader_ = participant_->open_reader<radreg::RegistrarStatus>(dds::status_reader_qos());
}

core::FusionNode FusionService::make_node() {
  return core::FusionNode(
      config_.engine, config_.fuse_shards, [this](const core::EpochEstimate& e) { on_estimate(e); },
      [this](const core::FusedState& s) { on_state(s); });
}

FusionService::~FusionService() {
  information_reader_ = {};  // its listener detached before the queue it fills goes away
  status_reader_ = {};
  participant_.reset();
}

// What the checkpoint holds: the fusion node's state (core::FusionNode::save), the bias
// publications and the changes it reported.
void FusionService::restore_checkpoint() {
  const std::string& file = config_.checkpoint_file;
  if (file.empty()) return;
  std::string id;
  const auto restore = [&](core::CheckpointReader& r) {
    r.tag("radreg fusion node 1");
    id = r.text("the fusion node's id");
    const std::uint64_t publications = r.u64("the bias publications");
    ChangeLog changes;
    changes.load(r);
    node_.load(r);
    bias_.set_publications(publications);
    changes_ = std::move(changes);
  };
  // Nothing of a refused one is kept.
  const auto clean = [&] {
    node_ = make_node();
    bias_.set_publications(0);
    changes_.clear();
  };
  if (!restore_checkpoint_file(file, config_.checkpoint_period_s, restore, clean)) return;
  spdlog::info(
      "checkpoint {} (of fusion node {}) restored: {} epochs fused{}; the shards' parts after it "
      "come from their history",
      file, id, node_.counters().epochs_fused,
      node_.last_fused() ? fmt::format(", the last {}", *node_.last_fused()) : std::string());
}

void FusionService::write_checkpoint() {
  core::CheckpointWriter w;
  w.tag("radreg fusion node 1");
  w.text(config_.id);
  w.u64(bias_.publications());
  changes_.save(w);
  node_.save(w);
  try {
    write_checkpoint_file(config_.checkpoint_file, w.bytes());
  } catch (const CheckpointFileError& e) {
    spdlog::error("checkpoint not written: {}", e.what());
  }
}

void FusionService::take_peer_status(std::int64_t now) {
  status_reader_.take(
      [&](const radreg::RegistrarStatus& s) {
        // Only fusion nodes: a shard's status says nothing of who publishes the estimate.
        if (s.fuse_shards() > 0) failover_.heard(s.registrar_id(), s.rank(), now);
      },
      [&](const radreg::RegistrarStatus& key) { failover_.gone(key.registrar_id()); });
}

void FusionService::decide_publishing(std::int64_t now) {
  if (!failover_.decide(now)) return;
  if (publishing()) {
    spdlog::warn(
        "fusion node {} (rank {}) publishes radreg/bias and radreg/fused_state: no fusion node of "
        "a better rank heard from for {} s",
        config_.id, config_.rank, config_.failover_timeout_s);
    // The shards may await a state the last publisher fused and never wrote.
    for (const core::FusedState& s : recent_states_) write_state(s);
    if (node_.latest()) bias_.publish(*node_.latest(), std::nullopt);
  } else {
    const std::string preferred = failover_.preferred(now).value_or("?");
    spdlog::warn("fusion node {} (rank {}) stands by: fusion node {} (rank {}) publishes",
                 config_.id, config_.rank, preferred, failover_.rank_of(preferred));
  }
  publish_status();
}

void FusionService::stop() {
  Program::stop();
  wake_.enqueue(1);
}

int FusionService::run() {
  spdlog::info(
      "registrar {} on domain {}: the fusion node of {} shards (parts from radreg/information), "
      "estimator {}, epoch {} s",
      config_.id, config_.dds.domain, config_.fuse_shards,
      core::to_string(config_.engine.estimator),
      static_cast<double>(config_.engine.epoch_ns) * 1e-9);
  // Stands by until it has heard who else is alive: never a second publisher beside a better
  // one that runs already.
  failover_.hold(app::wall_clock_ns() + std::llround(config_.failover_timeout_s * 1e9));
  std::vector<int> wakes(256);
  std::int64_t last_status_ns = 0;
  const auto status_period = std::llround(config_.status_period_s * 1e9);
  publish_status();
  while (!stop_requested()) {
    wake_.wait_dequeue_bulk_timed(wakes.begin(), wakes.size(), std::chrono::milliseconds(20));
    while (wake_.try_dequeue_bulk(wakes.begin(), wakes.size()) > 0) {
    }
    pass_ns_ = app::wall_clock_ns();
    take_parts();
    pass_ns_.reset();
    const std::int64_t now = app::wall_clock_ns();
    take_peer_status(now);
    decide_publishing(now);
    report_waiting(now);
    if (publishing() && node_.latest()) bias_.refresh(*node_.latest(), now, pass_ns_);
    if (checkpoints_.due(now)) {
      write_checkpoint();
      checkpoints_.written(now);
    }
    if (now - last_status_ns >= status_period) {
      publish_status();
      last_status_ns = now;
    }
  }
  publish_status();
  if (checkpoints_.on()) write_checkpoint();
  const auto& c = node_.counters();
  spdlog::info("registrar {}: stopping; {} parts, {} epochs fused, {} bias publications",
               config_.id, c.parts, c.epochs_fused, bias_.publications());
  return app::kOk;
}

void FusionService::take_parts() {
  information_reader_.take([&](const radreg::EpochInformation& wire) {
    try {
      node_.add(dds::to_core(wire));
      problem_.clear();
    } catch (const std::invalid_argument& e) {
      ++invalid_parts_;
      spdlog::error("EpochInformation of epoch {} from {} (shard {}/{}) refused: {}",
                    wire.epoch_index(), wire.registrar_id(), wire.shard_index(), wire.shard_count(),
                    e.what());
    } catch (const core::FusionProblem& e) {
      ++invalid_parts_;
      if (problem_ != e.what())
        spdlog::error("EpochInformation from {} refused: {}", wire.registrar_id(), e.what());
      problem_ = e.what();
    }
  });
  if (node_.counters().lost_epochs != reported_lost_) {
    spdlog::warn(
        "epoch {} not fused: a shard's part of it was lost (it left the shard's history before "
        "this fusion node read it); the next epoch holds everything, {} epochs so far",
        node_.last_lost().value_or(0), node_.counters().lost_epochs);
    reported_lost_ = node_.counters().lost_epochs;
  }
}

void FusionService::report_waiting(std::int64_t now) {
  const auto waiting = node_.waiting();
  if (!waiting || waiting->shards.empty()) {
    if (waiting_reported_) {
      spdlog::info("epoch {} fused after {:.1f} s: every shard's part came", *waiting_epoch_,
                   static_cast<double>(now - waiting_since_ns_) * 1e-9);
    }
    waiting_epoch_.reset();
    waiting_reported_ = false;
    waiting_text_.clear();
    return;
  }
  if (waiting_epoch_ != waiting->epoch) {
    waiting_epoch_ = waiting->epoch;
    waiting_since_ns_ = now;
    waiting_reported_ = false;
  }
  const double waited_s = static_cast<double>(now - waiting_since_ns_) * 1e-9;
  if (waited_s < config_.missing_report_s) return;
  waiting_text_ = fmt::format("epoch {} waits {:.0f} s for shard {} of {}", waiting->epoch,
                              waited_s, fmt::join(waiting->shards, ", "), config_.fuse_shards);
  if (!waiting_reported_) {
    spdlog::warn(
        "epoch {}: no part from shard {} of {} for {} s; its publication and every later one "
        "wait (is radreg-registrar --shard {}/{} running?)",
        waiting->epoch, fmt::join(waiting->shards, ", "), config_.fuse_shards,
        config_.missing_report_s, waiting->shards.front(), config_.fuse_shards);
    waiting_reported_ = true;
    publish_status();
  }
}

void FusionService::on_state(const core::FusedState& s) {
  if (recent_states_.empty() || recent_states_.back().epoch_index < s.epoch_index) {
    recent_states_.push_back(s);
    while (recent_states_.size() > static_cast<std::size_t>(std::max(1, config_.state_history)))
      recent_states_.pop_front();
  }
  if (publishing()) write_state(s);  // a standby fuses everything and writes nothing
}

void FusionService::write_state(const core::FusedState& s) {
  radreg::FusedState wire = dds::to_wire(s, config_.id);
  if (!state_writer_.write(wire))
    spdlog::error("cannot write the FusedState of epoch {}", s.epoch_index);
}

void FusionService::on_estimate(const core::EpochEstimate& e) {
  const bool changed = changes_.add(e);
  if (publishing()) bias_.offer(e, pass_ns_);
  if (changed) publish_status();
}

std::string FusionService::health() const {
  std::vector<std::string> reasons;
  if (!problem_.empty()) reasons.push_back(problem_);
  if (!waiting_text_.empty()) reasons.push_back(waiting_text_);
  if (!reasons.empty()) return fmt::format("degraded: {}", fmt::join(reasons, "; "));
  return node_.latest() ? "ok" : "waiting";
}

void FusionService::publish_status() {
  const auto& c = node_.counters();
  radreg::RegistrarStatus s;
  s.registrar_id(config_.id);
  s.version(radreg::kVersion);
  s.estimator(std::string(core::to_string(config_.engine.estimator)));
  s.published_ns(app::wall_clock_ns());
  // What a fusion node receives are parts, not plots: the shards' own statuses count those.
  s.received(c.parts + c.duplicates + invalid_parts_);
  s.accepted(c.parts);
  std::vector<radreg::RejectCount> rejected;
  for (std::size_t r = 0; r < core::kRejectReasonCount; ++r) {
    radreg::RejectCount rc;
    rc.reason(std::string(core::to_string(static_cast<core::RejectReason>(r))));
    rc.count(0);
    rejected.push_back(rc);
  }
  s.rejected(rejected);
  if (const auto& e = node_.latest()) {
    s.pairs(e->co_observations_used);
    s.active_targets(static_cast<std::uint32_t>(e->targets_used));
    s.sites(static_cast<std::uint32_t>(e->sites.size()));
  }
  s.epochs_closed(c.epochs_fused);
  s.bias_changes(node_.bias_changes());
  changes_.fill(s);
  s.queue_depth(information_reader_.unread());
  s.bias_publications(bias_.publications());
  s.health(health());
  s.rank(static_cast<std::uint32_t>(config_.rank));
  s.publishing(publishing());
  s.fuse_shards(static_cast<std::uint32_t>(config_.fuse_shards));
  bias_.report_latency(s);
  status_writer_.write(s);
}

}  // namespace radreg::registrar
