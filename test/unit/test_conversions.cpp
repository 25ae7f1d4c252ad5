// The nodes' message conversions, on plain messages: no master needed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "assignment1/ros/conversions.h"
#include "assignment1/ros/mission_conversions.h"

namespace assignment1::ros_conversions {
namespace {

TEST(Conversions, YawRoundTripsThroughAQuaternion) {
  for (double yaw : {0.0, 0.3, -1.2, 3.0, -3.1}) {
    const geometry_msgs::Quaternion q = toQuaternionMsg(yaw);
    EXPECT_NEAR(std::hypot(std::hypot(q.x, q.y), std::hypot(q.z, q.w)), 1.0, 1e-12);
    EXPECT_NEAR(q.x, 0.0, 1e-12);
    EXPECT_NEAR(q.y, 0.0, 1e-12);
    EXPECT_NEAR(yawOf(q), yaw, 1e-12);
  }
  geometry_msgs::Quaternion half_turn;  // 180 degrees about z
  half_turn.z = 1.0;
  EXPECT_NEAR(std::abs(yawOf(half_turn)), kPi, 1e-12);
}

TEST(Conversions, PosesAndTransformsKeepThePlanarPart) {
  const Pose2D p{1.5, -2.25, 0.7};
  const Pose2D from_pose = toPose2D(toPoseMsg(p));
  const Pose2D from_transform = toPose2D(toTransformMsg(p));
  for (const Pose2D& q : {from_pose, from_transform}) {
    EXPECT_DOUBLE_EQ(q.x, p.x);
    EXPECT_DOUBLE_EQ(q.y, p.y);
    EXPECT_NEAR(q.yaw, p.yaw, 1e-12);
  }
}

TEST(Conversions, TwistUsesForwardAndYawRateOnly) {
  geometry_msgs::Twist m = toTwistMsg({0.4, -0.2});
  EXPECT_EQ(m.linear.x, 0.4);
  EXPECT_EQ(m.angular.z, -0.2);
  EXPECT_EQ(m.linear.y, 0.0);
  m.linear.y = 5.0;  // a holonomic component the unicycle cannot use
  const Twist t = toTwist(m);
  EXPECT_EQ(t.v, 0.4);
  EXPECT_EQ(t.w, -0.2);
}

TEST(Conversions, LawTermsKeepEveryTermAndTheScansHeader) {
  mission::CorridorCommand c;
  c.valid = c.goal_clear = c.saturated = true;
  c.goal_angle = 0.1, c.heading = 0.2, c.centering = 0.3, c.z_rot_clockwise = -0.4, c.z_rot_counterclockwise = 0.5;
  c.error = 0.6, c.prev_error = 0.7, c.proportional = 0.8, c.derivative = 0.9, c.left = 1.1, c.right = INFINITY;
  c.linear = 0.25, c.angular = -1.0;
  std_msgs::Header h;
  h.stamp = ros::Time(12.5);
  h.frame_id = "base_laser_link";
  const CorridorLawTerms m = toLawTermsMsg(c, mission::CorridorLawConfig::Mode::kCentering, h);
  EXPECT_EQ(m.header.stamp, h.stamp);
  EXPECT_EQ(m.header.frame_id, "base_laser_link");
  EXPECT_EQ(m.mode, "centering");
  EXPECT_EQ(toLawTermsMsg(c, mission::CorridorLawConfig::Mode::kReport, h).mode, "report");
  EXPECT_TRUE(m.valid && m.goal_clear && m.saturated);
  const double got[] = {m.goal_angle, m.heading,    m.centering,    m.z_rot_clockwise, m.z_rot_counterclockwise,
                        m.error,      m.prev_error, m.proportional, m.derivative,      m.left,
                        m.linear,     m.angular};
  const double want[] = {0.1, 0.2, 0.3, -0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.1, 0.25, -1.0};
  for (size_t i = 0; i < 12; ++i) EXPECT_EQ(got[i], want[i]) << "field " << i;
  EXPECT_EQ(m.right, INFINITY) << "no right wall";
}

// Three beams at -1, -0.5 and 0 rad: a return, nothing in range, a return.
sensor_msgs::LaserScan threeBeams() {
  sensor_msgs::LaserScan m;
  m.angle_min = -1.0f;
  m.angle_increment = 0.5f;
  m.angle_max = 0.0f;
  m.range_min = 0.05f;
  m.range_max = 25.0f;
  m.ranges = {1.0f, INFINITY, 2.0f};
  return m;
}

TEST(Conversions, ScanKeepsGeometryStampAndRanges) {
  sensor_msgs::LaserScan m = threeBeams();
  m.header.stamp = ros::Time(12, 500000000);
  const Scan s = toScan(m);
  EXPECT_DOUBLE_EQ(s.stamp, 12.5);
  EXPECT_DOUBLE_EQ(s.bearing(2), 0.0);
  EXPECT_TRUE(s.valid(0));
  EXPECT_FALSE(s.valid(1));
  EXPECT_EQ(s.ranges, m.ranges);
  const sensor_msgs::LaserScan back = toLaserScanMsg(s);
  EXPECT_EQ(back.angle_max, m.angle_max);
  EXPECT_EQ(back.angle_increment, m.angle_increment);
  EXPECT_EQ(back.ranges, m.ranges);
}

TEST(Conversions, ScanProblemChecksGeometryAndRanges) {
  sensor_msgs::LaserScan m = threeBeams();
  EXPECT_EQ(scanProblem(m), "");
  m.ranges.assign(3, NAN);
  EXPECT_EQ(scanProblem(m), "every range is NaN");
  m.ranges.assign(9, 1.0f);
  EXPECT_EQ(scanProblem(m), "9 ranges for 3 angles");
  m.ranges.assign(3, 1.0f);
  tf2::BufferCore tf;
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "base_link";
  t.child_frame_id = "laser";
  t.transform.rotation.w = 1.0;
  ASSERT_TRUE(tf.setTransform(t, "test", true));
  m.header.frame_id = "laser";
  EXPECT_EQ(scanProblem(m, tf), "");
  m.header.frame_id = "/laser";  // a legacy leading slash, which tf2 strips
  EXPECT_EQ(scanProblem(m, tf), "");
  m.header.frame_id = "no_such_frame";
  EXPECT_EQ(scanProblem(m, tf), "frame 'no_such_frame' is unknown to tf");
  m.angle_increment = -0.5f;
  EXPECT_NE(scanProblem(m), "");
}

TEST(Conversions, GridRoundTripsThroughAnOccupancyGrid) {
  Grid g;
  g.width = 3;
  g.height = 2;
  g.resolution = 0.1;
  g.origin = {-1.0, 2.0};
  g.cells = {0, 100, -1, 0, 0, 100};
  const nav_msgs::OccupancyGrid m = toOccupancyGridMsg(g);
  EXPECT_EQ(m.info.width, 3u);
  EXPECT_EQ(m.info.origin.orientation.w, 1.0);
  const Grid back = toGrid(m);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_NEAR(back.resolution, 0.1, 1e-7);  // a float in the message
  EXPECT_EQ(back.origin.x, -1.0);
  EXPECT_EQ(back.cells, g.cells);
  EXPECT_EQ(back.atPoint({-0.85, 2.05}), 100);
}

TEST(Conversions, PictureBecomesABgr8ImageWithItsHeader) {
  cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
  bgr.at<cv::Vec3b>(1, 2) = cv::Vec3b(1, 2, 3);
  std_msgs::Header header;
  header.frame_id = "base_laser_link";
  header.stamp = ros::Time(4, 0);
  const sensor_msgs::ImagePtr m = toImageMsg(bgr, header);
  EXPECT_EQ(m->encoding, "bgr8");
  EXPECT_EQ(m->height, 2u);
  EXPECT_EQ(m->width, 3u);
  EXPECT_EQ(m->step, 9u);
  EXPECT_EQ(m->header.frame_id, "base_laser_link");
  ASSERT_EQ(m->data.size(), 18u);
  EXPECT_EQ(m->data[0], 10);
  EXPECT_EQ(m->data[2], 30);
  EXPECT_EQ(m->data[15], 1);
  EXPECT_EQ(m->data[17], 3);
}

TEST(Conversions, InfoGoalTakesTheYawInDegreesAndTheLawAsAFlag) {
  InfoGoal goal;
  goal.pose_B_x = 11.0;
  goal.pose_B_y = -0.5;
  goal.pose_B_yaw = -45.0;
  goal.motion_control_law = 1;
  mission::MissionGoal g;
  EXPECT_EQ(toMissionGoal(goal, &g), "");
  EXPECT_DOUBLE_EQ(g.x, 11.0);
  EXPECT_DOUBLE_EQ(g.y, -0.5);
  EXPECT_NEAR(g.yaw, -kPi / 4, 1e-12);
  EXPECT_TRUE(g.motion_control_law);
  goal.motion_control_law = 0;
  EXPECT_EQ(toMissionGoal(goal, &g), "");
  EXPECT_FALSE(g.motion_control_law);
  goal.motion_control_law = 2;  // not taken as true, as the seed's server did
  EXPECT_NE(toMissionGoal(goal, &g).find("motion_control_law is 2"), std::string::npos);
  goal.motion_control_law = 1;
  goal.pose_B_x = std::nan("");
  EXPECT_NE(toMissionGoal(goal, &g), "");  // the mission's own checks
}

TEST(Conversions, InfoResultListsTheTablesInOrder) {
  std::vector<mission::Table> tables(2);
  tables[0].position = {1.5, -2.0};
  tables[1].position = {0.25, 3.0};
  const InfoResult r = toInfoResult(tables);
  ASSERT_EQ(r.obstacles_positions_x.size(), 2u);
  ASSERT_EQ(r.obstacles_positions_y.size(), 2u);
  EXPECT_FLOAT_EQ(r.obstacles_positions_x[0], 1.5f);
  EXPECT_FLOAT_EQ(r.obstacles_positions_y[0], -2.0f);
  EXPECT_FLOAT_EQ(r.obstacles_positions_x[1], 0.25f);
  EXPECT_FLOAT_EQ(r.obstacles_positions_y[1], 3.0f);
  EXPECT_TRUE(toInfoResult({}).obstacles_positions_x.empty());
}

TEST(Conversions, PathRoundTripsAndForeignOrNonFinitePlansAreRefused) {
  std_msgs::Header header;
  header.frame_id = "map";
  header.stamp = ros::Time(12.5);
  const std::vector<Vec2> path{{0.0, 0.0}, {1.0, 0.5}, {2.0, -0.25}};
  nav_msgs::Path m = toPathMsg(path, header);
  ASSERT_EQ(m.poses.size(), 3u);
  EXPECT_EQ(m.poses[1].header.frame_id, "map");
  EXPECT_EQ(m.poses[1].header.stamp, ros::Time(12.5));
  EXPECT_DOUBLE_EQ(m.poses[2].pose.orientation.w, 1.0);
  std::vector<Vec2> plan;
  EXPECT_EQ(fromPathMsg(m, "map", &plan), "");
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_DOUBLE_EQ(plan[2].x, 2.0);
  EXPECT_DOUBLE_EQ(plan[2].y, -0.25);
  EXPECT_EQ(fromPathMsg(m, "odom", &plan), "it is in 'map', not in 'odom'");
  EXPECT_TRUE(plan.empty());
  m.poses[1].pose.position.y = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fromPathMsg(m, "map", &plan), "a position is not finite");
  EXPECT_TRUE(plan.empty());
  nav_msgs::Path empty;
  empty.header.frame_id = "odom";  // an empty plan says "no plan" in any frame
  EXPECT_EQ(fromPathMsg(empty, "map", &plan), "");
  EXPECT_TRUE(plan.empty());
}

TEST(Conversions, MoveBaseGoalProblemAsMoveBaseRefuses) {
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "map";
  goal.target_pose.pose = toPoseMsg({1.0, 2.0, 0.5});
  EXPECT_EQ(moveBaseGoalProblem(goal, "map"), "");
  move_base_msgs::MoveBaseGoal bad = goal;
  bad.target_pose.pose.orientation = geometry_msgs::Quaternion();  // all zero
  EXPECT_NE(moveBaseGoalProblem(bad, "map").find("invalid quaternion"), std::string::npos);
  bad.target_pose.pose.orientation.x = 1.0;  // upside down: not about the vertical
  EXPECT_NE(moveBaseGoalProblem(bad, "map").find("invalid quaternion"), std::string::npos);
  bad = goal;
  bad.target_pose.pose.position.x = std::nan("");
  EXPECT_NE(moveBaseGoalProblem(bad, "map").find("not a finite number"), std::string::npos);
  bad = goal;
  bad.target_pose.header.frame_id = "";
  EXPECT_NE(moveBaseGoalProblem(bad, "map").find("such as 'map'"), std::string::npos);
}

}  // namespace
}  // namespace assignment1::ros_conversions

