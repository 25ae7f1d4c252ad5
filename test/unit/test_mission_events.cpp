// The mission server's event queue, on plain data: what a goal's thread gets, and what it drops.
#include <gtest/gtest.h>

#include <thread>

#include "assignment1/ros/mission_events.h"

namespace assignment1 {
namespace {

using Kind = MissionEvent::Kind;

TEST(MissionEvents, TakesEventsOnlyWhileAGoalRunsInTheOrderTheyCame) {
  MissionEvents q;
  EXPECT_FALSE(q.isOpen());
  q.push(MissionEvent(Kind::kScan));  // no goal: dropped
  q.open();
  EXPECT_TRUE(q.isOpen());
  EXPECT_TRUE(q.take().empty());
  q.push(MissionEvent(Kind::kScan));
  q.push(MissionEvent(Kind::kPlan));
  q.push(MissionEvent(Kind::kTuning));
  const std::deque<MissionEvent> taken = q.take();
  ASSERT_EQ(taken.size(), 3u);
  EXPECT_EQ(taken[0].kind, Kind::kScan);
  EXPECT_EQ(taken[1].kind, Kind::kPlan);
  EXPECT_EQ(taken[2].kind, Kind::kTuning);
  EXPECT_TRUE(q.take().empty());  // taken once
  q.push(MissionEvent(Kind::kScan));
  q.close();  // what was left goes with the goal
  q.open();
  EXPECT_TRUE(q.take().empty());
}

TEST(MissionEvents, TheNewsOfAnOlderMoveBaseGoalIsStale) {
  MissionEvents q;
  q.open();
  const unsigned first = q.newMoveBaseGoal();
  const MissionEvent feedback(Kind::kMoveBaseFeedback, first);
  EXPECT_FALSE(q.isStale(feedback));
  const unsigned second = q.newMoveBaseGoal();
  EXPECT_NE(first, second);
  EXPECT_TRUE(q.isStale(feedback));
  EXPECT_FALSE(q.isStale(MissionEvent(Kind::kMoveBaseDone, second)));
  EXPECT_FALSE(q.isStale(MissionEvent(Kind::kScan)));  // only move_base's news carries a goal
  q.close();                                           // after the goal, its move_base goal's news is stale too
  EXPECT_TRUE(q.isStale(MissionEvent(Kind::kMoveBaseDone, second)));
}

TEST(MissionEvents, TakeWaitsForAnEventFromAnotherThread) {
  MissionEvents q;
  q.open();
  std::thread pusher([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    q.push(MissionEvent(Kind::kRejectedScan));
  });
  // The wait ends at the push, not at the timeout (a loaded machine may take a while to push).
  const auto began = std::chrono::steady_clock::now();
  const std::deque<MissionEvent> taken = q.take(std::chrono::milliseconds(30000));
  EXPECT_LT(std::chrono::steady_clock::now() - began, std::chrono::seconds(15));
  pusher.join();
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].kind, Kind::kRejectedScan);
}

}  // namespace
}  // namespace assignment1
