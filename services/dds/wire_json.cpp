#include "dds/wire_json.hpp"

namespace radreg::dds {

nlohmann::json to_json(const radreg::BiasEstimate& b) {
  nlohmann::json sites = nlohmann::json::array();
  for (const auto& s : b.sites()) {
    sites.push_back({{"site_id", s.site_id()},
                     {"range_m", s.range_m()},
                     {"azimuth_rad", s.azimuth_rad()},
                     {"elevation_rad", s.elevation_rad()},
                     {"sd_range_m", s.sd_range_m()},
                     {"sd_azimuth_rad", s.sd_azimuth_rad()},
                     {"sd_elevation_rad", s.sd_elevation_rad()},
                     {"information_ratio", s.information_ratio()},
                     {"weakest_direction", s.weakest_direction()},
                     {"estimated", s.estimated()}});
  }
  return {{"stamp_ns", b.stamp_ns()},
          {"estimator", b.estimator()},
          {"sites", sites},
          {"covariance", b.covariance()},
          {"range_gain", b.range_gain()},
          {"sd_range_gain", b.sd_range_gain()},
          {"time_s", b.time_s()},
          {"sd_time_s", b.sd_time_s()},
          {"weakest_directions", b.weakest_directions()},
          {"targets_used", b.targets_used()},
          {"pairs_used", b.pairs_used()},
          {"converged", b.converged()},
          {"epoch_index", b.epoch_index()},
          {"publication", b.publication()},
          {"published_ns", b.published_ns()},
          {"registrar_id", b.registrar_id()}};
}

nlohmann::json to_json(const radreg::BiasChangeReport& c) {
  return {{"site_id", c.site_id()},
          {"detected_epoch", c.detected_epoch()},
          {"detected_stamp_ns", c.detected_stamp_ns()},
          {"onset_epoch", c.onset_epoch()},
          {"onset_stamp_ns", c.onset_stamp_ns()},
          {"components", c.components()},
          {"statistic", c.statistic()},
          {"step", c.step()},
          {"step_sd", c.step_sd()},
          {"site_changes", c.site_changes()}};
}

nlohmann::json to_json(const radreg::RegistrarStatus& s) {
  nlohmann::json rejected = nlohmann::json::object();
  for (const auto& r : s.rejected()) rejected[r.reason()] = r.count();
  nlohmann::json changes = nlohmann::json::array();
  for (const auto& c : s.recent_bias_changes()) changes.push_back(to_json(c));
  return {{"registrar_id", s.registrar_id()},
          {"version", s.version()},
          {"estimator", s.estimator()},
          {"published_ns", s.published_ns()},
          {"received", s.received()},
          {"accepted", s.accepted()},
          {"rejected", rejected},
          {"pairs", s.pairs()},
          {"unpaired_plots", s.unpaired_plots()},
          {"gated", s.gated()},
          {"excluded_targets", s.excluded_targets()},
          {"adsb_disagreements", s.adsb_disagreements()},
          {"last_adsb_disagreement", s.last_adsb_disagreement()},
          {"bias_changes", s.bias_changes()},
          {"last_bias_change", s.last_bias_change()},
          {"recent_bias_changes", changes},
          {"site_restarts", s.site_restarts()},
          {"last_site_restart", s.last_site_restart()},
          {"evicted_targets", s.evicted_targets()},
          {"rank", s.rank()},
          {"publishing", s.publishing()},
          {"fuse_shards", s.fuse_shards()},
          {"close_to_publication_p50_us", s.close_to_publication_p50_us()},
          {"close_to_publication_p99_us", s.close_to_publication_p99_us()},
          {"close_to_publication_histogram",
           {{"le_s", s.close_to_publication_le_s()},
            {"cumulative", s.close_to_publication_cumulative()},
            {"sum_s", s.close_to_publication_sum_s()},
            {"count", s.close_to_publication_count()}}},
          {"epochs_closed", s.epochs_closed()},
          {"active_targets", s.active_targets()},
          {"sites", s.sites()},
          {"queue_depth", s.queue_depth()},
          {"worker_queue_depths", s.worker_queue_depths()},
          {"bias_publications", s.bias_publications()},
          {"health", s.health()}};
}

nlohmann::json to_json(const radreg::SiteDescriptor& d) {
  return {{"site_id", d.site_id()},
          {"lat_deg", d.lat_deg()},
          {"lon_deg", d.lon_deg()},
          {"height_m", d.height_m()},
          {"sigma_range_m", d.sigma_range_m()},
          {"sigma_azimuth_rad", d.sigma_azimuth_rad()},
          {"sigma_elevation_rad", d.sigma_elevation_rad()},
          {"scan_period_s", d.scan_period_s()},
          {"incarnation", d.incarnation()}};
}

}  // namespace radreg::dds
