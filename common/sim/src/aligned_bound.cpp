#include "radreg/sim/aligned_bound.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>

#include "radreg/core/geodesy.hpp"
#include "radreg/core/information.hpp"

namespace radreg::sim {
namespace {

struct BoundPlot {
  std::int64_t stamp_ns;
  int slot;
  // d measurement / d ECEF position at the truth: a radar's polar coordinates, an ADS-B
  // report's ECEF position itself (I).
  Eigen::Matrix3d position_jacobian;
  // d measurement / d bias: I on the estimated polar offsets, rho e_range for the range gain,
  // -(d measurement / d position) v for the time bias (the plot is of the position dt earlier).
  Eigen::Matrix<double, 3, core::kBiasPerSite> bias_jacobian;
  // d measurement / d the target's altimeter offset: a 2d plot's height moves with it.
  Eigen::Vector3d offset_jacobian = Eigen::Vector3d::Zero();
  Eigen::Matrix3d weight;  // Sigma^-1
};

// d (measured coordinates) / d bias of a radar plot at range `range_m` whose coordinates move
// with the target's position by `position_jacobian`, the target flying at `velocity_ecef`.
Eigen::Matrix<double, 3, core::kBiasPerSite> bias_jacobian_of(
    const SiteDescriptor& d, double range_m, const Eigen::Matrix3d& position_jacobian,
    const Eigen::Vector3d& velocity_ecef) {
  Eigen::Matrix<double, 3, core::kBiasPerSite> j =
      Eigen::Matrix<double, 3, core::kBiasPerSite>::Zero();
  for (int k = 0; k < core::kPolarParameters; ++k) j(k, k) = 1.0;
  j(core::kRangeParameter, core::kRangeGainParameter) = range_m;
  j.col(core::kTimeParameter) = -position_jacobian * velocity_ecef;
  for (int k = 0; k < core::kBiasPerSite; ++k) {
    if (!d.bias_model.estimates(k)) j.col(k).setZero();
  }
  return j;
}

// The index of a target's altimeter offset in the matrices below: after the n bias rows, before
// the knot positions.
int offset_index(int n) { return n; }

// Eliminates the altimeter offset (its prior information added) from an information on (bias,
// offset).
Eigen::MatrixXd eliminate_offset(const Eigen::MatrixXd& m, int n, double prior_information) {
  const double s = m(n, n) + prior_information;
  return m.topLeftCorner(n, n) - m.block(0, n, n, 1) * m.block(n, 0, 1, n) / s;
}

// Eliminates the 3 parameters at `at` from the information matrix (Schur complement).
Eigen::MatrixXd eliminate(const Eigen::MatrixXd& m, int at) {
  const int n = static_cast<int>(m.rows());
  std::vector<int> keep;
  for (int i = 0; i < n; ++i) {
    if (i < at || i >= at + 3) keep.push_back(i);
  }
  const int k = static_cast<int>(keep.size());
  Eigen::MatrixXd a(k, k), b(k, 3);
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j)
      a(i, j) = m(keep[static_cast<std::size_t>(i)], keep[static_cast<std::size_t>(j)]);
    b.row(i) = m.block<1, 3>(keep[static_cast<std::size_t>(i)], at);
  }
  const Eigen::Matrix3d c = m.block<3, 3>(at, at);
  return a - b * c.ldlt().solve(b.transpose());
}

// Adds one plot's J^T W J, J = [B on the site's bias, o on the target's altimeter offset at
// `offset`, coefficient * G on a knot position].
void add_plot(Eigen::MatrixXd& m, const BoundPlot& p, int offset,
              std::initializer_list<std::pair<int, double>> positions) {
  constexpr int kB = core::kBiasPerSite;
  const int b = kB * p.slot;
  m.block<kB, kB>(b, b) += p.bias_jacobian.transpose() * p.weight * p.bias_jacobian;
  const Eigen::Vector3d wo = p.weight * p.offset_jacobian;
  const core::BiasVector bwo = p.bias_jacobian.transpose() * wo;
  m.block<kB, 1>(b, offset) += bwo;
  m.block<1, kB>(offset, b) += bwo.transpose();
  m(offset, offset) += p.offset_jacobian.dot(wo);
  for (const auto& [at, c] : positions) {
    const Eigen::Matrix3d wg = c * p.weight * p.position_jacobian;
    const Eigen::Matrix<double, kB, 3> bwg = p.bias_jacobian.transpose() * wg;
    m.block<kB, 3>(b, at) += bwg;
    m.block<3, kB>(at, b) += bwg.transpose();
    const Eigen::RowVector3d owg = p.offset_jacobian.transpose() * wg;
    m.block<1, 3>(offset, at) += owg;
    m.block<3, 1>(at, offset) += owg.transpose();
    for (const auto& [at2, c2] : positions) {
      m.block<3, 3>(at, at2) += c2 * p.position_jacobian.transpose() * wg;
    }
  }
}

}  // namespace

