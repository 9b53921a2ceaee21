// Writing and restoring the Registrar's state (registrar.hpp: save, restore). The record opens
// with the engine config it was made with, field by field, so that a checkpoint of another
// config is refused by name rather than restored into a pipeline it does not fit.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "checkpoint_fields.hpp"
#include "fusion_records.hpp"
#include "radreg/core/engine_settings.hpp"
#include "registrar_impl.hpp"

namespace radreg::core {
namespace {

// 3: sites' kind and bias model, ADS-B plots' sd, position_out_of_range, observability's count,
// ADS-B disagreements. 4: 2d sites (atmosphere, sigma_baro, altitude resolution), targets'
// altimeter offsets, altitude_out_of_range. 5: debias_conversion. 6: five bias parameters per
// site (range gain and time), plots' velocity in aligned chains. 7: change evidence over all
// sites, the change detector's window of epochs, a bias change's onset and step. 8: a track's
// points as their plots' readings, not positions.
constexpr std::uint64_t kEngineFormat = 8;

std::string shown(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void save_descriptor(const SiteDescriptor& d, CheckpointWriter& w) {
  w.text(d.site_id);
  w.f64(d.lat_deg);
  w.f64(d.lon_deg);
  w.f64(d.height_m);
  w.f64(d.sigma_range_m);
  w.f64(d.sigma_azimuth_rad);
  w.f64(d.sigma_elevation_rad);
  w.f64(d.scan_period_s);
  w.u64(d.incarnation);
  w.u64(static_cast<std::uint64_t>(d.kind));
  w.u64(d.bias_model.estimated);
  w.f64(d.sigma_horizontal_m);
  w.f64(d.sigma_vertical_m);
  w.f64(d.atmosphere.qnh_hpa);
  w.f64(d.atmosphere.temperature_offset_c);
  w.f64(d.atmosphere.geoid_undulation_m);
  w.f64(d.sigma_baro_m);
  w.f64(d.altitude_resolution_m);
}

SiteDescriptor load_descriptor(CheckpointReader& r) {
  SiteDescriptor d;
  d.site_id = r.text("a site's id");
  d.lat_deg = r.f64("a site's latitude");
  d.lon_deg = r.f64("a site's longitude");
  d.height_m = r.f64("a site's height");
  d.sigma_range_m = r.f64("a site's range sd");
  d.sigma_azimuth_rad = r.f64("a site's azimuth sd");
  d.sigma_elevation_rad = r.f64("a site's elevation sd");
  d.scan_period_s = r.f64("a site's scan period");
  d.incarnation = r.u64("a site's incarnation");
  const std::uint64_t kind = r.u64("a site's kind");
  if (kind > static_cast<std::uint64_t>(SiteKind::adsb))
    r.fail("a site of unknown kind " + std::to_string(kind));
  d.kind = static_cast<SiteKind>(kind);
  const std::uint64_t model = r.u64("a site's bias model");
  if (model >= (1u << kBiasPerSite)) r.fail("a site's bias model of unknown parameters");
  d.bias_model.estimated = static_cast<std::uint8_t>(model);
  d.sigma_horizontal_m = r.f64("a site's horizontal sd");
  d.sigma_vertical_m = r.f64("a site's vertical sd");
  d.atmosphere.qnh_hpa = r.f64("a site's QNH");
  d.atmosphere.temperature_offset_c = r.f64("a site's temperature offset");
  d.atmosphere.geoid_undulation_m = r.f64("a site's geoid undulation");
  d.sigma_baro_m = r.f64("a site's altimeter sd");
  d.altitude_resolution_m = r.f64("a site's altitude resolution");
  return d;
}

void save_counters(const RegistrarCounters& c, CheckpointWriter& w) {
  w.u64(c.received);
  w.u64(c.accepted);
  w.u64(c.rejected.size());
  for (auto n : c.rejected) w.u64(n);
  for (std::uint64_t v :
       {c.co_observations, c.gated, c.excluded_targets, c.bias_changes, c.site_restarts,
        c.evicted_targets, c.unpaired_plots, c.epochs_closed, c.adsb_disagreements})
    w.u64(v);
}

RegistrarCounters load_counters(CheckpointReader& r) {
  RegistrarCounters c;
  c.received = r.u64("the received count");
  c.accepted = r.u64("the accepted count");
  if (r.count("the reject reasons") != c.rejected.size())
    r.fail("another set of reject reasons (a checkpoint of another version)");
  for (auto& n : c.rejected) n = r.u64("a reject count");
  for (std::uint64_t* v :
       {&c.co_observations, &c.gated, &c.excluded_targets, &c.bias_changes, &c.site_restarts,
        &c.evicted_targets, &c.unpaired_plots, &c.epochs_closed, &c.adsb_disagreements})
    *v = r.u64("a counter");
  return c;
}

}  // namespace

void Registrar::Impl::save(CheckpointWriter& w) {
  wait_idle();
  w.tag("radreg engine");
  w.u64(kEngineFormat);
  const auto fields = checkpointed_values(config_);
  w.u64(fields.size());
  for (const auto& [name, value] : fields) {
    w.text(name);
    w.f64(value);
  }

  w.tag("sites");
  w.u64(sites_.size());
  for (const auto& s : sites_) save_descriptor(s->descriptor, w);
  for (const SiteClock& c : clocks_) {
    w.u64(c.incarnation);
    w.boolean(c.has_incarnation);
    w.u64(c.past_incarnations.size());
    for (auto i : c.past_incarnations) w.u64(i);
    w.u64(c.last_sequence);
    w.boolean(c.has_sequence);
    w.i64(c.latest_stamp_ns);
    w.boolean(c.has_stamp);
    w.boolean(c.silent);
  }

  w.tag("pipeline");
  save_counters(counters_, w);
  w.boolean(latest_.has_value());
  if (latest_) save_epoch(*latest_, w);
  w.boolean(last_site_restart_.has_value());
  if (last_site_restart_) {
    w.text(last_site_restart_->site);
    w.u64(last_site_restart_->previous_incarnation);
    w.u64(last_site_restart_->incarnation);
    w.i64(last_site_restart_->stamp_ns);
  }
  w.boolean(last_adsb_disagreement_.has_value());
  if (last_adsb_disagreement_) {
    w.u64(last_adsb_disagreement_->target);
    w.text(last_adsb_disagreement_->station);
    w.i64(last_adsb_disagreement_->epoch_index);
  }
  save_information(retired_, w);
  w.u64(open_epochs_.size());
  for (const auto& [epoch, plots] : open_epochs_) {
    w.i64(epoch);
    w.u64(plots);
  }
  w.optional_i64(next_epoch_);
  w.optional_i64(newest_stamp_ns_);
  w.optional_i64(first_stamp_ns_);
  w.matrix(linearization_);
  w.matrix(linearization_covariance_);
  w.u64(site_co_observations_.size());
  for (auto n : site_co_observations_) w.u64(n);
  for (auto n : own_site_co_observations_) w.u64(n);
  w.u64(consistency_generation_);
  w.optional_i64(closable_through_);
  w.optional_i64(awaiting_);
  w.optional_i64(last_closed_);
  w.boolean(awaited_part_.has_value());
  if (awaited_part_) save_part(*awaited_part_, w);
  fusion_.save(w);

  w.tag("targets");
  std::vector<std::pair<TargetId, const TargetState*>> targets;
  for (const auto& partition : partitions_) {
    auto held = partition->targets_by_id();
    targets.insert(targets.end(), held.begin(), held.end());
  }
  std::sort(targets.begin(), targets.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  w.u64(targets.size());
  for (const auto& [id, state] : targets) {
    w.u64(id);
    TargetPartition::save_target(*state, w);
  }
  w.tag("end");
}

void Registrar::Impl::restore(CheckpointReader& r) {
  if (!sites_.empty() || counters_.received != 0)
    throw std::logic_error("Registrar::restore: only into a registrar that has seen nothing");
  wait_idle();
  r.tag("radreg engine");
  const std::uint64_t format = r.u64("the engine format");
  if (format != kEngineFormat)
    r.fail("engine format " + std::to_string(format) + ", this build reads " +
           std::to_string(kEngineFormat));
  const auto fields = checkpointed_values(config_);
  const std::size_t n_fields = r.count("the engine settings");
  if (n_fields != fields.size())
    r.fail(std::to_string(n_fields) + " engine settings where this build has " +
           std::to_string(fields.size()));
  for (const auto& [name, value] : fields) {
    const std::string written = r.text("an engine setting's name");
    const double was = r.f64("an engine setting");
    if (written != name) r.fail("engine setting '" + written + "' where '" + name + "' belongs");
    if (was != value && !(std::isnan(was) && std::isnan(value)))
      throw CheckpointError("made with another engine config: " + name + " was " + shown(was) +
                            ", the config now gives " + shown(value));
  }

  r.tag("sites");
  const std::size_t n_sites = r.count("the sites", 80);
  for (std::size_t i = 0; i < n_sites; ++i) {
    const SiteDescriptor d = load_descriptor(r);
    if (slot_by_id_.count(d.site_id) != 0) r.fail("site " + d.site_id + " twice");
    try {
      register_site(d);
    } catch (const std::invalid_argument& e) {
      r.fail(std::string("an invalid site: ") + e.what());
    }
  }
  for (SiteClock& c : clocks_) {
    c.incarnation = r.u64("a site's incarnation");
    c.has_incarnation = r.boolean("a site's incarnation flag");
    const std::size_t past = r.count("a site's past incarnations");
    if (past > kPastIncarnations) r.fail("more past incarnations than are kept");
    c.past_incarnations.clear();
    for (std::size_t i = 0; i < past; ++i) c.past_incarnations.push_back(r.u64("an incarnation"));
    c.last_sequence = r.u64("a site's last sequence");
    c.has_sequence = r.boolean("a site's sequence flag");
    c.latest_stamp_ns = r.i64("a site's latest stamp");
    c.has_stamp = r.boolean("a site's stamp flag");
    c.silent = r.boolean("a site's silence");
  }

  r.tag("pipeline");
  const int dim = static_cast<int>(kBiasPerSite * sites_.size());
  counters_ = load_counters(r);
  if (r.boolean("the latest estimate's presence")) {
    latest_ = load_epoch(r);
    if (latest_->sites != site_ids()) r.fail("the latest estimate of other sites");
  }
  if (r.boolean("the last site restart's presence")) {
    SiteRestart restart;
    restart.site = r.text("the restarted site");
    restart.previous_incarnation = r.u64("the previous incarnation");
    restart.incarnation = r.u64("the new incarnation");
    restart.stamp_ns = r.i64("the restart's stamp");
    last_site_restart_ = restart;
  }
  if (r.boolean("the last ADS-B disagreement's presence")) {
    AdsbDisagreement d;
    d.target = r.u64("the disagreeing target");
    d.station = r.text("the disagreeing station");
    d.epoch_index = r.i64("the disagreement's epoch");
    last_adsb_disagreement_ = d;
  }
  load_information(r, "the retired targets' information", retired_, dim);
  const std::size_t open = r.count("the open epochs", 16);
  for (std::size_t i = 0; i < open; ++i) {
    const std::int64_t epoch = r.i64("an open epoch");
    open_epochs_[epoch] = r.u64("an open epoch's plots");
  }
  next_epoch_ = r.optional_i64("the next epoch");
  newest_stamp_ns_ = r.optional_i64("the newest stamp");
  first_stamp_ns_ = r.optional_i64("the first stamp");
  read_matrix_of(r, "the linearisation point", linearization_, dim, 1);
  read_matrix_of(r, "the linearisation covariance", linearization_covariance_, dim, dim);
  if (r.count("the sites' co-observations") != sites_.size())
    r.fail("co-observation counts of another site count");
  for (auto& n : site_co_observations_) n = r.u64("a site's co-observations");
  for (auto& n : own_site_co_observations_) n = r.u64("a site's own co-observations");
  consistency_generation_ = r.u64("the consistency generation");
  closable_through_ = r.optional_i64("the epochs allowed to close");
  awaiting_ = r.optional_i64("the awaited fused state");
  last_closed_ = r.optional_i64("the last closed epoch");
  if (r.boolean("the awaited part's presence")) awaited_part_ = load_part(r, dim);
  if (awaited_part_.has_value() != awaiting_.has_value())
    r.fail("an awaited part without its epoch, or an epoch without its part");
  fusion_.load(r, static_cast<int>(sites_.size()));

  r.tag("targets");
  const std::size_t n_targets = r.count("the targets", 64);
  std::optional<TargetId> previous;
  for (std::size_t i = 0; i < n_targets; ++i) {
    const TargetId id = r.u64("a target id");
    if (previous && id <= *previous) r.fail("targets out of order");
    previous = id;
    const TargetState& state = partitions_[partition_of(id)]->restore_target(id, r);
    if (state.in_fusion) fusion_order_.emplace_back(id, &state.filter);
  }
  r.tag("end");
}

}  // namespace radreg::core
