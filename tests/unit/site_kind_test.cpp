// Site kinds and bias models (docs/design.md §4.6): what a site's model fixes is fixed, an
// ADS-B station pins a radar's bias absolutely, and the names read and written match.

#include "radreg/core/site_kind.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <memory>
#include <vector>

#include "radreg/core/checkpoint.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/observation.hpp"
#include "radreg/core/plot_check.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/sim/plot_generator.hpp"
#include "radreg/sim/scenario_file.hpp"

namespace radreg::core {
namespace {

SiteDescriptor radar(const char* id, double lat, double lon) {
  SiteDescriptor d;
  d.site_id = id;
  d.lat_deg = lat;
  d.lon_deg = lon;
  d.height_m = 100;
  d.sigma_range_m = 50;
  d.sigma_azimuth_rad = 5e-4;
  d.sigma_elevation_rad = 1e-3;
  return d;
}

SiteDescriptor adsb_station(const char* id, double lat, double lon) {
  SiteDescriptor d = radar(id, lat, lon);
  d.kind = SiteKind::adsb;
  d.bias_model = default_bias_model(SiteKind::adsb);
  d.sigma_horizontal_m = 20;
  d.sigma_vertical_m = 15;
  return d;
}

TEST(SiteKind, NamesReadAndWrittenMatch) {
  for (SiteKind k : {SiteKind::radar_3d, SiteKind::radar_2d, SiteKind::adsb})
    EXPECT_EQ(parse_site_kind(to_string(k)), k);
  EXPECT_FALSE(parse_site_kind("3D").has_value());
  EXPECT_EQ(to_string(default_bias_model(SiteKind::radar_3d)), "[range, azimuth, elevation]");
  EXPECT_EQ(to_string(default_bias_model(SiteKind::radar_2d)), "[range, azimuth, time]");
  EXPECT_EQ(to_string(default_bias_model(SiteKind::adsb)), "[]");
  EXPECT_EQ(bias_model_of({"elevation", "range"}), BiasModel{0b101});
  EXPECT_THROW(bias_model_of({"range", "range"}), std::invalid_argument);
  EXPECT_THROW(bias_model_of({"gain"}), std::invalid_argument);
}

TEST(SiteKind, AModelThatDoesNotFitTheKindIsRefusedByName) {
  SiteDescriptor d = adsb_station("ADSB", 50, 8);
  d.bias_model = BiasModel{0b001};
  auto problems = check(d);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].fields.front(), "bias_model");
  EXPECT_NE(problems[0].why.find("reference"), std::string::npos) << problems[0].why;
  d = radar("R", 50, 8);
  d.kind = SiteKind::radar_2d;
  problems = check(d);  // the 3d default still there: elevation
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].fields.front(), "bias_model");
  d = adsb_station("ADSB", 50, 8);
  d.sigma_vertical_m = 0;
  problems = check(d);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].fields.front(), "sigma_vertical_m");
}

TEST(SiteKind, AnAdsbPlotIsCheckedAsAPosition) {
  Plot p;
  p.site_id = "ADSB";
  p.lat_deg = 50;
  p.lon_deg = 8;
  p.height_m = 11000;
  EXPECT_FALSE(check_plot_values(p, SiteKind::adsb).has_value());
  // A radar's plot with these fields would have no range.
  EXPECT_EQ(check_plot_values(p, SiteKind::radar_3d), RejectReason::range_not_positive);
  p.lat_deg = 91;
  EXPECT_EQ(check_plot_values(p, SiteKind::adsb), RejectReason::position_out_of_range);
  p.lat_deg = 50;
  p.horizontal_sd_m = -1;
  EXPECT_EQ(check_plot_values(p, SiteKind::adsb), RejectReason::position_out_of_range);
  p.horizontal_sd_m = std::nan("");
  EXPECT_EQ(check_plot_values(p, SiteKind::adsb), RejectReason::not_finite);
}

