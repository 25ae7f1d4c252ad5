// scan_self_filter: republishes `scan` on `scan_filtered` with the returns off the robot's own
// body replaced by NaN (nav/self_filter.h), for a navigation stack that reads the raw scan and
// would otherwise mark the chassis (the real move_base; move_base_lite filters inside).
// Same header and geometry; a malformed scan, or one whose frame tf cannot place on the base,
// is dropped with a throttled warning, never passed on unfiltered.
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdio>
#include <string>

#include "assignment1/nav/self_filter.h"
#include "assignment1/ros/conversions.h"
#include "assignment1/ros/param_reader.h"

namespace assignment1 {
namespace {

struct ScanSelfFilterConfig {
  nav::SelfFilterConfig filter;
  std::string base_frame = "base_footprint";  // the robot's centre: move_base_lite's robot_base_frame
};

ScanSelfFilterConfig readConfig(ParamReader& p) {
  ScanSelfFilterConfig c;
  c.filter.radius = p.number("radius", c.filter.radius, 0.0, 10.0);
  c.base_frame = p.text("base_frame", c.base_frame);
  return c;
}

class ScanSelfFilter {
 public:
  explicit ScanSelfFilter(ScanSelfFilterConfig config) : cfg_(std::move(config)), listener_(tf_) {
    pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan_filtered", 10);
    sub_ = nh_.subscribe("scan", 10, &ScanSelfFilter::onScan, this, ros::TransportHints().tcpNoDelay());
  }

 private:
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    if (const std::string why = ros_conversions::scanProblem(*msg, tf_); !why.empty()) {
      ROS_WARN_THROTTLE(5.0, "dropping a scan on %s: %s", sub_.getTopic().c_str(), why.c_str());
      return;
    }
    Pose2D laser;
    try {
      // The laser is fixed to the base: the latest transform is the one at the scan's stamp.
      laser =
          ros_conversions::toPose2D(tf_.lookupTransform(cfg_.base_frame, msg->header.frame_id, ros::Time(0)).transform);
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "dropping a scan on %s: %s", sub_.getTopic().c_str(), e.what());
      return;
    }
    Scan scan = ros_conversions::toScan(*msg);
    nav::filterSelfReturns(laser, cfg_.filter.radius, &scan);
    sensor_msgs::LaserScan out = *msg;  // header, angles, timing and intensities as they came
    out.ranges = std::move(scan.ranges);
    pub_.publish(out);
  }

  ScanSelfFilterConfig cfg_;
  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace
}  // namespace assignment1

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "scan_self_filter");
  assignment1::ParamReader params(ros::NodeHandle("~"));
  const assignment1::ScanSelfFilterConfig config = assignment1::readConfig(params);
  if (params.failed()) return 1;
  assignment1::ScanSelfFilter node(config);
  ros::spin();
  return 0;
}
