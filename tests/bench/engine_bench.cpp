// radreg-bench-engine: the engine's hot paths. Run it on an idle machine:
//   build/release/bin/radreg-bench-engine --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// pair_update/2_sites is one pair update: Z', H', R built from two plots plus one per-target
// filter update (the default, relinearized, information form).

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "radreg/core/elevation_of_height.hpp"
#include "radreg/core/observation.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/core/target_filter.hpp"

namespace radreg::core {
namespace {

SiteDescriptor make_site(int i) {
  SiteDescriptor d;
  d.site_id = fmt::format("S{}", i);
  d.lat_deg = 57.0 + 0.9 * (i % 3);
  d.lon_deg = 10.0 + 1.1 * (i / 3);
  d.height_m = 50.0 + 10 * i;
  d.sigma_range_m = 150;
  d.sigma_azimuth_rad = 0.001;
  d.sigma_elevation_rad = 0.0015;
  return d;
}

// With `gain_and_time`, every site estimates its range gain and time bias too (issue 20).
struct Network {
  explicit Network(int site_count, bool gain_and_time = false) {
    std::vector<BiasModel> models;
    for (int i = 0; i < site_count; ++i) {
      SiteDescriptor d = make_site(i);
      if (gain_and_time) d.bias_model = BiasModel{0b11111};
      models.push_back(d.bias_model);
      sites.push_back(std::make_unique<SiteModel>(d, i));
    }
    prior = make_prior({}, {2000.0, 1.0, 1.0, 1.0, 1.0}, models);
  }
  // Measurements of one random aircraft by every site.
  std::vector<Eigen::Vector3d> measure(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> lat(57.2, 58.6), lon(10.2, 12.5), h(3000, 12000);
    const Eigen::Vector3d x =
        geodetic_to_ecef({lat(rng) * kDegToRad, lon(rng) * kDegToRad, h(rng)});
    std::vector<Eigen::Vector3d> m;
    for (const auto& s : sites) m.push_back(enu_to_polar(s->frame.ecef_to_enu(x)));
    return m;
  }
  std::vector<std::unique_ptr<SiteModel>> sites;
  Prior prior;
};

void pair_update(benchmark::State& state, int site_count, bool gain_and_time) {
  const Network net(site_count, gain_and_time);
  // An aircraft's speed, for the time bias's column.
  const Eigen::Vector3d velocity =
      gain_and_time ? Eigen::Vector3d(180, -120, 2) : Eigen::Vector3d::Zero();
  std::mt19937_64 rng(1);
  std::vector<std::array<SiteMeasurement, 2>> pairs;
  for (int i = 0; i < 1024; ++i) {
    const auto m = net.measure(rng);
    const int a = i % site_count,
              b = (i * 7 + 1) % site_count == a ? (a + 1) % site_count : (i * 7 + 1) % site_count;
    pairs.push_back(
        {SiteMeasurement{net.sites[static_cast<std::size_t>(std::min(a, b))].get(),
                         m[static_cast<std::size_t>(std::min(a, b))],
                         polar_bias(Eigen::Vector3d(100, 1e-3, 2e-3)), 0.0, velocity, 0.0},
         SiteMeasurement{net.sites[static_cast<std::size_t>(std::max(a, b))].get(),
                         m[static_cast<std::size_t>(std::max(a, b))],
                         polar_bias(Eigen::Vector3d(-50, 2e-3, 1e-3)), 0.0, velocity, 0.0}});
  }
  TargetFilter filter(EstimatorKind::relinearized, net.prior);
  PairObservation obs;
  std::size_t i = 0;
  for (auto _ : state) {
    build_co_observation<2>(pairs[i], obs);
    filter.apply(obs);
    i = (i + 1) & 1023;
  }
  benchmark::DoNotOptimize(filter.co_observations_applied());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(pair_update, 2_sites, 2, false);
BENCHMARK_CAPTURE(pair_update, 8_sites, 8, false);
BENCHMARK_CAPTURE(pair_update, 2_sites_gain_time, 2, true);
BENCHMARK_CAPTURE(pair_update, 8_sites_gain_time, 8, true);

// A 2D radar's plot: the elevation derived from the target's height (issue 20), against the
// cost of one pair update above.
void elevation_from_height(benchmark::State& state) {
  const SiteFrame frame(Geodetic{0.84, 0.19, 520.0});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> range(20e3, 250e3), azimuth(0.0, 6.28),
      height(3000.0, 12000.0);
  std::vector<Eigen::Vector3d> plots(1024);
  for (auto& p : plots) p = {range(rng), azimuth(rng), height(rng)};
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const auto& p = plots[i];
    sum += elevation_of_height(frame, p[0], p[1], p[2]).value_or(0.0);
    i = (i + 1) & 1023;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(elevation_from_height)->Name("elevation_of_height/2d_plot");

// The same, with the paper's Kalman filter in covariance form.
void pair_update_paper(benchmark::State& state) {
  const Network net(2);
  std::mt19937_64 rng(1);
  std::vector<std::array<SiteMeasurement, 2>> pairs;
  for (int i = 0; i < 1024; ++i) {
    const auto m = net.measure(rng);
    pairs.push_back({SiteMeasurement{net.sites[0].get(), m[0], BiasVector::Zero()},
                     SiteMeasurement{net.sites[1].get(), m[1], BiasVector::Zero()}});
  }
  TargetFilter filter(EstimatorKind::paper, net.prior);
  PairObservation obs;
  std::size_t i = 0;
  for (auto _ : state) {
    build_co_observation<2>(pairs[i], obs);
    filter.apply(obs);
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(pair_update_paper)->Name("pair_update_paper/2_sites");

// 256 targets, each seen by all of the network's sites at once.
std::vector<std::vector<SiteMeasurement>> all_sites_groups(const Network& net) {
  std::mt19937_64 rng(1);
  std::vector<std::vector<SiteMeasurement>> groups;
  for (int i = 0; i < 256; ++i) {
    const auto m = net.measure(rng);
    std::vector<SiteMeasurement> g;
    for (std::size_t s = 0; s < net.sites.size(); ++s)
      g.push_back({net.sites[s].get(), m[s], BiasVector::Zero()});
    groups.push_back(g);
  }
  return groups;
}

// One target seen by all 8 sites at once: 7 correlated differences.
void group_update_8_sites(benchmark::State& state) {
  const Network net(8);
  const auto groups = all_sites_groups(net);
  TargetFilter filter(EstimatorKind::relinearized, net.prior);
  GroupObservation obs;
  std::size_t i = 0;
  for (auto _ : state) {
    build_co_observation<Eigen::Dynamic>(groups[i], obs);
    filter.apply(obs);
    i = (i + 1) & 255;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(group_update_8_sites)->Name("group_update/8_sites");

// The same groups with the target's position eliminated (what the relinearized engine uses).
void group_information_8_sites(benchmark::State& state) {
  const Network net(8);
  const auto groups = all_sites_groups(net);
  TargetFilter filter(EstimatorKind::relinearized, net.prior);
  GroupInformation group;
  std::size_t i = 0;
  for (auto _ : state) {
    build_group_information(groups[i], group);
    filter.apply(group);
    i = (i + 1) & 255;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(group_information_8_sites)->Name("group_information/8_sites");

// Eq. 10-11 over N targets (2 sites): one fusion per iteration, items = targets fused.
void fusion(benchmark::State& state) {
  const Network net(2);
  std::mt19937_64 rng(2);
  const auto targets = static_cast<int>(state.range(0));
  std::vector<TargetFilter> filters(static_cast<std::size_t>(targets),
                                    TargetFilter(EstimatorKind::relinearized, net.prior));
  PairObservation obs;
  for (auto& f : filters) {
    for (int k = 0; k < 3; ++k) {
      const auto m = net.measure(rng);
      const SiteMeasurement two[] = {{net.sites[0].get(), m[0], BiasVector::Zero()},
                                     {net.sites[1].get(), m[1], BiasVector::Zero()}};
      build_co_observation<2>(two, obs);
      f.apply(obs);
    }
  }
  const Information prior_info = net.prior.information();
  for (auto _ : state) {
    Information total = prior_info;
    for (const auto& f : filters) f.add_fusion_terms(total);
    benchmark::DoNotOptimize(solve_information(total, net.prior.fixed));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * targets);
}
BENCHMARK(fusion)->Name("fusion/targets")->RangeMultiplier(10)->Range(10, 10000);

// The whole Registrar: validation, pairing, sharded filters, fusion once per epoch. A stream of
// ~100k plots from 2 sites; items = plots. Args: targets, workers.
void registrar_throughput(benchmark::State& state) {
  const auto targets = static_cast<int>(state.range(0));
  const auto workers = static_cast<int>(state.range(1));
  const Network net(2);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise;
  const int steps = std::max(2, 50000 / targets);
  std::vector<Plot> plots;
  std::vector<std::vector<Eigen::Vector3d>> where;
  for (int t = 0; t < targets; ++t) where.push_back(net.measure(rng));
  std::uint64_t seq[2] = {0, 0};
  for (int k = 1; k <= steps; ++k) {
    for (int s = 0; s < 2; ++s) {
      for (int t = 0; t < targets; ++t) {
        const Eigen::Vector3d& m = where[static_cast<std::size_t>(t)][static_cast<std::size_t>(s)];
        plots.push_back({fmt::format("S{}", s), static_cast<TargetId>(t),
                         static_cast<std::int64_t>(k) * 1'000'000'000, ++seq[s],
                         m[0] + 150 * noise(rng), m[1] + 1e-3 * noise(rng),
                         m[2] + 1.5e-3 * noise(rng)});
      }
    }
  }
  RegistrarConfig cfg;
  cfg.workers = workers;
  cfg.epoch_offset_ns = -500'000'000;
  cfg.per_target_estimates = false;
  for (auto _ : state) {
    Registrar reg(cfg, nullptr);
    reg.register_site(make_site(0));
    reg.register_site(make_site(1));
    for (const Plot& p : plots) reg.submit(p);
    reg.flush();
    benchmark::DoNotOptimize(reg.latest());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * plots.size()));
  state.counters["targets"] = targets;
  state.counters["workers"] = workers;
}
BENCHMARK(registrar_throughput)
    ->Name("registrar/plots")
    ->ArgNames({"targets", "workers"})
    ->Args({10, 0})
    ->Args({100, 0})
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Args({10000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Per plot, the Registrar with `sites` sites that all see every target, scanning once a second,
// site s `offset_ms` * s after site 0 (0: synchronous plots; else aligned, alignment.hpp).
// ~50k plots; items = plots. Compare 16 sites with 2, and offset 400 ms with 0, in one run.
void registrar_network(benchmark::State& state) {
  const auto sites = static_cast<int>(state.range(0));
  const auto offset_ms = state.range(1);
  const int targets = 20;
  const Network net(sites);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise;
  const int steps = std::max(2, 50000 / (targets * sites));
  std::vector<std::vector<Eigen::Vector3d>> where;
  for (int t = 0; t < targets; ++t) where.push_back(net.measure(rng));
  std::vector<Plot> plots;
  std::vector<std::uint64_t> seq(static_cast<std::size_t>(sites), 0);
  for (int k = 1; k <= steps; ++k) {
    for (int s = 0; s < sites; ++s) {
      for (int t = 0; t < targets; ++t) {
        const Eigen::Vector3d& m = where[static_cast<std::size_t>(t)][static_cast<std::size_t>(s)];
        plots.push_back({fmt::format("S{}", s), static_cast<TargetId>(t),
                         static_cast<std::int64_t>(k) * 1'000'000'000 + s * offset_ms * 1'000'000,
                         ++seq[static_cast<std::size_t>(s)], m[0] + 150 * noise(rng),
                         m[1] + 1e-3 * noise(rng), m[2] + 1.5e-3 * noise(rng)});
      }
    }
  }
  std::stable_sort(plots.begin(), plots.end(),
                   [](const Plot& a, const Plot& b) { return a.stamp_ns < b.stamp_ns; });
  RegistrarConfig cfg;
  cfg.epoch_offset_ns = -500'000'000;
  cfg.per_target_estimates = false;
  for (auto _ : state) {
    Registrar reg(cfg, nullptr);
    for (int s = 0; s < sites; ++s) {
      SiteDescriptor d = make_site(s);
      d.scan_period_s = 1.0;
      reg.register_site(d);
    }
    for (const Plot& p : plots) reg.submit(p);
    reg.flush();
    benchmark::DoNotOptimize(reg.latest());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * plots.size()));
  state.counters["sites"] = sites;
  state.counters["offset_ms"] = static_cast<double>(offset_ms);
}
BENCHMARK(registrar_network)
    ->Name("registrar/network")
    ->ArgNames({"sites", "offset_ms"})
    ->Args({2, 0})
    ->Args({2, 400})
    ->Args({16, 0})
    ->Args({16, 40})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace radreg::core

BENCHMARK_MAIN();
