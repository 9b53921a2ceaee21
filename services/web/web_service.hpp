#pragma once
// radreg-web: a display service, as a C2 display is. One DDS thread of its own takes the
// radreg topics into a WebState (listeners only wake it); cpp-httplib's pool serves the page,
// the API, /metrics and the live stream from the WebState. Neither side waits for the other.

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "dds/participant.hpp"
#include "dds/wake_listener.hpp"
#include "radreg.h"
#include "radreg/app/program.hpp"
#include "radreg/core/geodesy.hpp"
#include "web_auth.hpp"
#include "web_config.hpp"
#include "web_state.hpp"

namespace httplib {
class Server;
}

namespace radreg::web {

class WebService : public app::Program {
 public:
  // Creates the participant and readers and binds the HTTP address; throws dds::DdsError, or
  // std::runtime_error when the address cannot be bound (naming it).
  explicit WebService(const WebConfig& config);
  ~WebService() override;
  int run() override;
  void stop() override;

 private:
  void routes();
  void take_samples();

  WebConfig config_;
  WebState state_;
  std::unique_ptr<dds::Participant> participant_;
  moodycamel::BlockingConcurrentQueue<int> wake_;
  std::unique_ptr<dds::WakeListener> listener_;
  dds::Reader<radreg::BiasEstimate> bias_reader_;
  dds::Reader<radreg::RegistrarStatus> status_reader_;
  dds::Reader<radreg::SiteDescriptor> sites_reader_;
  dds::Reader<radreg::TargetBias> target_reader_;
  // The map's targets: plots (a best-effort sample of them) placed with their site's frame.
  dds::Reader<radreg::Plot> plots_reader_;
  dds::Reader<radreg::PlotBatch> batches_reader_;
  std::map<std::string, core::SiteFrame> frames_;
  void place(const std::string& site, std::uint64_t target, double range_m, double azimuth_rad,
             double elevation_rad, std::int64_t now);
  std::unique_ptr<httplib::Server> server_;
  std::unique_ptr<TokenList> tokens_;  // web.auth; none: every request served
  std::atomic<std::uint64_t> refused_no_credentials_{0};
  std::atomic<std::uint64_t> refused_bad_credentials_{0};
  std::thread http_thread_;
  std::atomic<int> streams_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace radreg::web
