#!/usr/bin/python3
"""The mission server without its inputs: aborted goals with their reasons, never a crash."""
import os
import subprocess
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from assignment1.goal_client import GoalClient
from assignment1.msg import InfoAction, InfoGoal


class ServerAloneTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_server_alone")
        # GoalClient: the refusals come at once, and SimpleActionClient drops a result that
        # comes before its send_goal returns (a loaded machine's race).
        cls.client = GoalClient("info", InfoAction)
        assert cls.client.wait_until_ready(30)

    def run_goal(self, goal, timeout=20.0):
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)))
        return self.client.get_state(), self.client.get_goal_status_text()

    def test_no_scan_aborts_the_corridor_stage(self):
        state, text = self.run_goal(InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=0.0, motion_control_law=1))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("No laser scan on /scan for 2.0 s", text)

    def test_no_move_base_aborts_the_navigation_stage(self):
        state, text = self.run_goal(InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=0.0, motion_control_law=0))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("No move_base action server at /move_base within 2.0 s", text)

    def test_infinite_fields_are_refused_and_the_server_lives_on(self):
        state, text = self.run_goal(InfoGoal(pose_B_x=1.0, pose_B_y=float("inf"), pose_B_yaw=0.0))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("pose_B_y", text)
        state, text = self.run_goal(InfoGoal(pose_B_x=1.0, pose_B_y=0.0, pose_B_yaw=float("nan")))
        self.assertIn("pose_B_yaw", text)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(1)), "still serving")

    def test_client_does_not_hang_when_no_clock_runs(self):
        # use_sim_time without a simulator: ROS time stands still; the client must still time out.
        rospy.set_param("/use_sim_time", True)
        try:
            proc = subprocess.run(["rosrun", "assignment1", "client", "1", "0", "0", "0", "0", "--timeout", "1"],
                                  capture_output=True, text=True, timeout=30,
                                  env=dict(os.environ, ROS_NAMESPACE="nowhere"))
        finally:
            rospy.delete_param("/use_sim_time")
        self.assertEqual(proc.returncode, 3, proc.stderr)
        self.assertIn("nothing publishes /clock", proc.stderr)

    def test_result_frame_is_published_beside_the_action(self):
        self.assertEqual(rospy.get_param("/info/result_frame"), "base_link")


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_server_alone", ServerAloneTest)
