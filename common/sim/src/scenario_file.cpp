#include "radreg/sim/scenario_file.hpp"

#include <cstdint>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "radreg/config/engine_reader.hpp"

namespace radreg::sim {
namespace {

using config::YamlField;

// A scenario's own stamps stay well inside the engine's stamp range (core::kMaxStampNs) for
// any sampling: 3e18 ns is the year 2065.
constexpr long long kMaxStartStampNs = 3'000'000'000'000'000'000LL;

Eigen::Vector3d vector3(const YamlField& f) {
  const auto items = f.sequence();
  if (items.size() != 3) f.fail("expected a sequence of 3 numbers [east, north, up]");
  return {items[0].number(), items[1].number(), items[2].number()};
}

ScenarioSite parse_site(const YamlField& f, bool bias_required, const config::SiteWeather& weather,
                        const std::vector<std::string>& extra_keys = {}) {
  std::vector<std::string> keys = config::site_descriptor_keys();
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  keys.insert(keys.end(),
              {"id", "bias", "max_range_m", "min_elevation_deg", "time_offset_s", "time_jitter_s",
               "detection_probability", "bias_drift", "bias_steps", "equipped_fraction", "nacp"});
  f.only_keys(keys);
  ScenarioSite s;
  s.descriptor = config::read_site_descriptor(f, f["id"].text(), weather);
  const bool adsb = s.descriptor.kind == core::SiteKind::adsb;
  if (adsb) {
    // The reference: a scenario cannot give it a bias (its reports are the aircraft's own).
    for (const char* key : {"bias", "bias_drift", "bias_steps"}) {
      if (auto v = f.optional(key))
        v->fail("an adsb site is the reference: it has no " + std::string(key));
    }
    if (auto e = f.optional("equipped_fraction"))
      s.equipped_fraction = e->number_in(0, 1, "0 to 1");
    if (auto n = f.optional("nacp")) {
      s.nacp = static_cast<int>(n->integer_in(0, 11));
    }
  } else {
    for (const char* key : {"equipped_fraction", "nacp"}) {
      if (auto v = f.optional(key)) v->fail("is for an adsb site");
    }
  }
  if (!adsb && (bias_required || f.has("bias")))
    s.true_bias = config::read_site_bias(f["bias"], core::BiasRole::bias,
                                         s.descriptor.kind != core::SiteKind::radar_2d);
  if (s.descriptor.kind == core::SiteKind::radar_2d && s.true_bias.elevation_rad != 0.0)
    f["bias"]["elevation_rad"].fail_value("must be 0: a 2d radar measures no elevation");
  if (auto r = f.optional("max_range_m")) s.max_range_m = r->positive();
  if (auto e = f.optional("min_elevation_deg"))
    s.min_elevation_rad = e->number_in(-90, 90, "-90 to 90 degrees") * core::kDegToRad;
  if (auto p = f.optional("scan_period_s"); p && !(s.descriptor.scan_period_s >= 1e-3))
    p->fail_value("must be 0.001 to 3600 s (a site of a scenario scans)");
  if (auto o = f.optional("time_offset_s"))
    s.time_offset_s = o->number_in(-3600, 3600, "-3600 to 3600 s");
  if (auto j = f.optional("time_jitter_s")) s.time_jitter_s = j->number_in(0, 60, "0 to 60 s");
  if (auto p = f.optional("detection_probability"))
    s.detection_probability = p->number_in(1e-6, 1, "more than 0, at most 1");
  if (auto d = f.optional("bias_drift"))
    s.bias_drift_sd = config::read_site_bias(*d, core::BiasRole::rate);
  if (auto steps = f.optional("bias_steps")) {
    for (const YamlField& st : steps->sequence()) {
      st.only_keys({"t_s", "range_m", "azimuth_rad", "elevation_rad", "range_gain", "time_s"});
      BiasStep step;
      const YamlField t = st["t_s"];
      step.t_s = t.number_in(0, 1e7, "0 to 1e7 s");
      if (!s.bias_steps.empty() && step.t_s < s.bias_steps.back().t_s)
        t.fail_value("must not be earlier than the previous step's t_s");
      step.change = config::read_site_bias_fields(st, core::BiasRole::bias);
      s.bias_steps.push_back(step);
    }
  }
  return s;
}

Outliers parse_outliers(const YamlField& f) {
  f.only_keys({"fraction", "range_error_m", "swap_fraction"});
  Outliers o;
  o.fraction = f["fraction"].number_in(0, 1, "0 to 1");
  if (auto r = f.optional("range_error_m")) o.range_error_m = r->number_in(0, 1e6, "0 to 1e6 m");
  if (auto w = f.optional("swap_fraction")) o.swap_fraction = w->number_in(0, 1, "0 to 1");
  return o;
}

Trajectory parse_trajectory(const YamlField& f, const Scenario& sc) {
  const std::string type = f["type"].one_of({"linear", "waypoints"});
  Trajectory t;
  if (type == "linear") {
    f.only_keys({"type", "frame", "p0_m", "velocity_mps"});
    t.kind = Trajectory::Kind::linear;
    const YamlField frame = f["frame"];
    t.frame_site = sc.site_index(frame.text());
    if (t.frame_site < 0) frame.fail_value("names no site of this scenario");
    t.p0_m = vector3(f["p0_m"]);
    t.velocity_mps = vector3(f["velocity_mps"]);
    return t;
  }
  f.only_keys({"type", "points"});
  t.kind = Trajectory::Kind::waypoints;
  for (const YamlField& p : f["points"].sequence()) {
    p.only_keys({"t_s", "lat_deg", "lon_deg", "height_m"});
    Waypoint w;
    const YamlField time = p["t_s"];
    w.t_s = time.number();
    if (!t.waypoints.empty() && w.t_s <= t.waypoints.back().t_s) {
      time.fail_value("must be later than the previous waypoint's t_s");
    }
    w.position.lat_rad = p["lat_deg"].number_in(-90, 90, "-90 to 90 degrees") * core::kDegToRad;
    w.position.lon_rad = p["lon_deg"].number_in(-180, 180, "-180 to 180 degrees") * core::kDegToRad;
    w.position.height_m = p["height_m"].number_in(-1e4, 1e5, "-10000 to 100000 m");
    t.waypoints.push_back(w);
  }
  if (t.waypoints.size() < 2) f["points"].fail("a waypoint trajectory needs at least 2 points");
  return t;
}

}  // namespace

ScenarioSite parse_scenario_site(const YamlField& f, bool bias_required,
                                 const config::SiteWeather& weather,
                                 const std::vector<std::string>& extra_keys) {
  return parse_site(f, bias_required, weather, extra_keys);
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario_field(YamlField::load_file(path));
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& name) {
  return parse_scenario_field(YamlField::from_string(yaml_text, name));
}

Scenario parse_scenario_field(const YamlField& root) {
  root.only_keys({"version", "name", "description", "atmosphere", "sites", "targets", "sampling",
                  "filter", "outliers", "runs", "seed"});
  root["version"].integer_in(1, 1);
  Scenario sc;
  sc.source = root.file();
  sc.name = root.has("name") ? root["name"].text() : std::string("unnamed");
  std::set<std::string> site_ids;
  config::SiteWeather weather;
  if (auto a = root.optional("atmosphere")) weather = config::read_atmosphere(*a);
  sc.atmosphere = weather.atmosphere;
  sc.sigma_baro_m = weather.sigma_baro_m;
  for (const YamlField& f : root["sites"].sequence()) {
    ScenarioSite s = parse_site(f, true, weather);
    if (!site_ids.insert(s.descriptor.site_id).second) {
      f["id"].fail("duplicate site id \"" + s.descriptor.site_id + "\"");
    }
    sc.sites.push_back(s);
  }
  if (sc.sites.size() < 2) root["sites"].fail("at least 2 sites are needed to register");
  std::set<TargetId> target_ids;
  for (const YamlField& f : root["targets"].sequence()) {
    f.only_keys({"id", "trajectory"});
    ScenarioTarget t;
    const YamlField id = f["id"];
    t.id = static_cast<TargetId>(id.integer_in(0, 0xFFFFFFFFLL));
    if (!target_ids.insert(t.id).second) id.fail("duplicate target id " + std::to_string(t.id));
    t.trajectory = parse_trajectory(f["trajectory"], sc);
    sc.targets.push_back(std::move(t));
  }
  const YamlField sampling = root["sampling"];
  sampling.only_keys({"period_s", "steps", "start_stamp_ns"});
  const YamlField period = sampling["period_s"];
  sc.period_s = period.number_in(1e-3, 3600.0, "0.001 to 3600 s");
  sc.steps = static_cast<int>(sampling["steps"].integer_in(1, 1000000));
  // Every site declares the period it scans at: the engine aligns to the fastest.
  for (ScenarioSite& s : sc.sites) s.descriptor.scan_period_s = s.scan_period(sc.period_s);
  config::FieldMap where;
  // The epoch is the sampling period, centred on the sampling instants (registrar_config_for).
  where.bind("epoch_ns", period);
  if (auto s = sampling.optional("start_stamp_ns")) {
    sc.start_stamp_ns = s->integer_in(0, kMaxStartStampNs);
    where.bind("epoch_offset_ns", *s);
  }
  if (auto f = root.optional("filter")) {
    // The epoch and its offset are the sampling's; the rest as in the registrar's engine:.
    config::read_engine_section(
        *f,
        {"estimator", "prior", "pairing_tolerance_s", "workers", "gate", "alignment",
         "process_noise", "change_detection", "debias_conversion"},
        sc.registrar, where);
  }
  where.raise_first(core::check(registrar_config_for(sc)), root);
  if (auto o = root.optional("outliers")) sc.outliers = parse_outliers(*o);
  if (auto r = root.optional("runs")) sc.runs = static_cast<int>(r->integer_in(1, 10000000));
  if (auto s = root.optional("seed")) {
    sc.seed = static_cast<std::uint64_t>(s->integer_in(0, 0x7FFFFFFFFFFFFFFFLL));
  }
  return sc;
}

}  // namespace radreg::sim