// Conditioning on the fixed rows is the solve on the other rows alone (to rounding: Eigen's
// vectorised loops group the sums by the matrix's size).
TEST(SiteKind, FixedRowsAreConditionedOnExactly) {
  const int n = 9;
  Eigen::MatrixXd g = Eigen::MatrixXd::Random(14, n);
  Information info(n);
  info.matrix = g.transpose() * g;
  info.vector = Eigen::VectorXd::Random(n);
  const std::vector<int> fixed = {2, 5, 6};
  const std::vector<int> free = {0, 1, 3, 4, 7, 8};
  const Estimate e = solve_information(info, fixed);
  Information reduced(static_cast<int>(free.size()));
  for (std::size_t i = 0; i < free.size(); ++i) {
    reduced.vector[static_cast<Eigen::Index>(i)] = info.vector[free[i]];
    for (std::size_t j = 0; j < free.size(); ++j)
      reduced.matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          info.matrix(free[i], free[j]);
  }
  const Estimate r = solve_information(reduced);
  for (std::size_t i = 0; i < free.size(); ++i) {
    const auto near = [](double x, double y) {
      return std::abs(x - y) <= 1e-12 * (1 + std::abs(y));
    };
    EXPECT_TRUE(near(e.bias[free[i]], r.bias[static_cast<Eigen::Index>(i)]));
    for (std::size_t j = 0; j < free.size(); ++j)
      EXPECT_TRUE(near(e.covariance(free[i], free[j]),
                       r.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))));
  }
  for (int f : fixed) {
    EXPECT_EQ(e.bias[f], 0.0);
    EXPECT_EQ(e.covariance.row(f).norm(), 0.0);
    EXPECT_EQ(e.covariance.col(f).norm(), 0.0);
  }
  const Prior prior =
      make_prior({}, {1000, 0.01, 0.01, 1e-3, 1.0}, {BiasModel{}, BiasModel{0b011}});
  // Site 0 fixes its range gain and time (rows 3, 4), site 1 its elevation too (7, 8, 9).
  EXPECT_EQ(prior.fixed, (std::vector<int>{3, 4, 7, 8, 9}));
  EXPECT_EQ(prior.information().matrix(7, 7), 0.0);
  EXPECT_EQ(prior.variance[7], 0.0);
  EXPECT_GT(prior.variance[5], 0.0);
}

// One radar plot and one ADS-B report of the same target, noise-free: three equations in the
// radar's three biases, which they give exactly (linearised at the truth).
TEST(SiteKind, AnAdsbReportPinsARadarsBiasAbsolutely) {
  const SiteModel r(radar("R", 50.0, 8.0), 0);
  const SiteModel a(adsb_station("ADSB", 50.3, 8.4), 1);
  const Geodetic where{50.6 * kDegToRad, 9.1 * kDegToRad, 10500};
  const Eigen::Vector3d x = geodetic_to_ecef(where);
  const Eigen::Vector3d bias(150, 0.002, -0.003);
  const std::vector<SiteMeasurement> group = {
      {&r, measurement_of(r, x) + bias, polar_bias(bias), 0.0, Eigen::Vector3d::Zero(), 0.0},
      {&a, measurement_of(a, x), BiasVector::Zero(), 12.0, Eigen::Vector3d::Zero(), 0.0}};
  EXPECT_NEAR(measurement_of(a, x)[2], 10500, 1e-6);
  PairObservation obs;
  build_co_observation<2>(group, obs);
  // The report's columns are zero: an ADS-B station has no bias.
  EXPECT_EQ(obs.design.rightCols<kBiasPerSite>().norm(), 0.0);
  const Eigen::Vector3d solved = obs.design.leftCols<3>().lu().solve(obs.pseudo_measurement);
  EXPECT_LT((solved - bias).cwiseQuotient(Eigen::Vector3d(1, 1e-5, 1e-5)).norm(), 1e-3)
      << solved.transpose();
  // The report's noise is on its own axes: 12 m per horizontal axis, 15 m up.
  const Eigen::Matrix3d local = enu_to_ecef_rotation(where);
  const Eigen::Matrix3d noise = local.transpose() * detail::adsb_terms(group[1]).noise_cov * local;
  EXPECT_NEAR(noise(0, 0), 144, 1e-9);
  EXPECT_NEAR(noise(1, 1), 144, 1e-9);
  EXPECT_NEAR(noise(2, 2), 225, 1e-9);
  EXPECT_NEAR(noise(0, 2), 0, 1e-9);
}

