// A node's side of the simulator's lockstep protocol (doc/lockstep.md, "The protocol"): it
// reports when it must act next and what it sent and received, and it acts only in the turns
// the simulator gives it, once the data of that instant is in. Disabled, it does nothing and
// costs nothing, so the same node runs unchanged against a real clock.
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
#include "assignment1/ros/tf_feed.h"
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

  // ---- The node's lockstep topics: each declared once, here ----

  /// Subscribes the node's `callback` to `topic` on `nh`'s queue (one thread must serve it),
  /// counted: the count follows the callback, so it says the message was handled. A message
  /// from any node but the simulator is reported at once, after `then` (a schedule change, say)
  /// has run. The queue holds `queue` messages when paced; in lockstep it drops none (a dropped
  /// message would hold a turn up until the guard). Without Nagle's delay in either mode.
  template <class M>
  ros::Subscriber subscribe(ros::NodeHandle nh, const std::string& topic, uint32_t queue,
                            std::function<void(const boost::shared_ptr<M const>&)> callback,
                            std::function<void()> then = {}) {
    const std::string name = nh.resolveName(topic);
    if (enabled_) {
      std::lock_guard<std::mutex> lock(mutex_);
      inputs_.insert(name);
    }
    return rawSubscribe<M>(nh, name, enabled_ ? 0 : queue,
                           [this, name, callback, then](const ros::MessageEvent<M const>& e) {
                             callback(e.getConstMessage());
                             if (enabled_) received(name, e.getPublisherName(), then);
                           });
  }
  template <class M, class Node>
  ros::Subscriber subscribe(ros::NodeHandle nh, const std::string& topic, uint32_t queue,
                            void (Node::*callback)(const boost::shared_ptr<M const>&), Node* node,
                            std::function<void()> then = {}) {
    return subscribe<M>(
        nh, topic, queue, [node, callback](const boost::shared_ptr<M const>& m) { (node->*callback)(m); },
        std::move(then));
  }
  /// A publisher of the node's own, counted by publish(): `queue` messages when paced, none
  /// dropped in lockstep (declared before start(), so the simulator can wait for its connection).
  template <class M>
  ros::Publisher advertise(ros::NodeHandle nh, const std::string& topic, uint32_t queue, bool latch = false) {
    ros::Publisher pub = nh.advertise<M>(topic, sim::publisherQueue(enabled_, queue), latch);
    publishes(pub.getTopic());
    return pub;
  }
  /// Publishes `msg` (a message or a shared pointer to one) on a publisher from advertise().
  template <class M>
  void publish(const ros::Publisher& pub, const M& msg) {
    pub.publish(msg);
    sent(pub.getTopic());
  }
  /// tf (/tf and /tf_static) into `buffer`, on `nh`'s queue, counted.
  std::unique_ptr<TfFeed> feedTf(tf2::BufferCore& buffer, const ros::NodeHandle& nh);
  /// A topic that a library object subscribes to for the node (an actionlib client's or
  /// server's), counted. Declare it before the object is made, so that its connection sends
  /// without Nagle's delay; the count subscribes in start(), after the library, so that it
  /// runs after the library's callback on the same queue.
  template <class M>
  void libraryInput(ros::NodeHandle nh, const std::string& topic, std::function<void()> then = {}) {
    if (!enabled_) return;
    listen<M>(nh, topic, [](const ros::MessageEvent<M const>&) {});  // only its TCP_NODELAY
    library_inputs_.push_back([this, nh, topic, then] { countReceived<M>(nh, topic, then); });
  }
  /// What this node publishes on `topic` through a library object's publisher (an actionlib
  /// server's or client's), counted by listening to itself; the count is brought up to date
  /// before each report.
  template <class M>
  void libraryOutput(ros::NodeHandle nh, const std::string& topic) {
    if (!enabled_) return;
    const std::string name = nh.resolveName(topic);
    publishes(name);
    nh.setCallbackQueue(&own_queue_);
    listen<M>(nh, topic, [this, name](const ros::MessageEvent<M const>& e) {
      if (e.getPublisherName() == ros::this_node::getName()) ++sent_[name];  // runs in report()
    });
  }
  /// This node publishes on `topic` with a publisher of its own (declared before start(), so
  /// that the simulator can wait for its connection to it), and one message went out.
  void publishes(const std::string& resolved_topic);
  void sent(const std::string& resolved_topic);
  /// A message on `topic`, counted by libraryOutput, may have just gone out by value (actionlib's
  /// cancel): the next report waits for it a moment (50 ms at most) before counting.
  void expectOwn(const std::string& resolved_topic);
  /// The simulator's topics whose messages give this node a turn at that instant.
  void wakeOn(const std::vector<std::string>& resolved_topics);

  /// Joins: the first report, once the library inputs' counters are in. Call once every topic
  /// is declared and the library objects are made.
  void start();
  /// Asks for a turn as soon as possible (a goal came in), and reports.
  void turnSoon();
  /// Outside a turn: the next turn at sim time >= `next` (0: none), and reports.
  void schedule(double next);

  // The turns, taken by one thread of the node's (its goal's): only that thread calls these.
  /// Blocks until this node's turn: /clock has reached it and the simulator's data of that
  /// instant is in. Returns false after `timeout` of wall time without one, or at shutdown.
  bool waitTurn(ros::WallDuration timeout);
  /// In a turn that waitTurn gave, at sim time turnTime().
  bool inTurn() const { return in_turn_; }
  double turnTime() const { return turn_time_; }
  /// Ends the turn if in one, else reports as schedule() does; the next turn at >= `next` (0: none).
  void endTurn(double next);

 private:
  /// Counts the messages of `topic` this node handles, per publisher, by a second subscription
  /// after the handler's on the same queue (for library inputs).
  template <class M>
  void countReceived(ros::NodeHandle nh, const std::string& topic, std::function<void()> then = {}) {
    const std::string name = nh.resolveName(topic);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      inputs_.insert(name);
    }
    listen<M>(nh, topic,
              [this, name, then](const ros::MessageEvent<M const>& e) { received(name, e.getPublisherName(), then); });
  }
  /// A subscription of the participant's own (a counter), kept while it lives.
  template <class M>
  void listen(ros::NodeHandle nh, const std::string& topic,
              const boost::function<void(const ros::MessageEvent<M const>&)>& callback) {
    subscribers_.push_back(rawSubscribe<M>(nh, topic, 0, callback));
  }
  template <class M>
  static ros::Subscriber rawSubscribe(ros::NodeHandle nh, const std::string& topic, uint32_t queue,
                                      const boost::function<void(const ros::MessageEvent<M const>&)>& callback) {
    ros::SubscribeOptions ops;
    // 0: unbounded; a count that missed a message would hold the turn up until the guard.
    ops.template initByFullCallbackType<const ros::MessageEvent<M const>&>(nh.resolveName(topic), queue, callback);
    ops.transport_hints = ros::TransportHints().tcpNoDelay();
    return nh.subscribe(ops);
  }
  void onTick(const ros::MessageEvent<LockstepTick const>& event);
  void received(const std::string& topic, const std::string& publisher, const std::function<void()>& then);
  /// What of the turn's instant has not come in yet ("" when all has).
  std::string missingData(const LockstepTick& tick) const;
  void report();  // with mutex_ held
  void finishTurn(double now, double next);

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
  bool in_turn_ = false;  // the turn-taking thread's own, as turn_time_
  double turn_time_ = 0.0;
  std::vector<std::string> wake_;
  std::map<std::string, uint64_t> sent_;
  std::set<std::string> inputs_;
  std::map<std::pair<std::string, std::string>, uint64_t> received_;
  LockstepReport::Ptr last_report_;
  uint64_t seq_ = 0;
  std::map<std::string, uint64_t> expected_own_;       // topic -> the count expectOwn waits for
  std::vector<std::function<void()>> library_inputs_;  // their counters, made in start()
};

}  // namespace assignment1
