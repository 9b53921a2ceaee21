#pragma once
// The two estimators radreg implements (docs/design.md §4) and their names, the one list every
// config reader and command line takes them from.

#include <array>
#include <optional>
#include <string_view>

namespace radreg::core {

enum class EstimatorKind { paper, relinearized };

inline constexpr std::array<std::string_view, 2> kEstimatorNames = {"paper", "relinearized"};

constexpr std::string_view to_string(EstimatorKind kind) {
  return kEstimatorNames[static_cast<std::size_t>(kind)];
}

// Nothing if name is not an estimator.
constexpr std::optional<EstimatorKind> parse_estimator(std::string_view name) {
  for (std::size_t i = 0; i < kEstimatorNames.size(); ++i) {
    if (kEstimatorNames[i] == name) return static_cast<EstimatorKind>(i);
  }
  return std::nullopt;
}

}  // namespace radreg::core
