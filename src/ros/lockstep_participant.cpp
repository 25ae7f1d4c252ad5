#include "assignment1/ros/lockstep_participant.h"

#include <unistd.h>

#include <chrono>

namespace assignment1 {

namespace {
constexpr double kSoon = 1e-3;  // "as soon as possible": the first instant after the last turn
}

LockstepMode readLockstepMode(ParamReader& params) {
  const ros::NodeHandle& nh = params.node();
  params.known("lockstep");
  if (!nh.hasParam("lockstep")) {
    nh.setParam("lockstep", std::string("auto"));
    return LockstepMode::kFollow;
  }
  bool on = false;
  std::string text;
  if (nh.getParam("lockstep", on)) return on ? LockstepMode::kOn : LockstepMode::kOff;
  if (nh.getParam("lockstep", text)) {
    if (text == "auto") return LockstepMode::kFollow;
    if (text == "true") return LockstepMode::kOn;
    if (text == "false") return LockstepMode::kOff;
  }
  params.problem("lockstep", "must be true, false or auto (follow the simulator), got '" + text + "'");
  return LockstepMode::kFollow;
}

bool resolveLockstep(LockstepMode mode, const ros::NodeHandle& nh) {
  if (mode != LockstepMode::kFollow) return mode == LockstepMode::kOn;
  while (ros::ok() && !ros::Time::isValid()) ros::WallDuration(0.005).sleep();
  bool on = false;
  return ros::ok() && nh.getParam(sim::kLockstepEnabledParam, on) && on;
}

LockstepParticipant::LockstepParticipant(bool enabled, const ros::NodeHandle& nh, const std::string& name)
    : enabled_(enabled), name_(name) {
  if (!enabled_) return;
  incarnation_ = name_ + "/" + std::to_string(getpid()) + "@" + std::to_string(ros::WallTime::now().toNSec());
  ros::NodeHandle report_nh(nh);
  report_pub_ = report_nh.advertise<LockstepReport>("lockstep/report", sim::kLockstepPublisherQueue);
  // Ticks on a queue of their own, which the thread waiting for its turn serves itself: one
  // thread hand-over less per turn, and a turn is noticed however busy the node's callbacks are.
  ros::NodeHandle tick_nh(nh);
  tick_nh.setCallbackQueue(&tick_queue_);
  tick_sub_ = tick_nh.subscribe(sim::lockstepTickTopic(name_), 100, &LockstepParticipant::onTick, this,
                                ros::TransportHints().tcpNoDelay());
  ros::NodeHandle heartbeat_nh(nh);
  heartbeat_nh.setCallbackQueue(&heartbeat_queue_);
  // Every 0.5 s the latest report again, in case a connection lost it; an idle node sends a
  // fresh one, from which the simulator, standing still, learns exactly what reached it.
  heartbeat_ = heartbeat_nh.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (next_ <= 0.0 && wake_.empty() && !turn_)
      report();
    else if (last_report_)
      report_pub_.publish(last_report_);
  });
  heartbeat_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &heartbeat_queue_);
  heartbeat_spinner_->start();
}

LockstepParticipant::~LockstepParticipant() {
  if (heartbeat_spinner_) heartbeat_spinner_->stop();
  std::lock_guard<std::mutex> lock(mutex_);
  cv_.notify_all();
}

void LockstepParticipant::publishes(const std::string& topic) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  sent_.emplace(topic, 0);
}

void LockstepParticipant::sent(const std::string& topic) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++sent_[topic];
}

void LockstepParticipant::wakeOn(const std::vector<std::string>& topics) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  wake_ = topics;
}

void LockstepParticipant::start() {
  if (!enabled_) return;
  for (const std::function<void()>& count : library_inputs_) count();  // after the libraries subscribed
  library_inputs_.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  report();
}

std::unique_ptr<TfFeed> LockstepParticipant::feedTf(tf2::BufferCore& buffer, const ros::NodeHandle& nh) {
  // Paced: tf2_ros::TransformListener's queue of 100. Lockstep: a turn waits for every tf
  // message of its instant, so none may be dropped (tf_feed.h), and each is counted.
  if (!enabled_) return std::make_unique<TfFeed>(buffer, nh, 100);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    inputs_.insert(nh.resolveName("/tf"));
    inputs_.insert(nh.resolveName("/tf_static"));
  }
  return std::make_unique<TfFeed>(buffer, nh, 0, [this](const std::string& topic, const std::string& publisher) {
    received(topic, publisher, {});
  });
}

void LockstepParticipant::turnSoon() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  soon_ = true;
  next_ = std::max(done_, 0.0) + kSoon;
  no_turn_since_ = ros::WallTime();
  report();
}

void LockstepParticipant::schedule(double next) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  next_ = next;
  if (next_ <= 0.0 && wake_.empty()) turn_.reset();  // no one will take it
  no_turn_since_ = ros::WallTime();
  report();
}

void LockstepParticipant::onTick(const ros::MessageEvent<LockstepTick const>& event) {
  const LockstepTick::ConstPtr& tick = event.getConstMessage();
  if (tick->node != name_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  // Every tick says who the simulator is and what it publishes, the first one as soon as this
  // node joined (at stamp zero: no turn): its data needs no acknowledgement.
  simulator_ = event.getPublisherName();
  simulator_topics_.insert(tick->topics.begin(), tick->topics.end());
  if (tick->stamp.isZero()) return;
  // A turn given just before this node said it needs none, or one of an instant it is past,
  // is taken by no one: sim time has moved on.
  if (tick->stamp < ros::Time::now() || tick->stamp.toSec() <= done_ + 1e-6 || (next_ <= 0.0 && wake_.empty())) return;
  turn_ = tick;
  cv_.notify_all();
}

void LockstepParticipant::received(const std::string& topic, const std::string& publisher,
                                   const std::function<void()>& then) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++received_[{topic, publisher}];
    if (turn_) cv_.notify_all();  // only a turn waits for data
    // The simulator's data only has to be in when a turn begins; what another node sent has
    // to be acknowledged, with whatever it changed in this node's schedule (this node's own
    // messages too: move_base_lite sends itself RViz's goals).
    if (publisher == simulator_ && simulator_topics_.count(topic)) return;
  }
  if (then) then();
  std::lock_guard<std::mutex> lock(mutex_);
  report();
}

