#include "radreg/core/atmosphere.hpp"

#include <cmath>

namespace radreg::core {
namespace {

constexpr double kG0 = 9.80665;                    // m/s^2
constexpr double kR = 287.05287;                   // J/(kg K), dry air
constexpr double kLapse = 0.0065;                  // K/m, to the tropopause
constexpr double kTropopause = 11000.0;            // m, geopotential
constexpr double kIsaSeaLevelT = 288.15;           // K
constexpr double kIsaSeaLevelP = 1013.25;          // hPa
constexpr double kEarthRadius = 6356766.0;         // m, r0 of the geopotential
constexpr double kExponent = kG0 / (kR * kLapse);  // ~5.2559

// Pressure (hPa) at geopotential height H in an atmosphere of sea-level pressure p0 and
// sea-level temperature t0.
double pressure_at(double h, double p0, double t0) {
  if (h <= kTropopause) return p0 * std::pow(1.0 - kLapse * h / t0, kExponent);
  const double t11 = t0 - kLapse * kTropopause;
  const double p11 = p0 * std::pow(t11 / t0, kExponent);
  return p11 * std::exp(-kG0 * (h - kTropopause) / (kR * t11));
}

// Its inverse: the geopotential height of pressure p.
double height_at(double p, double p0, double t0) {
  const double t11 = t0 - kLapse * kTropopause;
  const double p11 = p0 * std::pow(t11 / t0, kExponent);
  if (p >= p11) return t0 / kLapse * (1.0 - std::pow(p / p0, 1.0 / kExponent));
  return kTropopause + kR * t11 / kG0 * std::log(p11 / p);
}

double day_t0(const Atmosphere& a) { return kIsaSeaLevelT + a.temperature_offset_c; }

double geometric_of_geopotential(double h) { return kEarthRadius * h / (kEarthRadius - h); }
double geopotential_of_geometric(double z) { return kEarthRadius * z / (kEarthRadius + z); }

}  // namespace

double height_of_pressure_altitude(double pressure_altitude_m, const Atmosphere& a) {
  const double p = pressure_at(pressure_altitude_m, kIsaSeaLevelP, kIsaSeaLevelT);
  const double h = height_at(p, a.qnh_hpa, day_t0(a));
  return geometric_of_geopotential(h) + a.geoid_undulation_m;
}

double pressure_altitude_of_height(double height_m, const Atmosphere& a) {
  const double h = geopotential_of_geometric(height_m - a.geoid_undulation_m);
  const double p = pressure_at(h, a.qnh_hpa, day_t0(a));
  return height_at(p, kIsaSeaLevelP, kIsaSeaLevelT);
}

double height_per_pressure_altitude(double pressure_altitude_m, const Atmosphere& a) {
  // dh/dHp = dz/dH * dH/dp * dp/dHp; with dp/dH = -g0 p / (R T(H)) in both atmospheres, the
  // pressure cancels: dH/dHp = T_day(H) / T_isa(Hp).
  const double t_isa = pressure_altitude_m <= kTropopause
                           ? kIsaSeaLevelT - kLapse * pressure_altitude_m
                           : kIsaSeaLevelT - kLapse * kTropopause;
  const double p = pressure_at(pressure_altitude_m, kIsaSeaLevelP, kIsaSeaLevelT);
  const double h = height_at(p, a.qnh_hpa, day_t0(a));
  const double t_day = h <= kTropopause ? day_t0(a) - kLapse * h : day_t0(a) - kLapse * kTropopause;
  const double dz_dh = kEarthRadius * kEarthRadius / ((kEarthRadius - h) * (kEarthRadius - h));
  return dz_dh * t_day / t_isa;
}

double quantised_pressure_altitude(double pressure_altitude_m) {
  return std::round(pressure_altitude_m / kFlightLevelStepM) * kFlightLevelStepM;
}

double reported_pressure_altitude(double height_m, const Atmosphere& a, double altimeter_offset_m) {
  return quantised_pressure_altitude(pressure_altitude_of_height(height_m, a) + altimeter_offset_m);
}

std::vector<std::string> check(const Atmosphere& a) {
  std::vector<std::string> out;
  if (!(a.qnh_hpa >= 870.0 && a.qnh_hpa <= 1085.0))
    out.emplace_back("qnh_hpa must be in [870, 1085] hPa");
  if (!(std::abs(a.temperature_offset_c) <= 60.0))
    out.emplace_back("temperature_offset_c must be in [-60, 60] K");
  if (!(std::abs(a.geoid_undulation_m) <= 120.0))
    out.emplace_back("geoid_undulation_m must be in [-120, 120] m");
  return out;
}

}  // namespace radreg::core
