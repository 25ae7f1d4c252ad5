#!/usr/bin/python3
"""The simulator node through its ROS interface only: topics, tf, clock and services."""
import math
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import UInt32
from std_srvs.srv import Empty
from tf2_msgs.msg import TFMessage

from assignment1.srv import SetPose

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import yaw_of  # noqa: E402


class SimulatorTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_simulator")
        rospy.wait_for_service("/simulator/set_pose", timeout=30)
        cls.set_pose = rospy.ServiceProxy("/simulator/set_pose", SetPose)
        cls.reset = rospy.ServiceProxy("/simulator/reset", Empty)
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)

    def truth(self):
        return rospy.wait_for_message("/base_pose_ground_truth", Odometry, timeout=10)

    def test_scan_message_is_tiagos_laser(self):
        scan = rospy.wait_for_message("/scan", LaserScan, timeout=10)
        self.assertEqual(scan.header.frame_id, "base_laser_link")
        self.assertEqual(len(scan.ranges), 666)
        self.assertAlmostEqual(scan.angle_min, -1.9199, places=4)
        self.assertAlmostEqual(scan.angle_max, 1.9199, places=4)
        self.assertAlmostEqual(scan.angle_increment, 3.8398 / 665, places=6)
        # As gazebo_ros_laser fills them (laser_model gazebo): every beam cast at once.
        self.assertEqual((scan.scan_time, scan.time_increment), (0.0, 0.0))
        self.assertAlmostEqual(scan.range_min, 0.05, places=6)
        self.assertAlmostEqual(scan.range_max, 25.0, places=6)
        self.assertTrue(all(0.05 <= r <= 25.0 or math.isinf(r) for r in scan.ranges))
        # TIAGo's base meets beams 0-18 and 647-665 at 0.107-0.125 m; the start room's walls are
        # around 0.6-1.7 m.
        self.assertTrue(all(0.1 < r < 0.13 for r in scan.ranges[:19] + scan.ranges[-19:]), scan.ranges[:20])
        self.assertTrue(all(r > 0.3 for r in scan.ranges[19:-19]))
        self.assertTrue(any(0.3 < r < 3.0 for r in scan.ranges[19:-19]))
        # TIAGo publishes the same scan on scan_raw (Gazebo's) and scan (the course's navigation's copy).
        raw = rospy.wait_for_message("/scan_raw", LaserScan, timeout=10)
        self.assertEqual(len(raw.ranges), 666)

    def test_tf_chain_resolves(self):
        t = self.tf_buffer.lookup_transform("map", "base_laser_link", rospy.Time(0), rospy.Duration(10))
        laser = self.tf_buffer.lookup_transform("base_footprint", "base_laser_link", rospy.Time(0),
                                                rospy.Duration(10))
        self.assertAlmostEqual(laser.transform.translation.x, 0.202, places=6)
        self.assertAlmostEqual(laser.transform.translation.z, 0.095, places=6)
        truth = self.truth().pose.pose
        yaw = yaw_of(truth.orientation)
        expected_x = truth.position.x + 0.202 * math.cos(yaw)
        self.assertAlmostEqual(t.transform.translation.x, expected_x, delta=0.05)
        odom = rospy.wait_for_message("/odom", Odometry, timeout=10)
        self.assertEqual(odom.header.frame_id, "odom")
        self.assertEqual(odom.child_frame_id, "base_footprint")

    def test_clock_advances_at_the_requested_factor(self):
        factor = rospy.get_param("~expected_real_time_factor")
        first = rospy.wait_for_message("/clock", Clock, timeout=10).clock.to_sec()
        wall0 = time.time()
        time.sleep(3.0)
        last = rospy.wait_for_message("/clock", Clock, timeout=10).clock.to_sec()
        measured = (last - first) / (time.time() - wall0)
        self.assertAlmostEqual(measured, factor, delta=0.15 * factor)

    def test_map_is_latched_and_holds_the_walls(self):
        grid = rospy.wait_for_message("/map", OccupancyGrid, timeout=10)
        self.assertEqual(grid.header.frame_id, "map")
        self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)

        def cell(x, y):
            c = int((x - grid.info.origin.position.x) / grid.info.resolution)
            r = int((y - grid.info.origin.position.y) / grid.info.resolution)
            return grid.data[r * grid.info.width + c]

        self.assertEqual(cell(0.79, 1.2), 100)   # wall 1
        self.assertEqual(cell(3.0, 0.0), 0)      # the corridor
        self.assertEqual(cell(11.455, -3.794), 0)  # a table: not on the map

    def test_set_pose_moves_the_robot_and_refuses_walls(self):
        answer = self.set_pose(3.0, 0.0, 0.5)
        self.assertTrue(answer.success, answer.message)
        rospy.sleep(0.2)
        p = self.truth().pose.pose
        self.assertAlmostEqual(p.position.x, 3.0, places=3)
        self.assertAlmostEqual(p.position.y, 0.0, places=3)
        self.assertAlmostEqual(yaw_of(p.orientation), 0.5, places=3)
        refused = self.set_pose(0.79, 1.2, 0.0)
        self.assertFalse(refused.success)
        self.assertIn("walls[0]", refused.message)
        self.assertAlmostEqual(self.truth().pose.pose.position.x, 3.0, places=3)
        self.reset()
        rospy.sleep(0.2)
        self.assertAlmostEqual(self.truth().pose.pose.position.x, 0.0, places=3)

    def test_teleports_never_repeat_a_tf_stamp(self):
        # tf listeners refuse a second transform with a stamp they have (TF_REPEATED_DATA).
        seen, repeated = set(), []

        def on_tf(msg):
            for t in msg.transforms:
                key = (t.header.frame_id, t.child_frame_id, t.header.stamp.to_nsec())
                if key in seen:
                    repeated.append(key)
                seen.add(key)
        sub = rospy.Subscriber("/tf", TFMessage, on_tf)
        rospy.sleep(0.3)
        for i in range(30):
            if i % 2:
                self.set_pose(2.0 + 0.01 * i, 0.0, 0.0)
            else:
                self.reset()
        rospy.sleep(0.3)
        sub.unregister()
        self.assertGreater(len(seen), 10)
        self.assertEqual(repeated, [])
        self.reset()
        rospy.sleep(0.3)  # the reset pose out on every topic before the next test reads one

    def test_cmd_vel_drives_and_the_watchdog_stops(self):
        self.set_pose(2.0, 0.0, 0.0)
        start = rospy.get_time()
        twist = Twist()
        twist.linear.x = 0.3
        while rospy.get_time() - start < 2.0:
            self.cmd.publish(twist)
            rospy.sleep(0.05)
        moving = self.truth()
        self.assertGreater(moving.pose.pose.position.x, 2.3)
        self.assertAlmostEqual(moving.twist.twist.linear.x, 0.3, delta=0.01)
        rospy.sleep(1.5)  # no command for longer than the 0.5 s watchdog
        stopped = self.truth()
        self.assertEqual(stopped.twist.twist.linear.x, 0.0)
        bad = Twist()
        bad.linear.x = float("nan")
        self.cmd.publish(bad)
        rospy.sleep(0.3)
        self.assertEqual(self.truth().twist.twist.linear.x, 0.0, "a NaN command is ignored")
        self.reset()

    def test_collision_is_counted_on_a_latched_topic(self):
        before = rospy.wait_for_message("/simulator/collisions", UInt32, timeout=10).data
        self.assertTrue(self.set_pose(0.0, 0.0, math.pi).success)  # facing wall 3, 0.5 m behind
        twist = Twist()
        twist.linear.x = 0.4
        start = rospy.get_time()
        while rospy.get_time() - start < 3.0:
            self.cmd.publish(twist)
            rospy.sleep(0.05)
        after = rospy.wait_for_message("/simulator/collisions", UInt32, timeout=10).data
        self.assertEqual(after, before + 1)
        x = self.truth().pose.pose.position.x
        self.assertGreater(x, -0.8 + 0.075 + 0.27 - 0.05, "stopped at contact, not inside the wall")
        self.reset()

    def test_malformed_world_file_stops_the_node_with_one_line(self):
        cases = [("walls:\n  - {from: [0, 0], to: [1, 0], thikness: 0.2}\n", "walls[0]: unknown key 'thikness'"),
                 # 100 km away: a map of 10^13 cells, which once ended the node with std::bad_alloc
                 ("walls:\n  - {from: [100000, 0], to: [100001, 0]}\n", "walls[0]: from: (100000, 0) is more than")]
        for text, expected in cases:
            with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
                f.write(text + "robot: {start: [0, 0, 0]}\n")
            env = dict(os.environ, ROS_NAMESPACE="bad_world_check")
            proc = subprocess.run(["rosrun", "assignment1", "simulator", "_world:=" + f.name],
                                  env=env, capture_output=True, text=True, timeout=30)
            os.unlink(f.name)
            self.assertEqual(proc.returncode, 1, "exit code, not a signal: " + proc.stderr)
            self.assertIn(expected, proc.stderr + proc.stdout)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_simulator", SimulatorTest)
