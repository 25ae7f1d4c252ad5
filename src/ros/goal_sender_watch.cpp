#include "assignment1/ros/goal_sender_watch.h"

#include <ros/network.h>
#include <xmlrpcpp/XmlRpcClient.h>

namespace assignment1 {

GoalSenderWatch::GoalSenderWatch(ros::NodeHandle nh, const std::string& goal_topic, double period) {
  sub_ = nh.subscribe(goal_topic, 10, &GoalSenderWatch::onGoal, this, ros::TransportHints().tcpNoDelay());
  if (period <= 0.0) return;
  nh.setCallbackQueue(&queue_);
  timer_ = nh.createWallTimer(ros::WallDuration(period), [this](const ros::WallTimerEvent&) { check(); });
  spinner_.start();
}

GoalSenderWatch::~GoalSenderWatch() {
  sub_.shutdown();  // its callback, on the node's queue, writes the members that go below
  timer_.stop();
  spinner_.stop();
}

void GoalSenderWatch::onGoal(const ros::MessageEvent<move_base_msgs::MoveBaseActionGoal const>& event) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_ = event.getPublisherName();
}

void GoalSenderWatch::setRunning(bool running) {
  std::lock_guard<std::mutex> lock(mutex_);
  running_ = running;
  gone_.clear();
}

std::string GoalSenderWatch::goneSender() {
  std::lock_guard<std::mutex> lock(mutex_);
  return gone_ == latest_ ? gone_ : "";  // not a newer goal's sender
}

bool GoalSenderWatch::leftTheGraph(const std::string& sender) {
  if (!ros::master::check()) return false;  // no master to ask: assume nothing
  // The master keeps a node that was killed registered: ask the node itself, as rosnode ping.
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = sender;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return true;  // unregistered
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(std::string(payload), host, port)) return false;
  XmlRpc::XmlRpcClient node(host.c_str(), int(port), "/");
  XmlRpc::XmlRpcValue ping, answer;
  ping[0] = ros::this_node::getName();
  const bool alive = node.execute("getPid", ping, answer);
  node.close();
  return !alive;
}

void GoalSenderWatch::check() {
  std::string sender;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) return;
    sender = latest_;
  }
  if (sender.empty() || sender == ros::this_node::getName()) return;  // an RViz goal is our own
  if (!leftTheGraph(sender)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  gone_ = sender;
}

}  // namespace assignment1
