// Lockstep time management for the simulator, without ROS: conservative, as in co-simulation.
// Participants (controllers) tell the simulator when they must act next and how many messages
// they sent and received; the simulator gives each one its turn at the instants it asked for,
// one after the other, and advances sim time only when every turn due is done and every message
// a participant sent has reached every participant (or the simulator) that reads it. So what
// each participant sees at each instant, and in which order, does not depend on the wall clock,
// the machine's load or thread scheduling. The protocol: doc/lockstep.md, "The protocol".
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace assignment1::sim {

/// The topic on which the simulator gives `node` (a node's full name) its turns, one per
/// participant so that none wakes up for another's: lockstep/tick/<node>, e.g. lockstep/tick/server.
inline std::string lockstepTickTopic(const std::string& node) { return "lockstep/tick" + node; }

/// The parameter in which the simulator says whether it runs in lockstep (set before its first
/// /clock, deleted when it stops): participants whose ~lockstep is "auto" follow it.
inline constexpr const char* kLockstepEnabledParam = "lockstep/enabled";

/// In lockstep a turn waits for every message counted, and roscpp drops a link's oldest
/// message once its queue is full: the publishers that participants count queue this many per
/// subscriber (2000 s of sim time of the 50 Hz tf; a bound all the same, since a publisher's
/// queue holds for RViz or `rostopic echo` too). Participants' own subscriptions are unbounded.
inline constexpr unsigned kLockstepPublisherQueue = 100000;
/// A publisher's queue: `paced` messages when paced, none dropped in lockstep.
inline constexpr unsigned publisherQueue(bool lockstep, unsigned paced) {
  return lockstep ? kLockstepPublisherQueue : paced;
}

/// What a participant said in its latest report (the LockstepReport message, as plain data).
struct LockstepReport {
  std::string node, incarnation;
  // The name its messages carry to their receivers (the caller id): "" for its node name. When
  // several participants share one process, they all carry the process's, and the scheduler
  // counts what they sent on a topic together.
  std::string publisher;
  uint64_t seq = 0;    // counts the incarnation's reports (a repeat keeps its number)
  double done = -1.0;  // the instant of its last finished turn; < 0: none yet
  double next = 0.0;   // its next turn at the first instant >= next; <= 0: none
  std::vector<std::string> wake_topics;
  std::map<std::string, uint64_t> sent;                              // topic -> messages published there
  std::set<std::string> inputs;                                      // topics it reads from other participants
  std::map<std::pair<std::string, std::string>, uint64_t> received;  // (topic, publisher) -> count
};

class LockstepScheduler {
 public:
  /// `self`: the simulator's node name; `inputs`: the topics it reads from participants (cmd_vel).
  LockstepScheduler(std::string self, std::set<std::string> inputs);

  /// A report arrived; returns a line to log when a participant joined. A dropped participant
  /// joins again only with a report newer than those it had sent when it was dropped.
  std::string onReport(const LockstepReport& report);
  /// The simulator itself received a message on one of its inputs.
  void onReceived(const std::string& topic, const std::string& publisher);

  /// What sim time waits for at instant `now`: "" when nothing; otherwise why, and in *node
  /// the participant it waits for. `wall` starts the guard's count for that wait.
  std::string blocker(double now, double wall, std::string* node);
  /// How long (wall s) the current wait on `node` has lasted.
  double waitedFor(const std::string& node, double wall) const;
  /// Forgets a participant (dead or hanging); returns whether it was one.
  bool drop(const std::string& node);

  /// The participant whose turn comes next at `now` ("" for none), given the topics the
  /// simulator published at this instant; marks that turn as given.
  std::string nextTurn(double now, const std::set<std::string>& published_now);
  /// Whether some participant has asked for a future turn: only then does sim time run.
  bool timeNeeded() const;

  size_t participants() const { return reports_.size(); }
  /// How many publishers (caller ids: a process with several participants is one) the
  /// participants publish on `topic` through.
  size_t senders(const std::string& topic) const;
  bool has(const std::string& node) const { return reports_.count(node) != 0; }

 private:
  /// The caller id `node`'s messages carry (the simulator's own: self_).
  std::string callerOf(const std::string& node) const;
  /// What the participants publishing as `caller` sent on `topic`, but `receiver`'s own.
  uint64_t sentBy(const std::string& caller, const std::string& topic, const std::string& receiver) const;
  uint64_t receivedBy(const std::string& receiver, const std::string& topic, const std::string& caller) const;
  /// Counts from now on every (receiver, topic, caller) that `node` is the receiver or one of
  /// the senders of.
  void resetBaselines(const std::string& node);
  void resetBaseline(const std::string& receiver, const std::string& topic, const std::string& caller);
  /// The participants that read `topic` (and the simulator, if it does).
  std::vector<std::string> readersOf(const std::string& topic) const;

  std::string self_;
  LockstepReport own_;  // the simulator as a receiver
  std::map<std::string, LockstepReport> reports_;
  std::map<std::string, double> turn_given_;  // node -> the instant it was given a turn at
  // Counts from before a node (re)joined, which no one can deliver any more:
  // (receiver, topic, sender's caller id) -> sent minus received at that moment.
  std::map<std::tuple<std::string, std::string, std::string>, int64_t> baseline_;
  std::map<std::string, LockstepReport> dropped_;  // their last report when they were dropped
  std::string waiting_on_;                         // the node the current wait is for, and since when (wall)
  double waiting_since_ = 0.0;
};

}  // namespace assignment1::sim
