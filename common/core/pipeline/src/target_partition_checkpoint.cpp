// A target's whole state in a checkpoint: its pending plots, filter, alignment chain,
// provisional co-observations and consistency window. The aligned units it holds through
// shared pointers (a unit is whitened on the one before it, and a provisional one is formed
// again on what replaced its predecessor: identity matters) go into a table per target.

#include <algorithm>
#include <string>
#include <unordered_map>

#include "checkpoint_fields.hpp"
#include "target_partition.hpp"

namespace radreg::core {
namespace {

using UnitTable = std::vector<std::shared_ptr<const WhitenedUnit>>;

void save_slots(const std::vector<int>& slots, CheckpointWriter& w) {
  w.u64(slots.size());
  for (int s : slots) w.i64(s);
}

void save_pending(const PendingPlot& p, CheckpointWriter& w) {
  w.i64(p.stamp_ns);
  w.i64(p.slot);
  w.u64(p.sequence);
  w.matrix(p.polar);
  w.f64(p.horizontal_sd_m);
}

class TargetWriter {
 public:
  explicit TargetWriter(CheckpointWriter& w) : w_(w) {}

  void collect(const std::shared_ptr<const WhitenedUnit>& u) {
    if (u && std::find(table_.begin(), table_.end(), u) == table_.end()) table_.push_back(u);
  }
  void table() {
    w_.u64(table_.size());
    for (const auto& u : table_) {
      save_slots(u->slots, w_);
      w_.matrix(u->knot_design);
      w_.matrix(u->knot_pseudo);
      w_.matrix(u->knot_gram);
      w_.matrix(u->knot_noise);
      w_.matrix(u->knot_nuisance);
      w_.f64(u->nuisance_prior_information);
    }
  }
  void ref(const std::shared_ptr<const WhitenedUnit>& u) {
    if (!u) {
      w_.i64(-1);
      return;
    }
    w_.i64(std::find(table_.begin(), table_.end(), u) - table_.begin());
  }
  void recipe(const UnitRecipe& r) {
    w_.u64(r.plots.size());
    for (const SiteMeasurement& m : r.plots) {
      w_.i64(m.site->slot);
      w_.matrix(m.polar);
      w_.matrix(m.lin_bias);
      w_.f64(m.horizontal_sd_m);
      w_.matrix(m.velocity_ecef);
      w_.f64(m.lead_s);
    }
    w_.u64(r.rows.size());
    for (const UnitRow& row : r.rows) {
      w_.i64(row.own);
      w_.i64(row.ref_count);
      for (int i : row.ref) w_.i64(i);
      for (double c : row.coefficient) w_.f64(c);
      w_.f64(row.lever_s2);
    }
    w_.i64(r.closing_knot);
    w_.i64(r.shared_knot);
    ref(r.previous);
  }

 private:
  CheckpointWriter& w_;
  UnitTable table_;
};

class TargetReader {
 public:
  TargetReader(CheckpointReader& r, const std::vector<std::unique_ptr<SiteModel>>& sites)
      : r_(r), sites_(sites) {}

