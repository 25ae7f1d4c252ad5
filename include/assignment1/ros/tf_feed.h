// tf into a buffer, as tf2_ros::TransformListener does, but with a queue of the node's choice.
// In lockstep a participant's turn waits for every tf message of the instant, and the
// listener's fixed queue of 100 drops the oldest when the node falls behind the simulator
// (a loaded machine): the buffer would then miss transforms, and lookups between them would
// interpolate differently from run to run.
#pragma once

#include <ros/ros.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <functional>
#include <string>

namespace assignment1 {

class TfFeed {
 public:
  /// Called after each message is in the buffer, with its topic and publisher.
  using Handled = std::function<void(const std::string& topic, const std::string& publisher)>;
  /// `queue` 0: unbounded. Subscribes on `nh`'s callback queue, without Nagle's delay.
  TfFeed(tf2::BufferCore& buffer, ros::NodeHandle nh, uint32_t queue, Handled handled = {})
      : buffer_(buffer), handled_(std::move(handled)) {
    tf_sub_ = subscribe(nh, "/tf", queue, false);
    static_sub_ = subscribe(nh, "/tf_static", queue, true);
  }

 private:
  using Event = ros::MessageEvent<tf2_msgs::TFMessage const>;

  ros::Subscriber subscribe(ros::NodeHandle& nh, const std::string& topic, uint32_t queue, bool is_static) {
    ros::SubscribeOptions ops;
    const std::string name = nh.resolveName(topic);
    ops.initByFullCallbackType<const Event&>(name, queue, [this, name, is_static](const Event& e) {
      add(e, is_static);
      if (handled_) handled_(name, e.getPublisherName());
    });
    ops.transport_hints = ros::TransportHints().tcpNoDelay();
    return nh.subscribe(ops);
  }

  void add(const Event& e, bool is_static) {
    // Sim time that went back (a simulator restarted): the old transforms are of another run.
    const ros::Time now = ros::Time::now();
    if (now < last_update_) {
      ROS_WARN("Detected jump back in time. Clearing TF buffer.");
      buffer_.clear();
    }
    last_update_ = now;
    for (const geometry_msgs::TransformStamped& t : e.getMessage()->transforms) {
      try {
        buffer_.setTransform(t, e.getPublisherName(), is_static);
      } catch (const tf2::TransformException& ex) {  // a malformed transform costs only itself
        ROS_ERROR_THROTTLE(5.0, "dropping a transform from %s: %s", e.getPublisherName().c_str(), ex.what());
      }
    }
  }

  tf2::BufferCore& buffer_;
  Handled handled_;
  ros::Time last_update_;
  ros::Subscriber tf_sub_, static_sub_;
};

}  // namespace assignment1
