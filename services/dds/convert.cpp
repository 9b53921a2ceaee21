#include "dds/convert.hpp"

#include "radreg/core/site_kind.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

namespace radreg::dds {
namespace {

std::vector<radreg::SiteBias> site_biases(
    const core::Estimate& e, const std::vector<core::SiteId>& sites,
    const std::vector<core::SiteObservability>& observability = {},
    const std::vector<core::BiasModel>& models = {}) {
  std::vector<radreg::SiteBias> out;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const int r = core::kBiasPerSite * static_cast<int>(i);
    radreg::SiteBias b;
    b.site_id(sites[i]);
    b.range_m(e.bias[r]);
    b.azimuth_rad(e.bias[r + 1]);
    b.elevation_rad(e.bias[r + 2]);
    b.sd_range_m(std::sqrt(e.covariance(r, r)));
    b.sd_azimuth_rad(std::sqrt(e.covariance(r + 1, r + 1)));
    b.sd_elevation_rad(std::sqrt(e.covariance(r + 2, r + 2)));
    if (i < observability.size()) {
      const core::SiteObservability& o = observability[i];
      b.information_ratio(o.information_ratio);
      b.weakest_direction({o.weakest_direction[0], o.weakest_direction[1], o.weakest_direction[2]});
    }
    if (i < models.size()) b.estimated(core::bias_model_names(models[i]));
    out.push_back(std::move(b));
  }
  return out;
}

// The polar offsets' rows and columns of a covariance on beta: the 3N x 3N of the first wire
// version.
Eigen::MatrixXd polar_covariance(const Eigen::MatrixXd& full) {
  const Eigen::Index sites = full.rows() / core::kBiasPerSite;
  Eigen::MatrixXd out(3 * sites, 3 * sites);
  for (Eigen::Index a = 0; a < sites; ++a)
    for (Eigen::Index b = 0; b < sites; ++b)
      out.block<3, 3>(3 * a, 3 * b) =
          full.block<3, 3>(core::kBiasPerSite * a, core::kBiasPerSite * b);
  return out;
}

// The appended fields of BiasEstimate and TargetBias.
template <class Wire>
void set_gain_and_time(const core::Estimate& e, Wire& w) {
  const Eigen::Index sites = e.bias.size() / core::kBiasPerSite;
  std::vector<double> gain, sd_gain, time, sd_time;
  for (Eigen::Index s = 0; s < sites; ++s) {
    const Eigen::Index g = core::kBiasPerSite * s + core::kRangeGainParameter;
    const Eigen::Index t = core::kBiasPerSite * s + core::kTimeParameter;
    gain.push_back(e.bias[g]);
    sd_gain.push_back(std::sqrt(e.covariance(g, g)));
    time.push_back(e.bias[t]);
    sd_time.push_back(std::sqrt(e.covariance(t, t)));
  }
  w.range_gain(gain);
  w.sd_range_gain(sd_gain);
  w.time_s(time);
  w.sd_time_s(sd_time);
  w.full_covariance(row_major(e.covariance));
}

}  // namespace

std::vector<double> row_major(const Eigen::MatrixXd& m) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(m.size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out.push_back(m(r, c));
  }
  return out;
}

core::Plot to_core(const radreg::Plot& p) {
  core::Plot c;
  c.site_id = p.site_id();
  c.target_id = p.target_id();
  c.stamp_ns = p.stamp_ns();
  c.sequence = p.sequence_number();
  c.range_m = p.range_m();
  c.azimuth_rad = p.azimuth_rad();
  c.elevation_rad = p.elevation_rad();
  c.incarnation = p.incarnation();
  c.lat_deg = p.lat_deg();
  c.lon_deg = p.lon_deg();
  c.height_m = p.height_m();
  c.horizontal_sd_m = p.horizontal_sd_m();
  c.pressure_altitude_m = p.pressure_altitude_m();
  return c;
}

