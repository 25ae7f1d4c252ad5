// The simulator's lockstep scheduler on plain data: turns, delivery, joining, dropping.
#include <gtest/gtest.h>

#include "assignment1/sim/lockstep.h"

using namespace assignment1::sim;

namespace {
const char* kSim = "/simulator";
const char* kCmd = "/cmd_vel";

LockstepReport participant(const std::string& name, double done, double next) {
  LockstepReport r;
  r.node = name;
  r.incarnation = "1";
  r.done = done;
  r.next = next;
  return r;
}
}  // namespace

TEST(Lockstep, TimeStandsStillWithoutAParticipantAskingForIt) {
  LockstepScheduler s(kSim, {kCmd});
  EXPECT_FALSE(s.timeNeeded());
  EXPECT_NE(s.onReport(participant("/idle", -1, 0)).find("/idle joined"), std::string::npos);
  EXPECT_FALSE(s.timeNeeded());
  EXPECT_EQ(s.nextTurn(1.0, {"/scan"}), "");
  s.onReport(participant("/busy", -1, 0.5));
  EXPECT_TRUE(s.timeNeeded());
}

TEST(Lockstep, ATurnComesAtTheInstantAskedForAndHoldsTimeUntilDone) {
  LockstepScheduler s(kSim, {kCmd});
  s.onReport(participant("/p", 0.0, 0.05));
  std::string who;
  EXPECT_EQ(s.nextTurn(0.04, {}), "");
  EXPECT_EQ(s.nextTurn(0.05, {}), "/p");
  EXPECT_EQ(s.nextTurn(0.05, {}), "") << "one turn per instant";
  EXPECT_NE(s.blocker(0.05, 1.0, &who), "");
  EXPECT_EQ(who, "/p");
  EXPECT_DOUBLE_EQ(s.waitedFor("/p", 1.5), 0.5);
  s.onReport(participant("/p", 0.05, 0.10));
  EXPECT_EQ(s.blocker(0.05, 1.6, &who), "");
  EXPECT_EQ(who, "");
  EXPECT_EQ(s.nextTurn(0.06, {}), "");
  EXPECT_EQ(s.nextTurn(0.10, {}), "/p");
}

TEST(Lockstep, WakeTopicsGiveATurnWhenTheSimulatorPublishesOnThem) {
  LockstepScheduler s(kSim, {kCmd});
  LockstepReport r = participant("/server", 0.0, 10.0);
  r.wake_topics = {"/scan"};
  s.onReport(r);
  EXPECT_EQ(s.nextTurn(0.17, {"/odom"}), "");
  EXPECT_EQ(s.nextTurn(0.17, {"/odom", "/scan"}), "/server");
}

TEST(Lockstep, TurnsAtOneInstantGoOneAfterTheOtherInNameOrder) {
  LockstepScheduler s(kSim, {kCmd});
  s.onReport(participant("/server", 0.0, 0.1));
  s.onReport(participant("/move_base", 0.0, 0.1));
  std::string who;
  EXPECT_EQ(s.nextTurn(0.1, {}), "/move_base");
  s.blocker(0.1, 0.0, &who);
  EXPECT_EQ(who, "/move_base");
  s.onReport(participant("/move_base", 0.1, 0.15));
  s.blocker(0.1, 0.0, &who);
  EXPECT_EQ(who, "");
  EXPECT_EQ(s.nextTurn(0.1, {}), "/server");
}

TEST(Lockstep, TimeWaitsUntilWhatAParticipantSentHasArrived) {
  LockstepScheduler s(kSim, {kCmd});
  LockstepReport server = participant("/server", 0.0, 0.1), mbl = participant("/move_base", 0.0, 0.0);
  mbl.inputs = {"/move_base/goal"};
  s.onReport(server);
  s.onReport(mbl);
  server.sent = {{"/move_base/goal", 1}, {kCmd, 2}};
  s.onReport(server);
  std::string who;
  EXPECT_NE(s.blocker(0.1, 1.0, &who).find("received 0 of the 2 messages /server sent on /cmd_vel"), std::string::npos);
  EXPECT_EQ(who, "/server") << "for the simulator's own input, the sender is the one waited for";
  s.onReceived(kCmd, "/server");
  s.onReceived(kCmd, "/someone_else");  // counts only what a participant sent
  s.blocker(0.1, 1.1, &who);
  EXPECT_EQ(who, "/server");
  s.onReceived(kCmd, "/server");
  EXPECT_NE(s.blocker(0.1, 1.2, &who).find("received 0 of the 1 messages /server sent on /move_base/goal"),
            std::string::npos);
  EXPECT_EQ(who, "/move_base") << "a receiver is the one that has to say it got it";
  mbl.received = {{{"/move_base/goal", "/server"}, 1}};
  s.onReport(mbl);
  EXPECT_EQ(s.blocker(0.1, 1.3, &who), "");
}