  int slot(const char* what) { return r_.index(what, sites_.size(), false); }
  std::vector<int> slots(const char* what) {
    std::vector<int> out(r_.count(what));
    for (int& s : out) s = slot(what);
    return out;
  }
  PendingPlot pending() {
    PendingPlot p;
    p.stamp_ns = r_.i64("a pending plot's stamp");
    p.slot = slot("a pending plot's site");
    p.sequence = r_.u64("a pending plot's sequence");
    r_.matrix("a pending plot's measurement", p.polar);
    p.horizontal_sd_m = r_.f64("a pending plot's horizontal sd");
    return p;
  }
  void table() {
    table_.resize(r_.count("the aligned units"));
    for (auto& entry : table_) {
      auto u = std::make_shared<WhitenedUnit>();
      u->slots = slots("an aligned unit's sites");
      r_.matrix("an aligned unit's design", u->knot_design);
      if (u->knot_design.rows() != 3 ||
          u->knot_design.cols() != kBiasPerSite * static_cast<Eigen::Index>(u->slots.size()))
        r_.fail("an aligned unit's design of the wrong shape");
      r_.matrix("an aligned unit's pseudo-measurement", u->knot_pseudo);
      r_.matrix("an aligned unit's Gram matrix", u->knot_gram);
      r_.matrix("an aligned unit's knot noise", u->knot_noise);
      r_.matrix("an aligned unit's altimeter-offset column", u->knot_nuisance);
      u->nuisance_prior_information = r_.f64("an aligned unit's altimeter-offset prior");
      if (!(u->nuisance_prior_information >= 0.0))
        r_.fail("an aligned unit's altimeter-offset prior is negative");
      entry = std::move(u);
    }
  }
  std::shared_ptr<const WhitenedUnit> ref(const char* what) {
    const int i = r_.index(what, table_.size(), true);
    return i < 0 ? nullptr : table_[static_cast<std::size_t>(i)];
  }
  UnitRecipe recipe() {
    UnitRecipe out;
    out.plots.resize(r_.count("an aligned unit's plots"));
    for (SiteMeasurement& m : out.plots) {
      m.site = sites_[static_cast<std::size_t>(slot("an aligned unit's plot site"))].get();
      r_.matrix("an aligned unit's plot", m.polar);
      r_.matrix("an aligned unit's linearisation", m.lin_bias);
      m.horizontal_sd_m = r_.f64("an aligned unit's plot's horizontal sd");
      r_.matrix("an aligned unit's plot's velocity", m.velocity_ecef);
      m.lead_s = r_.f64("an aligned unit's plot's lead");
    }
    const std::size_t plots = out.plots.size();
    const auto plot_index = [&](const char* what, bool allow_none) {
      return r_.index(what, plots, allow_none);
    };
    out.rows.resize(r_.count("an aligned unit's rows"));
    for (UnitRow& row : out.rows) {
      row.own = plot_index("an aligned row's plot", false);
      row.ref_count = static_cast<int>(r_.index("an aligned row's reference count", 3, false));
      for (int& i : row.ref) i = static_cast<int>(r_.i64("an aligned row's reference"));
      for (int i = 0; i < row.ref_count; ++i) {
        if (row.ref[static_cast<std::size_t>(i)] < 0 ||
            static_cast<std::size_t>(row.ref[static_cast<std::size_t>(i)]) >= plots)
          r_.fail("an aligned row's reference outside its unit");
      }
      for (double& c : row.coefficient) c = r_.f64("an aligned row's coefficient");
      row.lever_s2 = r_.f64("an aligned row's lever");
    }
    out.closing_knot = plot_index("an aligned unit's closing knot", true);
    out.shared_knot = plot_index("an aligned unit's shared knot", true);
    out.previous = ref("the unit an aligned unit is whitened on");
    return out;
  }