// One noise-free radar plot of the target at `where` (with the radar's bias) and the ADS-B
// report of it at `reported`, both stamped `stamp_ns`; fails the test if either is rejected.
void submit_pair(Registrar& reg, const SiteModel& radar_model, const Eigen::Vector3d& bias,
                 TargetId target, std::int64_t stamp_ns, const Eigen::Vector3d& where_ecef,
                 const Eigen::Vector3d& reported_ecef, std::uint64_t& sequence) {
  const Eigen::Vector3d polar = measurement_of(radar_model, where_ecef) + bias;
  Plot p;
  p.target_id = target;
  p.stamp_ns = stamp_ns;
  p.sequence = ++sequence;
  p.site_id = radar_model.descriptor.site_id;
  p.range_m = polar[0];
  p.azimuth_rad = polar[1];
  p.elevation_rad = polar[2];
  EXPECT_FALSE(reg.submit(p).has_value());
  const Geodetic g = ecef_to_geodetic(reported_ecef);
  Plot q;
  q.target_id = target;
  q.stamp_ns = stamp_ns;
  q.sequence = ++sequence;
  q.site_id = "ADSB";
  q.lat_deg = g.lat_rad / kDegToRad;
  q.lon_deg = g.lon_rad / kDegToRad;
  q.height_m = g.height_m;
  EXPECT_FALSE(reg.submit(q).has_value());
}

// A 1 s epoch, the prior of the shipped scenarios.
// A radar R and an ADS-B station registered, with the radar's bias and the plots' sequence.
struct RadarAndStation {
  SiteDescriptor radar_site = radar("R", 50.0, 8.0);
  SiteDescriptor station = adsb_station("ADSB", 50.3, 8.4);
  SiteModel radar_model{radar_site, 0};
  Eigen::Vector3d bias{150, 0.002, -0.003};
  std::uint64_t sequence = 0;
  explicit RadarAndStation(Registrar& reg) {
    reg.register_site(radar_site);
    reg.register_site(station);
  }
};

RegistrarConfig one_second_epochs() {
  RegistrarConfig cfg;
  cfg.epoch_ns = 1'000'000'000;
  cfg.pairing_tolerance_ns = 100'000'000;
  cfg.prior_sd = {2000, 0.02, 0.03, 0.01, 10.0};
  return cfg;
}

// The registrar end to end: one radar and one ADS-B station, noise-free plots of three targets
// over a few epochs. The radar's bias comes out, the station's is fixed at 0 with sd 0, and
// the station has nothing to observe.
TEST(SiteKind, OneRadarIsRegisteredAgainstAdsbAlone) {
  const RegistrarConfig cfg = one_second_epochs();
  std::vector<EpochEstimate> epochs;
  Registrar reg(cfg, [&](const EpochEstimate& e) { epochs.push_back(e); });
  RadarAndStation net(reg);
  const SiteDescriptor& rd = net.radar_site;
  const SiteDescriptor& ad = net.station;
  const Eigen::Vector3d& bias = net.bias;
  for (int k = 1; k <= 6; ++k) {
    for (int t = 0; t < 3; ++t) {
      const Geodetic where{(50.4 + 0.2 * t) * kDegToRad, (8.6 + 0.3 * t + 0.01 * k) * kDegToRad,
                           9000.0 + 1000 * t};
      const Eigen::Vector3d x = geodetic_to_ecef(where);
      submit_pair(reg, net.radar_model, bias, static_cast<TargetId>(t + 1), k * cfg.epoch_ns, x, x,
                  net.sequence);
    }
  }
  reg.flush();
  ASSERT_FALSE(epochs.empty());
  const EpochEstimate& e = epochs.back();
  EXPECT_NEAR(e.fused.bias[0], bias[0], 1.0);
  EXPECT_NEAR(e.fused.bias[1], bias[1], 1e-5);
  EXPECT_NEAR(e.fused.bias[2], bias[2], 1e-5);
  for (int i = 3; i < 6; ++i) {
    EXPECT_EQ(e.fused.bias[i], 0.0);
    EXPECT_EQ(e.fused.covariance(i, i), 0.0);
  }
  ASSERT_EQ(e.observability.size(), 2u);
  EXPECT_EQ(e.observability[0].estimated_parameters, 3);
  EXPECT_GT(e.observability[0].information_ratio, 1.0);
  EXPECT_EQ(e.observability[1].estimated_parameters, 0);
  ASSERT_EQ(e.bias_models.size(), 2u);
  EXPECT_EQ(e.bias_models[1], BiasModel{0});

  // What a site estimates cannot change under the registrar.
  SiteDescriptor changed = rd;
  changed.bias_model = BiasModel{0b011};
  EXPECT_THROW(reg.register_site(changed), std::invalid_argument);

  // A checkpoint keeps the kinds and models.
  CheckpointWriter w;
  reg.save(w);
  Registrar again(cfg, [](const EpochEstimate&) {});
  CheckpointReader in(w.bytes());
  again.restore(in);
  EXPECT_THROW(again.register_site(changed), std::invalid_argument);
  EXPECT_NO_THROW(again.register_site(ad));
}

