#pragma once
// radreg-web: a display service, as a C2 display is. One DDS thread of its own takes the
// radreg topics into a WebState (listeners only wake it); cpp-httplib's pool serves the page,
// the API, /metrics and the live stream from the WebState. Neither side waits for the other.

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "dds/participant.hpp"
#include "dds/wake_listener.hpp"
#include "radreg/app/program.hpp"
#include "radreg/core/geodesy.hpp"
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
  eprosima::fastdds::dds::DataReader* bias_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* status_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* sites_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* target_reader_ = nullptr;
  // The map's targets: plots (a best-effort sample of them) placed with their site's frame.
  eprosima::fastdds::dds::DataReader* plots_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* batches_reader_ = nullptr;
  std::map<std::string, core::SiteFrame> frames_;
  void place(const std::string& site, std::uint64_t target, double range_m, double azimuth_rad,
             double elevation_rad, std::int64_t now);
  std::unique_ptr<httplib::Server> server_;
  std::thread http_thread_;
  std::atomic<int> streams_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace radreg::web
