#!/usr/bin/python3
"""The mission through its action, as a client sees it: feedback in the report's order, the
tables where the world file has them, failures with their reasons, and cancel."""
import copy
import math
import os
import struct
import sys
import threading
import time
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image, LaserScan
from std_msgs.msg import UInt32
from std_srvs.srv import Empty

from assignment1.feedback import FIXED, is_progress
from assignment1.goal_client import GoalClient
from assignment1.msg import InfoAction, InfoGoal
from assignment1.srv import SetPose

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import Latest, assert_tables_in_place, settle  # noqa: E402

class MissionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_mission")
        cls.client = GoalClient("info", InfoAction)
        assert cls.client.wait_until_ready(60), "no assignment1 action server"
        rospy.wait_for_service("/simulator/set_pose", timeout=30)
        cls.set_pose = rospy.ServiceProxy("/simulator/set_pose", SetPose)
        cls.reset = rospy.ServiceProxy("/simulator/reset", Empty)
        cls.truth = Latest("/base_pose_ground_truth", Odometry)
        cls.scan = Latest("/scan", LaserScan)
        cls.images = []  # every cluster picture, as it comes
        cls.image_sub = rospy.Subscriber("/server/clusters_image", Image, cls.images.append, queue_size=5)

    def collisions(self):
        return rospy.wait_for_message("/simulator/collisions", UInt32, timeout=10).data

    def run_mission(self, x, y, yaw, law, timeout=400.0):
        feedback = []
        goal = InfoGoal(pose_B_x=x, pose_B_y=y, pose_B_yaw=yaw, motion_control_law=1 if law else 0)
        self.client.send_goal(goal, feedback_cb=lambda f: feedback.append(f.status))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)), "no result in time")
        return self.client.get_state(), self.client.get_goal_status_text(), self.client.get_result(), feedback

    def assert_tables_match(self, result, expected_count=None):
        found = list(zip(result.obstacles_positions_x, result.obstacles_positions_y))
        if expected_count is not None:
            self.assertEqual(len(found), expected_count, found)
        assert_tables_in_place(self, found)

    def check_full_mission(self, law):
        self.reset()
        settle(0.5)
        before = self.collisions()
        images_before = len(self.images)
        state, text, result, feedback = self.run_mission(11.0, 0.0, -45.0, law)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        fixed = [f for f in feedback if not is_progress(f)]
        self.assertEqual(fixed, FIXED if law else FIXED[2:])
        self.assertTrue(any(f.startswith("Distance to Pose_B") for f in feedback), "progress lines")
        self.assert_tables_match(result, expected_count=4)  # all four are in view from (11, 0)
        self.assertEqual(self.collisions(), before)
        self.assertEqual(rospy.get_param("/info/result_frame"), "map")
        self.check_map_picture(images_before)

    def check_map_picture(self, images_before):
        """The goal's picture, on ~clusters_image and in plot_path: the map view (the default),
        1000 px wide, in the map frame, the same picture in both."""
        deadline = time.time() + 10.0
        while len(self.images) <= images_before and time.time() < deadline:
            time.sleep(0.01)
        self.assertGreater(len(self.images), images_before, "no picture on /server/clusters_image")
        img = self.images[-1]
        self.assertEqual(img.encoding, "bgr8")
        self.assertEqual(img.header.frame_id, "map", "the map view is drawn in the global frame")
        self.assertEqual(img.width, 1000)
        # Metres-true over the default world's path and tables (about 15.5 x 8.2 m) plus the axes,
        # title and legend: not a square, not a strip.
        self.assertTrue(450 <= img.height <= 800, img.height)
        self.assertEqual(img.step, 3 * img.width)
        self.assertEqual(len(img.data), img.step * img.height)
        self.assertGreater(len(set(img.data[::97])), 8, "a picture, not a blank")
        path = rospy.get_param("/info/cluster_image")
        with open(path, "rb") as f:
            head = f.read(24)
        self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n", path)
        self.assertEqual(struct.unpack(">II", head[16:24]), (img.width, img.height), "the file is the topic's picture")

    def test_1_full_mission_with_the_control_law(self):
        self.check_full_mission(law=True)

    def test_2_full_mission_with_move_base_only(self):
        self.check_full_mission(law=False)

    def test_3_start_sweep_over_the_start_box(self):
        # Corners of the box the law must cope with: x, y within 0.3 m, yaw within 20 degrees.
        for x, y, deg in [(0.3, 0.3, -20.0), (-0.3, -0.3, 20.0)]:
            self.assertTrue(self.set_pose(x, y, math.radians(deg)).success)
            settle(0.5)
            before = self.collisions()
            state, text, result, feedback = self.run_mission(10.8, -0.2, math.degrees(-0.4), law=True)
            self.assertEqual(state, GoalStatus.SUCCEEDED, "start (%g, %g, %g deg): %s" % (x, y, deg, text))
            self.assertIn(FIXED[1], feedback)
            self.assert_tables_match(result)
            self.assertEqual(self.collisions(), before, "start (%g, %g, %g deg)" % (x, y, deg))

    def test_4_pose_b_inside_a_wall_is_aborted_with_move_bases_reason(self):
        self.reset()
        settle(0.5)
        state, text, result, feedback = self.run_mission(9.69, -1.5, 0.0, law=False)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("move_base", text)
        self.assertIn("occupied cell", text)

    def test_5_nan_goal_is_refused_with_a_reason(self):
        state, text, result, feedback = self.run_mission(float("nan"), 0.0, 0.0, law=False, timeout=10)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("pose_B_x", text)

    def test_6_cancel_in_the_corridor_stops_the_robot(self):
        self.reset()
        settle(0.5)
        feedback = []
        self.client.send_goal(InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=0.0, motion_control_law=1),
                              feedback_cb=lambda f: feedback.append(f.status))
        rospy.sleep(15.0)
        moving = self.truth.get()
        self.assertGreater(moving.twist.twist.linear.x, 0.05, "driving with the control law")
        self.assertEqual([f for f in feedback if not is_progress(f)], FIXED[:1])
        # one every 5 s of sim time in the corridor (the first at 5 s)
        self.assertGreaterEqual(len([f for f in feedback if f.startswith("In the corridor: ")]), 2, feedback)
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        settle(1.0)
        stopped = self.truth.get(settled=True)
        self.assertEqual(stopped.twist.twist.linear.x, 0.0)
        self.assertEqual(stopped.twist.twist.angular.z, 0.0)

    def test_7_a_new_goal_preempts_the_running_one(self):
        self.reset()
        settle(0.5)
        self.client.send_goal(InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=0.0, motion_control_law=1))
        rospy.sleep(5.0)
        other = GoalClient("info", InfoAction)
        self.assertTrue(other.wait_until_ready(10))
        feedback = []
        other.send_goal(InfoGoal(pose_B_x=3.0, pose_B_y=0.0, pose_B_yaw=0.0, motion_control_law=0),
                        feedback_cb=lambda f: feedback.append(f.status))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.assertTrue(other.wait_for_result(rospy.Duration(200)))
        self.assertEqual(other.get_state(), GoalStatus.SUCCEEDED, other.get_goal_status_text())
        self.assertEqual([f for f in feedback if not is_progress(f)], FIXED[2:])

    def test_8_malformed_scans_all_along_never_mislead_the_mission(self):
        # Between the simulator's scans, malformed ones of every kind a driver or a bag can send.
        real = self.scan.get()  # a scan from a goal before: in lockstep none goes out while no goal runs
        bad = []
        for change in ("triple", "negated", "nan", "zero", "frame"):
            m = copy.deepcopy(real)
            if change == "triple":
                m.ranges = list(m.ranges) * 3  # 1998 ranges for 666 angles
            elif change == "negated":
                m.angle_increment = -m.angle_increment
            elif change == "nan":
                m.ranges = [float("nan")] * len(m.ranges)
            elif change == "zero":
                m.angle_increment = 0.0
            else:
                m.header.frame_id = "no_such_frame"
            bad.append(m)
        pub = rospy.Publisher("/scan", LaserScan, queue_size=10)
        stop = threading.Event()

        def flood():
            i = 0
            while not stop.is_set():
                m = bad[i % len(bad)]
                m.header.stamp = rospy.Time.now()
                pub.publish(m)
                i += 1
                time.sleep(0.02)
        thread = threading.Thread(target=flood, daemon=True)
        thread.start()
        try:
            self.check_full_mission(law=True)
        finally:
            stop.set()
            thread.join()
            pub.unregister()


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_mission", MissionTest)
