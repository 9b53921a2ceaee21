#pragma once
// From a radar's CAT048 reports to radreg plots, and back: the site's mapping of SAC/SIC, the
// date that turns a time of day into a stamp (with the midnight roll-over), the radar's earth
// model that turns a measured height into an elevation, and what is ignored (counted by
// reason). And the plot noise the format's quantisation adds.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

#include "radreg/asterix/cat021.hpp"
#include "radreg/asterix/cat048.hpp"
#include "radreg/core/types.hpp"

namespace radreg::asterix {

// How the radar relates a measured height to its elevation angle: the ray is straight over an
// earth of radius R, R = 4/3 x 6 371 000 m (four_thirds, standard refraction) or 6 371 000 m
// (spherical), so h = h_site + sqrt(r^2 + R^2 + 2 r R sin(el)) - R, with h and h_site on the
// same datum.
enum class EarthModel { four_thirds, spherical };
std::string_view to_string(EarthModel m);
std::optional<EarthModel> parse_earth_model(std::string_view name);
double earth_radius_m(EarthModel m);
double height_from_elevation(double range_m, double elevation_rad, double site_height_m,
                             EarthModel m);
// Nothing when no elevation gives that height at that range.
std::optional<double> elevation_from_height(double range_m, double height_m, double site_height_m,
                                            EarthModel m);

// The quantisation of CAT048 as noise (a uniform error over one LSB has variance LSB^2 / 12):
// added to a site's sds, the elevation's at the given range (it shrinks with range).
core::SiteBias quantisation_sd(double reference_range_m);
// A site's descriptor as a site reading ASTERIX announces it: its sds with the format's
// quantisation added (the elevation's at 100 km: it shrinks with range, and is far below any
// radar's elevation noise there).
core::SiteDescriptor with_quantisation(core::SiteDescriptor d);

enum class Ignored : std::size_t {
  other_source,        // SAC/SIC not this site's
  no_detection,        // I048/020 TYP 0: an extrapolated position, not a measurement
  test_or_simulated,   // I048/020 TST or SIM set
  no_address,          // no I048/220: no identity to pair the plot with other sites'
  no_time,             // no I048/140
  no_position,         // no I048/040
  no_height,           // no I048/110: a 2D report gives no elevation
  height_unreachable,  // no elevation gives the reported height at the reported range
  // A 2d site's (the aircraft's altitude is its third coordinate):
  psr_only,            // I048/020 TYP 1, a primary radar's detection: no altitude
  no_altitude,         // no I048/090
  altitude_not_valid,  // I048/090 V (not validated) or G (garbled) set
  // An ADS-B station's (CAT021):
  no_geometric_height,  // no I021/140: the reference needs the aircraft's GNSS height
  accuracy_unknown,     // I021/090 NACp 0: the position's error is unknown or beyond 10 NM
  count_
};
inline constexpr std::size_t kIgnoredCount = static_cast<std::size_t>(Ignored::count_);
std::string_view to_string(Ignored reason);

struct RadarSource {
  std::uint8_t sac = 0;
  std::uint8_t sic = 0;
  core::SiteId site_id;
  double site_height_m = 0.0;  // the datum of I048/110 (docs/asterix.md)
  EarthModel earth_model = EarthModel::four_thirds;
  // UTC midnight (ns since the epoch) of the day the first report belongs to.
  std::int64_t first_day_ns = 0;
  // 3d: the height (I048/110) gives the elevation. 2d: the plot carries the flight level
  // (I048/090) as its pressure altitude, and the report no I048/110. adsb: an ADS-B ground
  // station's CAT021 reports (site_height_m and earth_model unused).
  core::SiteKind kind = core::SiteKind::radar_3d;
  // adsb: the edition of its CAT021 (nothing in a record says which).
  Cat021Edition cat021_edition = Cat021Edition::v2;
};

// Turns the reports of one radar, in arrival order, into plots (without sequence numbers,
// which the site gives). Times of day roll over at midnight: a time more than 12 h before the
// last one is of the next day, more than 12 h after it of the day before.
class PlotReader {
 public:
  explicit PlotReader(const RadarSource& source) : source_(source), day_ns_(source.first_day_ns) {}
  std::variant<core::Plot, Ignored> plot_of(const Cat048Report& report);
  // An ADS-B station's report: the position at its time of applicability (I021/071; else the
  // time of reception, I021/073 and /074), WGS-84 latitude, longitude and geometric height, the
  // horizontal sd from NACp (docs/design.md §4.6; none given: the station's configured sd).
  std::variant<core::Plot, Ignored> plot_of(const Cat021Report& report);

 private:
  std::int64_t stamp_of(double time_of_day_s);  // rolling the day over at midnight
  RadarSource source_;
  std::int64_t day_ns_;
  std::optional<double> last_time_of_day_s_;
};

// The report a radar at `source` would send for a plot (the inverse of PlotReader), with
// detection type 5 (Mode S Roll-Call) and the target id as the Mode S address; a 3d site's with
// its height (I048/110), a 2d site's with its flight level (I048/090). Throws
// std::out_of_range for a plot the format cannot hold.
Cat048Report report_of(const core::Plot& plot, const RadarSource& source);

// The report an ADS-B station at `source` would send for an ADS-B plot: its position in
// I021/131, geometric height, the target id as the address, the time of applicability and of
// reception both the plot's stamp, and `nacp` (nothing: no I021/090). Throws
// std::out_of_range for a plot the format cannot hold.
Cat021Report adsb_report_of(const core::Plot& plot, const RadarSource& source,
                            std::optional<int> nacp);

// UTC midnight of the day holding stamp_ns, and the seconds since it.
std::int64_t utc_day_ns(std::int64_t stamp_ns);

}  // namespace radreg::asterix