Eigen::MatrixXd aligned_bound_variance(const Scenario& sc, const std::vector<core::Plot>& plots) {
  const int sites = static_cast<int>(sc.sites.size());
  const int n = core::kBiasPerSite * sites;
  const core::RegistrarConfig cfg = registrar_config_for(sc);
  std::vector<core::SiteFrame> frames;
  std::map<SiteId, int> slot_of;
  for (int i = 0; i < sites; ++i) {
    const auto& d = sc.sites[static_cast<std::size_t>(i)].descriptor;
    frames.emplace_back(
        core::Geodetic{d.lat_deg * core::kDegToRad, d.lon_deg * core::kDegToRad, d.height_m});
    slot_of[d.site_id] = i;
  }
  std::map<TargetId, const ScenarioTarget*> target_of;
  for (const ScenarioTarget& t : sc.targets) target_of[t.id] = &t;

  std::map<TargetId, std::vector<BoundPlot>> by_target;
  for (const core::Plot& p : plots) {
    const auto target = target_of.find(p.target_id);
    if (target == target_of.end()) continue;
    const int slot = slot_of.at(p.site_id);
    // A radar's plot stamped t + time_s is of the position at t.
    const ScenarioSite& site = sc.sites[static_cast<std::size_t>(slot)];
    const double time_bias =
        site.descriptor.kind == core::SiteKind::adsb ? 0.0 : site.true_bias.time_s;
    const double t_s = static_cast<double>(p.stamp_ns - sc.start_stamp_ns) * 1e-9 - time_bias;
    const auto position = sc.target_position_at(*target->second, t_s);
    if (!position) continue;
    const core::SiteFrame& frame = frames[static_cast<std::size_t>(slot)];
    const auto& d = sc.sites[static_cast<std::size_t>(slot)].descriptor;
    BoundPlot b;
    b.stamp_ns = p.stamp_ns;
    b.slot = slot;
    if (d.kind == core::SiteKind::adsb) {
      // The report's own east, north and up errors, in ECEF.
      const double horizontal = p.horizontal_sd_m > 0.0 ? p.horizontal_sd_m : d.sigma_horizontal_m;
      const Eigen::Matrix3d rot = core::enu_to_ecef_rotation(core::ecef_to_geodetic(*position));
      const Eigen::Vector3d variance(horizontal * horizontal, horizontal * horizontal,
                                     d.sigma_vertical_m * d.sigma_vertical_m);
      b.position_jacobian.setIdentity();
      b.bias_jacobian.setZero();
      b.weight = rot * variance.cwiseInverse().asDiagonal() * rot.transpose();
    } else if (d.kind == core::SiteKind::radar_2d) {
      // Slant range and azimuth, and the height of the target's altitude report: the offset's
      // and the quantisation's (resolution^2 / 12).
      const Eigen::Vector3d polar = core::enu_to_polar(frame.ecef_to_enu(*position));
      Eigen::Vector3d enu;
      Eigen::Matrix3d h;
      core::polar_to_enu_with_jacobian(polar, enu, h);
      const Eigen::Matrix3d polar_of_position = (-(frame.rotation() * h)).inverse();
      const core::Geodetic at = core::ecef_to_geodetic(*position);
      b.position_jacobian.topRows<2>() = polar_of_position.topRows<2>();
      b.position_jacobian.row(2) = core::enu_to_ecef_rotation(at).col(2).transpose();
      b.bias_jacobian = bias_jacobian_of(d, polar[0], b.position_jacobian,
                                         sc.target_velocity_at(*target->second, t_s));
      b.offset_jacobian << 0.0, 0.0, 1.0;
      b.weight = Eigen::Vector3d(1.0 / (d.sigma_range_m * d.sigma_range_m),
                                 1.0 / (d.sigma_azimuth_rad * d.sigma_azimuth_rad),
                                 12.0 / (d.altitude_resolution_m * d.altitude_resolution_m))
                     .asDiagonal();
    } else {
      const Eigen::Vector3d polar = core::enu_to_polar(frame.ecef_to_enu(*position));
      Eigen::Vector3d enu;
      Eigen::Matrix3d h;
      core::polar_to_enu_with_jacobian(polar, enu, h);  // h = -d enu / d polar (eq. 7)
      b.position_jacobian = (-(frame.rotation() * h)).inverse();
      b.bias_jacobian = bias_jacobian_of(d, polar[0], b.position_jacobian,
                                         sc.target_velocity_at(*target->second, t_s));
      b.weight = Eigen::Vector3d(1.0 / (d.sigma_range_m * d.sigma_range_m),
                                 1.0 / (d.sigma_azimuth_rad * d.sigma_azimuth_rad),
                                 1.0 / (d.sigma_elevation_rad * d.sigma_elevation_rad))
                     .asDiagonal();
    }
    by_target[p.target_id].push_back(b);
  }

  // The epoch of step k ends at start + (k + 1/2) period (registrar_config_for): a unit closed
  // by a knot stamped before it is in the estimate of step k.
  const auto step_of = [&](std::int64_t stamp_ns) {
    return static_cast<int>(
        std::max<std::int64_t>(1, (stamp_ns - cfg.epoch_offset_ns) / cfg.epoch_ns));
  };
  std::vector<Eigen::MatrixXd> delta(static_cast<std::size_t>(sc.steps) + 1,
                                     Eigen::MatrixXd::Zero(n, n));
  const int nb = n + 1;
  const int offset = offset_index(n);
  // The offsets' true distribution (plot_generator.hpp: altimeter_offset_m).
  const double offset_prior = 1.0 / (sc.sigma_baro_m * sc.sigma_baro_m);
  const std::int64_t max_gap = cfg.alignment.max_gap_ns;

  for (auto& [id, list] : by_target) {
    std::stable_sort(list.begin(), list.end(), [](const BoundPlot& a, const BoundPlot& b) {
      return a.stamp_ns != b.stamp_ns ? a.stamp_ns < b.stamp_ns : a.slot < b.slot;
    });
    // On (bias, the target's altimeter offset): nb rows.
    Eigen::MatrixXd committed = Eigen::MatrixXd::Zero(nb, nb);  // chains ended
    Eigen::MatrixXd latest = committed;                         // with the chain so far
    Eigen::MatrixXd reported = Eigen::MatrixXd::Zero(n, n);     // the offset eliminated
    std::size_t begin = 0;                                      // first plot the next chain may use
    while (begin < list.size()) {
      // The chain starts at the first epoch whose plots come from two sites; its knot site is
      // the fastest scanning of them.
      std::size_t first_other = begin;
      while (first_other < list.size() && list[first_other].slot == list[begin].slot) ++first_other;
      if (first_other == list.size()) break;
      const int start_step = step_of(list[first_other].stamp_ns);
      int knot_slot = -1;
      double fastest = 0.0;
      for (std::size_t i = begin; i < list.size() && step_of(list[i].stamp_ns) <= start_step; ++i) {
        const double period =
            core::knot_preference_of(sc.sites[static_cast<std::size_t>(list[i].slot)].descriptor);
        if (knot_slot < 0 || period < fastest || (period == fastest && list[i].slot < knot_slot)) {
          fastest = period;
          knot_slot = list[i].slot;
        }
      }
      Eigen::MatrixXd joint;  // (bias, position at the last knot)
      std::optional<std::int64_t> last_knot;
      std::size_t i = begin;
      std::size_t next_begin = list.size();
      while (i < list.size()) {
        // The next knot plot.
        std::size_t k = i;
        while (k < list.size() && list[k].slot != knot_slot) ++k;
        if (k == list.size()) break;
        const std::int64_t t = list[k].stamp_ns;
        if (last_knot && t - *last_knot > max_gap) {
          // The knot site lost the target: the engine gives up the chain at the first epoch
          // end past the gap, drops what it held, and chooses a knot site again after it.
          const std::int64_t e = cfg.epoch_ns;
          const std::int64_t reset_end =
              cfg.epoch_offset_ns + ((*last_knot + max_gap - cfg.epoch_offset_ns) / e + 1) * e;
          next_begin = static_cast<std::size_t>(
              std::partition_point(list.begin(), list.end(),
                                   [&](const BoundPlot& b) { return b.stamp_ns < reset_end; }) -
              list.begin());
          break;
        }
        Eigen::MatrixXd m = Eigen::MatrixXd::Zero(nb + 6, nb + 6);
        const int prev = nb, cur = nb + 3;
        if (last_knot) m.topLeftCorner(nb + 3, nb + 3) = joint;
        for (std::size_t j = i; j < list.size() && list[j].stamp_ns <= t; ++j) {
          const BoundPlot& p = list[j];
          if (j == k) {
            add_plot(m, p, offset, {{cur, 1.0}});
          } else if (p.stamp_ns == t) {
            if (p.slot != knot_slot) add_plot(m, p, offset, {{cur, 1.0}});
          } else if (last_knot && p.stamp_ns > *last_knot && p.slot != knot_slot) {
            const double w =
                static_cast<double>(p.stamp_ns - *last_knot) / static_cast<double>(t - *last_knot);
            add_plot(m, p, offset, {{prev, 1.0 - w}, {cur, w}});
          }
        }
        if (last_knot) {
          joint = eliminate(m, prev);
        } else {
          // No previous knot: its rows are empty.
          joint.resize(nb + 3, nb + 3);
          joint.topLeftCorner(nb, nb) = m.topLeftCorner(nb, nb);
          joint.topRightCorner(nb, 3) = m.block(0, cur, nb, 3);
          joint.bottomLeftCorner(3, nb) = m.block(cur, 0, 3, nb);
          joint.bottomRightCorner<3, 3>() = m.block<3, 3>(cur, cur);
        }
        // Plots up to and at this knot are used.
        i = k + 1;
        while (i < list.size() && list[i].stamp_ns == t) ++i;
        last_knot = t;
        latest = committed + eliminate(joint, nb);
        const Eigen::MatrixXd now = eliminate_offset(latest, n, offset_prior);
        const int step = step_of(t);
        if (step <= sc.steps) delta[static_cast<std::size_t>(step)] += now - reported;
        reported = now;
      }
      if (last_knot) committed = latest;
      begin = next_begin;
    }
  }

  const core::Prior prior = sc.prior();
  core::Information information = prior.information();
  Eigen::MatrixXd out(sc.steps, n);
  // A bias step (maintenance) as crlb_sd has it: the bound knows when it happens but not by how
  // much, the site's covariance growing there by the change detector's re-inflation (the
  // estimator that knows the onset).
  const core::BiasVector change = core::bias_vector_of(cfg.change_detection.reinflate_sd);
  for (int k = 1; k <= sc.steps; ++k) {
    Eigen::VectorXd grow = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < sc.sites.size(); ++i) {
      for (const BiasStep& step : sc.sites[i].bias_steps) {
        if (step.t_s > (k - 1) * sc.period_s && step.t_s <= k * sc.period_s)
          grow.segment<core::kBiasPerSite>(core::kBiasPerSite * static_cast<int>(i)) +=
              change.cwiseAbs2();
      }
    }
    for (int r : prior.fixed) grow[r] = 0.0;
    if (grow.any()) {
      Eigen::MatrixXd p = core::solve_information(information, prior.fixed).covariance;
      p.diagonal() += grow;
      core::isolate_fixed(p, prior.fixed, 1.0);
      information.matrix = p.llt().solve(Eigen::MatrixXd::Identity(n, n));
      core::isolate_fixed(information.matrix, prior.fixed, 0.0);
    }
    information.matrix += delta[static_cast<std::size_t>(k)];
    // Conditioned on the parameters the bias models fix (no information, no variance).
    const Eigen::MatrixXd bound = core::solve_information(information, prior.fixed).covariance;
    out.row(k - 1) = bound.diagonal().transpose();
  }
  return out;
}

}  // namespace radreg::sim
