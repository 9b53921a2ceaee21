#include "report.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>
#include <vector>

#include "radreg/sim/csv_formats.hpp"
#include "radreg/sim/statistics.hpp"

namespace radreg::sim {
namespace {

nlohmann::json series(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) {
      a.push_back(v[i]);
    } else {
      a.push_back(nullptr);
    }
  }
  return a;
}

Eigen::VectorXd rmse_series(const EstimateStatistics& s, int column, int steps) {
  Eigen::VectorXd v(steps);
  for (int k = 1; k <= steps; ++k) v[k - 1] = s.rmse(k, column);
  return v;
}

Eigen::VectorXd nees_series(const EstimateStatistics& s, int steps) {
  Eigen::VectorXd v(steps);
  for (int k = 1; k <= steps; ++k) v[k - 1] = s.mean_nees(k);
  return v;
}

}  // namespace

void write_summary_json(const std::filesystem::path& file, const RunInfo& info,
                        const MonteCarloResult& r) {
  nlohmann::json j;
  j["scenario"] = info.scenario;
  j["estimator"] = info.estimator;
  j["runs"] = info.runs;
  j["seed"] = info.seed;
  j["steps"] = r.steps;
  j["sites"] = r.sites;
  nlohmann::json rmse, crlb, nees;
  for (const auto& e : r.estimates) {
    nlohmann::json per_site;
    for (std::size_t i = 0; i < r.sites.size(); ++i) {
      for (int c = 0; c < core::kBiasPerSite; ++c) {
        per_site[r.sites[i]][std::string(component_name(c))] =
            series(rmse_series(e, core::kBiasPerSite * static_cast<int>(i) + c, r.steps));
      }
    }
    rmse[e.name] = per_site;
    nees[e.name] = series(nees_series(e, r.steps));
  }
  for (std::size_t i = 0; i < r.sites.size(); ++i) {
    for (int c = 0; c < core::kBiasPerSite; ++c) {
      crlb[r.sites[i]][std::string(component_name(c))] =
          series(r.crlb.col(core::kBiasPerSite * static_cast<int>(i) + c));
    }
  }
  j["rmse"] = rmse;
  j["crlb"] = crlb;
  j["nees"] = nees;
  const auto band = nees_band(r.estimated_dimension, info.runs);
  j["nees_band_95"] = {band.first, band.second};
  nlohmann::json steps = nlohmann::json::array();
  for (const StepReport& step : r.steps_seen) {
    const StepSummary s = summarize(step);
    steps.push_back({{"site", step.site},
                     {"t_s", step.t_s},
                     {"detected_runs", s.detected},
                     {"missed_runs", s.missed},
                     {"detection_delay_s", {{"median", s.delay_median_s}, {"p95", s.delay_p95_s}}},
                     {"reconverged_within_2sd_after_s",
                      {{"median", s.reconverged_median_s}, {"p95", s.reconverged_p95_s}}}});
  }
  j["bias_steps"] = steps;
  j["false_alarms"] = r.false_alarms;
  j["runs_with_false_alarm"] = r.runs_with_false_alarm;
  j["event_hours"] = r.event_hours;
  j["false_alarms_per_site_day"] = r.false_alarms_per_site_day();
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << j.dump(1) << '\n';
}

void write_rmse_csv(const std::filesystem::path& file, const RunInfo& info,
                    const MonteCarloResult& r) {
  auto out = fmt::output_file(file.string());
  out.print("estimator,estimate,site,component,k,rmse,crlb\n");
  for (const auto& e : r.estimates) {
    for (std::size_t i = 0; i < r.sites.size(); ++i) {
      for (int c = 0; c < core::kBiasPerSite; ++c) {
        const int col = core::kBiasPerSite * static_cast<int>(i) + c;
        for (int k = 1; k <= r.steps; ++k) {
          out.print("{},{},{},{},{},{:.9g},{:.9g}\n", info.estimator, e.name, r.sites[i],
                    component_name(c), k, e.rmse(k, col), r.crlb(k - 1, col));
        }
      }
    }
  }
}

