#include "radreg/sim/replay.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_file.hpp"
#include "radreg/sim/statistics.hpp"

namespace radreg::sim {

ReplaySites load_replay_sites(const std::string& path) {
  const config::YamlField root = config::YamlField::load_file(path);
  root.only_keys({"version", "name", "description", "atmosphere", "date", "sites"});
  root["version"].integer_in(1, 1);
  ReplaySites out;
  Eigen::VectorXd truth;
  bool every_bias = true;
  std::set<core::SiteId> ids;
  config::SiteWeather weather;
  if (auto a = root.optional("atmosphere")) weather = config::read_atmosphere(*a);
  if (auto d = root.optional("date")) out.date_ns = d->utc_date_ns();
  for (const config::YamlField& f : root["sites"].sequence()) {
    const ScenarioSite s = parse_scenario_site(f, false, weather, {"sac", "sic", "cat021_edition"});
    if (f.has("sac") != f.has("sic")) f.fail("a site's sac and sic come together");
    if (f.has("sac")) {
      out.asterix.push_back(ReplaySites::AsterixId{
          static_cast<std::uint8_t>(f["sac"].integer_in(0, 255)),
          static_cast<std::uint8_t>(f["sic"].integer_in(0, 255)),
          f.has("cat021_edition") ? f["cat021_edition"].one_of({"2", "0.23", "0.26"}) : "2"});
    } else {
      out.asterix.emplace_back();
    }
    if (!ids.insert(s.descriptor.site_id).second)
      f["id"].fail("duplicate site id \"" + s.descriptor.site_id + "\"");
    out.sites.push_back(s.descriptor);
    every_bias = every_bias && f.has("bias");
    truth.conservativeResize(truth.size() + core::kBiasPerSite);
    truth.tail<core::kBiasPerSite>() = core::bias_vector_of(s.true_bias);
  }
  if (every_bias) out.truth = truth;
  return out;
}

namespace {

RunReplay replay_one(const ReplaySites& sites, int run, const std::vector<core::Plot>& plots,
                     const core::RegistrarConfig& engine) {
  RunReplay out;
  out.run = run;
  out.plots = plots.size();
  core::RegistrarConfig c = engine;
  c.per_target_estimates = false;
  core::Registrar registrar(c, [&](const core::EpochEstimate& e) { out.epochs.push_back(e); });
  for (const auto& d : sites.sites) registrar.register_site(d);
  for (const core::Plot& p : plots) registrar.submit(p);
  registrar.flush();
  out.counters = registrar.counters();
  return out;
}

}  // namespace

std::vector<RunReplay> replay_runs(const ReplaySites& sites,
                                   const std::map<int, std::vector<core::Plot>>& runs,
                                   const core::RegistrarConfig& engine,
                                   const ReplayOptions& options) {
  std::vector<const std::pair<const int, std::vector<core::Plot>>*> order;
  for (const auto& entry : runs) order.push_back(&entry);
  std::vector<RunReplay> results(order.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> finished{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t i = next++; i < order.size(); i = next++) {
      try {
        if (options.cancel != nullptr && options.cancel->load()) throw Cancelled(finished.load());
        results[i] = replay_one(sites, order[i]->first, order[i]->second, engine);
        const int f = ++finished;
        if (options.progress) options.progress(f, static_cast<int>(order.size()));
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = order.size();
      }
    }
  };
  const int threads = std::max(
      1, std::min(options.threads, static_cast<int>(std::max<std::size_t>(1, order.size()))));
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  pool.clear();
  if (failure) std::rethrow_exception(failure);
  return results;
}

ReplayStatistics replay_statistics(const std::vector<RunReplay>& runs,
                                   const Eigen::VectorXd& truth) {
  std::set<std::int64_t> epochs;
  for (const RunReplay& r : runs) {
    for (const auto& e : r.epochs) epochs.insert(e.epoch_index);
  }
  ReplayStatistics s;
  s.epochs.assign(epochs.begin(), epochs.end());
  const auto n = static_cast<Eigen::Index>(s.epochs.size());
  s.rmse = Eigen::MatrixXd::Zero(n, truth.size());
  s.mean_nees = Eigen::VectorXd::Zero(n);
  s.runs = Eigen::VectorXd::Zero(n);
  for (const RunReplay& r : runs) {
    std::size_t at = 0;
    const core::EpochEstimate* current = nullptr;
    for (Eigen::Index i = 0; i < n; ++i) {
      while (at < r.epochs.size() &&
             r.epochs[at].epoch_index <= s.epochs[static_cast<std::size_t>(i)])
        current = &r.epochs[at++];
      if (current == nullptr || current->fused.bias.size() != truth.size()) continue;
      const Eigen::VectorXd error = current->fused.bias - truth;
      s.rmse.row(i) += error.cwiseAbs2().transpose();
      s.mean_nees[i] += nees(error, current->fused.covariance);
      s.runs[i] += 1.0;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (s.runs[i] == 0) continue;
    s.rmse.row(i) = (s.rmse.row(i) / s.runs[i]).cwiseSqrt();
    s.mean_nees[i] /= s.runs[i];
  }
  return s;
}

}  // namespace radreg::sim
