#include "dds/fusion_convert.hpp"

#include "dds/convert.hpp"

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace radreg::dds {
namespace {

void expect_size(const char* what, std::size_t size, std::size_t expected, std::size_t sites) {
  if (size != expected) {
    throw std::invalid_argument(std::string(what) + " holds " + std::to_string(size) +
                                " numbers where " + std::to_string(sites) + " sites need " +
                                std::to_string(expected));
  }
}

Eigen::MatrixXd square(const char* what, const std::vector<double>& v, std::size_t sites) {
  const std::size_t n = core::kBiasPerSite * sites;
  expect_size(what, v.size(), n * n, sites);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = v[r * n + c];
  }
  return m;
}

Eigen::VectorXd column(const char* what, const std::vector<double>& v, std::size_t sites) {
  expect_size(what, v.size(), core::kBiasPerSite * sites, sites);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

radreg::EpochInformation to_wire(const core::EpochInformation& p, const std::string& registrar) {
  radreg::EpochInformation w;
  w.shard_index(static_cast<std::uint32_t>(p.shard_index));
  w.shard_count(static_cast<std::uint32_t>(p.shard_count));
  w.epoch_index(p.epoch_index);
  w.stamp_ns(p.stamp_ns);
  w.has_previous_epoch(p.previous_epoch.has_value());
  w.previous_epoch(p.previous_epoch.value_or(0));
  w.sites(p.sites);
  w.information_matrix(row_major(p.information.matrix));
  w.information_vector(std::vector<double>(
      p.information.vector.data(), p.information.vector.data() + p.information.vector.size()));
  w.site_co_observations(p.site_co_observations);
  w.co_observations(p.co_observations);
  w.co_observations_in_epoch(p.co_observations_in_epoch);
  w.excluded_total(p.excluded_total);
  w.targets_used(p.targets_used);
  w.changed(p.changed);
  w.excluded_in_epoch(
      std::vector<std::uint64_t>(p.excluded_in_epoch.begin(), p.excluded_in_epoch.end()));
  if (!p.change_evidence.empty()) {
    w.change_fisher(row_major(p.change_evidence.fisher));
    w.change_vector(
        std::vector<double>(p.change_evidence.vector.data(),
                            p.change_evidence.vector.data() + p.change_evidence.vector.size()));
  }
  w.registrar_id(registrar);
  std::vector<std::uint8_t> models;
  for (core::BiasModel m : p.bias_models) models.push_back(m.estimated);
  w.bias_models(models);
  return w;
}

core::EpochInformation to_core(const radreg::EpochInformation& w) {
  core::EpochInformation p;
  p.shard_index = static_cast<int>(w.shard_index());
  p.shard_count = static_cast<int>(w.shard_count());
  p.epoch_index = w.epoch_index();
  p.stamp_ns = w.stamp_ns();
  if (w.has_previous_epoch()) p.previous_epoch = w.previous_epoch();
  p.sites = w.sites();
  const std::size_t n = p.sites.size();
  p.information.matrix = square("information_matrix", w.information_matrix(), n);
  p.information.vector = column("information_vector", w.information_vector(), n);
  expect_size("site_co_observations", w.site_co_observations().size(), n, n);
  p.site_co_observations = w.site_co_observations();
  p.co_observations = w.co_observations();
  p.co_observations_in_epoch = w.co_observations_in_epoch();
  p.excluded_total = w.excluded_total();
  p.targets_used = w.targets_used();
  p.changed = w.changed();
  p.excluded_in_epoch.assign(w.excluded_in_epoch().begin(), w.excluded_in_epoch().end());
  if (!w.change_fisher().empty() || !w.change_vector().empty()) {
    p.change_evidence.fisher = square("change_fisher", w.change_fisher(), n);
    p.change_evidence.vector = column("change_vector", w.change_vector(), n);
  }
  if (!w.bias_models().empty()) {
    expect_size("bias_models", w.bias_models().size(), n, n);
    for (std::uint8_t m : w.bias_models()) {
      if (m >= (1u << core::kBiasPerSite))
        throw std::invalid_argument("bias_models: " + std::to_string(m) +
                                    " has bits of no bias parameter");
      p.bias_models.push_back(core::BiasModel{m});
    }
  }
  return p;
}

radreg::FusedState to_wire(const core::FusedState& s, const std::string& registrar) {
  radreg::FusedState w;
  w.epoch_index(s.epoch_index);
  w.sites(s.sites);
  w.bias(std::vector<double>(s.bias.data(), s.bias.data() + s.bias.size()));
  w.covariance(row_major(s.covariance));
  w.site_co_observations(s.site_co_observations);
  w.consistency_generation(s.consistency_generation);
  w.registrar_id(registrar);
  return w;
}

core::FusedState to_core(const radreg::FusedState& w) {
  core::FusedState s;
  s.epoch_index = w.epoch_index();
  s.sites = w.sites();
  const std::size_t n = s.sites.size();
  s.bias = column("bias", w.bias(), n);
  s.covariance = square("covariance", w.covariance(), n);
  expect_size("site_co_observations", w.site_co_observations().size(), n, n);
  s.site_co_observations = w.site_co_observations();
  s.consistency_generation = w.consistency_generation();
  return s;
}

}  // namespace radreg::dds
