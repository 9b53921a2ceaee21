// The participant id a process takes: never the ports a dead process left (participant_id.hpp).
#include "dds/participant_id.hpp"

#include <gtest/gtest.h>

#include <set>

namespace radreg::dds {
namespace {

TEST(ParticipantId, WellKnownPortsOfTheSpecification) {
  EXPECT_EQ(metatraffic_unicast_port(0, 0), 7410U);
  EXPECT_EQ(user_unicast_port(0, 0), 7411U);
  EXPECT_EQ(metatraffic_unicast_port(1, 3), 7400U + 250U + 10U + 6U);
  EXPECT_EQ(user_unicast_port(135, 2), 41165U);
}

TEST(ParticipantId, IdsStayInTheDomainsPortsAndBelow65536) {
  EXPECT_EQ(participant_ids_on(0), 120);
  EXPECT_EQ(user_unicast_port(0, participant_ids_on(0) - 1), 7400U + 249U);
  EXPECT_EQ(participant_ids_on(232), 63);
  EXPECT_LE(user_unicast_port(232, participant_ids_on(232) - 1), 65535U);
  for (int domain = 0; domain <= 232; ++domain) {
    const int last = participant_ids_on(domain) - 1;
    ASSERT_GE(last, 0) << domain;
    EXPECT_LE(user_unicast_port(domain, last), 65535U) << domain;
    EXPECT_LT(user_unicast_port(domain, last), metatraffic_unicast_port(domain + 1, 0) - 10U)
        << domain;
  }
}

TEST(ParticipantId, StartsAtTheProcessIdSoARestartedProcessMovesOn) {
  const auto none = [](std::uint32_t) { return false; };
  EXPECT_EQ(choose_participant_id(0, 4321, {}, none), 4321 % 120);
  EXPECT_NE(choose_participant_id(7, 4321, {}, none), choose_participant_id(7, 4322, {}, none));
}

TEST(ParticipantId, SkipsIdsWhosePortsExistAndIdsThisProcessTook) {
  const int domain = 5;
  // Ids 10 and 11 are held (one by its user port only), 12 was taken here: 13 is next.
  const std::set<std::uint32_t> held{metatraffic_unicast_port(domain, 10),
                                     user_unicast_port(domain, 11)};
  const auto exists = [&](std::uint32_t port) { return held.contains(port); };
  EXPECT_EQ(choose_participant_id(domain, 10, {12}, exists), 13);
  // Wraps around the domain's ids.
  EXPECT_EQ(choose_participant_id(
                domain, 119, {},
                [](std::uint32_t port) { return port == metatraffic_unicast_port(5, 119); }),
            0);
}

TEST(ParticipantId, EveryPortHeldFallsBackToTheFirstIdNotTaken) {
  const auto all = [](std::uint32_t) { return true; };
  EXPECT_EQ(choose_participant_id(0, 50, {50, 51}, all), 52);
}

}  // namespace
}  // namespace radreg::dds
