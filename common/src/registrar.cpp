#include "radreg/registrar.hpp"

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <latch>
#include <stdexcept>
#include <string>
#include <thread>

namespace radreg::core {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

constexpr std::size_t kBatch = 256;

// splitmix64 finaliser: spreads sequential target ids evenly over the shards.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t RegistrarCounters::rejected_total() const {
  std::uint64_t n = 0;
  for (auto c : rejected) n += c;
  return n;
}

void validate(const RegistrarConfig& c) {
  require(c.workers >= 0 && c.workers <= 256,
          "workers must be in [0, 256], got " + std::to_string(c.workers));
  require(c.epoch_ns > 0, "epoch must be positive");
  require(c.pairing_tolerance_ns >= 0 && c.pairing_tolerance_ns < c.epoch_ns,
          "pairing tolerance must be in [0, epoch)");
  require(c.allowed_lateness_ns >= 0, "allowed lateness must not be negative");
  require(c.site_timeout_ns >= 0, "site timeout must not be negative");
  require(c.max_time_jump_ns > 0, "max time jump must be positive");
  const double sd[] = {c.prior_sd.range_m, c.prior_sd.azimuth_rad, c.prior_sd.elevation_rad};
  for (double s : sd) require(std::isfinite(s) && s > 0.0, "prior sd must be positive and finite");
  const double mean[] = {c.prior_mean.range_m, c.prior_mean.azimuth_rad,
                         c.prior_mean.elevation_rad};
  for (double m : mean) require(std::isfinite(m), "prior mean must be finite");
}

// One thread per shard; the registrar thread is the only producer of each queue.
class Registrar::WorkerPool {
 public:
  struct Task {
    enum class Kind { plots, close, barrier, stop } kind = Kind::plots;
    std::vector<std::pair<TargetId, PendingPlot>> plots;
    const EpochCommand* command = nullptr;
    ShardEpochResult* result = nullptr;
    std::latch* done = nullptr;
  };

  explicit WorkerPool(std::vector<std::unique_ptr<Shard>>& shards)
      : queues_(shards.size()), queued_plots_(shards.size()) {
    for (std::size_t i = 0; i < shards.size(); ++i) {
      threads_.emplace_back([this, i, shard = shards[i].get()] { run(i, *shard); });
    }
  }
  ~WorkerPool() {
    for (auto& q : queues_) {
      Task stop;
      stop.kind = Task::Kind::stop;
      q.enqueue(std::move(stop));
    }
    for (auto& t : threads_) t.join();
  }
  void push(std::size_t shard, Task&& task) {
    queued_plots_[shard].fetch_add(task.plots.size(), std::memory_order_relaxed);
    queues_[shard].enqueue(std::move(task));
  }
  // Plots handed to the worker and not yet taken into its shard.
  std::size_t depth(std::size_t shard) const {
    return queued_plots_[shard].load(std::memory_order_relaxed);
  }
  std::size_t size() const { return queues_.size(); }

 private:
  void run(std::size_t index, Shard& shard) {
    auto& queue = queues_[index];
    Task task;
    for (;;) {
      queue.wait_dequeue(task);
      switch (task.kind) {
        case Task::Kind::plots:
          for (const auto& [target, plot] : task.plots) shard.add_plot(target, plot);
          queued_plots_[index].fetch_sub(task.plots.size(), std::memory_order_relaxed);
          break;
        case Task::Kind::close:
          shard.close_epoch(*task.command, *task.result);
          task.done->count_down();
          break;
        case Task::Kind::barrier:
          task.done->count_down();
          break;
        case Task::Kind::stop:
          return;
      }
    }
  }

  std::vector<moodycamel::BlockingConcurrentQueue<Task>> queues_;
  std::vector<std::atomic<std::size_t>> queued_plots_;
  std::vector<std::jthread> threads_;
};

