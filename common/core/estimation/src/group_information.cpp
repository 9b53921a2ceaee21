#include "radreg/core/group_information.hpp"

#include <Eigen/LU>
#include <stdexcept>

namespace radreg::core {

void build_group_information(std::span<const SiteMeasurement> measurements, GroupInformation& out) {
  const int k = static_cast<int>(measurements.size());
  out.sites.resize(static_cast<std::size_t>(k));
  out.slots.resize(static_cast<std::size_t>(k));
  out.position_information.setZero();
  Eigen::Vector3d weighted_offset = Eigen::Vector3d::Zero();  // sum N_s^-1 (q_s - q_0)
  for (int s = 0; s < k; ++s) {
    const SiteMeasurement& m = measurements[static_cast<std::size_t>(s)];
    GroupSiteTerms& t = out.sites[static_cast<std::size_t>(s)];
    Eigen::Vector3d enu;
    Eigen::Matrix3d h;
    detail::convert_plot(*m.site, m.polar - m.lin_bias.head<kPolarParameters>(), enu, h);
    const Eigen::Matrix3d& rot = m.site->frame.rotation();
    out.slots[static_cast<std::size_t>(s)] = m.site->slot;
    t.a.noalias() = rot * h;
    t.pseudo_position = m.site->frame.origin_ecef() + rot * enu + motion_of(m) -
                        t.a * m.lin_bias.head<kPolarParameters>();
    t.noise_variance = m.site->noise_variance;
    const Eigen::Matrix3d a_inverse = h.inverse() * rot.transpose();
    t.weight_design.noalias() = -(t.noise_variance.cwiseInverse().asDiagonal() * a_inverse);
    t.weight.noalias() = -a_inverse.transpose() * t.weight_design;
    out.position_information += t.weight;
    if (s > 0)
      weighted_offset.noalias() += t.weight * (t.pseudo_position - out.sites[0].pseudo_position);
  }
  const Eigen::LLT<Eigen::Matrix3d> position(out.position_information);
  if (position.info() != Eigen::Success)
    throw std::runtime_error("co-observation: the target position is not determined");
  const Eigen::Vector3d mean_offset = position.solve(weighted_offset);  // x^ - q_0
  // F_s = C^-1 L_s^T with X = C C^T, so that L_s X^-1 L_t^T = F_s^T F_t.
  std::vector<Eigen::Matrix3d> f(static_cast<std::size_t>(k));
  // Each site's rows of beta: the polar offsets' three, then range gain and time, which a
  // site in this form does not estimate (zero).
  out.matrix.setZero(kBiasPerSite * k, kBiasPerSite * k);
  out.vector.setZero(kBiasPerSite * k);
  for (int s = 0; s < k; ++s) {
    const GroupSiteTerms& t = out.sites[static_cast<std::size_t>(s)];
    f[static_cast<std::size_t>(s)] = position.matrixL().solve(t.weight_design.transpose());
    out.vector.segment<3>(kBiasPerSite * s).noalias() =
        t.weight_design * (t.pseudo_position - out.sites[0].pseudo_position - mean_offset);
  }
  for (int s = 0; s < k; ++s) {
    for (int u = s; u < k; ++u) {
      Eigen::Matrix3d block;
      block.noalias() =
          -f[static_cast<std::size_t>(s)].transpose() * f[static_cast<std::size_t>(u)];
      if (u == s) {
        block.diagonal() += out.sites[static_cast<std::size_t>(s)].noise_variance.cwiseInverse();
        out.matrix.block<3, 3>(kBiasPerSite * s, kBiasPerSite * s) = block;
      } else {
        out.matrix.block<3, 3>(kBiasPerSite * s, kBiasPerSite * u) = block;
        out.matrix.block<3, 3>(kBiasPerSite * u, kBiasPerSite * s) = block.transpose();
      }
    }
  }
}

Eigen::MatrixXd group_gain(const GroupInformation& group, const Eigen::MatrixXd& p) {
  const int k = group.site_count();
  Eigen::MatrixXd p_sub(3 * k, 3 * k);
  Eigen::VectorXd noise(3 * k);
  for (int s = 0; s < k; ++s) {
    noise.segment<3>(3 * s) = group.sites[static_cast<std::size_t>(s)].noise_variance;
    for (int u = 0; u < k; ++u)
      p_sub.block<3, 3>(3 * s, 3 * u) =
          p.block<3, 3>(kBiasPerSite * group.slot(s), kBiasPerSite * group.slot(u));
  }
  Eigen::MatrixXd sum = p_sub;
  sum.diagonal() += noise;
  const Eigen::LLT<Eigen::MatrixXd> llt(sum);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("gate: the fused covariance is not positive definite");
  const Eigen::MatrixXd gain = p_sub * llt.solve(Eigen::MatrixXd(noise.asDiagonal()));
  return 0.5 * (gain + gain.transpose());
}

double group_normalized_innovation(const GroupInformation& group, const Eigen::VectorXd& b,
                                   const Eigen::MatrixXd& gain) {
  const int k = group.site_count();
  // Each plot's implied position at the estimate, relative to the reference's (only
  // differences matter: x absorbs a common shift).
  std::vector<Eigen::Vector3d> residual(static_cast<std::size_t>(k));
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (int s = 0; s < k; ++s) {
    const GroupSiteTerms& t = group.sites[static_cast<std::size_t>(s)];
    const GroupSiteTerms& ref = group.sites[0];
    residual[static_cast<std::size_t>(s)] = (t.pseudo_position - ref.pseudo_position) +
                                            t.a * b.segment<3>(kBiasPerSite * group.slot(s)) -
                                            ref.a * b.segment<3>(kBiasPerSite * group.slot(0));
    weighted.noalias() += t.weight * residual[static_cast<std::size_t>(s)];
  }
  const Eigen::Vector3d mean = group.position_information.llt().solve(weighted);
  double plots = 0.0;  // sum e_s^T N_s^-1 e_s about the weighted mean
  Eigen::VectorXd v(3 * k);
  for (int s = 0; s < k; ++s) {
    const GroupSiteTerms& t = group.sites[static_cast<std::size_t>(s)];
    const Eigen::Vector3d e = residual[static_cast<std::size_t>(s)] - mean;
    plots += e.dot(t.weight * e);
    v.segment<3>(3 * s).noalias() = t.weight_design * e;
  }
  const Eigen::VectorXd kv = gain * v;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d m = group.position_information;
  for (int s = 0; s < k; ++s) {
    const Eigen::Matrix3d& ls = group.sites[static_cast<std::size_t>(s)].weight_design;
    h.noalias() += ls.transpose() * kv.segment<3>(3 * s);
    Eigen::Matrix3d k_lambda = Eigen::Matrix3d::Zero();  // (K Lambda)_s
    for (int u = 0; u < k; ++u)
      k_lambda.noalias() +=
          gain.block<3, 3>(3 * s, 3 * u) * group.sites[static_cast<std::size_t>(u)].weight_design;
    m.noalias() -= ls.transpose() * k_lambda;
  }
  return plots - v.dot(kv) - h.dot(m.ldlt().solve(h));
}

}  // namespace radreg::core