 private:
  CheckpointReader& r_;
  const std::vector<std::unique_ptr<SiteModel>>& sites_;
  UnitTable table_;
};

}  // namespace

std::vector<std::pair<TargetId, const TargetState*>> TargetPartition::targets_by_id() const {
  std::vector<std::pair<TargetId, const TargetState*>> out;
  out.reserve(targets_.size());
  for (const auto& [id, state] : targets_) out.emplace_back(id, &state);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

void TargetPartition::save_target(const TargetState& s, CheckpointWriter& w) {
  w.tag("target");
  w.u64(s.pending.size());
  for (const PendingPlot& p : s.pending) save_pending(p, w);
  w.i64(s.last_stamp_ns);
  s.filter.save(w);
  w.boolean(s.in_fusion);
  w.i64(s.co_observations_in_epoch);

  TargetWriter units(w);
  units.collect(s.chain.whitened);
  units.collect(s.chain.plain.previous);
  for (const auto& p : s.provisional) {
    units.collect(p.whitened);
    if (p.aligned) units.collect(p.aligned->previous);
  }
  units.table();

  const AlignmentChain& c = s.chain;
  w.i64(c.knot_slot);
  w.boolean(c.has_knot);
  save_pending(c.last_knot, w);
  w.matrix(c.last_knot_lin);
  w.u64(static_cast<std::uint64_t>(c.tail));
  units.recipe(c.plain);
  units.ref(c.whitened);
  w.i64(s.track.slot);
  w.i64(s.track.count);
  for (int i = 0; i < s.track.count; ++i) {
    w.i64(s.track.points[static_cast<std::size_t>(i)].stamp_ns);
    w.matrix(s.track.points[static_cast<std::size_t>(i)].reading);
  }

  w.u64(s.provisional.size());
  for (const ProvisionalCoObservation& p : s.provisional) {
    save_slots(p.applied.slots, w);
    w.matrix(p.applied.matrix);
    w.matrix(p.applied.vector);
    save_nuisance_term(p.applied.nuisance, w);
    w.u64(p.plots.size());
    for (const MeasuredPlot& m : p.plots) {
      w.i64(m.slot);
      w.matrix(m.polar);
      w.f64(m.horizontal_sd_m);
      w.matrix(m.velocity_ecef);
      w.f64(m.lead_s);
    }
    w.boolean(p.aligned != nullptr);
    if (p.aligned) units.recipe(*p.aligned);
    units.ref(p.whitened);
    save_slots(p.counted_slots, w);
  }

  w.u64(s.consistency.size());
  for (const TargetState::ConsistencyEntry& e : s.consistency) {
    w.f64(e.nis);
    w.i64(e.dof);
    w.f64(e.offset.q);
    w.f64(e.offset.u);
    w.f64(e.offset.w);
    w.f64(e.offset.prior_information);
  }
  w.u64(s.consistency_epoch);
}

const TargetState& TargetPartition::restore_target(TargetId id, CheckpointReader& r) {
  if (targets_.count(id) != 0) r.fail("target " + std::to_string(id) + " twice");
  r.tag("target");
  TargetState s(kind_, *prior_);
  TargetReader in(r, *sites_);
  s.pending.resize(r.count("a target's pending plots"));
  for (PendingPlot& p : s.pending) p = in.pending();
  s.last_stamp_ns = r.i64("a target's last stamp");
  s.filter.load(r, static_cast<int>(prior_->mean.size()));
  s.in_fusion = r.boolean("a target's fusion flag");
  s.co_observations_in_epoch = static_cast<int>(r.i64("a target's co-observations in epoch"));

  in.table();
  AlignmentChain& c = s.chain;
  c.knot_slot = r.index("a chain's knot site", sites_->size(), true);
  c.has_knot = r.boolean("a chain's knot flag");
  c.last_knot = in.pending();
  r.matrix("a chain's knot linearisation", c.last_knot_lin);
  const std::uint64_t tail = r.u64("a chain's tail");
  if (tail > static_cast<std::uint64_t>(AlignmentChain::Tail::whitened))
    r.fail("a chain's tail of unknown kind " + std::to_string(tail));
  c.tail = static_cast<AlignmentChain::Tail>(tail);
  c.plain = in.recipe();
  c.whitened = in.ref("a chain's last unit");
  if (c.tail == AlignmentChain::Tail::whitened && !c.whitened)
    r.fail("a chain that ends in a whitened unit without one");
  s.track.slot = r.index("a track's site", sites_->size(), true);
  s.track.count = static_cast<int>(r.index("a track's points", TrackHistory::kPoints + 1, false));
  for (int i = 0; i < s.track.count; ++i) {
    auto& point = s.track.points[static_cast<std::size_t>(i)];
    point.stamp_ns = r.i64("a track point's stamp");
    r.matrix("a track point's reading", point.reading);
  }

  s.provisional.resize(r.count("a target's provisional co-observations"));
  for (ProvisionalCoObservation& p : s.provisional) {
    p.applied.slots = in.slots("a provisional co-observation's sites");
    const auto dim = kBiasPerSite * static_cast<Eigen::Index>(p.applied.slots.size());
    r.matrix("a provisional co-observation's information", p.applied.matrix);
    r.matrix("a provisional co-observation's information vector", p.applied.vector);
    if (p.applied.matrix.rows() != dim || p.applied.matrix.cols() != dim ||
        p.applied.vector.size() != dim)
      r.fail("a provisional co-observation's information of the wrong shape");
    load_nuisance_term(r, "a provisional co-observation's altimeter-offset terms",
                       p.applied.nuisance, dim);
    p.plots.resize(r.count("a provisional co-observation's plots"));
    for (MeasuredPlot& m : p.plots) {
      m.slot = in.slot("a provisional co-observation's plot site");
      r.matrix("a provisional co-observation's plot", m.polar);
      m.horizontal_sd_m = r.f64("a provisional co-observation's plot's horizontal sd");
      r.matrix("a provisional co-observation's plot's velocity", m.velocity_ecef);
      m.lead_s = r.f64("a provisional co-observation's plot's lead");
    }
    if (r.boolean("a provisional co-observation's alignment"))
      p.aligned = std::make_shared<const UnitRecipe>(in.recipe());
    p.whitened = in.ref("a provisional co-observation's whitened unit");
    p.counted_slots = in.slots("a provisional co-observation's counted sites");
  }

  const std::size_t window = r.count("a target's consistency window", 48);
  for (std::size_t i = 0; i < window; ++i) {
    TargetState::ConsistencyEntry e;
    e.nis = r.f64("a consistency entry");
    e.dof = static_cast<int>(r.i64("a consistency entry's dimension"));
    e.offset.q = r.f64("a consistency entry's offset terms");
    e.offset.u = r.f64("a consistency entry's offset terms");
    e.offset.w = r.f64("a consistency entry's offset terms");
    e.offset.prior_information = r.f64("a consistency entry's offset prior");
    if (!(e.offset.prior_information >= 0.0)) r.fail("a consistency entry's negative offset prior");
    s.consistency.push_back(e);
  }
  s.consistency_epoch = r.u64("a target's consistency generation");

  auto [it, added] = targets_.emplace(id, std::move(s));
  TargetState& held = it->second;
  if (!held.pending.empty()) with_pending_.emplace_back(id, &held);
  if (!held.provisional.empty()) with_provisional_.emplace_back(id, &held);
  return held;
}

}  // namespace radreg::core