TEST(Lockstep, ParticipantsInOneProcessAreCountedTogetherByTheNameTheirMessagesCarry) {
  // The simulator, the server and move_base in one process: every message carries /simulator.
  LockstepScheduler s(kSim, {kCmd});
  LockstepReport server = participant("/server", 0.0, 0.1), mbl = participant("/move_base", 0.0, 0.1);
  server.publisher = mbl.publisher = kSim;
  server.inputs = {"/move_base/feedback"};
  s.onReport(server);
  s.onReport(mbl);
  server.sent = {{kCmd, 2}};
  mbl.sent = {{kCmd, 1}, {"/move_base/feedback", 1}};
  s.onReport(server);
  s.onReport(mbl);
  EXPECT_EQ(s.senders(kCmd), 1u) << "one publisher: the process's";
  std::string who;
  EXPECT_NE(s.blocker(0.1, 1.0, &who).find("received 0 of the 3 messages /simulator sent on /cmd_vel"),
            std::string::npos);
  s.onReceived(kCmd, kSim);
  s.onReceived(kCmd, kSim);
  s.blocker(0.1, 1.0, &who);
  EXPECT_FALSE(who.empty()) << "two of three";
  s.onReceived(kCmd, kSim);
  EXPECT_NE(
      s.blocker(0.1, 1.0, &who).find("/server has received 0 of the 1 messages /simulator sent on /move_base/feedback"),
      std::string::npos);
  EXPECT_EQ(who, "/server");
  server.received = {{{"/move_base/feedback", kSim}, 1}};
  s.onReport(server);
  EXPECT_EQ(s.blocker(0.1, 1.0, &who), "");
  // One of them dropped: what the other sends is still waited for, its own past is not.
  EXPECT_TRUE(s.drop("/move_base"));
  EXPECT_EQ(s.blocker(0.1, 1.0, &who), "");
  server.sent[kCmd] = 3;
  s.onReport(server);
  s.blocker(0.1, 1.0, &who);
  EXPECT_EQ(who, "/server");
  s.onReceived(kCmd, kSim);
  EXPECT_EQ(s.blocker(0.1, 1.0, &who), "");
}

TEST(Lockstep, WhatWasSentBeforeAReceiverJoinedIsNotWaitedFor) {
  LockstepScheduler s(kSim, {kCmd});
  LockstepReport server = participant("/server", 0.0, 0.0);
  server.sent = {{"/move_base/goal", 3}};
  s.onReport(server);
  LockstepReport mbl = participant("/move_base", -1, 0.0);
  mbl.inputs = {"/move_base/goal"};
  s.onReport(mbl);
  std::string who;
  EXPECT_EQ(s.blocker(0.0, 0.0, &who), "");
  server.sent["/move_base/goal"] = 4;
  s.onReport(server);
  s.blocker(0.0, 0.0, &who);
  EXPECT_EQ(who, "/move_base");
  // It restarts: a new incarnation counts from zero, and the old counts are forgotten.
  mbl.incarnation = "2";
  EXPECT_NE(s.onReport(mbl), "");
  EXPECT_EQ(s.blocker(0.0, 0.0, &who), "");
}

TEST(Lockstep, ADroppedParticipantHoldsNothingUp) {
  LockstepScheduler s(kSim, {kCmd});
  s.onReport(participant("/p", 0.0, 0.1));
  EXPECT_EQ(s.nextTurn(0.1, {}), "/p");
  std::string who;
  s.blocker(0.1, 5.0, &who);
  EXPECT_EQ(who, "/p");
  EXPECT_TRUE(s.drop("/p"));
  EXPECT_FALSE(s.drop("/p"));
  EXPECT_EQ(s.blocker(0.1, 5.0, &who), "");
  EXPECT_FALSE(s.timeNeeded());
  EXPECT_EQ(s.participants(), 0u);
  // Its last report, repeated (a heartbeat), does not bring it back; a newer one does.
  LockstepReport again = participant("/p", 0.0, 0.1);
  EXPECT_EQ(s.onReport(again), "");
  EXPECT_EQ(s.participants(), 0u);
  again.seq = 1;
  EXPECT_NE(s.onReport(again), "");
  EXPECT_EQ(s.participants(), 1u);
}

TEST(Lockstep, AfterARestartTurnsOfTheOldRunAreForgotten) {
  // The simulator restarted: it is at 0.2 s, the participant's last turn was at 50 s.
  LockstepScheduler s(kSim, {kCmd});
  s.onReport(participant("/p", 50.0, 0.1));
  EXPECT_EQ(s.nextTurn(0.2, {}), "/p");
  std::string who;
  s.blocker(0.2, 0.0, &who);
  EXPECT_EQ(who, "/p");
  s.onReport(participant("/p", 0.2, 0.3));
  s.blocker(0.2, 0.0, &who);
  EXPECT_EQ(who, "");
}
