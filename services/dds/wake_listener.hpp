#pragma once
// A reader listener that only posts a wake-up: the services' one engine thread takes the
// samples itself, so no service work runs on a DDS thread and one thread takes from each reader
// (its order kept). A missed callback costs at most one poll of the engine loop.

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

namespace radreg::dds {

class WakeListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit WakeListener(moodycamel::BlockingConcurrentQueue<int>& queue) : queue_(queue) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* /*reader*/) override {
    queue_.enqueue(1);
  }

 private:
  moodycamel::BlockingConcurrentQueue<int>& queue_;
};

}  // namespace radreg::dds
