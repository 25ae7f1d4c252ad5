#!/usr/bin/python3
"""move_base_lite as a move_base user sees it: goals reached within tolerance with no
collision, bad goals aborted with a reason, cancel and preemption."""
import math
import os
import sys
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import UInt32
from std_srvs.srv import Empty

from assignment1.srv import SetPose

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import Latest, cases, quaternion_of_yaw, settle, yaw_of  # noqa: E402

XY_TOLERANCE = 0.10
YAW_TOLERANCE = 0.05


def goal(x, y, yaw, frame="map"):
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = frame
    g.target_pose.pose.position.x = x
    g.target_pose.pose.position.y = y
    g.target_pose.pose.orientation = quaternion_of_yaw(yaw)
    return g


class MoveBaseLiteTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_move_base_lite")
        cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(60)), "no move_base action server"
        rospy.wait_for_service("/simulator/set_pose", timeout=30)
        cls.set_pose = rospy.ServiceProxy("/simulator/set_pose", SetPose)
        cls.reset = rospy.ServiceProxy("/simulator/reset", Empty)
        cls.latest_truth = Latest("/base_pose_ground_truth", Odometry)

    def truth(self):
        # Read between goals (or, paced, while one runs: then `settled` changes nothing).
        return self.latest_truth.get(settled=True)

    def collisions(self):
        return rospy.wait_for_message("/simulator/collisions", UInt32, timeout=10).data

    def run_goal(self, g, timeout=150.0):
        self.client.send_goal(g)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)), "no result in time")
        return self.client.get_state(), self.client.get_goal_status_text()

    def assert_at(self, x, y, yaw):
        p = self.truth().pose.pose
        self.assertLessEqual(math.hypot(p.position.x - x, p.position.y - y), XY_TOLERANCE + 0.005,
                             "at (%.3f, %.3f)" % (p.position.x, p.position.y))
        err = math.atan2(math.sin(yaw_of(p.orientation) - yaw), math.cos(yaw_of(p.orientation) - yaw))
        self.assertLessEqual(abs(err), YAW_TOLERANCE + 0.005)

    def test_1_reaches_pose_b_examples_through_the_corridor(self):
        examples = [(11.0, 0.0, math.radians(-45)), (12.0, -2.0, 0.0), (11.0, 1.0, math.radians(-90)),
                    (10.5, 1.0, 0.5), (10.8, -0.2, -0.4)]
        for x, y, yaw in examples:
            self.reset()
            settle(0.5)
            before = self.collisions()
            state, text = self.run_goal(goal(x, y, yaw))
            self.assertEqual(state, GoalStatus.SUCCEEDED, "(%g, %g): %s" % (x, y, text))
            self.assertEqual(text, "Goal reached.")
            self.assert_at(x, y, yaw)
            self.assertEqual(self.collisions(), before, "no collision on the way to (%g, %g)" % (x, y))
            self.assertLess(abs(self.truth().twist.twist.linear.x), 0.01, "stopped at the goal")

    def test_2_goal_behind_a_table_is_reached_around_it(self):
        # Table 4 (not on the map) stands on the straight line between these two poses.
        self.assertTrue(self.set_pose(10.736, -0.55, -math.pi / 2).success)
        settle(0.5)
        before = self.collisions()
        closest = [1e9]
        sub = rospy.Subscriber("/base_pose_ground_truth", Odometry, lambda m: closest.__setitem__(
            0, min(closest[0], math.hypot(m.pose.pose.position.x - 10.736, m.pose.pose.position.y + 1.665))))
        state, text = self.run_goal(goal(10.736, -2.75, -math.pi / 2))
        sub.unregister()
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assert_at(10.736, -2.75, -math.pi / 2)
        self.assertEqual(self.collisions(), before)
        self.assertGreater(closest[0], 0.1831 + 0.27, "drove around the table")

    def test_3_bad_goals_are_aborted_with_their_reason(self):
        self.reset()
        settle(0.3)
        state, text = self.run_goal(goal(9.69, -1.5, 0.0), timeout=20)  # inside wall 17
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("occupied cell", text)
        state, text = self.run_goal(goal(50.0, 50.0, 0.0), timeout=20)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("outside the map", text)
        bad = goal(3.0, 0.0, 0.0)
        bad.target_pose.pose.orientation.w = 0.0
        state, text = self.run_goal(bad, timeout=20)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("invalid quaternion", text)
        state, text = self.run_goal(goal(3.0, 0.0, 0.0, frame="no_such_frame"), timeout=20)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("Failed to transform", text)
        state, text = self.run_goal(goal(3.0, 0.0, 0.0, frame=""), timeout=20)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("empty frame_id", text)
        self.assertLess(abs(self.truth().twist.twist.linear.x), 1e-6, "the robot did not move")

    def test_4_cancel_stops_the_robot_within_half_a_second(self):
        self.reset()
        settle(0.3)
        track = []  # (sim time, speed) from the simulator's own stamps
        sub = rospy.Subscriber("/base_pose_ground_truth", Odometry, lambda m: track.append(
            (m.header.stamp.to_sec(), abs(m.twist.twist.linear.x) + abs(m.twist.twist.angular.z))))
        self.client.send_goal(goal(11.0, 0.0, 0.0))
        rospy.sleep(6.0)
        self.assertGreater(abs(self.truth().twist.twist.linear.x), 0.1, "moving before the cancel")
        cancelled_at = rospy.get_time()
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(5)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        settle(1.5)
        sub.unregister()
        stopped = [t for t, speed in track if t >= cancelled_at and speed < 1e-3]
        self.assertTrue(stopped, "the robot never stopped")
        print("stopped %.3f s of sim time after the cancel" % (stopped[0] - cancelled_at))
        self.assertLess(stopped[0] - cancelled_at, 0.5)
        self.assertTrue(all(speed < 1e-3 for t, speed in track if t >= stopped[0]), "and stays stopped")

    def test_5_a_second_goal_preempts_the_first(self):
        self.reset()
        settle(0.3)
        other = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        other.wait_for_server(rospy.Duration(10))
        self.client.send_goal(goal(11.0, 0.0, 0.0))
        rospy.sleep(3.0)
        other.send_goal(goal(3.0, 0.0, math.pi))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.assertTrue(other.wait_for_result(rospy.Duration(60)))
        self.assertEqual(other.get_state(), GoalStatus.SUCCEEDED, other.get_goal_status_text())
        self.assert_at(3.0, 0.0, math.pi)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_move_base_lite", cases(MoveBaseLiteTest, sys.argv))
