#include "radreg/scenario.hpp"

#include <cmath>
#include <set>

#include "radreg/yaml_reader.hpp"

namespace radreg::core {
namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Eigen::Vector3d vector3(const YamlField& f) {
  const auto items = f.sequence();
  if (items.size() != 3) f.fail("expected a sequence of 3 numbers [east, north, up]");
  return {items[0].number(), items[1].number(), items[2].number()};
}

ScenarioSite parse_site(const YamlField& f) {
  f.only_keys({"id", "lat_deg", "lon_deg", "height_m", "sigma_range_m", "sigma_azimuth_deg",
               "sigma_elevation_deg", "bias", "max_range_m"});
  ScenarioSite s;
  s.descriptor.site_id = f["id"].text();
  s.descriptor.lat_deg = f["lat_deg"].number_in(-90, 90, "-90 to 90 degrees");
  s.descriptor.lon_deg = f["lon_deg"].number_in(-180, 180, "-180 to 180 degrees");
  s.descriptor.height_m = f["height_m"].number_in(-1e4, 1e5, "-10000 to 100000 m");
  s.descriptor.sigma_range_m = f["sigma_range_m"].positive();
  s.descriptor.sigma_azimuth_rad = f["sigma_azimuth_deg"].positive() * kDegToRad;
  s.descriptor.sigma_elevation_rad = f["sigma_elevation_deg"].positive() * kDegToRad;
  s.true_bias = parse_site_bias(f["bias"], false);
  if (auto r = f.optional("max_range_m")) s.max_range_m = r->positive();
  return s;
}

Trajectory parse_trajectory(const YamlField& f, const Scenario& sc) {
  const std::string type = f["type"].one_of({"linear", "waypoints"});
  Trajectory t;
  if (type == "linear") {
    f.only_keys({"type", "frame", "p0_m", "velocity_mps"});
    t.kind = Trajectory::Kind::linear;
    const YamlField frame = f["frame"];
    t.frame_site = sc.site_index(frame.text());
    if (t.frame_site < 0)
      frame.fail("value \"" + frame.text() + "\" names no site of this scenario");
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
      time.fail("value must be later than the previous waypoint's t_s");
    }
    w.position.lat_rad = p["lat_deg"].number_in(-90, 90, "-90 to 90 degrees") * kDegToRad;
    w.position.lon_rad = p["lon_deg"].number_in(-180, 180, "-180 to 180 degrees") * kDegToRad;
    w.position.height_m = p["height_m"].number_in(-1e4, 1e5, "-10000 to 100000 m");
    t.waypoints.push_back(w);
  }
  if (t.waypoints.size() < 2) f["points"].fail("a waypoint trajectory needs at least 2 points");
  return t;
}

void parse_filter(const YamlField& f, RegistrarConfig& c) {
  f.only_keys({"estimator", "prior", "pairing_tolerance_s", "workers"});
  if (auto e = f.optional("estimator")) {
    parse_estimator(e->one_of({"paper", "relinearized"}), c.estimator);
  }
  if (auto p = f.optional("prior")) {
    p->only_keys({"beta0", "sd"});
    c.prior_mean = parse_site_bias((*p)["beta0"], false);
    c.prior_sd = parse_site_bias((*p)["sd"], true);
  }
  if (auto t = f.optional("pairing_tolerance_s")) {
    c.pairing_tolerance_ns = std::llround(t->number_in(0.0, 10.0, "0 to 10 s") * 1e9);
  }
  if (auto w = f.optional("workers")) c.workers = static_cast<int>(w->integer_in(0, 256));
}

}  // namespace

SiteBias parse_site_bias(const YamlField& f, bool positive) {
  f.only_keys({"range_m", "azimuth_rad", "elevation_rad"});
  SiteBias b;
  if (positive) {
    b.range_m = f["range_m"].positive();
    b.azimuth_rad = f["azimuth_rad"].positive();
    b.elevation_rad = f["elevation_rad"].positive();
  } else {
    b.range_m = f["range_m"].number_in(-1e5, 1e5, "-100000 to 100000 m");
    b.azimuth_rad = f["azimuth_rad"].number_in(-0.5, 0.5, "-0.5 to 0.5 rad");
    b.elevation_rad = f["elevation_rad"].number_in(-0.5, 0.5, "-0.5 to 0.5 rad");
  }
  return b;
}

std::int64_t Scenario::stamp_of_step(int k) const {
  return start_stamp_ns + std::llround(static_cast<double>(k) * period_s * 1e9);
}

int Scenario::site_index(const SiteId& id) const {
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (sites[i].descriptor.site_id == id) return static_cast<int>(i);
  }
  return -1;
}

std::optional<Eigen::Vector3d> Scenario::target_position(const ScenarioTarget& target,
                                                         int k) const {
  const double t = k * period_s;
  const Trajectory& tr = target.trajectory;
  if (tr.kind == Trajectory::Kind::linear) {
    const ScenarioSite& s = sites[static_cast<std::size_t>(tr.frame_site)];
    const SiteFrame frame(Geodetic{s.descriptor.lat_deg * kDegToRad,
                                   s.descriptor.lon_deg * kDegToRad, s.descriptor.height_m});
    return frame.enu_to_ecef(tr.p0_m + tr.velocity_mps * t);
  }
  const auto& w = tr.waypoints;
  if (t < w.front().t_s || t > w.back().t_s) return std::nullopt;
  std::size_t i = 1;
  while (i + 1 < w.size() && w[i].t_s < t) ++i;
  const double u = (t - w[i - 1].t_s) / (w[i].t_s - w[i - 1].t_s);
  const Eigen::Vector3d a = geodetic_to_ecef(w[i - 1].position);
  const Eigen::Vector3d b = geodetic_to_ecef(w[i].position);
  return a + u * (b - a);
}

