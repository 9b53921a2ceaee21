// dds::Reader<T> and dds::Writer<T> between two participants of this process: every sample
// comes once, `max` bounds a take, unread() counts, and an instance disposed reaches on_gone
// as its latest sample (its key). A domain of its own (below the integration tests' 100-232), and
// ids that name this process, so that another run on the machine cannot be mistaken for ours.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.hpp"
#include "radreg.h"

namespace radreg::dds {
namespace {

DdsSettings settings() {
  DdsSettings s;
  s.domain = 10 + static_cast<int>(getpid() % 80);
  return s;
}

radreg::RegistrarStatus status(const std::string& id, std::uint64_t received) {
  radreg::RegistrarStatus s;
  s.registrar_id(id);
  s.received(received);
  return s;
}

// Takes from `reader` until `done` or 10 s passed.
template <class T, class Done>
void take_until(Reader<T>& reader, const std::function<void(const T&)>& on_data,
                const std::function<void(const T&)>& on_gone, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    reader.take(on_data, on_gone);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(Endpoints, SamplesInOrderBoundedTakesAndAWriterThatLeft) {
  const std::string ours = "endpoints-test-" + std::to_string(getpid());
  Participant reading(settings(), "endpoints-test reader");
  Reader<radreg::RegistrarStatus> reader =
      reading.open_reader<radreg::RegistrarStatus>(status_reader_qos());
  ASSERT_TRUE(reader);
  auto writing = std::make_unique<Participant>(settings(), "endpoints-test writer");
  Writer<radreg::RegistrarStatus> writer =
      writing->open_writer<radreg::RegistrarStatus>(status_writer_qos());
  ASSERT_TRUE(writer.wait_for_reader(10.0));
  EXPECT_EQ(writer.matched_readers(), 1);

  // Three instances (keep-last 1 each), so all three stay to be taken.
  for (std::uint64_t i = 1; i <= 3; ++i)
    ASSERT_TRUE(writer.write(status(ours + "-" + std::to_string(i), i)));
  ASSERT_TRUE(writer.wait_for_acknowledgments(10.0));
  EXPECT_EQ(reader.unread(), 3u);

  std::vector<std::uint64_t> seen;
  const std::function<void(const radreg::RegistrarStatus&)> keep =
      [&](const radreg::RegistrarStatus& s) {
        if (s.registrar_id().rfind(ours, 0) == 0) seen.push_back(s.received());
      };
  std::vector<std::string> gone;
  const std::function<void(const radreg::RegistrarStatus&)> lost =
      [&](const radreg::RegistrarStatus& key) {
        if (key.registrar_id().rfind(ours, 0) == 0) gone.push_back(key.registrar_id());
      };
  EXPECT_EQ(reader.take(keep, lost, 2), 2u) << "max bounds the samples taken";
  EXPECT_EQ(reader.take(keep, lost), 1u);
  std::sort(seen.begin(), seen.end());  // in order per instance, instances in handle order
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(reader.take(keep, lost), 0u) << "nothing left";

  // The writer disposes its instances: each comes back as gone, as its latest sample.
  for (std::uint64_t i = 1; i <= 3; ++i)
    ASSERT_TRUE(writer.dispose(status(ours + "-" + std::to_string(i), 0)));
  take_until<radreg::RegistrarStatus>(reader, keep, lost, [&] { return gone.size() == 3; });
  std::sort(gone.begin(), gone.end());
  EXPECT_EQ(gone, (std::vector<std::string>{ours + "-1", ours + "-2", ours + "-3"}));
}

// A site waits for a registrar, not for any reader: a best-effort display matches at once and
// acknowledges nothing; a participant that reliably reads only one of the two topics is not a
// registrar either; one that reliably reads both is.
TEST(Endpoints, AReliableSubscriberOfEveryTopicIsWaitedFor) {
  Participant site(settings(), "endpoints-test site");
  Writer<radreg::Plot> plots = site.open_writer<radreg::Plot>(plots_writer_qos(100));
  Writer<radreg::SiteDescriptor> sites =
      site.open_writer<radreg::SiteDescriptor>(sites_writer_qos());
  const std::array<const eprosima::fastdds::dds::DataWriter*, 2> writers{plots.get(), sites.get()};

  Participant display(settings(), "endpoints-test display");
  Reader<radreg::Plot> map = display.open_reader<radreg::Plot>(plots_display_reader_qos(16));
  ASSERT_TRUE(plots.wait_for_reader(10.0)) << "the display matched";
  EXPECT_FALSE(site.wait_for_reliable_subscriber(writers, 1.0, nullptr));

  Participant half(settings(), "endpoints-test sites only");
  Reader<radreg::SiteDescriptor> descriptors =
      half.open_reader<radreg::SiteDescriptor>(sites_reader_qos());
  ASSERT_TRUE(sites.wait_for_reader(10.0));
  EXPECT_FALSE(site.wait_for_reliable_subscriber(writers, 1.0, nullptr));

  {
    Participant registrar(settings(), "endpoints-test registrar");
    Reader<radreg::Plot> plot_reader = registrar.open_reader<radreg::Plot>(plots_reader_qos(100));
    Reader<radreg::SiteDescriptor> site_reader =
        registrar.open_reader<radreg::SiteDescriptor>(sites_reader_qos());
    EXPECT_TRUE(site.wait_for_reliable_subscriber(writers, 10.0, nullptr));
  }
  // The registrar left: waiting again waits (a stop flag ends it at once).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (plots.matched_readers() > 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(site.wait_for_reliable_subscriber(writers, 0.5, nullptr));
  const std::atomic<bool> stop{true};
  EXPECT_FALSE(site.wait_for_reliable_subscriber(writers, 10.0, &stop));
}

TEST(Endpoints, NoEntityWritesNothingAndTakesNothing) {
  Reader<radreg::Plot> none;
  Writer<radreg::Plot> nobody;
  EXPECT_FALSE(none);
  EXPECT_FALSE(nobody);
  EXPECT_EQ(none.take([](const radreg::Plot&) { FAIL(); }), 0u);
  EXPECT_EQ(none.unread(), 0u);
  EXPECT_FALSE(nobody.write(radreg::Plot{}));
  EXPECT_EQ(nobody.matched_readers(), 0);
  EXPECT_FALSE(nobody.wait_for_reader(0.05));
}

}  // namespace
}  // namespace radreg::dds
