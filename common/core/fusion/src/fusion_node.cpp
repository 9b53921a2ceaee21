#include "radreg/core/fusion_node.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "fusion_records.hpp"

namespace radreg::core {

FusionNode::FusionNode(const RegistrarConfig& config, int shards, EstimateSink estimates,
                       StateSink states)
    : config_(config),
      shards_(shards),
      estimates_(std::move(estimates)),
      states_(std::move(states)),
      fusion_(config),
      last_(static_cast<std::size_t>(shards > 0 ? shards : 0)) {
  validate(config_);
  if (shards < 1 || shards > 256)
    throw std::invalid_argument("the shard count " + std::to_string(shards) +
                                " must be in [1, 256]");
}

FusionNode::PartOutcome FusionNode::add(const EpochInformation& part) {
  if (part.shard_count != shards_ || part.shard_index < 0 || part.shard_index >= shards_) {
    throw FusionProblem("a part of shard " + std::to_string(part.shard_index) + "/" +
                        std::to_string(part.shard_count) + " reached a fusion of " +
                        std::to_string(shards_) + " shards");
  }
  if (last_fused_ && part.epoch_index <= *last_fused_) {
    ++counters_.duplicates;
    return PartOutcome::past;
  }
  auto& slot = held_[part.epoch_index];
  slot.resize(static_cast<std::size_t>(shards_));
  auto& mine = slot[static_cast<std::size_t>(part.shard_index)];
  if (mine) {
    ++counters_.duplicates;
    return PartOutcome::duplicate;
  }
  mine = part;
  ++counters_.parts;
  fuse_ready();
  return PartOutcome::held;
}

const EpochInformation* FusionNode::next_part(int shard, std::int64_t epoch) const {
  for (auto it = held_.upper_bound(epoch); it != held_.end(); ++it) {
    const auto& p = it->second[static_cast<std::size_t>(shard)];
    if (p) return &*p;
  }
  return nullptr;
}

void FusionNode::fuse_ready() {
  while (!held_.empty()) {
    const std::int64_t epoch = held_.begin()->first;
    auto& slot = held_.begin()->second;
    // A shard that did not close this epoch (its plots of it came late there, say) counts with
    // what it held before: its latest part, nothing changed.
    std::vector<EpochInformation> stand_ins;
    stand_ins.reserve(static_cast<std::size_t>(shards_));
    std::vector<const EpochInformation*> parts(static_cast<std::size_t>(shards_), nullptr);
    std::int64_t stamp_ns = 0;
    bool lost = false;
    for (int i = 0; i < shards_; ++i) {
      const auto& p = slot[static_cast<std::size_t>(i)];
      if (p) {
        parts[static_cast<std::size_t>(i)] = &*p;
        stamp_ns = p->stamp_ns;
        continue;
      }
      const EpochInformation* later = next_part(i, epoch);
      if (later == nullptr) return;
      if (later->previous_epoch && *later->previous_epoch >= epoch) {
        // The shard closed this epoch, and its part came before the later one or not at all:
        // a shard's parts arrive in order, so it was lost (a fusion node started after it
        // left the shard's history). The parts being cumulative, the next epoch fused holds
        // everything; this one is dropped, and counted.
        lost = true;
        continue;
      }
      EpochInformation stand_in;
      if (last_[static_cast<std::size_t>(i)]) stand_in = *last_[static_cast<std::size_t>(i)];
      stand_in.shard_index = i;
      stand_in.epoch_index = epoch;
      stand_in.changed = false;
      stand_in.co_observations_in_epoch = 0;
      stand_in.excluded_in_epoch.clear();
      stand_in.change_evidence = {};
      stand_ins.push_back(std::move(stand_in));
      parts[static_cast<std::size_t>(i)] = &stand_ins.back();
      ++counters_.skipped;
    }
    if (lost) {
      for (int i = 0; i < shards_; ++i) {
        auto& p = slot[static_cast<std::size_t>(i)];
        if (p) last_[static_cast<std::size_t>(i)] = std::move(*p);
      }
      held_.erase(held_.begin());
      last_lost_ = epoch;
      ++counters_.lost_epochs;
      continue;
    }
    std::optional<EpochEstimate> out = fusion_.fuse(epoch, stamp_ns, parts);
    for (int i = 0; i < shards_; ++i) {
      auto& p = slot[static_cast<std::size_t>(i)];
      if (p) last_[static_cast<std::size_t>(i)] = std::move(*p);
    }
    held_.erase(held_.begin());
    last_fused_ = epoch;
    ++counters_.epochs_fused;
    if (out) {
      latest_ = std::move(out);
      if (estimates_) estimates_(*latest_);
    }
    if (states_) states_(fusion_.state(epoch));
  }
}

std::optional<FusionNode::Waiting> FusionNode::waiting() const {
  if (held_.empty()) return std::nullopt;
  Waiting w;
  w.epoch = held_.begin()->first;
  for (int i = 0; i < shards_; ++i) {
    if (held_.begin()->second[static_cast<std::size_t>(i)]) continue;
    if (next_part(i, w.epoch) == nullptr) w.shards.push_back(i);
  }
  return w;
}

namespace {

void save_optional_part(const std::optional<EpochInformation>& p, CheckpointWriter& w) {
  w.boolean(p.has_value());
  if (p) save_part(*p, w);
}

// A part over its own sites: a shard behind may have fewer than the fusion.
std::optional<EpochInformation> load_optional_part(CheckpointReader& r) {
  if (!r.boolean("whether a part is held")) return std::nullopt;
  return load_part(r, std::nullopt);
}

}  // namespace

void FusionNode::save(CheckpointWriter& w) const {
  w.tag("fusion node");
  w.i64(shards_);
  w.u64(fusion_.sites().size());
  for (const SiteId& s : fusion_.sites()) w.text(s);
  w.u64(fusion_.bias_models().size());
  for (BiasModel m : fusion_.bias_models()) w.u64(m.estimated);
  fusion_.save(w);
  w.u64(held_.size());
  for (const auto& [epoch, slot] : held_) {
    w.i64(epoch);
    for (int i = 0; i < shards_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      save_optional_part(k < slot.size() ? slot[k] : std::nullopt, w);
    }
  }
  for (const auto& p : last_) save_optional_part(p, w);
  w.optional_i64(last_fused_);
  w.optional_i64(last_lost_);
  w.boolean(latest_.has_value());
  if (latest_) save_epoch(*latest_, w);
  for (std::uint64_t v : {counters_.parts, counters_.duplicates, counters_.epochs_fused,
                          counters_.skipped, counters_.lost_epochs})
    w.u64(v);
}

void FusionNode::load(CheckpointReader& r) {
  r.tag("fusion node");
  const std::int64_t shards = r.i64("the fusion node's shard count");
  if (shards != shards_) {
    r.fail("a fusion node of " + std::to_string(shards) + " shards, this one fuses " +
           std::to_string(shards_));
  }
  std::vector<SiteId> sites(r.count("the fusion's sites"));
  for (SiteId& s : sites) s = r.text("a site of the fusion");
  std::vector<BiasModel> models(r.count("the fusion's bias models"));
  for (BiasModel& m : models) m.estimated = static_cast<std::uint8_t>(r.u64("a bias model"));
  // Restored into a new Fusion, swapped in only once all of it was read.
  Fusion fusion(config_);
  if (!sites.empty()) {
    try {
      fusion.set_sites(sites, models);
    } catch (const FusionProblem& e) {
      r.fail(std::string("the fusion's sites: ") + e.what());
    }
  }
  fusion.load(r, static_cast<int>(sites.size()));
  std::map<std::int64_t, std::vector<std::optional<EpochInformation>>> held;
  const auto epochs = r.count("the epochs held");
  for (std::size_t e = 0; e < epochs; ++e) {
    auto& slot = held[r.i64("an epoch held")];
    for (int i = 0; i < shards_; ++i) slot.push_back(load_optional_part(r));
  }
  std::vector<std::optional<EpochInformation>> last;
  for (int i = 0; i < shards_; ++i) last.push_back(load_optional_part(r));
  const auto last_fused = r.optional_i64("the last epoch fused");
  const auto last_lost = r.optional_i64("the last epoch lost");
  std::optional<EpochEstimate> latest;
  if (r.boolean("whether an estimate is held")) latest = load_epoch(r);
  Counters c;
  for (std::uint64_t* v : {&c.parts, &c.duplicates, &c.epochs_fused, &c.skipped, &c.lost_epochs})
    *v = r.u64("a fusion node's counter");
  fusion_ = std::move(fusion);
  held_ = std::move(held);
  last_ = std::move(last);
  last_fused_ = last_fused;
  last_lost_ = last_lost;
  latest_ = std::move(latest);
  counters_ = c;
}

}  // namespace radreg::core
