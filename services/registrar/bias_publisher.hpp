#pragma once
// radreg/bias as a whole registrar and a fusion node both publish it: the publication policy
// (a new estimate that moved enough, or the latest again when the period is due), the wire form
// with its publication count and stamp, and the latency from the start of the engine call that
// produced an estimate to its publication (radreg/status reports its p50 and p99).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "dds/endpoints.hpp"
#include "latency_histogram.hpp"
#include "latency_window.hpp"
#include "radreg/core/publication_policy.hpp"
#include "radreg/core/registrar.hpp"

namespace radreg {
class BiasEstimate;
class RegistrarStatus;
}  // namespace radreg

namespace radreg::registrar {

class BiasPublisher {
 public:
  BiasPublisher(const core::PublicationSettings& policy, std::string registrar_id,
                std::string estimator);
  // Where to write; none (a shard, or before the participant exists): nothing is written.
  void set_writer(dds::Writer<radreg::BiasEstimate> writer) { writer_ = std::move(writer); }

  // A new estimate, from an engine call that began at `call_ns`: published if the policy says so.
  void offer(const core::EpochEstimate& e, std::optional<std::int64_t> call_ns);
  // The latest estimate again if the policy's period has elapsed at `now_ns`.
  void refresh(const core::EpochEstimate& latest, std::int64_t now_ns,
               std::optional<std::int64_t> call_ns);
  // `e` at once, whatever the policy (a standby taking over: displays need not wait).
  void publish(const core::EpochEstimate& e, std::optional<std::int64_t> call_ns);

  std::uint64_t publications() const { return publications_; }
  // The count a checkpoint held, so that publication numbers go on across a restart.
  void set_publications(std::uint64_t n) { publications_ = n; }
  // The close-to-publication fields of radreg/status: the window's p50 and p99, the histogram.
  void report_latency(radreg::RegistrarStatus& status) const;

 private:
  core::PublicationPolicy policy_;
  std::string registrar_id_;
  std::string estimator_;
  dds::Writer<radreg::BiasEstimate> writer_;
  std::uint64_t publications_ = 0;
  LatencyWindow latency_us_{1024};
  LatencyHistogram latency_s_;
};

}  // namespace radreg::registrar
