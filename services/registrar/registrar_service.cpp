#include "registrar_service.hpp"
#include "radreg/app/wall_clock.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "checkpoint_file.hpp"
#include "dds/convert.hpp"
#include "dds/fusion_convert.hpp"
#include "radreg/app/version.hpp"
#include "radreg/core/registrar_config.hpp"

namespace radreg::registrar {

namespace {
// The live service decides that a site fell silent on the wall clock (plots arriving), not on
// event time: a site replaying at full speed may be far ahead of another in event time.
core::RegistrarConfig live_engine_config(core::RegistrarConfig c) {
  c.site_timeout_ns = 0;
  return c;
}
}  // namespace

RegistrarService::RegistrarService(const RegistrarServiceConfig& config)
    : config_(config),
      shard_link_(static_cast<std::size_t>(config.state_history),
                  std::llround(config.missing_report_s * 1e9)),
      failover_(config.id, static_cast<std::uint32_t>(config.rank),
                std::llround(config.failover_timeout_s * 1e9)),
      registrar_(make_registrar()),
      checkpoints_(!config.checkpoint_file.empty(), std::llround(config.checkpoint_period_s * 1e9),
                   app::wall_clock_ns()),
      startup_hold_(config.expected_sites, std::llround(config.startup_wait_s * 1e9),
                    std::llround(config.unknown_site_wait_s * 1e9), 1'000'000),
      bias_(config.publication, config.id, std::string(core::to_string(config.engine.estimator))),
      site_timeout_ns_(config.engine.site_timeout_ns) {
  restore_checkpoint();
  participant_ = std::make_unique<dds::Participant>(config_.dds, "radreg-registrar " + config_.id);
  listener_ = std::make_unique<dds::WakeListener>(wake_);
  if (shard()) {
    information_writer_ = participant_->open_writer<radreg::EpochInformation>(
        dds::information_writer_qos(config_.state_history));
    fused_state_reader_ = participant_->open_reader<radreg::FusedState>(
        dds::fused_state_reader_qos(config_.state_history), listener_.get());
  } else {
    bias_.set_writer(participant_->open_writer<radreg::BiasEstimate>(dds::bias_writer_qos()));
  }
  target_writer_ = participant_->open_writer<radreg::TargetBias>(dds::target_bias_writer_qos());
  status_writer_ = participant_->open_writer<radreg::RegistrarStatus>(dds::status_writer_qos());
  // No listener: polled every pass of the engine loop (it runs at least every 20 ms).
  status_reader_ = participant_->open_reader<radreg::RegistrarStatus>(dds::status_reader_qos());
  sites_reader_ =
      participant_->open_reader<radreg::SiteDescriptor>(dds::sites_reader_qos(), listener_.get());
  plots_reader_ = participant_->open_reader<radreg::Plot>(
      dds::plots_reader_qos(config_.plot_reader_depth), listener_.get());
  try {
    batches_reader_ = participant_->open_reader<radreg::PlotBatch>(
        dds::plot_batches_reader_qos(config_.batch_reader_depth), listener_.get());
  } catch (const dds::DdsError& e) {
    // Permissions issued before batches existed: single plots still come.
    if (!participant_->secure()) throw;
    spdlog::warn(
        "{}: plots in batches (radreg/plot_batches) will not be received; issue this "
        "registrar's permissions again (deploy/security/make-pki.sh) to take them",
        e.what());
  }
}

RegistrarService::~RegistrarService() {
  // The listeners stop before the queue they fill goes away: the readers detach them.
  plots_reader_ = {};
  batches_reader_ = {};
  sites_reader_ = {};
  fused_state_reader_ = {};
  status_reader_ = {};
  participant_.reset();
}

std::unique_ptr<core::Registrar> RegistrarService::make_registrar() {
  core::Registrar::PartSink parts;
  if (shard()) parts = [this](const core::EpochInformation& p) { on_part(p); };
  return std::make_unique<core::Registrar>(
      live_engine_config(config_.engine), [this](const core::EpochEstimate& e) { on_estimate(e); },
      std::move(parts));
}

void RegistrarService::restore_checkpoint() {
  const std::string& file = config_.checkpoint_file;
  if (file.empty()) return;
  std::string id;
  const auto restore = [&](core::CheckpointReader& r) {
    r.tag("radreg registrar service 2");
    id = r.text("the registrar id");
    bias_.set_publications(r.u64("the bias publications"));
    changes_.load(r);
    last_site_restart_ = r.text("the last site restart");
    invalid_sites_ = r.u64("the invalid site descriptors");
    registrar_->restore(r);
  };
  // Nothing of a refused one is kept: a fresh engine and fresh counters.
  const auto clean = [&] {
    registrar_ = make_registrar();
    bias_.set_publications(0);
    changes_.clear();
    last_site_restart_.clear();
    invalid_sites_ = 0;
  };
  if (!restore_checkpoint_file(file, config_.checkpoint_period_s, restore, clean)) return;
  const std::int64_t now = app::wall_clock_ns();
  std::vector<core::Plot> none;
  for (const core::SiteId& site : registrar_->site_ids()) {
    startup_hold_.site_registered(site, now, none);
    last_heard_ns_.try_emplace(site, now);
  }
  const auto& c = registrar_->counters();
  spdlog::info(
      "checkpoint {} (of registrar {}) restored: {} sites, {} targets, {} plots accepted, {} "
      "epochs closed{}; plots after it come from the sites' history",
      file, id, registrar_->site_ids().size(), registrar_->targets_held(), c.accepted,
      c.epochs_closed,
      registrar_->latest() ? fmt::format(", latest epoch {}", registrar_->latest()->epoch_index)
                           : std::string());
}

void RegistrarService::write_checkpoint() {
  const auto started = std::chrono::steady_clock::now();
  core::CheckpointWriter w;
  w.tag("radreg registrar service 2");
  w.text(config_.id);
  w.u64(bias_.publications());
  changes_.save(w);
  w.text(last_site_restart_);
  w.u64(invalid_sites_);
  registrar_->save(w);
  try {
    write_checkpoint_file(config_.checkpoint_file, w.bytes());
  } catch (const CheckpointFileError& e) {
    // Kept running: the estimate matters more than its checkpoint. Said at every attempt.
    spdlog::error("checkpoint not written: {}", e.what());
    return;
  }
  spdlog::debug("checkpoint {}: {} bytes, {} plots accepted, in {} ms", config_.checkpoint_file,
                w.bytes().size(), registrar_->counters().accepted,
                std::chrono::duration_cast<std::chrono::milliseconds>(
                    std::chrono::steady_clock::now() - started)
                    .count());
}

void RegistrarService::stop() {
  Program::stop();
  wake_.enqueue(1);
}

int RegistrarService::run() {
  spdlog::info(
      "registrar {} on domain {}{}: estimator {}, {} workers, epoch {} s, expecting sites [{}]",
      config_.id, config_.dds.domain,
      shard() ? fmt::format(", shard {} of {} (parts on radreg/information)",
                            config_.engine.shard_index, config_.engine.shard_count)
              : "",
      core::to_string(config_.engine.estimator), config_.engine.workers,
      static_cast<double>(config_.engine.epoch_ns) * 1e-9, fmt::join(config_.expected_sites, ", "));
  std::vector<int> wakes(256);
  std::vector<core::Plot> ready;
  IdleFlush idle_flush(std::llround(config_.idle_flush_s * 1e9), app::wall_clock_ns());
  std::int64_t last_status_ns = 0;
  const auto status_period = std::llround(config_.status_period_s * 1e9);
  checkpoints_.written(app::wall_clock_ns());
  // Restored while waiting: the fusion node may never have got that part (it drops a
  // duplicate).
  if (shard()) {
    if (const core::EpochInformation* part = registrar_->awaited_part()) on_part(*part);
  }
  publish_status();
  bool more = false;
  while (!stop_requested()) {
    // Sleep until a listener says there is data (or 20 ms), unless the last pass left some.
    if (!more)
      wake_.wait_dequeue_bulk_timed(wakes.begin(), wakes.size(), std::chrono::milliseconds(20));
    while (wake_.try_dequeue_bulk(wakes.begin(), wakes.size()) > 0) {
    }
    const std::int64_t now = app::wall_clock_ns();
    idle_flush.pass(now);
    ready.clear();
    take_sites(now, ready);
    more = take_plots(now, ready, idle_flush);
    startup_hold_.poll(now, ready);
    register_pending_sites(now);
    // One clock reading for the pass, not one per plot: an epoch closed by any of these plots
    // counts its latency from here.
    if (!ready.empty()) engine_call_ns_ = app::wall_clock_ns();
    for (const core::Plot& p : ready) submit(p);
    engine_call_ns_.reset();
    if (shard()) take_fused_states(now);
    if (!ready.empty()) idle_flush.plots_submitted(now);
    take_peer_status(now);
    decide_publishing(now);
    check_silence(now);
    if (idle_flush.due(now, startup_hold_.held() > 0, registrar_->has_open_epochs())) {
      spdlog::info("no plot for {} s: closing the open epochs", config_.idle_flush_s);
      engine_call_ns_ = app::wall_clock_ns();
      registrar_->flush();
      engine_call_ns_.reset();
    }
    if (publishing() && registrar_->latest())
      bias_.refresh(*registrar_->latest(), now, engine_call_ns_);
    if (now - last_status_ns >= status_period) {
      publish_status();
      last_status_ns = now;
    }
    if (checkpoints_.due(now)) {
      write_checkpoint();
      checkpoints_.written(now);
    }
  }
  publish_status();
  if (checkpoints_.on()) write_checkpoint();
  spdlog::info(
      "registrar {}: stopping; {} plots received, {} accepted, {} rejected, {} co-observations",
      config_.id, registrar_->counters().received, registrar_->counters().accepted,
      registrar_->counters().rejected_total(), registrar_->counters().co_observations);
  return app::kOk;
}

void RegistrarService::take_sites(std::int64_t now, std::vector<core::Plot>& ready) {
  sites_reader_.take([&](const radreg::SiteDescriptor& wire) {
    const core::SiteDescriptor site = dds::to_core(wire);
    try {
      core::validate(site);
    } catch (const std::invalid_argument& err) {
      ++invalid_sites_;
      spdlog::warn("SiteDescriptor rejected: {}", err.what());
      return;
    }
    if (startup_hold_.open()) {
      register_site(site, now);
    } else {
      spdlog::info("site {} announced; held until every expected site has", site.site_id);
      pending_sites_.push_back(site);
    }
    startup_hold_.site_registered(site.site_id, now, ready);
    register_pending_sites(now);
  });
}

bool RegistrarService::take_plots(std::int64_t now, std::vector<core::Plot>& ready,
                                  IdleFlush& idle_flush) {
  // Per pass, up to this many plots from each topic: the loop's other work (sites, status,
  // publication) is not starved by a backlog.
  constexpr std::size_t kPlotsPerPass = 4096;
  const auto offer = [&](const core::Plot& plot) {
    idle_flush.plot_taken(now);
    if (auto it = last_heard_ns_.find(plot.site_id); it != last_heard_ns_.end()) {
      it->second = now;
      silent_.erase(plot.site_id);
    }
    startup_hold_.offer(plot, now, ready);
  };
  const std::size_t single = plots_reader_.take(
      [&](const radreg::Plot& wire) { offer(dds::to_core(wire)); }, {}, kPlotsPerPass);
  std::size_t batched = 0;
  const auto unpack = [&](const radreg::PlotBatch& batch) {
    batch_plots_.clear();
    dds::append_plots(batch, batch_plots_);
    // An empty batch carries nothing to judge: it is not a plot, so no counter has it.
    batched += std::max<std::size_t>(batch_plots_.size(), 1);
    for (const core::Plot& plot : batch_plots_) offer(plot);
  };
  while (batched < kPlotsPerPass && batches_reader_.take(unpack, {}, 1) == 1) {
  }
  return single == kPlotsPerPass || batched >= kPlotsPerPass;
}

void RegistrarService::register_pending_sites(std::int64_t now) {
  if (!startup_hold_.open() || pending_sites_.empty()) return;
  const auto rank = [this](const core::SiteDescriptor& d) {
    const auto& x = config_.expected_sites;
    return std::pair(static_cast<std::size_t>(std::find(x.begin(), x.end(), d.site_id) - x.begin()),
                     d.site_id);
  };
  std::stable_sort(pending_sites_.begin(), pending_sites_.end(),
                   [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  for (const auto& d : pending_sites_) register_site(d, now);
  pending_sites_.clear();
}

void RegistrarService::register_site(const core::SiteDescriptor& site, std::int64_t now) {
  const auto what = registrar_->register_site(site);
  if (what != core::SiteRegistration::unchanged) {
    spdlog::info("site {} {}: {:.5f} deg, {:.5f} deg, {:.1f} m", site.site_id,
                 what == core::SiteRegistration::added ? "registered" : "updated", site.lat_deg,
                 site.lon_deg, site.height_m);
  }
  last_heard_ns_.try_emplace(site.site_id, now);
}

void RegistrarService::take_peer_status(std::int64_t now) {
  status_reader_.take(
      [&](const radreg::RegistrarStatus& s) { failover_.heard(s.registrar_id(), s.rank(), now); },
      // The instance lost its writer (the registrar stopped, or its participant's lease ran out).
      [&](const radreg::RegistrarStatus& key) { failover_.gone(key.registrar_id()); });
}

void RegistrarService::decide_publishing(std::int64_t now) {
  if (shard() || !failover_.decide(now)) return;  // a shard: the fusion node publishes
  if (failover_.publishing()) {
    spdlog::warn(
        "registrar {} (rank {}) takes over publishing radreg/bias: no registrar of a better rank "
        "heard from for {} s",
        config_.id, config_.rank, config_.failover_timeout_s);
    // Displays get the current estimate at once, not at the next change or period.
    if (registrar_->latest()) bias_.publish(*registrar_->latest(), std::nullopt);
  } else {
    const std::string preferred = failover_.preferred(now).value_or("?");
    spdlog::warn("registrar {} (rank {}) stands by: registrar {} (rank {}) publishes radreg/bias",
                 config_.id, config_.rank, preferred, failover_.rank_of(preferred));
  }
  publish_status();
}

void RegistrarService::check_silence(std::int64_t now) {
  if (site_timeout_ns_ <= 0) return;
  for (const auto& [site, heard] : last_heard_ns_) {
    if (now - heard < site_timeout_ns_ || silent_.count(site) != 0) continue;
    silent_.insert(site);
    spdlog::warn("site {}: no plot for {} s; it no longer holds epochs open", site,
                 static_cast<double>(site_timeout_ns_) * 1e-9);
    registrar_->mark_site_silent(site);
  }
}

void RegistrarService::submit(const core::Plot& plot) {
  const std::uint64_t restarts = registrar_->counters().site_restarts;
  if (auto reason = registrar_->submit(plot)) log_rejection(plot, *reason);
  if (registrar_->counters().site_restarts != restarts) {
    const core::SiteRestart& r = *registrar_->last_site_restart();
    last_site_restart_ = fmt::format("site {}: incarnation {} after {}, from stamp_ns {}", r.site,
                                     r.incarnation, r.previous_incarnation, r.stamp_ns);
    spdlog::warn(
        "site {} restarted: incarnation {} after {}; its sequence numbers start again, plots of "
        "the incarnation before are stale from now on",
        r.site, r.incarnation, r.previous_incarnation);
    publish_status();
  }
}

void RegistrarService::log_adsb_disagreements() {
  const std::uint64_t n = registrar_->counters().adsb_disagreements;
  if (n == adsb_disagreements_logged_) return;
  const auto& d = registrar_->last_adsb_disagreement();
  spdlog::warn(
      "ADS-B disagrees with the radars: {} target(s) since the last report, the latest target "
      "{} against station {} at epoch {} (a bad NACp, spoofing or a wrong address?); excluded "
      "from the fusion",
      n - adsb_disagreements_logged_, d ? d->target : 0, d ? d->station : "",
      d ? d->epoch_index : 0);
  adsb_disagreements_logged_ = n;
}

void RegistrarService::log_rejection(const core::Plot& plot, core::RejectReason reason) {
  // At most once per reason per second, with the count of those not logged.
  const auto r = static_cast<std::size_t>(reason);
  const std::int64_t now = app::wall_clock_ns();
  if (now - last_logged_ns_[r] < 1'000'000'000) {
    ++unlogged_[r];
    return;
  }
  spdlog::warn(
      "plot rejected ({}): site {} target {} sequence {} stamp {} range {} az {} el {}{}",
      core::to_string(reason), plot.site_id, plot.target_id, plot.sequence, plot.stamp_ns,
      plot.range_m, plot.azimuth_rad, plot.elevation_rad,
      unlogged_[r] > 0 ? fmt::format(" (+{} more since the last message)", unlogged_[r]) : "");
  last_logged_ns_[r] = now;
  unlogged_[r] = 0;
}

void RegistrarService::on_estimate(const core::EpochEstimate& e) {
  for (const core::TargetId t : e.excluded_targets) {
    spdlog::warn(
        "target {} excluded from the fusion at epoch {}: its innovations are not those of "
        "one target (a wrong or shared identity?)",
        t, e.epoch_index);
  }
  log_adsb_disagreements();
  if (changes_.add(e)) publish_status();
  if (!publishing()) return;  // a standby computes everything and publishes nothing
  bias_.offer(e, engine_call_ns_);
  if (config_.publish_target_bias) {
    for (const auto& t : e.targets) {
      radreg::TargetBias wire = dds::to_wire(t, e.sites, e.stamp_ns, e.bias_models);
      target_writer_.write(wire);
    }
  }
}

void RegistrarService::on_part(const core::EpochInformation& part) {
  radreg::EpochInformation wire = dds::to_wire(part, config_.id);
  if (!information_writer_.write(wire))
    spdlog::error("cannot write the EpochInformation of epoch {}", part.epoch_index);
  shard_link_.part_sent(app::wall_clock_ns());
  for (const core::TargetId t : part.excluded_in_epoch) {
    spdlog::warn(
        "target {} excluded from the fusion at epoch {}: its innovations are not those of "
        "one target (a wrong or shared identity?)",
        t, part.epoch_index);
  }
  if (config_.publish_target_bias) {
    for (const auto& t : part.targets) {
      radreg::TargetBias tw = dds::to_wire(t, part.sites, part.stamp_ns, part.bias_models);
      target_writer_.write(tw);
    }
  }
}

void RegistrarService::take_fused_states(std::int64_t now) {
  fused_state_reader_.take([&](const radreg::FusedState& wire) {
    try {
      shard_link_.received(dds::to_core(wire));
    } catch (const std::invalid_argument& e) {
      spdlog::error("FusedState of epoch {} from {} refused: {}", wire.epoch_index(),
                    wire.registrar_id(), e.what());
    }
  });
  // Each state applied may close epochs and send the next part, whose state may be here
  // already (a restarted shard going over its epochs again).
  while (const auto awaited = registrar_->awaited_epoch()) {
    const core::FusedState* state = shard_link_.state_of(*awaited);
    if (state == nullptr) break;
    engine_call_ns_ = app::wall_clock_ns();
    try {
      registrar_->apply_fused_state(*state);
    } catch (const core::FusionProblem& e) {
      if (shard_link_.refused(e.what())) spdlog::error("{}", e.what());
      engine_call_ns_.reset();
      break;
    }
    engine_call_ns_.reset();
    if (const auto waited_s = shard_link_.applied(*awaited, now))
      spdlog::info("the fused state of epoch {} came after {:.1f} s", *awaited, *waited_s);
  }
  const auto awaited = registrar_->awaited_epoch();
  if (awaited && shard_link_.overdue(*awaited, now)) {
    spdlog::warn(
        "shard {} of {}: no fused state of epoch {} for {} s (is the fusion node, "
        "radreg-registrar --fuse {}, running?); its next epochs wait",
        config_.engine.shard_index, config_.engine.shard_count, *awaited, config_.missing_report_s,
        config_.engine.shard_count);
    publish_status();
    if (const core::EpochInformation* part = registrar_->awaited_part()) {
      radreg::EpochInformation again = dds::to_wire(*part, config_.id);
      information_writer_.write(again);
    }
  }
}

void RegistrarService::publish_status() {
  const auto& c = registrar_->counters();
  radreg::RegistrarStatus s;
  s.registrar_id(config_.id);
  s.version(radreg::kVersion);
  s.estimator(std::string(core::to_string(config_.engine.estimator)));
  s.published_ns(app::wall_clock_ns());
  s.received(c.received);
  s.accepted(c.accepted);
  std::vector<radreg::RejectCount> rejected;
  for (std::size_t r = 0; r < core::kRejectReasonCount; ++r) {
    radreg::RejectCount rc;
    rc.reason(std::string(core::to_string(static_cast<core::RejectReason>(r))));
    rc.count(c.rejected[r]);
    rejected.push_back(rc);
  }
  s.rejected(rejected);
  s.pairs(c.co_observations);  // the wire's name: co-observations of 2 or more sites
  s.unpaired_plots(c.unpaired_plots);
  s.gated(c.gated);
  s.excluded_targets(c.excluded_targets);
  s.adsb_disagreements(c.adsb_disagreements);
  if (const auto& d = registrar_->last_adsb_disagreement())
    s.last_adsb_disagreement(fmt::format("target {} against station {} at epoch {}", d->target,
                                         d->station, d->epoch_index));
  s.bias_changes(c.bias_changes);
  changes_.fill(s);
  s.site_restarts(c.site_restarts);
  s.evicted_targets(c.evicted_targets);
  s.rank(static_cast<std::uint32_t>(config_.rank));
  s.publishing(publishing());
  bias_.report_latency(s);
  s.last_site_restart(last_site_restart_);
  s.epochs_closed(c.epochs_closed);
  s.active_targets(static_cast<std::uint32_t>(registrar_->active_targets()));
  s.sites(static_cast<std::uint32_t>(registrar_->site_ids().size()));
  // An unread batch counts once: its plots are known only when it is read.
  s.queue_depth(plots_reader_.unread() + batches_reader_.unread() + startup_hold_.held());
  std::vector<std::uint64_t> depths;
  for (auto d : registrar_->queue_depths()) depths.push_back(d);
  s.worker_queue_depths(depths);
  s.bias_publications(shard() ? shard_link_.parts_sent() : bias_.publications());
  s.health(health());
  status_writer_.write(s);
}

// "waiting" (no estimate yet), "ok", or "degraded: " with every reason that holds.
std::string RegistrarService::health() const {
  std::vector<std::string> reasons;
  if (startup_hold_.overflowed() > 0) reasons.emplace_back("startup hold overflowed");
  if (invalid_sites_ > 0) reasons.emplace_back("invalid SiteDescriptor received");
  if (!shard_link_.problem().empty()) reasons.push_back(shard_link_.problem());
  if (shard()) {
    if (auto waiting =
            shard_link_.waiting_reason(registrar_->awaited_epoch(), app::wall_clock_ns()))
      reasons.push_back(*waiting);
  }
  if (!reasons.empty()) return fmt::format("degraded: {}", fmt::join(reasons, "; "));
  if (shard()) return registrar_->counters().epochs_closed > 0 ? "ok" : "waiting";
  return registrar_->latest() ? "ok" : "waiting";
}

}  // namespace radreg::registrar
