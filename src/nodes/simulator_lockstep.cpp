// The simulator's side of lockstep (doc/lockstep.md): it gives the participants their turns
// and holds sim time until they are done; sim::LockstepScheduler decides, this translates.
#include <ros/callback_queue.h>

#include <algorithm>
#include <sstream>

#include "simulator_ros.h"

namespace assignment1 {

bool SimulatorNode::settleInstant() {
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  const double now = sim_->time();
  while (ros::ok() && !stopRequested()) {
    const double wall = ros::WallTime::now().toSec();
    std::string who;
    const std::string why = lockstep_->blocker(now, wall, &who);
    if (!who.empty()) {
      if (lockstep_->waitedFor(who, wall) > cfg_.lockstep_timeout) {
        ROS_WARN(
            "lockstep: dropped %s, which kept sim time waiting for %.1f s of wall time (%s); the simulation "
            "goes on without waiting for it",
            who.c_str(), cfg_.lockstep_timeout, why.c_str());
        lockstep_->drop(who);
        continue;
      }
      queue->callAvailable(ros::WallDuration(0.001));  // returns as soon as something arrives
      continue;
    }
    const std::string turn = lockstep_->nextTurn(now, published_now_);
    if (turn.empty()) return true;
    publishTick(turn, {});
  }
  return false;
}

void SimulatorNode::publishTick(const std::string& node, const std::set<std::string>& coming) {
  if (clock_sent_ != now()) publishClock();
  LockstepTick tick;
  tick.stamp = now();
  tick.node = node;
  std::map<std::string, uint64_t> counts = published_;
  for (const std::string& topic : coming) ++counts[topic];
  const std::map<std::string, int64_t>& missed = missed_[node];
  for (const auto& [topic, count] : counts) {
    const auto m = missed.find(topic);
    tick.topics.push_back(topic);
    tick.counts.push_back(uint64_t(std::max<int64_t>(0, int64_t(count) - (m == missed.end() ? 0 : m->second))));
  }
  ros::Publisher& pub = tick_pubs_[node];
  // A participant that joined while sim time ran may not be connected to its tick topic yet.
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(cfg_.lockstep_timeout);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < give_up && ros::ok())
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
  pub.publish(boost::make_shared<LockstepTick>(tick));
}

std::string SimulatorNode::waitingFor() {
  // Only at the start: a participant that dies later, while it needs no time, holds up nothing.
  if (all_joined_) return "";
  std::string names;
  for (const std::string& name : cfg_.lockstep_wait_for) {
    const auto pub = tick_pubs_.find(name);
    if (!lockstep_->has(name) || pub == tick_pubs_.end() || pub->second.getNumSubscribers() == 0)
      names += (names.empty() ? "" : ", ") + name;
  }
  // A command sent before this node is connected to its sender would be lost.
  for (const ros::Subscriber& sub : cmd_subs_)
    if (names.empty() && sub.getNumPublishers() < lockstep_->senders(sub.getTopic()))
      names = "this node is connected to every participant's " + sub.getTopic() + " publisher";
  all_joined_ = names.empty();
  return names;
}

bool SimulatorNode::standStill() {
  if (standing_since_.isZero()) standing_since_ = ros::WallTime::now();
  if (!said_standing_) {
    const std::string absent = waitingFor();
    if (!absent.empty())
      ROS_INFO("lockstep: sim time stands at %.3f s until %s joined", sim_->time(), absent.c_str());
    else
      ROS_INFO("lockstep: sim time stands at %.3f s until a participant asks for time (%zu joined)", sim_->time(),
               lockstep_->participants());
    said_standing_ = true;
  }
  // Late joiners still learn the time; everything else waits for a report.
  for (int i = 0; i < 20 && ros::ok() && !stopRequested(); ++i) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    if (lockstep_->timeNeeded() && waitingFor().empty()) return true;
  }
  publishClock();
  return ros::ok() && !stopRequested();
}

void SimulatorNode::onLockstepReport(const LockstepReport::ConstPtr& m) {
  sim::LockstepReport r;
  r.node = m->node;
  r.incarnation = m->incarnation;
  r.publisher = m->publisher;
  r.seq = m->seq;
  r.done = m->done.isZero() ? -1.0 : m->done.toSec();
  r.next = m->next.toSec();
  r.wake_topics = m->wake_topics;
  for (size_t i = 0; i < m->sent_topics.size() && i < m->sent_counts.size(); ++i)
    r.sent[m->sent_topics[i]] = m->sent_counts[i];
  r.inputs.insert(m->input_topics.begin(), m->input_topics.end());
  const size_t n = std::min({m->received_topics.size(), m->received_publishers.size(), m->received_counts.size()});
  for (size_t i = 0; i < n; ++i) r.received[{m->received_topics[i], m->received_publishers[i]}] = m->received_counts[i];
  const std::string joined = lockstep_->onReport(r);
  // What it missed of this node's data before it subscribed it will never receive: learnt when
  // it joins, and again from each report while sim time has stood still for a moment (nothing
  // of this node's is in flight then).
  const bool quiet = !standing_since_.isZero() && (ros::WallTime::now() - standing_since_).toSec() > 0.1;
  if (!joined.empty()) ROS_INFO("%s", joined.c_str());
  if (joined.empty() && !(quiet && lockstep_->has(r.node))) return;
  // Each participant its own tick topic, so that no one wakes up for another's turn.
  if (!tick_pubs_.count(r.node)) {
    // On connecting, a tick at stamp zero (no turn) tells the participant this node's name and
    // data topics, whose messages it need not acknowledge, before its first turn.
    const std::string node = r.node;
    tick_pubs_[node] = nh_.advertise<LockstepTick>(
        sim::lockstepTickTopic(node), 10, [this, node](const ros::SingleSubscriberPublisher& pub) {
          LockstepTick hello;
          hello.node = node;
          for (const std::string& topic :
               {scan_pub_.getTopic(), odom_pub_.getTopic(), truth_pub_.getTopic(), tf_pub_.getTopic(),
                map_pub_.getTopic(), collisions_pub_.getTopic(), std::string("/tf_static")}) {
            const auto it = published_.find(topic);
            hello.topics.push_back(topic);
            hello.counts.push_back(it == published_.end() ? 0 : it->second);
          }
          pub.publish(hello);
        });
  }
  std::map<std::string, int64_t>& missed = missed_[r.node];
  missed.clear();
  for (const auto& [topic, count] : published_) {
    const auto got = r.received.find({topic, ros::this_node::getName()});
    missed[topic] = int64_t(count) - int64_t(got == r.received.end() ? 0 : got->second);
  }
}

void SimulatorNode::published(const ros::Publisher& pub) { published(pub.getTopic()); }

void SimulatorNode::published(const std::string& topic) {
  ++published_[topic];
  published_now_.insert(topic);
}

}  // namespace assignment1
