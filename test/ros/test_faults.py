#!/usr/bin/python3
"""A fault during a mission, caused here by PID (SIGKILL): move_base killed while it drives."""
import os
import signal
import sys
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from nav_msgs.msg import Odometry

from assignment1.bus import pid_of
from assignment1.msg import InfoAction, InfoGoal

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import Latest  # noqa: E402


class FaultsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_faults")
        cls.client = actionlib.SimpleActionClient("info", InfoAction)
        assert cls.client.wait_for_server(rospy.Duration(60)), "no assignment1 action server"
        cls.truth = Latest("/base_pose_ground_truth", Odometry)

    def test_move_base_killed_while_driving_aborts_naming_it_and_stops_the_robot(self):
        feedback = []
        self.client.send_goal(InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=-45.0, motion_control_law=0),
                              feedback_cb=lambda f: feedback.append(f.status))
        deadline = time.time() + 60
        while not any(l.startswith("Distance to Pose_B") for l in feedback) and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(any(l.startswith("Distance to Pose_B") for l in feedback), feedback)
        os.kill(pid_of("/move_base"), signal.SIGKILL)
        killed = time.time()
        while not self.client.wait_for_result(rospy.Duration(0.1)) and time.time() - killed < 10:
            pass
        self.assertLess(time.time() - killed, 5.0, "noticed within a few seconds of wall time")
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        text = self.client.get_goal_status_text()
        self.assertIn("move_base action server at /move_base went away", text)
        # The server's stop reached the base: ground truth says it stands still.
        time.sleep(1.0)
        truth = self.truth.get(settled=True)  # the last one: in lockstep nothing goes out once no goal runs
        self.assertLess(abs(truth.twist.twist.linear.x), 0.01)
        self.assertLess(abs(truth.twist.twist.angular.z), 0.01)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "faults", FaultsTest)