namespace assignment1 {

TEST(Conversions, TableMarkersInTheFrameGivenNumberedFromOne) {
  std_msgs::Header header;
  header.frame_id = "map";
  header.stamp = ros::Time(12.5);
  const std::vector<mission::Table> tables{{{1.0, 0.0}, 0.2}, {{0.0, 2.0}, 0.0}};
  const visualization_msgs::MarkerArray a = ros_conversions::toTableMarkers(tables, {10.0, 0.0, kPi / 2}, header, 0.3);
  ASSERT_EQ(a.markers.size(), 5u);
  EXPECT_EQ(a.markers[0].action, visualization_msgs::Marker::DELETEALL);
  const visualization_msgs::Marker& first = a.markers[1];
  EXPECT_EQ(first.header.frame_id, "map");
  EXPECT_EQ(first.header.stamp, ros::Time(12.5));
  EXPECT_EQ(first.type, visualization_msgs::Marker::CYLINDER);
  EXPECT_NEAR(first.pose.position.x, 10.0, 1e-9);  // (1, 0) turned by 90 deg, then moved by (10, 0)
  EXPECT_NEAR(first.pose.position.y, 1.0, 1e-9);
  EXPECT_NEAR(first.scale.x, 0.4, 1e-9);
  EXPECT_EQ(a.markers[2].text, "1");
  EXPECT_NEAR(a.markers[3].scale.x, 0.6, 1e-9) << "no fitted radius: the default";
  EXPECT_NEAR(a.markers[3].pose.position.x, 8.0, 1e-9);
  EXPECT_EQ(a.markers[4].text, "2");
}

}  // namespace assignment1
