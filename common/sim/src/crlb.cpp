#include "radreg/sim/crlb.hpp"

#include <Eigen/Cholesky>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "radreg/core/information.hpp"
#include "radreg/core/observation.hpp"
#include "radreg/core/site_model.hpp"

namespace radreg::sim {

using core::add_co_observation;
using core::build_co_observation;
using core::GroupObservation;
using core::Information;
using core::SiteMeasurement;
using core::SiteModel;

Eigen::MatrixXd crlb_sd(const Scenario& sc) {
  std::vector<std::unique_ptr<SiteModel>> sites;
  for (std::size_t i = 0; i < sc.sites.size(); ++i) {
    sites.push_back(std::make_unique<SiteModel>(sc.sites[i].descriptor, static_cast<int>(i)));
  }
  const int n = 3 * static_cast<int>(sites.size());
  const core::RegistrarConfig cfg = registrar_config_for(sc);
  // J starts at P0^-1; its vector part is not used.
  Information fisher =
      core::make_prior(cfg.prior_mean, cfg.prior_sd, static_cast<int>(sites.size())).information();
  Eigen::MatrixXd out(sc.steps, n);
  std::vector<SiteMeasurement> group;
  GroupObservation obs;
  // With drifting biases, the posterior bound of the random walk: before each step the bound's
  // covariance grows by the walk's variance over the period (the Kalman filter's recursion at
  // the true geometry, which is the posterior Cramér-Rao bound of a linear Gaussian model).
  Eigen::VectorXd walk_variance = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < sc.sites.size(); ++i) {
    const SiteBias& q = sc.sites[i].bias_drift_sd;
    walk_variance.segment<3>(3 * static_cast<int>(i)) << q.range_m * q.range_m,
        q.azimuth_rad * q.azimuth_rad, q.elevation_rad * q.elevation_rad;
  }
  walk_variance *= sc.period_s;
  // A bias step (maintenance) is the model's change: the bound knows when it happens (an oracle
  // the estimator approaches with its detection delay) but not by how much, the site's
  // covariance growing by the change detector's re-inflation.
  const SiteBias& change = cfg.change_detection.reinflate_sd;
  for (int k = 1; k <= sc.steps; ++k) {
    Eigen::VectorXd grow = walk_variance;
    for (std::size_t i = 0; i < sc.sites.size(); ++i) {
      for (const BiasStep& step : sc.sites[i].bias_steps) {
        if (step.t_s > (k - 1) * sc.period_s && step.t_s <= k * sc.period_s) {
          grow.segment<3>(3 * static_cast<int>(i)) += Eigen::Vector3d(
              change.range_m * change.range_m, change.azimuth_rad * change.azimuth_rad,
              change.elevation_rad * change.elevation_rad);
        }
      }
    }
    if (grow.any()) {
      Eigen::MatrixXd p = fisher.matrix.llt().solve(Eigen::MatrixXd::Identity(n, n));
      p.diagonal() += grow;
      fisher.matrix = p.llt().solve(Eigen::MatrixXd::Identity(n, n));
    }
    for (const ScenarioTarget& target : sc.targets) {
      const auto position = sc.target_position(target, k);
      if (!position) continue;
      group.clear();
      for (std::size_t i = 0; i < sites.size(); ++i) {
        const Eigen::Vector3d truth = core::enu_to_polar(sites[i]->frame.ecef_to_enu(*position));
        if (!sc.visible(static_cast<int>(i), truth)) continue;
        group.push_back({sites[i].get(), truth, Eigen::Vector3d::Zero()});
      }
      if (group.size() < 2) continue;
      build_co_observation<Eigen::Dynamic>(group, obs);
      add_co_observation(obs, fisher);
    }
    const Eigen::MatrixXd bound = fisher.matrix.llt().solve(Eigen::MatrixXd::Identity(n, n));
    out.row(k - 1) = bound.diagonal().cwiseSqrt().transpose();
  }
  return out;
}

}  // namespace radreg::sim
