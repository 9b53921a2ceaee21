#include "radreg/core/startup_hold.hpp"

#include <gtest/gtest.h>

namespace radreg::core {
namespace {

Plot plot(const char* site, std::uint64_t seq) {
  Plot p;
  p.site_id = site;
  p.sequence = seq;
  return p;
}

std::vector<std::uint64_t> sequences(const std::vector<Plot>& plots) {
  std::vector<std::uint64_t> out;
  for (const auto& p : plots) out.push_back(p.sequence);
  return out;
}

TEST(StartupHold, HoldsEverythingUntilEveryExpectedSiteIsKnown) {
  StartupHold hold({"A", "B"}, 1'000'000'000, 500'000'000, 1000);
  std::vector<Plot> ready;
  hold.site_registered("A", 0, ready);
  hold.offer(plot("A", 1), 10, ready);
  hold.offer(plot("B", 2), 20, ready);
  hold.offer(plot("A", 3), 30, ready);
  EXPECT_TRUE(ready.empty());
  EXPECT_FALSE(hold.open());
  hold.site_registered("B", 40, ready);
  EXPECT_TRUE(hold.open());
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{1, 2, 3}));
  ready.clear();
  hold.offer(plot("B", 4), 50, ready);
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{4}));
}

TEST(StartupHold, OpensAfterTheStartupWait) {
  StartupHold hold({"A", "B"}, 1000, 100, 1000);
  std::vector<Plot> ready;
  hold.site_registered("A", 0, ready);
  hold.offer(plot("A", 1), 0, ready);
  hold.poll(999, ready);
  EXPECT_TRUE(ready.empty());
  hold.poll(1000, ready);
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{1}));
}

TEST(StartupHold, UnknownSitePlotsWaitInOrderThenGoOn) {
  StartupHold hold({}, 0, 100, 1000);
  std::vector<Plot> ready;
  hold.site_registered("A", 0, ready);
  hold.offer(plot("Z", 1), 0, ready);
  hold.offer(plot("A", 2), 10, ready);
  hold.offer(plot("Z", 3), 50, ready);
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{2}));
  hold.poll(100, ready);  // Z1 waited long enough; Z3 stays behind... until its own wait
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{2, 1}));
  hold.poll(150, ready);
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{2, 1, 3}));
}

TEST(StartupHold, ALateDescriptorReleasesItsSitesPlotsBeforeNewOnes) {
  StartupHold hold({}, 0, 1'000'000, 1000);
  std::vector<Plot> ready;
  hold.offer(plot("B", 1), 0, ready);
  hold.offer(plot("B", 2), 1, ready);
  hold.site_registered("B", 2, ready);
  hold.offer(plot("B", 3), 3, ready);
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{1, 2, 3}));
}

TEST(StartupHold, OverflowLetsTheOldestThrough) {
  StartupHold hold({"A"}, 1'000'000, 1'000'000, 2);
  std::vector<Plot> ready;
  for (std::uint64_t i = 1; i <= 3; ++i) hold.offer(plot("A", i), 0, ready);
  EXPECT_EQ(sequences(ready), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(hold.overflowed(), 1u);
  EXPECT_EQ(hold.held(), 2u);
}

}  // namespace
}  // namespace radreg::core
