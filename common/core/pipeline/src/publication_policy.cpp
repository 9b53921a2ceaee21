#include "radreg/core/publication_policy.hpp"

#include "radreg/core/observation.hpp"

#include <cmath>

namespace radreg::core {

bool PublicationPolicy::should_publish(const EpochEstimate& e) const {
  if (!last_bias_ || last_bias_->size() != e.fused.bias.size()) return true;
  for (int i = 0; i < e.fused.bias.size(); ++i) {
    const double sd = std::sqrt(e.fused.covariance(i, i));
    if (std::abs(e.fused.bias[i] - (*last_bias_)[i]) > settings_.change_fraction * sd) return true;
  }
  return false;
}

bool PublicationPolicy::due(std::int64_t now_ns) const {
  return !last_published_ns_ || now_ns - *last_published_ns_ >= settings_.period_ns;
}

void PublicationPolicy::published(const EpochEstimate& e, std::int64_t now_ns) {
  last_bias_ = e.fused.bias;
  last_published_ns_ = now_ns;
}

bool PublicationPolicy::converged(const EpochEstimate& e) const {
  const BiasVector limit = bias_vector_of(settings_.converged_sd);
  for (int i = 0; i < e.fused.bias.size(); ++i) {
    if (std::sqrt(e.fused.covariance(i, i)) > limit[i % kBiasPerSite]) return false;
  }
  if (e.observability.size() * kBiasPerSite != static_cast<std::size_t>(e.fused.bias.size()))
    return false;
  for (const SiteObservability& o : e.observability) {
    if (o.estimated_parameters == 0) continue;  // a reference: nothing to converge
    if (o.information_ratio < settings_.min_information_ratio) return false;
  }
  return e.fused.bias.size() > 0;
}

}  // namespace radreg::core
