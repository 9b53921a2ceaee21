#include "bias_publisher.hpp"

#include <spdlog/spdlog.h>

#include <utility>
#include <vector>

#include "dds/convert.hpp"
#include "radreg/app/wall_clock.hpp"

namespace radreg::registrar {
BiasPublisher::BiasPublisher(const core::PublicationSettings& policy, std::string registrar_id,
                             std::string estimator)
    : policy_(policy), registrar_id_(std::move(registrar_id)), estimator_(std::move(estimator)) {}

void BiasPublisher::offer(const core::EpochEstimate& e, std::optional<std::int64_t> call_ns) {
  if (policy_.should_publish(e)) publish(e, call_ns);
}

void BiasPublisher::refresh(const core::EpochEstimate& latest, std::int64_t now_ns,
                            std::optional<std::int64_t> call_ns) {
  if (policy_.due(now_ns)) publish(latest, call_ns);
}

void BiasPublisher::publish(const core::EpochEstimate& e, std::optional<std::int64_t> call_ns) {
  if (!writer_) return;
  radreg::BiasEstimate wire = dds::to_wire(e, estimator_);
  wire.converged(policy_.converged(e));
  wire.publication(++publications_);
  const std::int64_t now = app::wall_clock_ns();
  wire.published_ns(now);
  wire.registrar_id(registrar_id_);
  if (!writer_.write(wire)) spdlog::error("cannot write BiasEstimate {}", publications_);
  if (call_ns) {
    const double latency_s = static_cast<double>(app::wall_clock_ns() - *call_ns) * 1e-9;
    latency_us_.add(latency_s * 1e6);
    latency_s_.add(latency_s);
  }
  policy_.published(e, now);
}

void BiasPublisher::report_latency(radreg::RegistrarStatus& status) const {
  status.close_to_publication_p50_us(latency_us_.percentile(0.5));
  status.close_to_publication_p99_us(latency_us_.percentile(0.99));
  status.close_to_publication_le_s(
      std::vector<double>(LatencyHistogram::kBoundsS.begin(), LatencyHistogram::kBoundsS.end()));
  const auto& counts = latency_s_.cumulative_counts();
  status.close_to_publication_cumulative(std::vector<std::uint64_t>(counts.begin(), counts.end()));
  status.close_to_publication_sum_s(latency_s_.sum_s());
  status.close_to_publication_count(latency_s_.count());
}

}  // namespace radreg::registrar
