#pragma once
// Which remote readers acknowledge what they receive (reliable ones: discovery says so) and
// which readers each of our writers matched. A publisher that must know its samples reached a
// service, not only a best-effort display, waits on this: DataWriter::wait_for_acknowledgments
// returns at once when every matched reader is best-effort, and Fast DDS 2.9 does not say which
// readers a writer matched (get_matched_subscription_data is unsupported).

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <map>
#include <mutex>
#include <set>
#include <span>

namespace radreg::dds {

class ReaderDirectory {
 public:
  // Discovery: a remote reader appeared or changed its QoS, or left.
  void discovered(const eprosima::fastrtps::rtps::GUID_t& reader, bool reliable);
  void removed(const eprosima::fastrtps::rtps::GUID_t& reader);
  // A writer's publication-matched event: `change` > 0 matched `reader`, < 0 lost it.
  void matched(const eprosima::fastdds::dds::DataWriter* writer,
               const eprosima::fastrtps::rtps::InstanceHandle_t& reader, int change);
  // Whether one remote participant has a reliable reader matched by every writer of `writers`
  // (a registrar: its plots reader and its sites reader).
  bool one_participant_reliably_matched(
      std::span<const eprosima::fastdds::dds::DataWriter* const> writers) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, bool> reliable_;
  std::map<const eprosima::fastdds::dds::DataWriter*, std::set<eprosima::fastrtps::rtps::GUID_t>>
      matched_;
};

}  // namespace radreg::dds