Registrar::Registrar(const RegistrarConfig& config, Sink sink)
    : config_(config), sink_(std::move(sink)) {
  validate(config_);
  rebuild_prior();
  const int shard_count = std::max(1, config_.workers);
  for (int i = 0; i < shard_count; ++i) {
    shards_.push_back(std::make_unique<Shard>(config_.estimator, &sites_, &prior_));
  }
  shard_results_.resize(shards_.size());
  outbox_.resize(shards_.size());
  if (config_.workers > 0) pool_ = std::make_unique<WorkerPool>(shards_);
}

Registrar::~Registrar() = default;

void Registrar::rebuild_prior() {
  const int n = static_cast<int>(sites_.size()) * kBiasPerSite;
  prior_ = make_prior(config_.prior_mean, config_.prior_sd, static_cast<int>(sites_.size()));
  prior_information_ = prior_.information();
  const int old = static_cast<int>(linearization_.size());
  linearization_.conservativeResize(n);
  if (n > old) linearization_.tail(n - old) = prior_.mean.tail(n - old);
}

void validate(const SiteDescriptor& d) {
  require(!d.site_id.empty(), "site_id must not be empty");
  require(std::isfinite(d.lat_deg) && std::abs(d.lat_deg) <= 90.0,
          "site " + d.site_id + ": lat_deg must be in [-90, 90]");
  require(std::isfinite(d.lon_deg) && std::abs(d.lon_deg) <= 180.0,
          "site " + d.site_id + ": lon_deg must be in [-180, 180]");
  require(std::isfinite(d.height_m) && std::abs(d.height_m) < 1e5,
          "site " + d.site_id + ": height_m must be finite and within 100 km of the ellipsoid");
  for (double s : {d.sigma_range_m, d.sigma_azimuth_rad, d.sigma_elevation_rad}) {
    require(std::isfinite(s) && s > 0.0, "site " + d.site_id + ": noise sigmas must be positive");
  }
}

SiteRegistration Registrar::register_site(const SiteDescriptor& d) {
  validate(d);
  wait_idle();
  auto it = slot_by_id_.find(d.site_id);
  if (it != slot_by_id_.end()) {
    SiteModel& existing = *sites_[it->second];
    const auto& e = existing.descriptor;
    if (e.lat_deg == d.lat_deg && e.lon_deg == d.lon_deg && e.height_m == d.height_m &&
        e.sigma_range_m == d.sigma_range_m && e.sigma_azimuth_rad == d.sigma_azimuth_rad &&
        e.sigma_elevation_rad == d.sigma_elevation_rad) {
      return SiteRegistration::unchanged;
    }
    existing = SiteModel(d, existing.slot);
    return SiteRegistration::updated;
  }
  const int slot = static_cast<int>(sites_.size());
  sites_.push_back(std::make_unique<SiteModel>(d, slot));
  slot_by_id_.emplace(d.site_id, static_cast<std::size_t>(slot));
  clocks_.emplace_back();
  rebuild_prior();
  for (auto& shard : shards_) shard->resize_filters();
  return SiteRegistration::added;
}

std::int64_t Registrar::epoch_of(std::int64_t stamp_ns) const {
  return floor_div(stamp_ns - config_.epoch_offset_ns, config_.epoch_ns);
}

std::int64_t Registrar::epoch_end(std::int64_t epoch) const {
  return config_.epoch_offset_ns + (epoch + 1) * config_.epoch_ns;
}

std::size_t Registrar::shard_of(TargetId target) const {
  return static_cast<std::size_t>(mix(target) % shards_.size());
}

