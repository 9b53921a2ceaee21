#include "capacity_bench.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench_support.hpp"
#include "capacity_network.hpp"
#include "dds/convert.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"

namespace radreg::bench {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

// One network of `sites` and `targets` for o.seconds through a registrar process (its log is
// kept in `work` until the end).
nlohmann::json measure(const CapacityOptions& o, int sites, int targets, int shards,
                       const std::filesystem::path& work) {
  const std::string name = shards > 0 ? fmt::format("{}x{}-{}shards", sites, targets, shards)
                                      : fmt::format("{}x{}", sites, targets);
  // Stamps begin 2 s from now: time to announce the sites and be matched.
  const std::int64_t start_ns = wall_ns() + 2'000'000'000;
  CapacityNetwork network(sites, targets, start_ns);
  std::vector<std::string> ids;
  for (const auto& d : network.descriptors()) ids.push_back(d.site_id);
  const auto config = work / (name + "-registrar.yaml");
  std::ofstream(config) << fmt::format(
      R"(version: 1
dds: {{domain: {}, shm_segment_mb: 16, shm_port_queue: 8192}}
registrar: {{id: capacity, expected_sites: [{}], idle_flush_s: 0}}
engine: {{estimator: relinearized, workers: {}, epoch_s: 1, target_timeout_s: 300,
  alignment: {{enabled: true}}, change_detection: {{enabled: {}}}}}
publish: {{bias_period_s: 1, change_fraction: 0, target_bias: false, status_period_s: 0.5}}
)",
      o.domain, fmt::join(ids, ", "), o.workers, o.change_detection);
  // One whole registrar, or the fusion node first and then its shards; their CPU is read
  // per process.
  std::vector<pid_t> processes;
  std::vector<std::string> roles;
  if (shards == 0) {
    processes.push_back(
        spawn_registrar(o.registrar, config.string(), (work / (name + "-registrar.log")).string()));
    roles.emplace_back("registrar");
  } else {
    processes.push_back(spawn_registrar(o.registrar, config.string(),
                                        (work / (name + "-fusion.log")).string(),
                                        {"--fuse", std::to_string(shards)}));
    roles.emplace_back("fusion");
    for (int i = 0; i < shards; ++i) {
      processes.push_back(spawn_registrar(o.registrar, config.string(),
                                          (work / fmt::format("{}-shard{}.log", name, i)).string(),
                                          {"--shard", fmt::format("{}/{}", i, shards)}));
      roles.push_back(fmt::format("shard{}", i));
    }
  }
  const pid_t registrar = processes.front();

