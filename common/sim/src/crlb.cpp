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
  for (int k = 1; k <= sc.steps; ++k) {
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