std::optional<RejectReason> Registrar::submit(const Plot& plot) {
  ++counters_.received;
  const auto reject = [this](RejectReason r) {
    ++counters_.rejected[static_cast<std::size_t>(r)];
    return std::optional<RejectReason>(r);
  };
  if (auto bad = check_plot_values(plot)) return reject(*bad);
  auto it = slot_by_id_.find(plot.site_id);
  if (it == slot_by_id_.end()) return reject(RejectReason::unknown_site);
  SiteClock& clock = clocks_[it->second];
  if (clock.has_sequence && plot.sequence <= clock.last_sequence) {
    return reject(plot.sequence == clock.last_sequence ? RejectReason::duplicate_sequence
                                                       : RejectReason::stale_sequence);
  }
  if (newest_stamp_ns_ && std::abs(static_cast<double>(plot.stamp_ns - *newest_stamp_ns_)) >
                              static_cast<double>(config_.max_time_jump_ns)) {
    return reject(RejectReason::time_jump);
  }
  const std::int64_t epoch = epoch_of(plot.stamp_ns);
  if (next_epoch_ && epoch < *next_epoch_) return reject(RejectReason::late);

  ++counters_.accepted;
  clock.last_sequence = plot.sequence;
  clock.has_sequence = true;
  clock.silent = false;
  if (!clock.has_stamp || plot.stamp_ns > clock.latest_stamp_ns) {
    clock.latest_stamp_ns = plot.stamp_ns;
    clock.has_stamp = true;
  }
  if (!newest_stamp_ns_ || plot.stamp_ns > *newest_stamp_ns_) newest_stamp_ns_ = plot.stamp_ns;
  if (!first_stamp_ns_) first_stamp_ns_ = plot.stamp_ns;
  ++open_epochs_[epoch];

  PendingPlot pending{plot.stamp_ns, static_cast<int>(it->second), plot.sequence,
                      Eigen::Vector3d(plot.range_m, plot.azimuth_rad, plot.elevation_rad)};
  const std::size_t shard = shard_of(plot.target_id);
  if (pool_) {
    outbox_[shard].emplace_back(plot.target_id, pending);
    if (outbox_[shard].size() >= kBatch) send_outbox(shard);
  } else {
    shards_[shard]->add_plot(plot.target_id, pending);
  }
  close_ready_epochs();
  return std::nullopt;
}

std::optional<std::int64_t> Registrar::watermark() const {
  if (!newest_stamp_ns_) return std::nullopt;
  std::optional<std::int64_t> oldest;
  for (const SiteClock& c : clocks_) {
    // A registered site that has sent nothing yet holds the watermark at the first stamp seen,
    // until its timeout: its first plots are not late merely for being its first.
    const std::int64_t latest = c.has_stamp ? c.latest_stamp_ns : *first_stamp_ns_;
    if (c.silent) continue;
    if (config_.site_timeout_ns > 0 && latest < *newest_stamp_ns_ - config_.site_timeout_ns)
      continue;
    if (!oldest || latest < *oldest) oldest = latest;
  }
  if (!oldest) return std::nullopt;
  return *oldest - config_.allowed_lateness_ns;
}

void Registrar::close_ready_epochs() {
  const auto mark = watermark();
  if (!mark) return;
  const std::int64_t closable =
      floor_div(*mark - config_.pairing_tolerance_ns - config_.epoch_offset_ns, config_.epoch_ns) -
      1;
  while (!open_epochs_.empty() && open_epochs_.begin()->first <= closable) {
    const std::int64_t epoch = open_epochs_.begin()->first;
    open_epochs_.erase(open_epochs_.begin());
    close_epoch(epoch);
  }
  if (!next_epoch_ || closable + 1 > *next_epoch_) next_epoch_ = closable + 1;
}

void Registrar::flush() {
  while (!open_epochs_.empty()) {
    const std::int64_t epoch = open_epochs_.begin()->first;
    open_epochs_.erase(open_epochs_.begin());
    close_epoch(epoch);
    next_epoch_ = epoch + 1;
  }
}

void Registrar::send_outbox(std::size_t shard) {
  if (outbox_[shard].empty()) return;
  WorkerPool::Task task;
  task.kind = WorkerPool::Task::Kind::plots;
  task.plots.swap(outbox_[shard]);
  outbox_[shard].reserve(kBatch);
  pool_->push(shard, std::move(task));
}

void Registrar::mark_site_silent(const SiteId& id) {
  auto it = slot_by_id_.find(id);
  if (it == slot_by_id_.end() || clocks_[it->second].silent) return;
  clocks_[it->second].silent = true;
  close_ready_epochs();
}

