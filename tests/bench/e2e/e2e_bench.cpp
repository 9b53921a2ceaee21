// radreg-bench e2e: the service path against raw Fast DDS, in one run, on loopback.
//  (a) raw: one writer -> one reader (another process) of the Plot type with the plots QoS:
//      throughput of N plots as fast as they go, and latency at a paced rate;
//  (b) service: this process plays two sites, a radreg-registrar process runs the engine:
//      plots/s processed with none lost, and the latency from a plot's write to the reception
//      of the first BiasEstimate that includes it, at the same paced rate.
// With --batch N[,N...] both send plots in PlotBatch samples of N (radreg/plot_batches; 1: one
// Plot per sample on radreg/plots), each size measured raw and through the service in turn;
// the throughput tests then send --plots x max(1, N/8) plots.
// Prints one JSON object with --json. Run: build/release/bin/radreg-bench e2e --json
// With --secure both again with DDS-Security (a PKI of deploy/security/make-pki.sh: the sites
// as a site identity, the bias and status read by a display identity), in the same run, and
// the ratios secure / plain.
// radreg-bench soak: a long run at a fixed rate through a radreg-registrar process, with
// targets that come and go (ids replaced every --target-lifetime-s), reporting the
// registrar's RSS over time and plots lost. Run: build/release/bin/radreg-bench soak --json

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "capacity_bench.hpp"
#include "dds/convert.hpp"
#include "dds/participant.hpp"
#include "dds/security.hpp"
#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/scenario_file.hpp"

namespace {

namespace core = radreg::core;
namespace rdds = radreg::dds;
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using radreg::bench::percentile;
using radreg::bench::rss_kib;
using radreg::bench::wall_ns;

constexpr radreg::core::TargetId kEndOfPhase = 0xFFFFFFFFFFFFFFFFULL;

struct Options {
  int domain = 90;
  std::optional<int> service_domain;  // default: domain + 1
  std::string scenario = RADREG_SOURCE_DIR "/deploy/scenarios/zhang2013.yaml";
  int plots = 20000;
  double rate = 10000;
  double latency_s = 3.0;
  std::string registrar;
  bool json = false;
  int reader_depth = 100000;
  int window = 2000;
  int shm_mb = 16;
  int shm_queue = 8192;
  std::vector<int> batches{1};  // plots per sample; 1: radreg/plots
  bool secure = false;
  std::optional<int> secure_domain, secure_service_domain;  // default: +2 of the plain ones
  // soak
  double minutes = 10;
  double soak_rate = 20000;
  int targets = 1000;
  double target_lifetime_s = 60;
  double target_timeout_s = 30;
  double warmup_s = 120;
};

// The identities of a secure measurement, from a PKI made by make-pki.sh; none: plain.
struct Pki {
  std::string dir;
  // The dds.security section of IDENTITY, as YAML flow.
  std::string section(const std::string& identity) const {
    return fmt::format(
        "{{identity_ca: {0}/identity_ca.pem, certificate: {0}/{1}/cert.pem, private_key: "
        "{0}/{1}/key.pem, permissions_ca: {0}/permissions_ca.pem, governance: "
        "{0}/governance.p7s, permissions: {0}/{1}/permissions.p7s}}",
        dir, identity);
  }
  rdds::SecuritySettings of(const std::string& identity) const {
    return rdds::parse_security_settings(radreg::config::YamlField::from_string(
        section(identity), "<radreg-bench " + identity + ">"));
  }
};

Pki make_pki(const std::filesystem::path& work) {
  const std::string dir = (work / "pki").string();
  const std::string cmd = fmt::format(
      "bash '{}/deploy/security/make-pki.sh' '{}' registrar:registrar site:bench "
      "display:display >/dev/null",
      RADREG_SOURCE_DIR, dir);
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("make-pki.sh failed: " + cmd);
  return Pki{dir};
}

rdds::DdsSettings settings(const Options& o, int domain, const Pki* pki = nullptr,
                           const std::string& identity = "") {
  rdds::DdsSettings s;
  s.domain = domain;
  s.shm_segment_bytes = static_cast<std::uint32_t>(o.shm_mb * 1024 * 1024);
  s.shm_port_queue = static_cast<std::uint32_t>(o.shm_queue);
  if (pki != nullptr) s.security = pki->of(identity);
  return s;
}

// Paces writes at `rate` per second for `seconds`, calling write(i) for each.
template <typename F>
void paced(double rate, double seconds, F&& write) {
  const auto start = Clock::now();
  const auto total = static_cast<std::int64_t>(rate * seconds);
  for (std::int64_t i = 0; i < total; ++i) {
    const auto when = start + std::chrono::nanoseconds(
                                  static_cast<std::int64_t>(1e9 * static_cast<double>(i) / rate));
    while (Clock::now() < when) {
    }
    write(i);
  }
}

// Plots in each throughput test with batches of `batch`: enough samples to measure.
int plots_for(const Options& o, int batch) { return o.plots * std::max(1, batch / 8); }

// Writes plots one per sample (batch 1, radreg/plots) or in PlotBatch samples of `batch` plots
// per site (radreg/plot_batches), as radreg-site does.
class PlotWriter {
 public:
  PlotWriter(fdds::DataWriter* writer, int batch) : writer_(writer), batch_(batch) {}
  void add(radreg::Plot& p) {
    if (batch_ == 1) {
      writer_->write(&p);
      return;
    }
    // As radreg-site does: the plots of a site, then one conversion of the batch.
    std::vector<core::Plot>& b = open_[p.site_id()];
    b.push_back(rdds::to_core(p));
    if (b.size() == static_cast<std::size_t>(batch_)) send(b);
  }
  // Sends every part-full batch.
  void flush() {
    for (auto& [site, b] : open_) {
      if (!b.empty()) send(b);
    }
  }
  // The end of a phase: what is open, then a sample whose (first) target is kEndOfPhase.
  void mark_end(radreg::Plot& p) {
    flush();
    p.target_id(kEndOfPhase);
    add(p);
    flush();
  }

