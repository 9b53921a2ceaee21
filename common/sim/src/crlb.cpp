#include "radreg/sim/crlb.hpp"

#include <Eigen/Cholesky>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "radreg/core/adsb_accuracy.hpp"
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
  const int n = core::kBiasPerSite * static_cast<int>(sites.size());
  const core::RegistrarConfig cfg = registrar_config_for(sc);
  // J starts at P0^-1; its vector part is not used. A parameter a bias model fixes has no
  // information and no variance: the bound is conditioned on it (core::solve_information).
  const core::Prior prior = sc.prior();
  Information fisher = prior.information();
  const auto covariance_of = [&prior](const Information& info) {
    return core::solve_information(info, prior.fixed).covariance;
  };
  Eigen::MatrixXd out(sc.steps, n);
  std::vector<SiteMeasurement> group;
  GroupObservation obs;
  // A target seen by a 2d radar has its altimeter offset as a nuisance: its information is
  // kept apart and added with the offset eliminated (core::SiteInformation). With drift, the
  // walk's growth is applied to the rest only: the bound of a drifting 2d network is then
  // approximate (docs/simulator.md).
  std::vector<core::SiteInformation> with_offset(sc.targets.size());
  // With drifting biases, the posterior bound of the random walk: before each step the bound's
  // covariance grows by the walk's variance over the period (the Kalman filter's recursion at
  // the true geometry, which is the posterior Cramér-Rao bound of a linear Gaussian model).
  Eigen::VectorXd walk_variance = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < sc.sites.size(); ++i) {
    walk_variance.segment<core::kBiasPerSite>(core::kBiasPerSite * static_cast<int>(i)) =
        core::bias_vector_of(sc.sites[i].bias_drift_sd).cwiseAbs2();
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
          grow.segment<core::kBiasPerSite>(core::kBiasPerSite * static_cast<int>(i)) +=
              core::bias_vector_of(change).cwiseAbs2();
        }
      }
    }
    for (int r : prior.fixed) grow[r] = 0.0;
    if (grow.any()) {
      Eigen::MatrixXd p = covariance_of(fisher);
      p.diagonal() += grow;
      core::isolate_fixed(p, prior.fixed, 1.0);
      fisher.matrix = p.llt().solve(Eigen::MatrixXd::Identity(n, n));
      core::isolate_fixed(fisher.matrix, prior.fixed, 0.0);
    }
    for (std::size_t t = 0; t < sc.targets.size(); ++t) {
      const ScenarioTarget& target = sc.targets[t];
      const auto position = sc.target_position(target, k);
      if (!position) continue;
      group.clear();
      for (std::size_t i = 0; i < sites.size(); ++i) {
        const Eigen::Vector3d polar = core::enu_to_polar(sites[i]->frame.ecef_to_enu(*position));
        if (!sc.visible(static_cast<int>(i), polar)) continue;
        if (sites[i]->kind() == core::SiteKind::adsb &&
            !sc.equipped(static_cast<int>(i), target.id))
          continue;
        // At the truth: the target's true velocity is the time bias's column.
        group.push_back({sites[i].get(), core::measurement_of(*sites[i], *position),
                         core::BiasVector::Zero(),
                         core::nacp_horizontal_sd_m(sc.sites[i].nacp).value_or(0.0),
                         sc.target_velocity_at(target, k * sc.period_s), 0.0});
      }
      if (group.size() < 2) continue;
      build_co_observation<Eigen::Dynamic>(group, obs);
      if (obs.nuisance_prior_information > 0.0) {
        add_co_observation(obs, with_offset[t]);
      } else {
        add_co_observation(obs, fisher);
      }
    }
    Information total = fisher;
    for (const core::SiteInformation& info : with_offset) info.add_to(total);
    const Eigen::MatrixXd bound = covariance_of(total);
    out.row(k - 1) = bound.diagonal().cwiseSqrt().transpose();
  }
  return out;
}

}  // namespace radreg::sim
