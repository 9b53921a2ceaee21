#pragma once
// What a site measures (its kind) and which of its systematic errors the engine estimates (its
// bias model), docs/design.md §4.6. A parameter a site's model leaves out is fixed at zero: its
// column of the design is dropped, and the solve conditions on it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "radreg/core/types.hpp"

namespace radreg::core {

std::string_view to_string(SiteKind kind);
std::optional<SiteKind> parse_site_kind(std::string_view text);
// "3d, 2d, adsb": for error messages and --help.
std::string site_kind_names();

// The parameter names in beta's order within a site: range, azimuth, elevation, range_gain,
// time.
std::string_view bias_parameter_name(int parameter);
std::optional<int> parse_bias_parameter(std::string_view text);
// "range, azimuth, elevation, range_gain, time".
std::string bias_parameter_names();

// 3d: range, azimuth, elevation; 2d: range, azimuth; adsb: none (it is the reference).
BiasModel default_bias_model(SiteKind kind);
// Why a model does not fit a kind (a 2d radar measures no elevation; an ADS-B station is the
// reference and has no bias), or nothing.
std::optional<std::string> bias_model_problem(SiteKind kind, BiasModel model);
// The model from parameter names; throws std::invalid_argument naming the unknown or repeated
// name.
BiasModel bias_model_of(const std::vector<std::string>& names);
// "[range, azimuth]", in beta's order.
std::string to_string(BiasModel model);
std::vector<std::string> bias_model_names(BiasModel model);

}  // namespace radreg::core