void append_plots(const radreg::PlotBatch& batch, std::vector<core::Plot>& out) {
  out.reserve(out.size() + batch.plots().size() + batch.positions().size());
  std::uint64_t sequence = batch.first_sequence_number();
  // What every plot of the batch has: its site, incarnation and place in the sequence.
  const auto next = [&](const auto& b) -> core::Plot& {
    core::Plot& c = out.emplace_back();
    c.site_id = batch.site_id();
    c.target_id = b.target_id();
    c.stamp_ns = b.stamp_ns();
    c.sequence = sequence++;  // unsigned: a hostile first number wraps, and is then stale
    c.incarnation = batch.incarnation();
    return c;
  };
  const auto& altitudes = batch.pressure_altitudes_m();
  if (!altitudes.empty() && altitudes.size() != batch.plots().size())
    throw std::invalid_argument("a PlotBatch of site " + batch.site_id() + " with " +
                                std::to_string(altitudes.size()) + " pressure altitudes for " +
                                std::to_string(batch.plots().size()) + " plots");
  for (std::size_t k = 0; k < batch.plots().size(); ++k) {
    const radreg::BatchedPlot& b = batch.plots()[k];
    core::Plot& c = next(b);
    c.range_m = b.range_m();
    c.azimuth_rad = b.azimuth_rad();
    c.elevation_rad = b.elevation_rad();
    if (!altitudes.empty()) c.pressure_altitude_m = altitudes[k];
  }
  for (const radreg::BatchedPosition& b : batch.positions()) {
    core::Plot& c = next(b);
    c.lat_deg = b.lat_deg();
    c.lon_deg = b.lon_deg();
    c.height_m = b.height_m();
    c.horizontal_sd_m = b.horizontal_sd_m();
  }
}

radreg::PlotBatch to_wire_batch(std::span<const core::Plot> plots, core::SiteKind kind) {
  if (plots.empty()) throw std::invalid_argument("a PlotBatch needs at least one plot");
  const core::Plot& first = plots.front();
  radreg::PlotBatch batch;
  batch.site_id(first.site_id);
  batch.incarnation(first.incarnation);
  batch.first_sequence_number(first.sequence);
  const bool positions = kind == core::SiteKind::adsb;
  const bool altitudes = kind == core::SiteKind::radar_2d;
  if (positions) {
    batch.positions().reserve(plots.size());
  } else {
    batch.plots().reserve(plots.size());
  }
  if (altitudes) batch.pressure_altitudes_m().reserve(plots.size());
  for (std::size_t k = 0; k < plots.size(); ++k) {
    const core::Plot& c = plots[k];
    if (c.site_id != first.site_id || c.incarnation != first.incarnation ||
        c.sequence != first.sequence + k) {
      throw std::invalid_argument("plot " + std::to_string(k) +
                                  " of a PlotBatch is not the next of the same site and "
                                  "incarnation");
    }
    if (positions) {
      radreg::BatchedPosition& b = batch.positions().emplace_back();
      b.target_id(c.target_id);
      b.stamp_ns(c.stamp_ns);
      b.lat_deg(c.lat_deg);
      b.lon_deg(c.lon_deg);
      b.height_m(c.height_m);
      b.horizontal_sd_m(c.horizontal_sd_m);
      continue;
    }
    radreg::BatchedPlot& b = batch.plots().emplace_back();
    b.target_id(c.target_id);
    b.stamp_ns(c.stamp_ns);
    b.range_m(c.range_m);
    b.azimuth_rad(c.azimuth_rad);
    b.elevation_rad(c.elevation_rad);
    if (altitudes) batch.pressure_altitudes_m().push_back(c.pressure_altitude_m);
  }
  return batch;
}

radreg::Plot to_wire(const core::Plot& c) {
  radreg::Plot p;
  p.site_id(c.site_id);
  p.target_id(c.target_id);
  p.stamp_ns(c.stamp_ns);
  p.sequence_number(c.sequence);
  p.range_m(c.range_m);
  p.azimuth_rad(c.azimuth_rad);
  p.elevation_rad(c.elevation_rad);
  p.incarnation(c.incarnation);
  p.lat_deg(c.lat_deg);
  p.lon_deg(c.lon_deg);
  p.height_m(c.height_m);
  p.horizontal_sd_m(c.horizontal_sd_m);
  p.pressure_altitude_m(c.pressure_altitude_m);
  return p;
}