// A target whose ADS-B position is 200 m off what the radar sees (a wrong position: most
// co-observations pass the gate, their sum does not) is excluded and named as an ADS-B
// disagreement; the others register the radar.
TEST(SiteKind, AnAircraftWhoseAdsbDisagreesWithTheRadarIsNamed) {
  const RegistrarConfig cfg = one_second_epochs();
  Registrar reg(cfg, [](const EpochEstimate&) {});
  RadarAndStation net(reg);
  const Eigen::Vector3d& bias = net.bias;
  for (int k = 1; k <= 120; ++k) {
    for (int t = 0; t < 4; ++t) {
      const Geodetic where{(50.4 + 0.2 * t) * kDegToRad, (8.6 + 0.3 * t + 0.002 * k) * kDegToRad,
                           9000.0 + 1000 * t};
      const Eigen::Vector3d x = geodetic_to_ecef(where);
      // Target 4 reports a position 200 m east of where it is.
      const Eigen::Vector3d reported =
          t == 3 ? Eigen::Vector3d(x + enu_to_ecef_rotation(where) * Eigen::Vector3d(200, 0, 0))
                 : x;
      submit_pair(reg, net.radar_model, bias, static_cast<TargetId>(t + 1), k * cfg.epoch_ns, x,
                  reported, net.sequence);
    }
  }
  reg.flush();
  EXPECT_EQ(reg.counters().excluded_targets, 1u);
  EXPECT_EQ(reg.counters().adsb_disagreements, 1u);
  ASSERT_TRUE(reg.last_adsb_disagreement().has_value());
  EXPECT_EQ(reg.last_adsb_disagreement()->target, 4u);
  EXPECT_EQ(reg.last_adsb_disagreement()->station, "ADSB");
  // A checkpoint keeps it.
  CheckpointWriter w;
  reg.save(w);
  Registrar again(cfg, [](const EpochEstimate&) {});
  CheckpointReader in(w.bytes());
  again.restore(in);
  EXPECT_EQ(again.counters().adsb_disagreements, 1u);
  ASSERT_TRUE(again.last_adsb_disagreement().has_value());
  EXPECT_EQ(again.last_adsb_disagreement()->epoch_index, reg.last_adsb_disagreement()->epoch_index);
}