 private:
  void send(std::vector<core::Plot>& plots) {
    radreg::PlotBatch b = rdds::to_wire_batch(plots);
    writer_->write(&b);
    plots.clear();
  }
  fdds::DataWriter* writer_;
  int batch_;
  std::map<std::string, std::vector<core::Plot>> open_;
};

// The writer of plots or batches on `participant`, with a history of `plots`.
fdds::DataWriter* plot_writer(rdds::Participant& participant, int batch, int plots) {
  if (batch == 1)
    return participant.writer(participant.plots_topic(), rdds::plots_writer_qos(plots + 10));
  return participant.writer(participant.plot_batches_topic(),
                            rdds::plot_batches_writer_qos(plots / batch + 10));
}

// The raw reader, in a child process forked before this one touches DDS: waits for `go` to
// exist, counts phase 1, records latencies in phase 2, and writes
// {last_receive_ns, received, latencies_us[]} to `out`.
int raw_reader(const Options& o, int domain, const Pki* pki, int batch, const std::string& go,
               const std::string& out) {
  while (!std::filesystem::exists(go)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  rdds::Participant participant(settings(o, domain, pki, "registrar"), "radreg-bench raw reader");
  auto* reader =
      batch == 1
          ? participant.reader(participant.plots_topic(), rdds::plots_reader_qos(o.reader_depth))
          : participant.reader(participant.plot_batches_topic(),
                               rdds::plot_batches_reader_qos(o.reader_depth / batch + 16));
  std::uint64_t received = 0;
  std::int64_t last_ns = 0;
  std::vector<double> latencies;
  int phase = 1;
  radreg::Plot p;
  radreg::PlotBatch b;
  std::vector<std::pair<std::uint64_t, std::int64_t>> plots;  // (target, stamp)
  fdds::SampleInfo info;
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  while (phase <= 2 && Clock::now() < deadline) {
    plots.clear();
    const auto rc =
        batch == 1 ? reader->take_next_sample(&p, &info) : reader->take_next_sample(&b, &info);
    if (rc != ReturnCode_t::RETCODE_OK) {
      std::this_thread::sleep_for(std::chrono::microseconds(50));
      continue;
    }
    if (!info.valid_data) continue;
    const std::int64_t now = wall_ns();
    if (batch == 1) {
      plots.emplace_back(p.target_id(), p.stamp_ns());
    } else {
      for (const auto& x : b.plots()) plots.emplace_back(x.target_id(), x.stamp_ns());
    }
    for (const auto& [target, stamp] : plots) {
      if (target == kEndOfPhase) {
        ++phase;
      } else if (phase == 1) {
        ++received;
        last_ns = now;
      } else {
        latencies.push_back(static_cast<double>(now - stamp) * 1e-3);
      }
    }
  }
  nlohmann::json j = {
      {"last_receive_ns", last_ns}, {"received", received}, {"latencies_us", latencies}};
  std::ofstream(out) << j.dump();
  return 0;
}

struct Geometry {
  std::vector<core::SiteDescriptor> sites;
  std::vector<std::array<Eigen::Vector3d, 2>> polar;  // per target, per site
};

// The first two sites of the scenario (the paper's A and B) and random targets around A.
Geometry paper_geometry(const std::string& scenario_file, int targets) {
  const radreg::sim::Scenario sc = radreg::sim::load_scenario(scenario_file);
  Geometry g;
  g.sites = {sc.sites.at(0).descriptor, sc.sites.at(1).descriptor};
  const auto frame = [](const core::SiteDescriptor& d) {
    return core::SiteFrame(
        core::Geodetic{d.lat_deg * core::kDegToRad, d.lon_deg * core::kDegToRad, d.height_m});
  };
  const core::SiteFrame a = frame(g.sites[0]);
  const core::SiteFrame b = frame(g.sites[1]);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> e(-60000, 60000), u(2000, 11000);
  for (int t = 0; t < targets; ++t) {
    const Eigen::Vector3d x = a.enu_to_ecef({e(rng), e(rng), u(rng)});
    g.polar.push_back({core::enu_to_polar(a.ecef_to_enu(x)), core::enu_to_polar(b.ecef_to_enu(x))});
  }
  return g;
}

pid_t spawn_registrar(const Options& o, const std::string& config, const std::string& log) {
  return radreg::bench::spawn_registrar(o.registrar, config, log);
}

// Writes the sites' descriptors and waits for the registrar to match the plots writer.
void announce_sites(const Geometry& g, fdds::DataWriter* sites, fdds::DataWriter* plots) {
  for (const auto& s : g.sites) {
    radreg::SiteDescriptor d = rdds::to_wire(s);
    sites->write(&d);
  }
  if (!rdds::wait_for_reader(plots, 20, nullptr))
    throw std::runtime_error("registrar did not match");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

// One site's plot of a target of the geometry.
void fill_plot(radreg::Plot& p, const Geometry& g, int site, std::size_t target, std::uint64_t id,
               std::int64_t stamp, std::uint64_t sequence) {
  const auto& m = g.polar[target][static_cast<std::size_t>(site)];
  p.site_id(g.sites[static_cast<std::size_t>(site)].site_id);
  p.target_id(id);
  p.stamp_ns(stamp);
  p.sequence_number(sequence);
  p.range_m(m[0]);
  p.azimuth_rad(m[1]);
  p.elevation_rad(m[2]);
}

// A raw reader process, forked before this one touches DDS, that starts on go().
struct RawReader {
  pid_t pid = 0;
  std::string go_file, out;
  void go() const { std::ofstream(go_file) << "go\n"; }
};

RawReader fork_raw_reader(const Options& o, int domain, const Pki* pki, int batch,
                          const std::filesystem::path& work, const std::string& name) {
  RawReader r{0, (work / (name + ".go")).string(), (work / (name + ".json")).string()};
  r.pid = fork();
  if (r.pid == 0) _exit(raw_reader(o, domain, pki, batch, r.go_file, r.out));
  return r;
}

// One measurement of (a) and (b); `lost` gets the service's plots lost.
nlohmann::json measure(const Options& o, int batch, int raw_domain, int domain, const Pki* pki,
                       const RawReader& raw, const std::filesystem::path& work,
                       const std::string& name, std::uint64_t& lost) {
  namespace fs = std::filesystem;
  const int plots = plots_for(o, batch);
  // At least 16 samples in flight between acknowledgements.
  const int window = std::max(o.window, 16 * batch);
  const std::string& raw_out = raw.out;
  double raw_plots_per_s = 0, raw_p50 = 0, raw_p99 = 0;
  std::uint64_t raw_received = 0;
  raw.go();
  const pid_t child = raw.pid;
  {
    rdds::Participant participant(settings(o, raw_domain, pki, "bench"), "radreg-bench raw writer");
    auto* writer = plot_writer(participant, batch, plots);
    PlotWriter out(writer, batch);
    if (!rdds::wait_for_reader(writer, 20, nullptr))
      throw std::runtime_error("raw reader did not match");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    radreg::Plot p;
    p.site_id("A");
    p.range_m(100000);
    p.azimuth_rad(1);
    p.elevation_rad(0.1);
    std::uint64_t sequence = 0;
    const std::int64_t first = wall_ns();
    for (int i = 0; i < plots; ++i) {
      p.target_id(static_cast<std::uint64_t>(i % 100));
      p.sequence_number(++sequence);
      p.stamp_ns(first + i);
      out.add(p);
      if ((i + 1) % window == 0)
        writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    }
    p.sequence_number(++sequence);
    out.mark_end(p);
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(30, 0));
    paced(o.rate, o.latency_s, [&](std::int64_t i) {
      p.target_id(static_cast<std::uint64_t>(i % 100));
      p.sequence_number(++sequence);
      p.stamp_ns(wall_ns());
      out.add(p);
    });
    p.sequence_number(++sequence);
    out.mark_end(p);
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(30, 0));
    int status = 0;
    waitpid(child, &status, 0);
    const auto r = nlohmann::json::parse(std::ifstream(raw_out));
    raw_received = r["received"].get<std::uint64_t>();
    raw_plots_per_s =
        static_cast<double>(raw_received) /
        (static_cast<double>(r["last_receive_ns"].get<std::int64_t>() - first) * 1e-9);
    const auto lat = r["latencies_us"].get<std::vector<double>>();
    raw_p50 = percentile(lat, 0.5);
    raw_p99 = percentile(lat, 0.99);
  }

  // (b) the service.
  const fs::path config = work / (name + "-registrar.yaml");
  std::ofstream(config) << fmt::format(
      R"(version: 1
dds: {{domain: {}, shm_segment_mb: {}, shm_port_queue: {}{}}}
registrar: {{id: bench, expected_sites: [A, B], idle_flush_s: 5, plot_reader_depth: {},
  batch_reader_depth: {}}}
engine: {{estimator: relinearized, workers: 0, epoch_s: 0.01, pairing_tolerance_s: 0.001}}
publish: {{bias_period_s: 1, change_fraction: 0, target_bias: false, status_period_s: 0.02}}
)",
      domain, o.shm_mb, o.shm_queue,
      pki != nullptr ? ", security: " + pki->section("registrar") : std::string(),
      std::max(plots + 10, 1000), std::max(plots / batch + 10, 16));
  const std::string log = (work / (name + "-registrar.log")).string();
  const pid_t registrar = spawn_registrar(o, config.string(), log);
  double service_plots_per_s = 0, p50 = 0, p99 = 0;
  std::uint64_t accepted = 0;
  lost = 0;
  {
    // The sites write, a display reads: two identities when secure.
    rdds::Participant participant(settings(o, domain, pki, "bench"), "radreg-bench sites");
    rdds::Participant display(settings(o, domain, pki, "display"), "radreg-bench display");
    auto* sites = participant.writer(participant.sites_topic(), rdds::sites_writer_qos());
    auto* writer = plot_writer(participant, batch, plots);
    PlotWriter out(writer, batch);
    auto* bias = display.reader(display.bias_topic(), rdds::bias_reader_qos(10000));
    auto* status = display.reader(display.status_topic(), rdds::status_reader_qos());
    const Geometry g = paper_geometry(o.scenario, 100);
    announce_sites(g, sites, writer);
    std::uint64_t sequence[2] = {0, 0};
    radreg::Plot p;
    auto write_pair = [&](int target, std::int64_t stamp) {
      for (int s = 0; s < 2; ++s) {
        fill_plot(p, g, s, static_cast<std::size_t>(target), static_cast<std::uint64_t>(target),
                  stamp, ++sequence[s]);
        out.add(p);
      }
    };
    // Throughput: event time runs 10 us per pair, so 10 ms epochs of 1000 pairs close as we go.
    const std::int64_t base = wall_ns() - 600'000'000'000LL;
    const std::int64_t first = wall_ns();
    for (int i = 0; i < plots / 2; ++i) {
      write_pair(i % 100, base + 10'000LL * i);
      if ((2 * i + 2) % window == 0)
        writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    }
    out.flush();
    const std::uint64_t sent = static_cast<std::uint64_t>(plots / 2) * 2;
    radreg::RegistrarStatus st;
    fdds::SampleInfo info;
    std::int64_t done_ns = 0;
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < deadline && done_ns == 0) {
      while (status->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && st.accepted() >= sent) done_ns = wall_ns();
        accepted = st.accepted();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    service_plots_per_s =
        static_cast<double>(accepted) / (static_cast<double>(done_ns - first) * 1e-9);
    lost = sent - std::min(sent, accepted);

    // Latency: stamps are the write times; a plot is in the first estimate whose stamp is past it.
    std::this_thread::sleep_for(std::chrono::milliseconds(5300));  // let the idle flush pass
    radreg::BiasEstimate b;
    while (bias->take_next_sample(&b, &info) == ReturnCode_t::RETCODE_OK) {
    }
    std::vector<std::int64_t> written;
    std::vector<std::pair<std::int64_t, std::int64_t>> estimates;  // (stamp, received)
    std::atomic<bool> reading{true};
    std::thread receiver([&] {
      fdds::SampleInfo i2;
      radreg::BiasEstimate e;
      while (reading.load()) {
        while (bias->take_next_sample(&e, &i2) == ReturnCode_t::RETCODE_OK) {
          if (i2.valid_data) estimates.emplace_back(e.stamp_ns(), wall_ns());
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    });
    paced(o.rate / 2, o.latency_s, [&](std::int64_t i) {
      const std::int64_t now = wall_ns();
      written.push_back(now);
      write_pair(static_cast<int>(i % 100), now);
    });
    out.flush();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    reading = false;
    receiver.join();
    std::vector<double> lat;
    std::size_t e = 0;
    for (std::int64_t w : written) {
      while (e < estimates.size() && estimates[e].first <= w) ++e;
      if (e < estimates.size()) lat.push_back(static_cast<double>(estimates[e].second - w) * 1e-3);
    }
    p50 = percentile(lat, 0.5);
    p99 = percentile(lat, 0.99);
    // Acknowledged before the writer goes: deleting a writer whose large history is still
    // unacknowledged spun for minutes in Fast DDS 2.9 (heartbeat gaps against the release).
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(30, 0));
  }
  kill(registrar, SIGINT);
  int st = 0;
  waitpid(registrar, &st, 0);

  if (lost > 0) {
    fmt::print(stderr, "radreg-bench: {}: {} plots lost; registrar log kept in {}\n", name, lost,
               log);
  }
  return {{"raw_plots_per_s", raw_plots_per_s},
          {"raw_received", raw_received},
          {"service_plots_per_s", service_plots_per_s},
          {"ratio", service_plots_per_s / raw_plots_per_s},
          {"plots_lost", lost},
          {"batch", batch},
          {"plots", plots},
          {"latency_rate_plots_per_s", o.rate},
          {"latency_p50_us", p50},
          {"latency_p99_us", p99},
          {"raw_latency_p50_us", raw_p50},
          {"raw_latency_p99_us", raw_p99},
          {"epoch_s", 0.01},
          {"note",
           "service latency includes waiting for the 10 ms epoch to close (event time); with "
           "batches both latencies include waiting for the batch to fill"}};
}

// Plain (and with --secure, secure) measurements of one batch size.
nlohmann::json measure_batch(const Options& o, int batch, const RawReader& plain_reader,
                             const std::optional<RawReader>& secure_reader,
                             const std::optional<Pki>& pki, const std::filesystem::path& work,
                             std::uint64_t& lost) {
  const int domain = o.service_domain.value_or(o.domain + 1);
  const int secure_raw_domain = o.secure_domain.value_or(o.domain + 2);
  const int secure_domain = o.secure_service_domain.value_or(domain + 2);
  const std::string tag = fmt::format("batch{}-", batch);
  std::uint64_t plain_lost = 0, secure_lost = 0;
  nlohmann::json j =
      measure(o, batch, o.domain, domain, nullptr, plain_reader, work, tag + "plain", plain_lost);
  lost += plain_lost;
  if (!pki) return j;
  const nlohmann::json plain = j;
  const nlohmann::json secure = measure(o, batch, secure_raw_domain, secure_domain, &*pki,
                                        *secure_reader, work, tag + "secure", secure_lost);
  lost += secure_lost;
  const auto ratio = [&](const char* key) {
    return secure[key].get<double>() / plain[key].get<double>();
  };
  return {{"batch", batch},
          {"plain", plain},
          {"secure", secure},
          {"secure_over_plain",
           {{"raw_plots_per_s", ratio("raw_plots_per_s")},
            {"service_plots_per_s", ratio("service_plots_per_s")},
            {"raw_latency_p50_us", ratio("raw_latency_p50_us")},
            {"raw_latency_p99_us", ratio("raw_latency_p99_us")},
            {"latency_p50_us", ratio("latency_p50_us")},
            {"latency_p99_us", ratio("latency_p99_us")}}},
          {"security",
           "PKI-DH, Access-Permissions, AES-GCM-GMAC; governance of make-pki.sh (submessages "
           "and payloads encrypted, and whole RTPS messages: rtps_protection_kind ENCRYPT, the "
           "writers paced by a flow controller)"}};
}

int run_e2e(const Options& o) {
  namespace fs = std::filesystem;
  const fs::path work = fs::temp_directory_path() / fmt::format("radreg-bench-{}", getpid());
  fs::create_directories(work);
  // Every raw reader is forked now, before this process has DDS threads; each joins its domain
  // only when its measurement starts, so the batch sizes, measured in turn, share the domains.
  std::optional<Pki> pki;
  if (o.secure) pki = make_pki(work);
  const int secure_raw_domain = o.secure_domain.value_or(o.domain + 2);
  std::vector<RawReader> plain_readers;
  std::vector<std::optional<RawReader>> secure_readers;
  for (int batch : o.batches) {
    plain_readers.push_back(
        fork_raw_reader(o, o.domain, nullptr, batch, work, fmt::format("plain-raw-{}", batch)));
    secure_readers.emplace_back();
    if (pki)
      secure_readers.back() = fork_raw_reader(o, secure_raw_domain, &*pki, batch, work,
                                              fmt::format("secure-raw-{}", batch));
  }
  std::uint64_t lost = 0;
  nlohmann::json j;
  if (o.batches.size() == 1) {
    j = measure_batch(o, o.batches[0], plain_readers[0], secure_readers[0], pki, work, lost);
  } else {
    // One row per batch size: what the table of docs/measurements.md shows.
    nlohmann::json rows = nlohmann::json::array(), table = nlohmann::json::array();
    for (std::size_t k = 0; k < o.batches.size(); ++k) {
      if (k > 0) std::this_thread::sleep_for(std::chrono::seconds(1));  // the last one's leases
      const nlohmann::json m =
          measure_batch(o, o.batches[k], plain_readers[k], secure_readers[k], pki, work, lost);
      const nlohmann::json& plain = pki ? m["plain"] : m;
      table.push_back({{"batch", o.batches[k]},
                       {"raw_plots_per_s", plain["raw_plots_per_s"]},
                       {"service_plots_per_s", plain["service_plots_per_s"]},
                       {"service_over_raw", plain["ratio"]},
                       {"plots_lost", plain["plots_lost"]}});
      rows.push_back(m);
    }
    j = {{"table", table}, {"measurements", rows}};
  }
  fmt::print("{}\n", o.json ? j.dump() : j.dump(2));
  const bool ok = lost == 0;
  if (ok) fs::remove_all(work);
  return ok ? 0 : 1;
}

int run_soak(const Options& o) {
  namespace fs = std::filesystem;
  const fs::path work = fs::temp_directory_path() / fmt::format("radreg-soak-{}", getpid());
  fs::create_directories(work);
  const int domain = o.service_domain.value_or(o.domain + 1);
  const fs::path config = work / "registrar.yaml";
  std::ofstream(config) << fmt::format(R"(version: 1
dds: {{domain: {}, shm_segment_mb: {}, shm_port_queue: {}}}
registrar: {{id: soak, expected_sites: [A, B], idle_flush_s: 5, plot_reader_depth: 100000}}
engine: {{estimator: relinearized, workers: 0, epoch_s: 1, target_timeout_s: {}}}
publish: {{bias_period_s: 1, change_fraction: 0, target_bias: false, status_period_s: 1}}
)",
                                       domain, o.shm_mb, o.shm_queue, o.target_timeout_s);
  const std::string log = (work / "registrar.log").string();
  const pid_t registrar = spawn_registrar(o, config.string(), log);
  std::uint64_t sent = 0;
  radreg::RegistrarStatus last;
  bool have_status = false;
  nlohmann::json samples = nlohmann::json::array();
  long rss_start = -1, rss_end = -1;
  {
    rdds::Participant participant(settings(o, domain), "radreg-bench soak sites");
    auto* sites = participant.writer(participant.sites_topic(), rdds::sites_writer_qos());
    auto* writer = participant.writer(participant.plots_topic(), rdds::plots_writer_qos(100000));
    auto* status = participant.reader(participant.status_topic(), rdds::status_reader_qos());
    const Geometry g = paper_geometry(o.scenario, o.targets);
    announce_sites(g, sites, writer);
    const auto take_status = [&] {
      radreg::RegistrarStatus st;
      fdds::SampleInfo info;
      while (status->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) {
          last = st;
          have_status = true;
        }
      }
    };
    // Every 10 ms a burst of pairs, stamped now (event time = wall time). Slot t of the target
    // population carries id t + (generation << 32), the generation advancing every lifetime
    // (the slots staggered), so that ids fall silent and are evicted all the time.
    std::uint64_t sequence[2] = {0, 0};
    radreg::Plot p;
    const double total_s = o.minutes * 60.0;
    const double per_tick = o.soak_rate / 2.0 / 100.0;  // pairs per 10 ms
    const auto start = Clock::now();
    const std::int64_t start_ns = wall_ns();
    double owed = 0.0;
    std::uint64_t next_target = 0;
    auto next_sample = start + std::chrono::seconds(30);
    for (std::int64_t tick = 0;; ++tick) {
      const auto when = start + std::chrono::milliseconds(10 * tick);
      if (when > start + std::chrono::duration<double>(total_s)) break;
      std::this_thread::sleep_until(when);
      owed += per_tick;
      const std::int64_t now = wall_ns();
      const double elapsed_s = static_cast<double>(now - start_ns) * 1e-9;
      for (; owed >= 1.0; owed -= 1.0) {
        const std::uint64_t slot = next_target++ % static_cast<std::uint64_t>(o.targets);
        const auto generation = static_cast<std::uint64_t>(
            (elapsed_s +
             o.target_lifetime_s * static_cast<double>(slot) / static_cast<double>(o.targets)) /
            o.target_lifetime_s);
        for (int s = 0; s < 2; ++s) {
          fill_plot(p, g, s, slot, slot + (generation << 32), now, ++sequence[s]);
          writer->write(&p);
          ++sent;
        }
      }
      if (Clock::now() >= next_sample) {
        next_sample += std::chrono::seconds(30);
        take_status();
        const long rss = rss_kib(registrar);
        if (rss_start < 0 && elapsed_s >= o.warmup_s) rss_start = rss;
        samples.push_back({{"t_s", std::round(elapsed_s)},
                           {"rss_kib", rss},
                           {"sent", sent},
                           {"accepted", have_status ? last.accepted() : 0},
                           {"active_targets", have_status ? last.active_targets() : 0},
                           {"evicted_targets", have_status ? last.evicted_targets() : 0}});
        fmt::print(stderr,
                   "radreg-bench soak: {:.0f} s of {:.0f}: {} plots sent, {} accepted, {} active "
                   "targets, {} evicted, registrar RSS {} KiB\n",
                   elapsed_s, total_s, sent, have_status ? last.accepted() : 0,
                   have_status ? last.active_targets() : 0,
                   have_status ? last.evicted_targets() : 0, rss);
      }
    }
    rss_end = rss_kib(registrar);
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(60, 0));
    const auto deadline = Clock::now() + std::chrono::seconds(30);
    while (Clock::now() < deadline) {
      take_status();
      if (have_status && last.received() >= sent) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
  kill(registrar, SIGINT);
  int st = 0;
  waitpid(registrar, &st, 0);
  const std::uint64_t accepted = have_status ? last.accepted() : 0;
  const std::uint64_t lost = sent - std::min(sent, accepted);
  const double growth =
      rss_start > 0 ? static_cast<double>(rss_end - rss_start) / static_cast<double>(rss_start)
                    : std::nan("");
  nlohmann::json j = {{"minutes", o.minutes},
                      {"rate_plots_per_s", o.soak_rate},
                      {"targets", o.targets},
                      {"target_lifetime_s", o.target_lifetime_s},
                      {"target_timeout_s", o.target_timeout_s},
                      {"plots_sent", sent},
                      {"plots_accepted", accepted},
                      {"plots_lost", lost},
                      {"evicted_targets", have_status ? last.evicted_targets() : 0},
                      {"rss_kib_after_warmup", rss_start},
                      {"rss_kib_end", rss_end},
                      {"rss_growth", growth},
                      {"warmup_s", o.warmup_s},
                      {"samples", samples}};
  fmt::print("{}\n", o.json ? j.dump() : j.dump(2));
  if (lost == 0) {
    fs::remove_all(work);
  } else {
    fmt::print(stderr, "radreg-bench soak: {} plots lost; registrar log kept in {}\n", lost, log);
  }
  return lost == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"radreg-bench: end-to-end benchmarks of the radreg service"};
  Options o;
  auto* e2e =
      cli.add_subcommand("e2e", "raw Fast DDS vs site -> registrar, throughput and latency");
  e2e->add_option("--domain", o.domain, "DDS domain of the raw test")->capture_default_str();
  e2e->add_option("--service-domain", o.service_domain,
                  "DDS domain of the service test (default: --domain + 1)");
  e2e->add_option("--scenario", o.scenario, "scenario whose first two sites the sites play")
      ->capture_default_str();
  e2e->add_option("--plots", o.plots, "plots in each throughput test")->capture_default_str();
  e2e->add_option("--rate", o.rate, "plots/s in the latency tests")->capture_default_str();
  e2e->add_option("--latency-seconds", o.latency_s, "duration of each latency test")
      ->capture_default_str();
  e2e->add_option("--registrar", o.registrar,
                  "radreg-registrar binary (default: next to this one)");
  e2e->add_flag("--json", o.json, "one JSON object on stdout");
  e2e->add_option("--window", o.window,
                  "throughput tests: wait for acknowledgements every this many plots")
      ->capture_default_str();
  e2e->add_option("--shm-mb", o.shm_mb, "shared-memory segment size (0: Fast DDS default)")
      ->capture_default_str();
  e2e->add_option("--shm-queue", o.shm_queue, "shared-memory port queue (messages)")
      ->capture_default_str();
  e2e->add_option("--reader-depth", o.reader_depth, "raw reader history (samples)")
      ->capture_default_str();
  e2e->add_option("--batch", o.batches,
                  "plots per DDS sample, one or more (e.g. 1,16,256): 1 sends Plot samples on "
                  "radreg/plots, more PlotBatch samples on radreg/plot_batches; each size is "
                  "measured raw and through the service, with --plots x max(1, N/8) plots")
      ->delimiter(',')
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  e2e->add_flag("--secure", o.secure, "measure again with DDS-Security and report secure / plain");
  e2e->add_option("--secure-domain", o.secure_domain,
                  "with --secure: DDS domain of the secure raw test (default: --domain + 2)");
  e2e->add_option("--secure-service-domain", o.secure_service_domain,
                  "with --secure: DDS domain of the secure service test (default: service + 2)");
  auto* soak = cli.add_subcommand(
      "soak", "a long run at a fixed rate through the registrar: RSS over time, plots lost");
  soak->add_option("--domain", o.domain, "DDS domain - 1 (the run uses --domain + 1)")
      ->capture_default_str();
  soak->add_option("--minutes", o.minutes, "duration")->capture_default_str();
  soak->add_option("--rate", o.soak_rate, "plots/s (two sites)")->capture_default_str();
  soak->add_option("--targets", o.targets, "targets in the air at once")->capture_default_str();
  soak->add_option("--target-lifetime-s", o.target_lifetime_s,
                   "each target's id is replaced by a new one after this long")
      ->capture_default_str();
  soak->add_option("--target-timeout-s", o.target_timeout_s, "the registrar's target_timeout_s")
      ->capture_default_str();
  soak->add_option("--warmup-s", o.warmup_s, "RSS growth is measured from this time on")
      ->capture_default_str();
  soak->add_option("--registrar", o.registrar,
                   "radreg-registrar binary (default: next to this one)");
  soak->add_option("--scenario", o.scenario, "scenario whose first two sites the sites play")
      ->capture_default_str();
  soak->add_flag("--json", o.json, "one JSON object on stdout");
  radreg::bench::CapacityOptions cap;
  auto* capacity = cli.add_subcommand(
      "capacity",
      "whether one registrar keeps up with a simulated network in real time (N sites scanning "
      "every 4-12 s, M targets each seen by 2-4 of them, plots in batches)");
  capacity->add_option("--sites", cap.sites, "numbers of sites, e.g. 16,64")
      ->delimiter(',')
      ->check(CLI::Range(2, 256))
      ->capture_default_str();
  capacity->add_option("--targets", cap.targets, "numbers of targets, e.g. 1000,10000")
      ->delimiter(',')
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  capacity->add_option("--seconds", cap.seconds, "each network runs this long (real time)")
      ->check(CLI::Range(5.0, 86400.0))
      ->capture_default_str();
  capacity->add_option("--warmup-s", cap.warmup_s, "CPU and RSS are measured from this time on")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  capacity->add_option("--workers", cap.workers, "the registrar's engine.workers")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  capacity
      ->add_option("--shards", cap.shards,
                   "registrar layouts, e.g. 0,2,4: 0 = one whole registrar, N = N shard "
                   "registrars (--shard I/N) and their fusion node (--fuse N)")
      ->delimiter(',')
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  capacity->add_flag("--change-detection", cap.change_detection,
                     "the registrar's engine.change_detection on (window and threshold as "
                     "shipped): its cost per epoch");
  capacity->add_option("--domain", cap.domain, "DDS domain")->capture_default_str();
  capacity->add_option("--registrar", cap.registrar,
                       "radreg-registrar binary (default: next to this one)");
  capacity->add_flag("--json", cap.json, "one JSON object on stdout");
  cli.require_subcommand(1);
  CLI11_PARSE(cli, argc, argv);
  // stdout is the JSON; the adapter's log (security, Fast DDS) goes to stderr, warnings up.
  spdlog::set_default_logger(spdlog::stderr_color_mt("radreg-bench"));
  spdlog::set_level(spdlog::level::warn);
  if (o.registrar.empty()) {
    o.registrar =
        (std::filesystem::canonical("/proc/self/exe").parent_path() / "radreg-registrar").string();
  }
  if (cap.registrar.empty()) cap.registrar = o.registrar;
  if (capacity->parsed() && cap.warmup_s >= cap.seconds) {
    fmt::print(stderr, "radreg-bench capacity: --warmup-s must be below --seconds\n");
    return 2;
  }
  try {
    if (capacity->parsed()) return radreg::bench::run_capacity(cap);
    return soak->parsed() ? run_soak(o) : run_e2e(o);
  } catch (const std::exception& e) {
    fmt::print(stderr, "radreg-bench: {}\n", e.what());
    return 1;
  }
}
