#pragma once
// Typed readers and writers of the radreg topics: what the services hold instead of Fast DDS's
// DataReader* and DataWriter*. Each IDL type travels on one topic (topics.hpp), so the type
// names the topic. One reading idiom: a listener only wakes the service's own thread
// (WakeListener), which takes the samples itself with take(), so no service work runs on a DDS
// thread and one thread takes from each reader, in order.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>

namespace eprosima::fastdds::dds {
class DataReader;
class DataWriter;
}  // namespace eprosima::fastdds::dds

namespace radreg::dds {

template <class T>
class Reader {
 public:
  Reader();  // none: a topic this process could not read (its permissions)
  explicit Reader(eprosima::fastdds::dds::DataReader* reader);
  ~Reader();  // the listener detached first: no callback into a service being destroyed
  Reader(Reader&& other) noexcept;
  Reader& operator=(Reader&& other) noexcept;
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  explicit operator bool() const { return reader_ != nullptr; }

  // Takes what the reader holds, oldest first, until it is empty or `max` samples of data were
  // given: each sample of data to `on_data`; each instance whose writers all left or disposed it
  // to `on_gone`, as its latest sample of data (Fast DDS 2.9 cannot give an instance's key,
  // get_key_value is unsupported: the reader keeps each instance's latest sample for this,
  // which suits the topics of few instances it is used on). Returns the samples of data given.
  // None: nothing to take.
  std::size_t take(const std::function<void(const T&)>& on_data,
                   const std::function<void(const T& key)>& on_gone = {},
                   std::size_t max = std::numeric_limits<std::size_t>::max());
  // Samples received and not yet taken (0 for none).
  std::uint64_t unread() const;

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  struct Instances;  // instance handle -> its latest sample, for on_gone
  std::unique_ptr<Instances> instances_;
};

template <class T>
class Writer {
 public:
  Writer() = default;  // none: write() writes nothing and says so
  explicit Writer(eprosima::fastdds::dds::DataWriter* writer) : writer_(writer) {}
  Writer(Writer&& other) noexcept : writer_(other.writer_) { other.writer_ = nullptr; }
  Writer& operator=(Writer&& other) noexcept {
    writer_ = other.writer_;
    other.writer_ = nullptr;
    return *this;
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  explicit operator bool() const { return writer_ != nullptr; }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }

  // False when there is no writer or Fast DDS refused the sample (its history full past the
  // reliability's max_blocking_time).
  bool write(const T& sample);
  // The instance of `sample`'s key is gone (its readers see it through Reader::take's
  // on_gone). False when there is no writer or Fast DDS refused.
  bool dispose(const T& sample);
  // Readers matched now.
  int matched_readers() const;
  // Until at least one reader matched, `timeout_s` passed or `stop` was set.
  bool wait_for_reader(double timeout_s, const std::atomic<bool>* stop = nullptr) const;
  // Until every matched reader acknowledged every sample written, or `timeout_s` passed.
  bool wait_for_acknowledgments(double timeout_s) const;

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace radreg::dds