std::vector<std::filesystem::path> draw_figures(const std::filesystem::path& dir,
                                                const RunInfo& info, const MonteCarloResult& r) {
  namespace fs = std::filesystem;
  const fs::path data_dir = dir / "figure-data";
  fs::create_directories(data_dir);
  std::vector<fs::path> pngs;
  std::string script =
      "set terminal pngcairo size 1500,450 font ',10'\nset datafile missing 'nan'\n";
  const char* labels[] = {"range bias RMSE (m)", "azimuth bias RMSE (rad)",
                          "elevation bias RMSE (rad)", "range gain RMSE", "time bias RMSE (s)"};
  for (std::size_t i = 0; i < r.sites.size(); ++i) {
    // One panel per parameter the site estimates (a bound above 0 at the end); the polar offsets
    // always, as before (a fixed one is an empty panel).
    std::vector<int> shown;
    for (int c = 0; c < core::kBiasPerSite; ++c) {
      const int col = core::kBiasPerSite * static_cast<int>(i) + c;
      if (c < core::kPolarParameters || r.crlb(r.steps - 1, col) > 0.0) shown.push_back(c);
    }
    const fs::path data = data_dir / fmt::format("rmse_{}.dat", r.sites[i]);
    {
      auto out = fmt::output_file(data.string());
      for (int k = 1; k <= r.steps; ++k) {
        out.print("{}", k);
        for (int c : shown) {
          const int col = core::kBiasPerSite * static_cast<int>(i) + c;
          out.print(" {:.9g}", r.crlb(k - 1, col));
          for (const auto& e : r.estimates) out.print(" {:.9g}", e.rmse(k, col));
        }
        out.print("\n");
      }
    }
    const fs::path png = dir / fmt::format("rmse_{}.png", r.sites[i]);
    pngs.push_back(png);
    const int per_component = 1 + static_cast<int>(r.estimates.size());
    script += fmt::format(
        "set output '{}'\nset multiplot layout 1,{} title '{} — site {} ({}, {} runs)'\n",
        png.string(), shown.size(), info.scenario, r.sites[i], info.estimator, info.runs);
    script += "set logscale y\nset grid\nset key top right\nset xlabel 'k (step)'\n";
    for (std::size_t n = 0; n < shown.size(); ++n) {
      const int c = shown[n];
      const int base = 2 + static_cast<int>(n) * per_component;
      script += fmt::format(
          "set ylabel '{}'\nplot '{}' using 1:{} with lines lw 2 dt 2 lc rgb 'black' title 'CRLB'",
          labels[c], data.string(), base);
      for (std::size_t e = 0; e < r.estimates.size(); ++e) {
        const bool fused = e == 0;
        script += fmt::format(", '' using 1:{} with lines lw {} title '{}'", base + 1 + e,
                              fused ? 3 : 1, r.estimates[e].name);
      }
      script += "\n";
    }
    script += "unset multiplot\nunset logscale y\n";
  }
  const fs::path nees_data = data_dir / "nees.dat";
  {
    auto out = fmt::output_file(nees_data.string());
    for (int k = 1; k <= r.steps; ++k) {
      out.print("{} {:.9g}\n", k, r.fused().mean_nees(k));
    }
  }
  const auto band = nees_band(r.estimated_dimension, info.runs);
  const fs::path nees_png = dir / "nees.png";
  pngs.push_back(nees_png);
  script += fmt::format(
      "set terminal pngcairo size 800,450 font ',10'\nset output '{}'\n"
      "set title 'Mean NEES of the fused estimate ({}, {} runs, dim {})'\nset xlabel 'k (step)'\n"
      "set ylabel 'NEES'\nset logscale y\nset grid\n"
      "plot '{}' using 1:2 with lines lw 2 title 'fused', {} with lines dt 2 lc rgb 'black' "
      "title '95 % band', {} with lines dt 2 lc rgb 'black' notitle, {} with lines lc rgb 'gray' "
      "title 'dim'\n",
      nees_png.string(), info.estimator, info.runs, r.estimated_dimension, nees_data.string(),
      band.first, band.second, r.estimated_dimension);
  const fs::path script_file = data_dir / "figures.gp";
  {
    std::ofstream out(script_file);
    out << script;
  }
  const std::string command = "gnuplot '" + script_file.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0) {
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(status) + ") on " +
                             script_file.string() +
                             "; install gnuplot-nox (deploy/install-deps.sh) or use --no-figures");
  }
  return pngs;
}

}  // namespace radreg::sim