core::SiteDescriptor to_core(const radreg::SiteDescriptor& s) {
  core::SiteDescriptor d;
  d.site_id = s.site_id();
  d.lat_deg = s.lat_deg();
  d.lon_deg = s.lon_deg();
  d.height_m = s.height_m();
  d.sigma_range_m = s.sigma_range_m();
  d.sigma_azimuth_rad = s.sigma_azimuth_rad();
  d.sigma_elevation_rad = s.sigma_elevation_rad();
  d.scan_period_s = s.scan_period_s();
  d.incarnation = s.incarnation();
  if (!s.kind().empty()) {
    const auto kind = core::parse_site_kind(s.kind());
    if (!kind)
      throw std::invalid_argument("site " + s.site_id() + ": kind '" + s.kind() + "' is none of " +
                                  core::site_kind_names());
    d.kind = *kind;
  }
  d.bias_model = s.bias_model().empty()
                     ? core::default_bias_model(d.kind)
                     : core::bias_model_of({s.bias_model().begin(), s.bias_model().end()});
  if (s.sigma_horizontal_m() > 0.0) d.sigma_horizontal_m = s.sigma_horizontal_m();
  if (s.sigma_vertical_m() > 0.0) d.sigma_vertical_m = s.sigma_vertical_m();
  // 0: not given (a writer before these fields), the defaults.
  if (s.qnh_hpa() != 0.0) d.atmosphere.qnh_hpa = s.qnh_hpa();
  d.atmosphere.temperature_offset_c = s.temperature_offset_c();
  d.atmosphere.geoid_undulation_m = s.geoid_undulation_m();
  if (s.sigma_baro_m() != 0.0) d.sigma_baro_m = s.sigma_baro_m();
  if (s.altitude_resolution_m() != 0.0) d.altitude_resolution_m = s.altitude_resolution_m();
  return d;
}

radreg::SiteDescriptor to_wire(const core::SiteDescriptor& c) {
  radreg::SiteDescriptor s;
  s.site_id(c.site_id);
  s.lat_deg(c.lat_deg);
  s.lon_deg(c.lon_deg);
  s.height_m(c.height_m);
  s.sigma_range_m(c.sigma_range_m);
  s.sigma_azimuth_rad(c.sigma_azimuth_rad);
  s.sigma_elevation_rad(c.sigma_elevation_rad);
  s.scan_period_s(c.scan_period_s);
  s.incarnation(c.incarnation);
  s.kind(std::string(core::to_string(c.kind)));
  s.bias_model(core::bias_model_names(c.bias_model));
  s.sigma_horizontal_m(c.sigma_horizontal_m);
  s.sigma_vertical_m(c.sigma_vertical_m);
  s.qnh_hpa(c.atmosphere.qnh_hpa);
  s.temperature_offset_c(c.atmosphere.temperature_offset_c);
  s.geoid_undulation_m(c.atmosphere.geoid_undulation_m);
  s.sigma_baro_m(c.sigma_baro_m);
  s.altitude_resolution_m(c.altitude_resolution_m);
  return s;
}

radreg::BiasEstimate to_wire(const core::EpochEstimate& e, const std::string& estimator) {
  radreg::BiasEstimate b;
  b.stamp_ns(e.stamp_ns);
  b.estimator(estimator);
  b.sites(site_biases(e.fused, e.sites, e.observability, e.bias_models));
  b.covariance(row_major(polar_covariance(e.fused.covariance)));
  set_gain_and_time(e.fused, b);
  std::vector<double> directions;
  for (const core::SiteObservability& o : e.observability)
    directions.insert(directions.end(), o.weakest_direction.begin(), o.weakest_direction.end());
  b.weakest_directions(directions);
  b.targets_used(static_cast<std::uint32_t>(e.targets_used));
  b.pairs_used(e.co_observations_used);
  b.epoch_index(e.epoch_index);
  return b;
}

radreg::TargetBias to_wire(const core::TargetEstimate& t, const std::vector<core::SiteId>& sites,
                           std::int64_t stamp_ns, const std::vector<core::BiasModel>& models) {
  radreg::TargetBias b;
  b.target_id(t.target_id);
  b.stamp_ns(stamp_ns);
  b.sites(site_biases(t.estimate, sites, {}, models));
  b.covariance(row_major(polar_covariance(t.estimate.covariance)));
  set_gain_and_time(t.estimate, b);
  b.pairs_used(static_cast<std::uint32_t>(t.co_observations));
  return b;
}

}  // namespace radreg::dds
