// A node's side of the simulator's lockstep protocol (README "Lockstep"): it reports when it
// must act next and what it sent and received, and it acts only in the turns the simulator
// gives it, once the data of that instant is in. Disabled, it does nothing and costs nothing,
// so the same node runs unchanged against a real clock.
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "assignment1/LockstepReport.h"
#include "assignment1/LockstepTick.h"
#include "assignment1/ros/param_reader.h"
#include "assignment1/sim/lockstep.h"

namespace assignment1 {

/// A node's ~lockstep: take part, do not, or follow the simulator (the default, "auto"): take
/// part when the simulator runs in lockstep, which it says in its parameter lockstep/enabled.
enum class LockstepMode { kOff, kOn, kFollow };
/// ~lockstep as true, false or "auto"; unset: "auto", written back.
LockstepMode readLockstepMode(ParamReader& params);
/// Whether to take part. kFollow waits for valid ROS time (the simulator sets lockstep/enabled
/// before its first /clock; with a real clock, or Gazebo's, there is none: no lockstep), then
/// reads the parameter relative to `nh`. False at shutdown.
bool resolveLockstep(LockstepMode mode, const ros::NodeHandle& nh);
/// `config` with `lockstep` resolved from `lockstep_mode`, for a node's member initialisers.
template <class Config>
Config withLockstepResolved(Config config, const ros::NodeHandle& nh) {
  config.lockstep = resolveLockstep(config.lockstep_mode, nh);
  return config;
}

class LockstepParticipant {
 public:
  /// `enabled` false: every call below is a no-op (waitTurn never returns a turn). `nh`: the
  /// node's handle (its namespace, remappings and callback queue); `name`: the participant's
  /// full name, its node's, or its own when several participants share one process (their
  /// messages all carry the process's name, which the reports say).
  explicit LockstepParticipant(bool enabled, const ros::NodeHandle& nh = ros::NodeHandle(),
                               const std::string& name = ros::this_node::getName());
  ~LockstepParticipant();

  bool enabled() const { return enabled_; }

  /// Counts the messages of `topic` this node handles, per publisher. Call it after the
  /// node's own subscription to `topic` on the same NodeHandle (so the same callback queue,
  /// which must be served by one thread): the count then says a message was handled, not
  /// merely that it arrived. A message from any node but the simulator is reported at once,
  /// after `then` (for example a schedule change) has run.
  template <class M>
  void countReceived(ros::NodeHandle nh, const std::string& topic, std::function<void()> then = {}) {
    if (!enabled_) return;
    const std::string name = nh.resolveName(topic);
    inputs_.insert(name);
    subscribe<M>(nh, topic, [this, name, then](const ros::MessageEvent<M const>& e) {
      received(name, e.getPublisherName(), then);
    });
  }
  /// Makes `topic`'s connection to this node send without delay (TCP_NODELAY): a turn waits for
  /// every message, and Nagle's algorithm would hold each one back for tens of milliseconds.
  /// The first subscription to a topic in a node makes its connections, so call this before
  /// the subscriptions of code that does not ask for it itself (tf's listener, actionlib's).
  template <class M>
  void noDelay(ros::NodeHandle nh, const std::string& topic) {
    if (!enabled_) return;
    subscribe<M>(nh, topic, [](const ros::MessageEvent<M const>&) {});
  }
  /// Counts what this node publishes on `topic` through a publisher it does not own (an
  /// actionlib server's or client's), by listening to itself; the count is brought up to date
  /// before each report.
  template <class M>
  void countOwn(ros::NodeHandle nh, const std::string& topic) {
    if (!enabled_) return;
    const std::string name = nh.resolveName(topic);
    publishes(name);
    nh.setCallbackQueue(&own_queue_);
    subscribe<M>(nh, topic, [this, name](const ros::MessageEvent<M const>& e) {
      if (e.getPublisherName() == ros::this_node::getName()) ++sent_[name];  // runs in report()
    });
  }
  /// This node publishes on `topic` with a publisher of its own (declared before start(), so
  /// that the simulator can wait for its connection to it), and one message went out.
  void publishes(const std::string& resolved_topic);
  void sent(const std::string& resolved_topic);
  /// A message on `topic`, counted by countOwn, may have just gone out by value (actionlib's
  /// cancel): the next report waits for it a moment (50 ms at most) before counting.
  void expectOwn(const std::string& resolved_topic);
  /// The simulator's topics whose messages give this node a turn at that instant.
  void wakeOn(const std::vector<std::string>& resolved_topics);

  /// Joins: the first report. Call once everything is counted.
  void start();
  /// Asks for a turn as soon as possible (a goal came in), and reports.
  void turnSoon();
  /// Outside a turn: the next turn at sim time >= `next` (0: none), and reports.
  void schedule(double next);

  /// Blocks until this node's turn: /clock has reached it and the simulator's data of that
  /// instant is in. Returns false after `timeout` of wall time without one, or at shutdown.
  bool waitTurn(double* now, ros::WallDuration timeout);
  /// Ends the turn at `now` (from waitTurn), asking for the next one at >= `next` (0: none).
  void finishTurn(double now, double next);

 private:
  template <class M>
  void subscribe(ros::NodeHandle& nh, const std::string& topic,
                 const boost::function<void(const ros::MessageEvent<M const>&)>& callback) {
    ros::SubscribeOptions ops;
    // Unbounded (0): a count that missed a message would hold the turn up until the guard.
    ops.template initByFullCallbackType<const ros::MessageEvent<M const>&>(nh.resolveName(topic), 0, callback);
    ops.transport_hints = ros::TransportHints().tcpNoDelay();
    subscribers_.push_back(nh.subscribe(ops));
  }
  void onTick(const ros::MessageEvent<LockstepTick const>& event);
  void received(const std::string& topic, const std::string& publisher, const std::function<void()>& then);
  /// What of the turn's instant has not come in yet ("" when all has).
  std::string missingData(const LockstepTick& tick) const;
  void report();  // with mutex_ held

  const bool enabled_;
  const std::string name_;
  std::string incarnation_;
  ros::CallbackQueue tick_queue_, own_queue_, heartbeat_queue_;
  std::unique_ptr<ros::AsyncSpinner> heartbeat_spinner_;
  ros::Publisher report_pub_;
  ros::Subscriber tick_sub_;
  ros::WallTimer heartbeat_;  // re-sends the latest report, in case a connection dropped it
  std::vector<ros::Subscriber> subscribers_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::string simulator_;                   // the node that sends the ticks
  std::set<std::string> simulator_topics_;  // what it publishes (from its ticks)
  LockstepTick::ConstPtr turn_;             // a turn given and not yet taken
  bool soon_ = false;                       // turnSoon since the last turn began
  ros::WallTime turn_wait_complaint_;       // when a wait is worth a(nother) warning
  ros::WallTime no_turn_since_;             // waitTurn has seen no turn since
  double done_ = -1.0, next_ = 0.0;
  std::vector<std::string> wake_;
  std::map<std::string, uint64_t> sent_;
  std::set<std::string> inputs_;
  std::map<std::pair<std::string, std::string>, uint64_t> received_;
  LockstepReport::Ptr last_report_;
  uint64_t seq_ = 0;
  std::map<std::string, uint64_t> expected_own_;  // topic -> the count expectOwn waits for
};

/// noDelay for tf's two topics (before a tf2_ros::TransformListener subscribes to them).
bool noDelayTf(LockstepParticipant& lockstep, ros::NodeHandle& nh);  // true

}  // namespace assignment1