Eigen::VectorXd Scenario::true_bias_vector() const {
  Eigen::VectorXd b(3 * static_cast<int>(sites.size()));
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const SiteBias& s = sites[i].true_bias;
    b.segment<3>(3 * static_cast<int>(i)) << s.range_m, s.azimuth_rad, s.elevation_rad;
  }
  return b;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario_field(YamlField::load_file(path));
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& name) {
  return parse_scenario_field(YamlField::from_string(yaml_text, name));
}

Scenario parse_scenario_field(const YamlField& root) {
  root.only_keys(
      {"version", "name", "description", "sites", "targets", "sampling", "filter", "runs", "seed"});
  root["version"].integer_in(1, 1);
  Scenario sc;
  sc.source = root.file();
  sc.name = root.has("name") ? root["name"].text() : std::string("unnamed");
  std::set<std::string> site_ids;
  for (const YamlField& f : root["sites"].sequence()) {
    ScenarioSite s = parse_site(f);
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
  sc.period_s = sampling["period_s"].number_in(1e-3, 3600.0, "0.001 to 3600 s");
  sc.steps = static_cast<int>(sampling["steps"].integer_in(1, 1000000));
  if (auto s = sampling.optional("start_stamp_ns")) {
    sc.start_stamp_ns = s->integer_in(0, 4'000'000'000'000'000'000LL);
  }
  if (auto f = root.optional("filter")) parse_filter(*f, sc.registrar);
  if (sc.registrar.pairing_tolerance_ns * 2 >= std::llround(sc.period_s * 1e9)) {
    root["filter"]["pairing_tolerance_s"].fail("must be less than half of sampling.period_s");
  }
  if (auto r = root.optional("runs")) sc.runs = static_cast<int>(r->integer_in(1, 10000000));
  if (auto s = root.optional("seed")) {
    sc.seed = static_cast<std::uint64_t>(s->integer_in(0, 0x7FFFFFFFFFFFFFFFLL));
  }
  return sc;
}

RegistrarConfig registrar_config_for(const Scenario& sc) {
  RegistrarConfig c = sc.registrar;
  c.epoch_ns = std::llround(sc.period_s * 1e9);
  c.epoch_offset_ns = sc.start_stamp_ns - c.epoch_ns / 2;
  c.site_timeout_ns = std::max<std::int64_t>(c.site_timeout_ns, 10 * c.epoch_ns);
  return c;
}

double NoiseSource::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Marsaglia's polar method on 53-bit uniforms in (-1, 1).
  for (;;) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-52 - 1.0;
    const double v = static_cast<double>(engine_() >> 11) * 0x1.0p-52 - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) {
      const double m = std::sqrt(-2.0 * std::log(s) / s);
      spare_ = v * m;
      has_spare_ = true;
      return u * m;
    }
  }
}

std::uint64_t run_seed(std::uint64_t seed, int run, int site_index) {
  return splitmix(splitmix(splitmix(seed) ^ static_cast<std::uint64_t>(run)) ^
                  static_cast<std::uint64_t>(site_index));
}

PlotGenerator::PlotGenerator(const Scenario& scenario, std::uint64_t seed, int run, int site_index)
    : scenario_(scenario),
      site_index_(site_index),
      frame_(Geodetic{
          scenario.sites[static_cast<std::size_t>(site_index)].descriptor.lat_deg * kDegToRad,
          scenario.sites[static_cast<std::size_t>(site_index)].descriptor.lon_deg * kDegToRad,
          scenario.sites[static_cast<std::size_t>(site_index)].descriptor.height_m}),
      noise_(run_seed(seed, run, site_index)) {}

std::vector<Plot> PlotGenerator::step(int k) {
  const ScenarioSite& site = scenario_.sites[static_cast<std::size_t>(site_index_)];
  const SiteDescriptor& d = site.descriptor;
  std::vector<Plot> plots;
  for (const ScenarioTarget& target : scenario_.targets) {
    const auto position = scenario_.target_position(target, k);
    if (!position) continue;
    const Eigen::Vector3d truth = enu_to_polar(frame_.ecef_to_enu(*position));
    if (site.max_range_m && truth[0] > *site.max_range_m) continue;
    Plot p;
    p.site_id = d.site_id;
    p.target_id = target.id;
    p.stamp_ns = scenario_.stamp_of_step(k);
    p.sequence = ++sequence_;
    // measured = true + bias + noise (DESIGN §4)
    p.range_m = truth[0] + site.true_bias.range_m + d.sigma_range_m * noise_.normal();
    p.azimuth_rad =
        wrap_two_pi(truth[1] + site.true_bias.azimuth_rad + d.sigma_azimuth_rad * noise_.normal());
    p.elevation_rad =
        truth[2] + site.true_bias.elevation_rad + d.sigma_elevation_rad * noise_.normal();
    plots.push_back(p);
  }
  return plots;
}

}  // namespace radreg::core
