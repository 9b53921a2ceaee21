// The registrar service's decisions without DDS: failover, a shard's link to the fusion node,
// the checkpoint and idle-flush schedules, and the role from the command line.

#include <gtest/gtest.h>

#include <string>

#include "engine_schedule.hpp"
#include "failover.hpp"
#include "role.hpp"
#include "shard_link.hpp"

namespace radreg::registrar {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

TEST(Failover, PublishesAloneAndStandsByForABetterRank) {
  Failover f("b", 1, 3 * kS);
  EXPECT_TRUE(f.publishing());
  EXPECT_FALSE(f.decide(0));  // nobody else: it keeps publishing
  f.heard("c", 2, 0);         // a worse rank changes nothing
  EXPECT_FALSE(f.decide(0));
  f.heard("a", 0, kS);
  EXPECT_TRUE(f.decide(kS));
  EXPECT_FALSE(f.publishing());
  EXPECT_EQ(f.preferred(kS), "a");
  EXPECT_EQ(f.rank_of("a"), 0u);
  EXPECT_FALSE(f.decide(2 * kS));  // still standing by
}

TEST(Failover, HeldItStandsByUntilTheHoldEndsThenDecidesOnWhatItHeard) {
  Failover alone("a", 0, 3 * kS);
  alone.hold(2 * kS);
  EXPECT_FALSE(alone.publishing());
  EXPECT_FALSE(alone.decide(kS));  // held: no publisher yet, whatever its rank
  EXPECT_TRUE(alone.decide(2 * kS));
  EXPECT_TRUE(alone.publishing());
  Failover behind("b", 1, 3 * kS);
  behind.hold(2 * kS);
  behind.heard("a", 0, kS);
  EXPECT_FALSE(behind.decide(2 * kS));  // a better one heard while held: it stays standing by
  EXPECT_FALSE(behind.publishing());
}

TEST(Failover, TakesOverWhenTheBetterOneIsSilentForTheTimeoutOrGone) {
  Failover f("b", 1, 3 * kS);
  f.heard("a", 0, 0);
  ASSERT_TRUE(f.decide(0));
  EXPECT_FALSE(f.decide(3 * kS));  // exactly the timeout: still alive
  EXPECT_TRUE(f.decide(3 * kS + 1));
  EXPECT_TRUE(f.publishing());
  f.heard("a", 0, 4 * kS);  // back
  EXPECT_TRUE(f.decide(4 * kS));
  EXPECT_FALSE(f.publishing());
  f.gone("a");  // its status instance lost its writer: gone at once
  EXPECT_TRUE(f.decide(4 * kS));
  EXPECT_TRUE(f.publishing());
}

TEST(Failover, EqualRanksGoByIdAndItsOwnStatusIsIgnored) {
  Failover f("b", 0, 3 * kS);
  f.heard("b", 0, 0);  // its own status, read back
  EXPECT_FALSE(f.preferred(0).has_value());
  f.heard("c", 0, 0);
  EXPECT_FALSE(f.preferred(0).has_value());
  f.heard("a", 0, 0);
  EXPECT_EQ(f.preferred(0), "a");
  f.heard("a0", 0, 0);  // of the better ones, the best
  EXPECT_EQ(f.preferred(0), "a");
  Failover worst("z", 5, 3 * kS);
  worst.heard("y", 4, 0);
  worst.heard("x", 3, 0);
  EXPECT_EQ(worst.preferred(0), "x");
}

core::FusedState state(std::int64_t epoch) {
  core::FusedState s;
  s.epoch_index = epoch;
  return s;
}

TEST(ShardLink, KeepsTheNewestStatesOfTheHistory) {
  ShardLink link(3, 5 * kS);
  for (std::int64_t e : {4, 1, 2, 3, 0}) link.received(state(e));
  EXPECT_EQ(link.state_of(0), nullptr);
  EXPECT_EQ(link.state_of(1), nullptr);
  for (std::int64_t e : {2, 3, 4}) {
    ASSERT_NE(link.state_of(e), nullptr) << e;
    EXPECT_EQ(link.state_of(e)->epoch_index, e);
  }
  link.received(state(3));  // a duplicate replaces
  EXPECT_NE(link.state_of(3), nullptr);
}

TEST(ShardLink, ReportsAMissingStateOnceAndSaysHowLongItTook) {
  ShardLink link(8, 5 * kS);
  EXPECT_FALSE(link.overdue(7, 100 * kS));  // no part sent yet: nothing awaited
  link.part_sent(10 * kS);
  EXPECT_EQ(link.parts_sent(), 1u);
  EXPECT_FALSE(link.overdue(7, 14 * kS));
  EXPECT_FALSE(link.waiting_reason(7, 14 * kS).has_value());
  EXPECT_TRUE(link.overdue(7, 15 * kS));
  EXPECT_FALSE(link.overdue(7, 20 * kS));  // once per epoch
  EXPECT_EQ(link.waiting_reason(7, 22 * kS), "waiting 12 s for the fused state of epoch 7");
  EXPECT_FALSE(link.waiting_reason(8, 22 * kS).has_value());  // another epoch awaited now
  const auto waited = link.applied(7, 23 * kS);
  ASSERT_TRUE(waited.has_value());
  EXPECT_DOUBLE_EQ(*waited, 13.0);
  EXPECT_FALSE(link.waiting_reason(7, 23 * kS).has_value());
  link.part_sent(23 * kS);
  EXPECT_FALSE(link.applied(8, 24 * kS).has_value());  // never reported: nothing to say
}

TEST(ShardLink, ARefusalIsLoggedOnceAndClearedByTheNextState) {
  ShardLink link(8, kS);
  EXPECT_TRUE(link.refused("sites differ"));
  EXPECT_FALSE(link.refused("sites differ"));
  EXPECT_EQ(link.problem(), "sites differ");
  EXPECT_TRUE(link.refused("another"));
  link.applied(1, 0);
  EXPECT_TRUE(link.problem().empty());
}

TEST(CheckpointSchedule, DueEveryPeriodWhenOn) {
  CheckpointSchedule off(false, kS, 0);
  EXPECT_FALSE(off.due(100 * kS));
  EXPECT_FALSE(off.on());
  CheckpointSchedule on(true, 10 * kS, 5 * kS);
  EXPECT_FALSE(on.due(14 * kS));
  EXPECT_TRUE(on.due(15 * kS));
  on.written(15 * kS);
  EXPECT_FALSE(on.due(24 * kS));
  EXPECT_TRUE(on.due(25 * kS));
}

TEST(IdleFlush, WaitsForTheFirstPlotThenForIdleness) {
  IdleFlush idle(2 * kS, 0);
  for (std::int64_t t = 0; t <= 10 * kS; t += kS / 50) idle.pass(t);
  EXPECT_FALSE(idle.due(10 * kS, false, true));  // no plot in this process's life yet
  idle.plot_taken(10 * kS);
  idle.plots_submitted(10 * kS);
  std::int64_t t = 10 * kS;
  for (; t < 12 * kS; t += kS / 50) {
    idle.pass(t);
    EXPECT_FALSE(idle.due(t, false, true)) << t;
  }
  idle.pass(12 * kS);
  EXPECT_TRUE(idle.due(12 * kS, false, true));
  EXPECT_FALSE(idle.due(12 * kS, true, true));    // plots held: not idle
  EXPECT_FALSE(idle.due(12 * kS, false, false));  // nothing open: nothing to flush
}

TEST(IdleFlush, ALongGapBetweenPassesIsNotIdleness) {
  IdleFlush idle(2 * kS, 0);
  idle.plots_submitted(0);
  idle.pass(kS / 2);
  idle.pass(8 * kS);  // stopped or starved for 7.5 s: plots may wait in the middleware
  EXPECT_FALSE(idle.due(8 * kS, false, true));
  idle.pass(9 * kS);
  EXPECT_FALSE(idle.due(9 * kS, false, true));
  IdleFlush never(0, 0);
  never.plots_submitted(0);
  EXPECT_FALSE(never.due(100 * kS, false, true));
}

TEST(Role, ShardSpecsAreCheckedWhole) {
  const auto s = parse_shard("1/3");
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->count, 3);
  EXPECT_TRUE(parse_shard("0/1").has_value());
  EXPECT_TRUE(parse_shard("255/256").has_value());
  for (const char* bad :
       {"3/3", "-1/2", "0/0", "0/257", "1", "1/", "/2", "a/2", "1/2x", " 1/2", "1/2/3", ""}) {
    EXPECT_FALSE(parse_shard(bad).has_value()) << bad;
  }
}

TEST(Role, AShardsIdAndCheckpointGetItsIndexUnlessGiven) {
  RegistrarServiceConfig c;
  c.id = "reg";
  c.checkpoint_file = "reg.ckpt";
  RegistrarServiceConfig a = c;
  apply_shard({2, 4}, false, false, a);
  EXPECT_EQ(a.engine.shard_index, 2);
  EXPECT_EQ(a.engine.shard_count, 4);
  EXPECT_EQ(a.id, "reg-shard2");
  EXPECT_EQ(a.checkpoint_file, "reg.ckpt-shard2");
  RegistrarServiceConfig b = c;
  apply_shard({0, 2}, true, true, b);
  EXPECT_EQ(b.id, "reg");
  EXPECT_EQ(b.checkpoint_file, "reg.ckpt");
  RegistrarServiceConfig none = c;
  none.checkpoint_file.clear();
  apply_shard({1, 2}, false, false, none);
  EXPECT_TRUE(none.checkpoint_file.empty());  // off stays off
}

}  // namespace
}  // namespace radreg::registrar
