#include "bias_publisher.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <spdlog/spdlog.h>

#include <utility>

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
  if (writer_ == nullptr) return;
  radreg::BiasEstimate wire = dds::to_wire(e, estimator_);
  wire.converged(policy_.converged(e));
  wire.publication(++publications_);
  const std::int64_t now = app::wall_clock_ns();
  wire.published_ns(now);
  wire.registrar_id(registrar_id_);
  if (!writer_->write(&wire)) spdlog::error("cannot write BiasEstimate {}", publications_);
  if (call_ns) latency_us_.add(static_cast<double>(app::wall_clock_ns() - *call_ns) * 1e-3);
  policy_.published(e, now);
}

}  // namespace radreg::registrar
