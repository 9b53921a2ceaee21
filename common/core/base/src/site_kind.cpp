#include "radreg/core/site_kind.hpp"

#include <array>
#include <stdexcept>

namespace radreg::core {
namespace {
constexpr std::array<std::string_view, 3> kKindNames{"3d", "2d", "adsb"};
constexpr std::array<std::string_view, kBiasPerSite> kParameterNames{
    "range", "azimuth", "elevation", "range_gain", "time"};

template <std::size_t N>
std::string joined(const std::array<std::string_view, N>& names) {
  std::string s;
  for (std::string_view n : names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}
}  // namespace

std::string_view to_string(SiteKind kind) { return kKindNames[static_cast<std::size_t>(kind)]; }

std::optional<SiteKind> parse_site_kind(std::string_view text) {
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    if (text == kKindNames[i]) return static_cast<SiteKind>(i);
  }
  return std::nullopt;
}

std::string site_kind_names() { return joined(kKindNames); }

std::string_view bias_parameter_name(int parameter) {
  return kParameterNames.at(static_cast<std::size_t>(parameter));
}

std::optional<int> parse_bias_parameter(std::string_view text) {
  for (std::size_t i = 0; i < kParameterNames.size(); ++i) {
    if (text == kParameterNames[i]) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::string bias_parameter_names() { return joined(kParameterNames); }

BiasModel default_bias_model(SiteKind kind) {
  switch (kind) {
    case SiteKind::radar_3d:
      return BiasModel{0b111};
    case SiteKind::radar_2d:
      // A Mode S radar's plots are stamped by its own clock: its time bias is as much a part of
      // its registration as range and azimuth (FAA's PR² estimates those three).
      return BiasModel{static_cast<std::uint8_t>(
          (1u << kRangeParameter) | (1u << kAzimuthParameter) | (1u << kTimeParameter))};
    case SiteKind::adsb:
      return BiasModel{0};
  }
  return BiasModel{};
}

std::optional<std::string> bias_model_problem(SiteKind kind, BiasModel model) {
  if (kind == SiteKind::adsb && model.estimated != 0)
    return "an adsb site is the reference: its bias_model must be empty, not " + to_string(model);
  if (kind == SiteKind::radar_2d && model.estimates(kElevationParameter))
    return "a 2d radar measures no elevation: its bias_model cannot hold elevation";
  if (model.estimated >> kBiasPerSite != 0) return "unknown bias parameters";
  return std::nullopt;
}

BiasModel bias_model_of(const std::vector<std::string>& names) {
  BiasModel model{0};
  for (const std::string& name : names) {
    const auto p = parse_bias_parameter(name);
    if (!p)
      throw std::invalid_argument("unknown bias parameter '" + name +
                                  "' (known: " + bias_parameter_names() + ")");
    if (model.estimates(*p)) throw std::invalid_argument("bias parameter '" + name + "' twice");
    model.estimated = static_cast<std::uint8_t>(model.estimated | (1u << *p));
  }
  return model;
}

std::vector<std::string> bias_model_names(BiasModel model) {
  std::vector<std::string> names;
  for (int p = 0; p < kBiasPerSite; ++p) {
    if (model.estimates(p)) names.emplace_back(bias_parameter_name(p));
  }
  return names;
}

std::string to_string(BiasModel model) {
  std::string s = "[";
  for (const std::string& n : bias_model_names(model)) {
    if (s.size() > 1) s += ", ";
    s += n;
  }
  return s + "]";
}

}  // namespace radreg::core
