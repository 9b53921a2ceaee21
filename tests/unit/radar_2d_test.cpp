// 2D Mode S radars (docs/design.md §4.6): a plot's position from its slant range, azimuth and
// the target's reported height; its derivatives; the target's altimeter offset eliminated
// exactly; the plot's checks; a scenario's and a config's 2d keys.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <string>
#include <vector>

#include "radreg/core/atmosphere.hpp"
#include "radreg/core/elevation_of_height.hpp"
#include "radreg/core/information.hpp"
#include "radreg/core/observation.hpp"
#include "radreg/core/plot_check.hpp"
#include "radreg/core/publication_policy.hpp"
#include "radreg/core/registrar.hpp"
#include "radreg/core/registrar_config.hpp"
#include "radreg/core/site_kind.hpp"
#include "radreg/sim/scenario_file.hpp"
#include "test_support.hpp"

namespace radreg::core {
namespace {

SiteDescriptor mode_s_radar(const char* id, double lat, double lon) {
  SiteDescriptor d;
  d.site_id = id;
  d.kind = SiteKind::radar_2d;
  d.bias_model = default_bias_model(SiteKind::radar_2d);
  d.lat_deg = lat;
  d.lon_deg = lon;
  d.height_m = 300;
  d.sigma_range_m = 30;
  d.sigma_azimuth_rad = 8e-4;
  d.atmosphere.qnh_hpa = 1002;
  d.atmosphere.temperature_offset_c = -7;
  d.atmosphere.geoid_undulation_m = 48;
  d.sigma_baro_m = 30;
  return d;
}

// The ECEF position of a 2d measurement (range, azimuth, height), exactly.
Eigen::Vector3d position_of(const SiteModel& site, const Eigen::Vector3d& m) {
  const double e = *elevation_of_height(site.frame, m[0], m[1], m[2]);
  return site.frame.enu_to_ecef(polar_to_enu({m[0], m[1], e}));
}

TEST(Radar2d, APlotIsThePointOfItsRangeAzimuthAndHeight) {
  const SiteModel site(mode_s_radar("R", 50.0, 8.5), 0);
  const Eigen::Vector3d target = geodetic_to_ecef({50.6 * kDegToRad, 9.3 * kDegToRad, 10'500.0});
  const Eigen::Vector3d m = measurement_of(site, target);
  EXPECT_NEAR(m[2], 10'500.0, 1e-6);
  const detail::SiteTerms t =
      detail::site_terms({&site, m, BiasVector::Zero(), 0.0, Eigen::Vector3d::Zero(), 0.0});
  EXPECT_LT((t.position_ecef - target).norm(), 1e-5);
}

TEST(Radar2d, ItsColumnsAreTheDerivativesOfThePosition) {
  SiteDescriptor d = mode_s_radar("R", 50.0, 8.5);
  const SiteModel site(d, 0);
  for (const Eigen::Vector3d& target :
       {geodetic_to_ecef({50.6 * kDegToRad, 9.3 * kDegToRad, 10'500.0}),
        geodetic_to_ecef({49.8 * kDegToRad, 8.3 * kDegToRad, 3'000.0}),
        geodetic_to_ecef({51.7 * kDegToRad, 8.6 * kDegToRad, 12'000.0})}) {
    const Eigen::Vector3d m = measurement_of(site, target);
    const Eigen::Vector3d lin(35.0, 1e-3, 0.0);
    const detail::SiteTerms t =
        detail::site_terms({&site, m, polar_bias(lin), 0.0, Eigen::Vector3d::Zero(), 0.0});
    // a = -d position / d (range, azimuth) at the corrected measurement; the offset's column
    // is -d position / d height.
    const Eigen::Vector3d steps(1.0, 1e-6, 1.0);
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d up = m - lin, down = m - lin;
      up[c] += steps[c];
      down[c] -= steps[c];
      const Eigen::Vector3d derivative =
          (position_of(site, up) - position_of(site, down)) / (2 * steps[c]);
      const Eigen::Vector3d column = c < 2 ? Eigen::Vector3d(t.a.col(c)) : t.nuisance;
      EXPECT_LT((column + derivative).norm(), 1e-6 * derivative.norm()) << "column " << c;
    }
    EXPECT_EQ(t.a.col(2).norm(), 0.0);  // no elevation bias
    EXPECT_LT((t.position_ecef - position_of(site, m - lin)).norm(), 1e-6);
    // The noise: range, azimuth and the report's quantisation through those columns.
    const double q = d.altitude_resolution_m * d.altitude_resolution_m / 12.0;
    const Eigen::Matrix3d expected =
        d.sigma_range_m * d.sigma_range_m * t.a.col(0) * t.a.col(0).transpose() +
        d.sigma_azimuth_rad * d.sigma_azimuth_rad * t.a.col(1) * t.a.col(1).transpose() +
        q * t.nuisance * t.nuisance.transpose();
    EXPECT_LT((t.noise_cov - expected).norm(), 1e-9 * expected.norm());
  }
}

// The information of (beta, offset) as one dense matrix, from the same co-observations.
TEST(Radar2d, TheAltimeterOffsetIsEliminatedExactly) {
  const SiteModel a(mode_s_radar("A", 50.0, 8.5), 0);
  const SiteModel b(mode_s_radar("B", 50.9, 9.1), 1);
  SiteInformation info;
  const int n = 2 * kBiasPerSite;
  Eigen::MatrixXd joint = Eigen::MatrixXd::Zero(n + 1, n + 1);
  Eigen::VectorXd joint_vector = Eigen::VectorXd::Zero(n + 1);
  double prior = 0.0;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3d target =
        geodetic_to_ecef({(50.3 + 0.02 * k) * kDegToRad, (8.9 - 0.03 * k) * kDegToRad, 10'000.0});
    std::vector<SiteMeasurement> ms = {
        {&a, measurement_of(a, target) + Eigen::Vector3d(40, 1e-3, 25), BiasVector::Zero(), 0.0,
         Eigen::Vector3d::Zero(), 0.0},
        {&b, measurement_of(b, target) + Eigen::Vector3d(-20, 2e-4, 25), BiasVector::Zero(), 0.0,
         Eigen::Vector3d::Zero(), 0.0}};
    PairObservation obs;
    build_co_observation<2>(ms, obs);
    ASSERT_GT(obs.nuisance_prior_information, 0.0);
    prior = obs.nuisance_prior_information;
    add_co_observation(obs, info);
    Eigen::Matrix<double, 3, 2 * kBiasPerSite + 1> g;
    g << obs.design, obs.nuisance;
    const Eigen::Matrix3d w = obs.noise_cov.inverse();
    joint += g.transpose() * w * g;
    joint_vector += g.transpose() * w * obs.pseudo_measurement;
  }
  joint(n, n) += prior;
  const Eigen::MatrixXd schur = joint.topLeftCorner(n, n) - joint.topRightCorner(n, 1) *
                                                                joint.bottomLeftCorner(1, n) /
                                                                joint(n, n);
  const Eigen::VectorXd schur_vector =
      joint_vector.head(n) - joint.topRightCorner(n, 1) * joint_vector[n] / joint(n, n);
  Information total(n);
  info.add_to(total);
  EXPECT_LT((total.matrix - schur).norm(), 1e-9 * schur.norm());
  EXPECT_LT((total.vector - schur_vector).norm(), 1e-9 * schur_vector.norm());
  // And it is less than what the pairs would give with the height known exactly.
  Eigen::MatrixXd known = joint.topLeftCorner(n, n);
  EXPECT_GT((known - schur).trace(), 0.0);
}

TEST(Radar2d, APlotsAltitudeIsChecked) {
  Plot p;
  p.site_id = "R";
  p.range_m = 90'000;
  p.azimuth_rad = 1.0;
  p.elevation_rad = std::nan("");  // a 2d radar has none: not looked at
  p.pressure_altitude_m = 10'000;
  EXPECT_FALSE(check_plot_values(p, SiteKind::radar_2d).has_value());
  p.pressure_altitude_m = 31'000;
  EXPECT_EQ(check_plot_values(p, SiteKind::radar_2d), RejectReason::altitude_out_of_range);
  p.pressure_altitude_m = std::nan("");
  EXPECT_EQ(check_plot_values(p, SiteKind::radar_2d), RejectReason::not_finite);

  RegistrarConfig c;
  Registrar registrar(c, [](const EpochEstimate&) {});
  registrar.register_site(mode_s_radar("R", 50.0, 8.5));
  p.pressure_altitude_m = 10'000;
  p.sequence = 1;
  EXPECT_FALSE(registrar.submit(p).has_value());
  p.sequence = 2;
  p.range_m = 5'000;  // 10 km up, 5 km away: no elevation reaches it
  EXPECT_EQ(registrar.submit(p), RejectReason::altitude_out_of_range);
  p.sequence = 3;
  p.range_m = 10'500;  // within reach, but 70 degrees up: the cone of silence
  EXPECT_EQ(registrar.submit(p), RejectReason::altitude_out_of_range);
  EXPECT_EQ(
      registrar.counters().rejected[static_cast<std::size_t>(RejectReason::altitude_out_of_range)],
      2u);
}

// The day's QNH changes while the radar runs: a site re-announced with another atmosphere (or
// altimeter sd, or altitude resolution) is an updated site, whose later plots get the new
// heights, not an unchanged one.
TEST(Radar2d, ANewAtmosphereUpdatesTheSite) {
  Registrar registrar(RegistrarConfig{}, [](const EpochEstimate&) {});
  SiteDescriptor d = mode_s_radar("R", 50.0, 8.5);
  ASSERT_EQ(registrar.register_site(d), SiteRegistration::added);
  EXPECT_EQ(registrar.register_site(d), SiteRegistration::unchanged);
  d.atmosphere.qnh_hpa = 1009;
  EXPECT_EQ(registrar.register_site(d), SiteRegistration::updated);
  d.sigma_baro_m = 45;
  EXPECT_EQ(registrar.register_site(d), SiteRegistration::updated);
  d.altitude_resolution_m = 30.48;
  EXPECT_EQ(registrar.register_site(d), SiteRegistration::updated);
  EXPECT_EQ(registrar.register_site(d), SiteRegistration::unchanged);
}

TEST(Radar2d, ADescriptorSaysWhatIsWrongWithIt) {
  SiteDescriptor d = mode_s_radar("R", 50.0, 8.5);
  EXPECT_TRUE(check(d).empty());
  d.bias_model = BiasModel{0b111};
  auto problems = check(d);
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].fields.front(), "bias_model");
  d = mode_s_radar("R", 50.0, 8.5);
  d.sigma_baro_m = 0;
  problems = check(d);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].fields.front(), "sigma_baro_m");
  d = mode_s_radar("R", 50.0, 8.5);
  d.atmosphere.qnh_hpa = 700;
  problems = check(d);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].fields.front(), "atmosphere");
  EXPECT_NE(problems[0].why.find("qnh_hpa"), std::string::npos) << problems[0].why;
}

constexpr const char* k2dScenario = R"(version: 1
atmosphere: {qnh_hpa: 1021, sigma_baro_m: 40}
sites:
  - {id: A, kind: 2d, lat_deg: 50, lon_deg: 8, height_m: 100, sigma_range_m: 30,
     sigma_azimuth_deg: 0.05, bias: {range_m: 100, azimuth_rad: 0.001}}
  - {id: B, kind: 2d, lat_deg: 50.8, lon_deg: 8.4, height_m: 100, sigma_range_m: 30,
     sigma_azimuth_deg: 0.05, bias: {range_m: 100, azimuth_rad: 0.001},
     atmosphere: {temperature_offset_c: -5}, altitude_resolution_m: 30.48}
targets:
  - {id: 1, trajectory: {type: linear, frame: A, p0_m: [10000, 40000, 10000], velocity_mps: [200, 0, 0]}}
sampling: {period_s: 1, steps: 10}
)";

TEST(Radar2d, AScenarioGivesItsSitesTheDaysAtmosphere) {
  const sim::Scenario sc = sim::parse_scenario(k2dScenario, "2d.yaml");
  EXPECT_EQ(sc.sigma_baro_m, 40.0);
  const SiteDescriptor& a = sc.sites[0].descriptor;
  const SiteDescriptor& b = sc.sites[1].descriptor;
  EXPECT_EQ(a.atmosphere.qnh_hpa, 1021.0);
  EXPECT_EQ(a.sigma_baro_m, 40.0);
  EXPECT_EQ(a.altitude_resolution_m, 7.62);
  // A site's own atmosphere: what it gives, the scenario's for the rest.
  EXPECT_EQ(b.atmosphere.qnh_hpa, 1021.0);
  EXPECT_EQ(b.atmosphere.temperature_offset_c, -5.0);
  EXPECT_EQ(b.altitude_resolution_m, 30.48);
  EXPECT_EQ(to_string(a.bias_model), "[range, azimuth, time]");
}

TEST(Radar2d, AScenarioSaysWhatIsWrongWithA2dSite) {
  const auto error_of = [](const std::string& from, const std::string& to) {
    std::string text = k2dScenario;
    text.replace(text.find(from), from.size(), to);
    try {
      sim::parse_scenario(text, "2d.yaml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("azimuth_rad: 0.001}}", "azimuth_rad: 0.001, elevation_rad: 0.002}}")
                .find("a 2d radar measures no elevation"),
            std::string::npos);
  EXPECT_NE(error_of("qnh_hpa: 1021", "qnh_hpa: 2021").find("qnh_hpa"), std::string::npos);
  EXPECT_NE(error_of("temperature_offset_c: -5", "temperature: -5").find("temperature"),
            std::string::npos);
  EXPECT_NE(error_of("kind: 2d, lat_deg: 50.8,", "lat_deg: 50.8, sigma_elevation_deg: 0.1,")
                .find("is for a 2d site"),
            std::string::npos);
}

// Without ADS-B (atc-2d.yaml) a clock offset common to every radar moves every plot of a
// target by the same v dt and leaves the co-observations unchanged: each radar's time bias is
// reported unobservable (its information ratio below the limit, its weakest direction its time)
// and the estimate is not converged. With the ADS-B station (atc-2d-adsb.yaml) every radar is
// observable in every direction. One run of 10 minutes each.
TEST(Radar2d, WithoutAdsbTheCommonClockOffsetIsNamedUnobservable) {
  for (const char* name : {"atc-2d.yaml", "atc-2d-adsb.yaml"}) {
    const sim::Scenario sc = sim::load_scenario(test::scenario_path(name));
    Registrar reg(sim::registrar_config_for(sc), nullptr);
    for (const auto& s : sc.sites) reg.register_site(s.descriptor);
    for (const Plot& p : test::run_plots(sc, 0)) reg.submit(p);
    reg.flush();
    ASSERT_TRUE(reg.latest().has_value()) << name;
    const EpochEstimate& e = *reg.latest();
    const bool reference = std::string(name) == "atc-2d-adsb.yaml";
    const PublicationPolicy policy{PublicationSettings{}};
    const double limit = policy.settings().min_information_ratio;
    for (std::size_t i = 0; i < sc.sites.size(); ++i) {
      const SiteObservability& o = e.observability[i];
      const std::string& id = sc.sites[i].descriptor.site_id;
      if (sc.sites[i].descriptor.kind == SiteKind::adsb) {
        EXPECT_EQ(o.estimated_parameters, 0) << name << " " << id;
        continue;
      }
      EXPECT_EQ(o.estimated_parameters, 3) << name << " " << id;  // range, azimuth, time
      if (reference) {
        EXPECT_GE(o.information_ratio, limit) << name << " " << id;
      } else {
        EXPECT_LT(o.information_ratio, limit) << name << " " << id;
        EXPECT_GT(std::abs(o.weakest_direction[kTimeParameter]), 0.99) << name << " " << id;
      }
    }
    if (!reference) {
      EXPECT_FALSE(policy.converged(e)) << name;
    }
  }
}

}  // namespace
}  // namespace radreg::core