  dds::DdsSettings settings;
  settings.domain = o.domain;
  settings.shm_segment_bytes = 16u << 20;
  settings.shm_port_queue = 8192;
  std::uint64_t sent = 0, accepted = 0, estimates = 0;
  // Per registrar id: its latest accepted count (every shard takes every plot).
  std::map<std::string, std::uint64_t> accepted_by;
  std::vector<double> cpu_start(processes.size(), 0.0), cpu_end(processes.size(), 0.0);
  std::uint64_t max_queue = 0;
  double cpu0 = 0, cpu1 = 0, own0 = 0, own1 = 0, drain_s = -1;
  long rss0 = -1, rss1 = -1;
  std::uint64_t accepted0 = 0, accepted1 = 0;
  radreg::RegistrarStatus last_status;
  radreg::BiasEstimate last_bias;
  {
    dds::Participant participant(settings, "radreg-bench capacity sites");
    auto* site_writer = participant.writer(participant.sites_topic(), dds::sites_writer_qos());
    auto* batch_writer =
        participant.writer(participant.plot_batches_topic(), dds::plot_batches_writer_qos(4096));
    auto* status = participant.reader(participant.status_topic(), dds::status_reader_qos());
    auto* bias = participant.reader(participant.bias_topic(), dds::bias_reader_qos(1));
    for (const auto& d : network.descriptors()) {
      radreg::SiteDescriptor wire = dds::to_wire(d);
      site_writer->write(&wire);
    }
    if (!dds::wait_for_reader(batch_writer, 20, nullptr))
      throw std::runtime_error("the registrar did not match");
    bool warm = false;
    const auto take = [&] {
      fdds::SampleInfo info;
      radreg::RegistrarStatus s;
      while (status->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        const bool takes_plots = shards == 0 || s.registrar_id() != "capacity";
        if (!takes_plots || shards == 0) last_status = s;
        if (takes_plots) {
          accepted_by[s.registrar_id()] = s.accepted();
          if (accepted_by.size() == static_cast<std::size_t>(std::max(1, shards))) {
            accepted = accepted_by.begin()->second;
            for (const auto& [id, n] : accepted_by) accepted = std::min(accepted, n);
          }
        }
        // In the steady state: at the start the startup hold holds plots until every site's
        // descriptor came, which is no backlog.
        if (!warm) continue;
        max_queue = std::max<std::uint64_t>(max_queue, s.queue_depth());
        for (auto d : s.worker_queue_depths()) max_queue = std::max<std::uint64_t>(max_queue, d);
      }
      radreg::BiasEstimate b;
      while (bias->take_next_sample(&b, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        last_bias = b;
        ++estimates;
      }
    };
    std::vector<std::vector<core::Plot>> due;
    const std::int64_t end_ns = start_ns + std::llround(o.seconds * 1e9);
    const std::int64_t warm_ns = start_ns + std::llround(o.warmup_s * 1e9);
    std::int64_t last_progress = start_ns;
    while (wall_ns() < end_ns) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const std::int64_t now = wall_ns();
      for (auto& plots : due) plots.clear();
      network.plots_until(std::min(now, end_ns), due);
      for (auto& plots : due) {
        for (std::size_t i = 0; i < plots.size(); i += 4096) {
          const std::size_t n = std::min<std::size_t>(4096, plots.size() - i);
          radreg::PlotBatch wire =
              dds::to_wire_batch(std::span<const core::Plot>(plots.data() + i, n));
          batch_writer->write(&wire);
          sent += n;
        }
      }
      take();
      if (!warm && now >= warm_ns) {
        warm = true;
        cpu0 = 0;
        for (std::size_t i = 0; i < processes.size(); ++i) {
          cpu_start[i] = cpu_seconds(processes[i]);
          cpu0 += cpu_start[i];
        }
        own0 = cpu_seconds(getpid());
        rss0 = rss_kib(registrar);
        accepted0 = accepted;
      }
      if (now - last_progress >= 10'000'000'000LL) {
        last_progress = now;
        fmt::print(stderr, "radreg-bench capacity {}: {:.0f} s, {} plots sent, {} accepted\n", name,
                   static_cast<double>(now - start_ns) * 1e-9, sent, accepted);
      }
    }
    cpu1 = 0;
    for (std::size_t i = 0; i < processes.size(); ++i) {
      cpu_end[i] = cpu_seconds(processes[i]);
      cpu1 += cpu_end[i];
    }
    own1 = cpu_seconds(getpid());
    rss1 = rss_kib(registrar);
    take();
    accepted1 = accepted;
    // Drained: every plot sent accepted (the status comes every 0.5 s).
    const auto drain_start = Clock::now();
    while (Clock::now() - drain_start < std::chrono::seconds(20)) {
      take();
      if (accepted >= sent) {
        drain_s = std::chrono::duration<double>(Clock::now() - drain_start).count();
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    batch_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
  }
  for (const pid_t p : processes) kill(p, SIGINT);
  for (const pid_t p : processes) {
    int st = 0;
    waitpid(p, &st, 0);
  }
  // Reliable and keep-all: a plot not accepted yet is queued, never dropped.
  const std::uint64_t behind = sent - std::min(sent, accepted);

  // The estimate against the truth, in sds: a registrar that keeps up estimates sanely.
  double z2 = 0;
  int components = 0;
  const auto& truth = network.true_biases();
  for (const auto& b : last_bias.sites()) {
    const auto it = std::find(ids.begin(), ids.end(), b.site_id());
    if (it == ids.end()) continue;
    const core::SiteBias& t = truth[static_cast<std::size_t>(it - ids.begin())];
    const double z[3] = {(b.range_m() - t.range_m) / b.sd_range_m(),
                         (b.azimuth_rad() - t.azimuth_rad) / b.sd_azimuth_rad(),
                         (b.elevation_rad() - t.elevation_rad) / b.sd_elevation_rad()};
    for (double v : z) {
      z2 += v * v;
      ++components;
    }
  }
  const double measured_s = o.seconds - o.warmup_s;
  const double plots_measured = static_cast<double>(accepted1 - accepted0);
  const double p99_us = last_status.close_to_publication_p99_us();
  const bool keeps_up = behind == 0 && drain_s >= 0 && drain_s <= 5.0 && p99_us < 1e6 &&
                        static_cast<double>(max_queue) < network.plots_per_s();
  nlohmann::json per_process = nlohmann::json::array();
  double shard_cpu_max = 0, shard_cpu_sum = 0;
  for (std::size_t i = 0; i < processes.size(); ++i) {
    const double cpu = cpu_end[i] - cpu_start[i];
    per_process.push_back(
        {{"role", roles[i]},
         {"cpu_fraction", cpu / measured_s},
         {"cpu_us_per_plot", plots_measured > 0 ? cpu / plots_measured * 1e6 : std::nan("")}});
    if (roles[i] != "fusion") {
      shard_cpu_max = std::max(shard_cpu_max, cpu);
      shard_cpu_sum += cpu;
    }
  }
  const double takers = static_cast<double>(std::max(1, shards));
  return {{"sites", sites},
          {"targets", targets},
          {"shards", shards},
          {"processes", per_process},
          {"cpu_us_per_plot_per_shard_mean",
           plots_measured > 0 ? shard_cpu_sum / takers / plots_measured * 1e6 : std::nan("")},
          {"cpu_us_per_plot_per_shard_max",
           plots_measured > 0 ? shard_cpu_max / plots_measured * 1e6 : std::nan("")},
          {"sites_per_target", network.sites_per_target()},
          {"offered_plots_per_s", network.plots_per_s()},
          {"plots_sent", sent},
          {"plots_accepted", accepted},
          {"plots_behind_after_20_s", behind},
          {"keeps_up", keeps_up},
          {"drain_s", drain_s},
          {"max_queue_depth_after_warmup", max_queue},
          {"close_to_publication_p50_us", last_status.close_to_publication_p50_us()},
          {"close_to_publication_p99_us", p99_us},
          {"registrar_cpu_fraction", (cpu1 - cpu0) / measured_s},
          {"registrar_cpu_us_per_plot",
           plots_measured > 0 ? (cpu1 - cpu0) / plots_measured * 1e6 : std::nan("")},
          {"registrar_rss_kib_start", rss0},
          {"registrar_rss_kib_end", rss1},
          {"bench_cpu_fraction", (own1 - own0) / measured_s},
          {"estimates_received", estimates},
          {"epochs_closed", last_status.epochs_closed()},
          {"active_targets", last_status.active_targets()},
          {"pairs", last_status.pairs()},
          {"estimate_rms_z", components > 0 ? std::sqrt(z2 / components) : std::nan("")}};
}

}  // namespace

int run_capacity(const CapacityOptions& o) {
  namespace fs = std::filesystem;
  const fs::path work = fs::temp_directory_path() / fmt::format("radreg-capacity-{}", getpid());
  fs::create_directories(work);
  nlohmann::json rows = nlohmann::json::array();
  for (int sites : o.sites) {
    for (int targets : o.targets) {
      for (int shards : o.shards) {
        rows.push_back(measure(o, sites, targets, shards, work));
        fmt::print(stderr, "radreg-bench capacity: {}\n", rows.back().dump());
        std::this_thread::sleep_for(std::chrono::seconds(1));
      }
    }
  }
  const nlohmann::json j = {
      {"networks", rows},
      {"seconds", o.seconds},
      {"warmup_s", o.warmup_s},
      {"workers", o.workers},
      {"change_detection", o.change_detection},
      {"note",
       "one machine: the registrar and this process (every site, plots in batches) share its "
       "cores; keeps_up = every plot accepted within 5 s of the last one sent, "
       "close-to-publication p99 under one epoch (1 s), queues under 1 s of plots"}};
  fmt::print("{}\n", o.json ? j.dump() : j.dump(2));
  fs::remove_all(work);
  return 0;
}

}  // namespace radreg::bench