void Registrar::wait_idle() {
  if (!pool_) return;
  for (std::size_t i = 0; i < outbox_.size(); ++i) send_outbox(i);
  std::latch done(static_cast<std::ptrdiff_t>(pool_->size()));
  for (std::size_t i = 0; i < pool_->size(); ++i) {
    WorkerPool::Task task;
    task.kind = WorkerPool::Task::Kind::barrier;
    task.done = &done;
    pool_->push(i, std::move(task));
  }
  done.wait();
}

void Registrar::close_epoch(std::int64_t epoch) {
  EpochCommand command;
  command.epoch_end_ns = epoch_end(epoch);
  command.pairing_tolerance_ns = config_.pairing_tolerance_ns;
  command.linearization =
      config_.estimator == EstimatorKind::relinearized ? &linearization_ : nullptr;
  command.per_target_estimates = config_.per_target_estimates;

  if (pool_) {
    std::latch done(static_cast<std::ptrdiff_t>(shards_.size()));
    for (std::size_t i = 0; i < shards_.size(); ++i) {
      send_outbox(i);
      WorkerPool::Task task;
      task.kind = WorkerPool::Task::Kind::close;
      task.command = &command;
      task.result = &shard_results_[i];
      task.done = &done;
      pool_->push(i, std::move(task));
    }
    done.wait();
  } else {
    shards_[0]->close_epoch(command, shard_results_[0]);
  }

  std::uint64_t pairs = 0;
  std::vector<TargetEstimate> updated;
  const std::size_t known = fusion_order_.size();
  for (std::size_t i = 0; i < shards_.size(); ++i) {
    ShardEpochResult& r = shard_results_[i];
    pairs += r.pairs;
    counters_.unpaired_plots += r.unpaired_plots;
    fusion_order_.insert(fusion_order_.end(), r.new_targets.begin(), r.new_targets.end());
    for (auto& t : r.updated) updated.push_back(std::move(t));
  }
  if (fusion_order_.size() != known) {
    const auto by_id = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::sort(fusion_order_.begin() + static_cast<std::ptrdiff_t>(known), fusion_order_.end(),
              by_id);
    std::inplace_merge(fusion_order_.begin(),
                       fusion_order_.begin() + static_cast<std::ptrdiff_t>(known),
                       fusion_order_.end(), by_id);
  }
  ++counters_.epochs_closed;
  if (pairs == 0) return;
  counters_.pairs += pairs;

  // Eq. 10-11 in target order. relinearized counts the prior once (DESIGN §4); paper sums
  // every target's P_i^-1, its prior included, as printed.
  const int n = prior_.mean.size();
  Information total =
      config_.estimator == EstimatorKind::relinearized ? prior_information_ : Information(n);
  for (const auto& [id, filter] : fusion_order_) filter->add_fusion_terms(total);

  EpochEstimate out;
  out.epoch_index = epoch;
  out.stamp_ns = command.epoch_end_ns;
  out.sites = site_ids();
  out.fused = solve_information(total);
  out.targets_used = fusion_order_.size();
  out.pairs_used = counters_.pairs;
  out.pairs_in_epoch = pairs;
  std::sort(updated.begin(), updated.end(), [](const TargetEstimate& a, const TargetEstimate& b) {
    return a.target_id < b.target_id;
  });
  out.targets = std::move(updated);
  if (config_.estimator == EstimatorKind::relinearized) linearization_ = out.fused.bias;
  latest_ = out;
  if (sink_) sink_(*latest_);
}

std::vector<SiteId> Registrar::site_ids() const {
  std::vector<SiteId> ids;
  ids.reserve(sites_.size());
  for (const auto& s : sites_) ids.push_back(s->descriptor.site_id);
  return ids;
}

const SiteModel* Registrar::site(const SiteId& id) const {
  auto it = slot_by_id_.find(id);
  return it == slot_by_id_.end() ? nullptr : sites_[it->second].get();
}

std::vector<std::size_t> Registrar::queue_depths() const {
  std::vector<std::size_t> d;
  if (!pool_) return d;
  for (std::size_t i = 0; i < pool_->size(); ++i) d.push_back(outbox_[i].size() + pool_->depth(i));
  return d;
}

}  // namespace radreg::core