std::string LockstepParticipant::missingData(const LockstepTick& tick) const {
  for (size_t i = 0; i < tick.topics.size() && i < tick.counts.size(); ++i) {
    if (!inputs_.count(tick.topics[i])) continue;
    const auto it = received_.find({tick.topics[i], simulator_});
    const uint64_t got = it == received_.end() ? 0 : it->second;
    if (got < tick.counts[i])
      return std::to_string(got) + " of the " + std::to_string(tick.counts[i]) + " messages on " + tick.topics[i];
  }
  if (ros::Time::now() < tick.stamp) return "/clock at " + std::to_string(ros::Time::now().toSec()) + " s";
  return "";
}

bool LockstepParticipant::waitTurn(ros::WallDuration timeout) {
  in_turn_ = false;
  if (!enabled_) return false;
  const ros::WallTime deadline = ros::WallTime::now() + timeout;
  std::unique_lock<std::mutex> lock(mutex_);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    if (const double t = ros::Time::now().toSec(); done_ > 0.0 && t > 0.0 && t < done_ - 0.5) {
      // Sim time went back (the simulator restarted): the turns asked for were of the old run.
      done_ = -1.0;
      turn_.reset();
      if (next_ > 0.0) next_ = t + kSoon;
      report();
    }
    if (!turn_) {
      const ros::WallTime wall = ros::WallTime::now();
      if (no_turn_since_.isZero()) no_turn_since_ = wall;
      if ((wall - no_turn_since_).toSec() > 5.0 && wall > turn_wait_complaint_) {
        ROS_WARN("lockstep: no turn from the simulator for %.0f s of wall time (does it run with ~lockstep?)",
                 (wall - no_turn_since_).toSec());
        turn_wait_complaint_ = wall + ros::WallDuration(10.0);
      }
      lock.unlock();
      tick_queue_.callAvailable(std::min(deadline - ros::WallTime::now(), ros::WallDuration(0.005)));
      lock.lock();
      continue;
    }
    const std::string missing = missingData(*turn_);
    if (missing.empty()) {
      turn_time_ = turn_->stamp.toSec();
      in_turn_ = true;
      turn_.reset();
      soon_ = false;
      turn_wait_complaint_ = no_turn_since_ = ros::WallTime();
      return true;
    }
    // (ROS's throttled logging counts sim time, which stands still here.)
    if (ros::WallTime::now() > turn_wait_complaint_) {
      if (!turn_wait_complaint_.isZero())
        ROS_WARN("lockstep: the turn at %.3f s waits for %s from %s", turn_->stamp.toSec(), missing.c_str(),
                 simulator_.c_str());
      turn_wait_complaint_ = ros::WallTime::now() + ros::WallDuration(1.0);
    }
    // The data's counters notify; /clock is read by roscpp on a thread of its own, so it is polled.
    cv_.wait_for(lock, std::chrono::microseconds(100));
  }
  return false;
}

void LockstepParticipant::endTurn(double next) {
  if (!in_turn_) return schedule(next);
  in_turn_ = false;
  finishTurn(turn_time_, next);
}

void LockstepParticipant::finishTurn(double now, double next) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = now;
  next_ = next;
  if (next_ <= 0.0 && wake_.empty()) turn_.reset();
  no_turn_since_ = ros::WallTime();
  if (soon_ && (next_ <= 0.0 || next_ > now + kSoon)) next_ = now + kSoon;  // asked for during the turn
  report();
}

void LockstepParticipant::expectOwn(const std::string& topic) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  expected_own_[topic] = sent_[topic] + 1;
}

void LockstepParticipant::report() {
  own_queue_.callAvailable();  // this node's own publications through others' publishers, counted
  // A message published by value reaches this node's own subscription through the poll thread,
  // a moment later: wait a little for one that may have gone out.
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(0.05);
  for (auto it = expected_own_.begin(); it != expected_own_.end();) {
    while (sent_[it->first] < it->second && ros::WallTime::now() < until)
      own_queue_.callAvailable(ros::WallDuration(0.002));
    it = expected_own_.erase(it);
  }
  auto report = boost::make_shared<LockstepReport>();
  LockstepReport& r = *report;
  r.node = name_;
  r.incarnation = incarnation_;
  if (ros::this_node::getName() != name_) r.publisher = ros::this_node::getName();
  r.seq = ++seq_;
  if (done_ >= 0.0) r.done = ros::Time(done_);
  if (next_ > 0.0) r.next = ros::Time(next_);
  r.wake_topics = wake_;
  for (const auto& [topic, count] : sent_) {
    r.sent_topics.push_back(topic);
    r.sent_counts.push_back(count);
  }
  r.input_topics.assign(inputs_.begin(), inputs_.end());
  for (const auto& [key, count] : received_) {
    r.received_topics.push_back(key.first);
    r.received_publishers.push_back(key.second);
    r.received_counts.push_back(count);
  }
  report_pub_.publish(report);
  last_report_ = report;
}

}  // namespace assignment1
