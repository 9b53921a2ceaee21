#include "dds/endpoints.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <array>
#include <chrono>
#include <cstring>
#include <map>
#include <thread>

#include "radreg.h"

namespace radreg::dds {

namespace fdds = eprosima::fastdds::dds;

template <class T>
struct Reader<T>::Instances {
  std::map<std::array<std::uint8_t, 16>, T> latest;
};

template <class T>
Reader<T>::Reader() = default;

template <class T>
Reader<T>::Reader(fdds::DataReader* reader)
    : reader_(reader), instances_(std::make_unique<Instances>()) {}

template <class T>
Reader<T>::Reader(Reader&& other) noexcept
    : reader_(other.reader_), instances_(std::move(other.instances_)) {
  other.reader_ = nullptr;
}

template <class T>
Reader<T>::~Reader() {
  if (reader_ != nullptr) reader_->set_listener(nullptr);
}

template <class T>
Reader<T>& Reader<T>::operator=(Reader&& other) noexcept {
  if (this != &other) {
    if (reader_ != nullptr) reader_->set_listener(nullptr);
    reader_ = other.reader_;
    instances_ = std::move(other.instances_);
    other.reader_ = nullptr;
  }
  return *this;
}

// One sample at a time: a loaned take() of 4096 at once measured slower here (the registrar's
// e2e ratio 0.31-0.52 against 0.68-0.71).
template <class T>
std::size_t Reader<T>::take(const std::function<void(const T&)>& on_data,
                            const std::function<void(const T&)>& on_gone, std::size_t max) {
  if (reader_ == nullptr) return 0;
  T sample;
  fdds::SampleInfo info;
  std::size_t given = 0;
  while (given < max && reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    std::array<std::uint8_t, 16> handle;
    const eprosima::fastrtps::rtps::octet* bytes = info.instance_handle.value;
    std::memcpy(handle.data(), bytes, handle.size());
    if (info.valid_data) {
      ++given;
      if (on_gone) instances_->latest.insert_or_assign(handle, sample);
      on_data(sample);
    } else if (on_gone) {
      // No data: the instance lost its writers. Which one it is, only its handle says.
      if (const auto it = instances_->latest.find(handle); it != instances_->latest.end()) {
        const T last = std::move(it->second);
        instances_->latest.erase(it);
        on_gone(last);
      }
    }
  }
  return given;
}

template <class T>
std::uint64_t Reader<T>::unread() const {
  return reader_ != nullptr ? reader_->get_unread_count() : 0;
}

template <class T>
bool Writer<T>::write(const T& sample) {
  // Fast DDS's write takes a non-const pointer but does not change the sample.
  return writer_ != nullptr && writer_->write(const_cast<T*>(&sample));
}

template <class T>
bool Writer<T>::dispose(const T& sample) {
  return writer_ != nullptr &&
         writer_->dispose(const_cast<T*>(&sample), fdds::HANDLE_NIL) == ReturnCode_t::RETCODE_OK;
}

template <class T>
int Writer<T>::matched_readers() const {
  if (writer_ == nullptr) return 0;
  fdds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

template <class T>
bool Writer<T>::wait_for_reader(double timeout_s, const std::atomic<bool>* stop) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (matched_readers() > 0) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    if (stop != nullptr && stop->load()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

template <class T>
bool Writer<T>::wait_for_acknowledgments(double timeout_s) const {
  if (writer_ == nullptr) return false;
  const auto ns = static_cast<std::int64_t>(timeout_s * 1e9);
  return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             static_cast<std::int32_t>(ns / 1'000'000'000),
             static_cast<std::uint32_t>(ns % 1'000'000'000))) == ReturnCode_t::RETCODE_OK;
}

// Every IDL type of a topic (topics.hpp).
#define RADREG_ENDPOINTS(T) \
  template class Reader<T>; \
  template class Writer<T>;
RADREG_ENDPOINTS(radreg::SiteDescriptor)
RADREG_ENDPOINTS(radreg::Plot)
RADREG_ENDPOINTS(radreg::PlotBatch)
RADREG_ENDPOINTS(radreg::BiasEstimate)
RADREG_ENDPOINTS(radreg::TargetBias)
RADREG_ENDPOINTS(radreg::RegistrarStatus)
RADREG_ENDPOINTS(radreg::EpochInformation)
RADREG_ENDPOINTS(radreg::FusedState)
#undef RADREG_ENDPOINTS

}  // namespace radreg::dds