// A 3d radar whose model leaves out elevation: the elevation bias is fixed at 0, the others
// estimated as before.
TEST(SiteKind, ARadarsFixedParameterStaysZero) {
  const sim::Scenario sc = sim::parse_scenario(R"(
version: 1
sites:
  - {id: A, lat_deg: 50, lon_deg: 8, height_m: 100, sigma_range_m: 50, sigma_azimuth_deg: 0.03,
     sigma_elevation_deg: 0.05, bias: {range_m: 100, azimuth_rad: 0.001, elevation_rad: 0}}
  - {id: B, lat_deg: 50.5, lon_deg: 9, height_m: 100, sigma_range_m: 50, sigma_azimuth_deg: 0.03,
     sigma_elevation_deg: 0.05, bias_model: [range, azimuth],
     bias: {range_m: -80, azimuth_rad: -0.002, elevation_rad: 0}}
targets:
  - {id: 1, trajectory: {type: linear, frame: A, p0_m: [40000, 30000, 9000], velocity_mps: [100, 0, 0]}}
  - {id: 2, trajectory: {type: linear, frame: A, p0_m: [-30000, 60000, 10000], velocity_mps: [0, -100, 0]}}
sampling: {period_s: 4, steps: 30}
)",
                                               "fixed.yaml");
  EXPECT_EQ(sc.sites[1].descriptor.bias_model, BiasModel{0b011});
  EXPECT_EQ(sc.estimated_dimension(), 5);
  std::vector<EpochEstimate> epochs;
  Registrar reg(sim::registrar_config_for(sc),
                [&](const EpochEstimate& e) { epochs.push_back(e); });
  for (const auto& s : sc.sites) reg.register_site(s.descriptor);
  std::vector<sim::PlotGenerator> gens;
  for (int i = 0; i < 2; ++i) gens.emplace_back(sc, sc.seed, 0, i);
  for (int k = 1; k <= sc.steps; ++k) {
    for (auto& g : gens) {
      for (const Plot& p : g.step(k)) reg.submit(p);
    }
  }
  reg.flush();
  ASSERT_FALSE(epochs.empty());
  const Estimate& f = epochs.back().fused;
  const int elevation_b = kBiasPerSite + kElevationParameter;
  EXPECT_EQ(f.bias[elevation_b], 0.0);
  EXPECT_EQ(f.covariance(elevation_b, elevation_b), 0.0);
  EXPECT_GT(f.covariance(kBiasPerSite + kAzimuthParameter, kBiasPerSite + kAzimuthParameter), 0.0);
  EXPECT_EQ(epochs.back().observability[1].estimated_parameters, 2);
  EXPECT_EQ(epochs.back().observability[1].weakest_direction[2], 0.0);
}

TEST(SiteKind, AScenarioSaysWhatIsWrongWithAnAdsbSite) {
  const auto scenario_with = [](const std::string& adsb) {
    return std::string(R"(
version: 1
sites:
  - {id: A, lat_deg: 50, lon_deg: 8, height_m: 100, sigma_range_m: 50, sigma_azimuth_deg: 0.03,
     sigma_elevation_deg: 0.05, bias: {range_m: 100, azimuth_rad: 0.001, elevation_rad: 0}}
  - )") + adsb +
           R"(
targets:
  - {id: 1, trajectory: {type: linear, frame: A, p0_m: [40000, 30000, 9000], velocity_mps: [100, 0, 0]}}
sampling: {period_s: 4, steps: 3}
)";
  };
  const auto error_of = [&](const std::string& adsb) -> std::string {
    try {
      sim::parse_scenario(scenario_with(adsb), "adsb.yaml");
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("{id: S, kind: adsb, lat_deg: 50, lon_deg: 8, height_m: 0, nacp: 8}"), "");
  EXPECT_NE(error_of("{id: S, kind: adsb, lat_deg: 50, lon_deg: 8, height_m: 0, "
                     "bias: {range_m: 1, azimuth_rad: 0, elevation_rad: 0}}")
                .find("reference"),
            std::string::npos);
  EXPECT_NE(error_of("{id: S, kind: adsb, lat_deg: 50, lon_deg: 8, height_m: 0, "
                     "bias_model: [range]}")
                .find("bias_model"),
            std::string::npos);
  EXPECT_NE(error_of("{id: S, kind: ads-b, lat_deg: 50, lon_deg: 8, height_m: 0}").find("kind"),
            std::string::npos);
  EXPECT_NE(
      error_of("{id: S, kind: adsb, lat_deg: 50, lon_deg: 8, height_m: 0, nacp: 12}").find("nacp"),
      std::string::npos);
  EXPECT_NE(error_of("{id: S, lat_deg: 50, lon_deg: 8, height_m: 0, sigma_range_m: 5, "
                     "sigma_azimuth_deg: 0.1, sigma_elevation_deg: 0.1, sigma_vertical_m: 3, "
                     "bias: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}}")
                .find("adsb"),
            std::string::npos);
}

}  // namespace
}  // namespace radreg::core
