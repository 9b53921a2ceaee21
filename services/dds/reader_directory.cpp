#include "dds/reader_directory.hpp"

namespace radreg::dds {

using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::GuidPrefix_t;

void ReaderDirectory::discovered(const GUID_t& reader, bool reliable) {
  std::lock_guard lock(mutex_);
  reliable_[reader] = reliable;
}

void ReaderDirectory::removed(const GUID_t& reader) {
  std::lock_guard lock(mutex_);
  reliable_.erase(reader);
}

void ReaderDirectory::matched(const eprosima::fastdds::dds::DataWriter* writer,
                              const eprosima::fastrtps::rtps::InstanceHandle_t& reader,
                              int change) {
  const GUID_t guid = eprosima::fastrtps::rtps::iHandle2GUID(reader);
  std::lock_guard lock(mutex_);
  if (change > 0) {
    matched_[writer].insert(guid);
  } else if (change < 0) {
    matched_[writer].erase(guid);
  }
}

bool ReaderDirectory::one_participant_reliably_matched(
    std::span<const eprosima::fastdds::dds::DataWriter* const> writers) const {
  std::lock_guard lock(mutex_);
  if (writers.empty()) return false;
  // The participants with a reliable reader matched by the first writer, then kept while every
  // other writer matched a reliable reader of theirs too.
  const auto reliable_participants = [&](const eprosima::fastdds::dds::DataWriter* writer) {
    std::set<GuidPrefix_t> participants;
    const auto m = matched_.find(writer);
    if (m == matched_.end()) return participants;
    for (const GUID_t& reader : m->second) {
      const auto r = reliable_.find(reader);
      if (r != reliable_.end() && r->second) participants.insert(reader.guidPrefix);
    }
    return participants;
  };
  std::set<GuidPrefix_t> common = reliable_participants(writers.front());
  for (const auto* writer : writers.subspan(1)) {
    const std::set<GuidPrefix_t> these = reliable_participants(writer);
    std::erase_if(common, [&](const GuidPrefix_t& p) { return !these.contains(p); });
  }
  return !common.empty();
}

}  // namespace radreg::dds
