#pragma once
// When the registrar publishes the fused bias: at a fixed period, and at once whenever some
// site's estimate moved by more than `change_fraction` of its standard deviation since the last
// publication. And what "converged" means: every site's sd at or below the limits, and every
// site observable.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "radreg/core/epoch_estimate.hpp"

namespace radreg::core {

struct PublicationSettings {
  std::int64_t period_ns = 1'000'000'000;  // republish the latest at least this often
  double change_fraction = 0.25;           // 0: publish every epoch
  SiteBias converged_sd{100.0, 0.002, 0.002, 1e-4, 0.05};
  // ...and every site observable: the data inform its weakest direction this many times more
  // than its prior does (SiteObservability::information_ratio).
  double min_information_ratio = 10.0;
};

class PublicationPolicy {
 public:
  explicit PublicationPolicy(const PublicationSettings& s) : settings_(s) {}
  // A new epoch estimate: true if it moved enough since the last publication (or there was
  // none) that it must be published now. Changes nothing; published() records a publication.
  bool should_publish(const EpochEstimate& e) const;
  // The period has elapsed since the last publication (wall clock).
  bool due(std::int64_t now_ns) const;
  void published(const EpochEstimate& e, std::int64_t now_ns);
  bool converged(const EpochEstimate& e) const;
  const PublicationSettings& settings() const { return settings_; }

 private:
  PublicationSettings settings_;
  std::optional<Eigen::VectorXd> last_bias_;
  std::optional<std::int64_t> last_published_ns_;
};

}  // namespace radreg::core
