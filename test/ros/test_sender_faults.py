#!/usr/bin/python3
"""The mission server killed (SIGKILL, by PID) under a running client while move_base_lite
drives for it: the client says so, and the robot does not drive on for a node that is gone."""
import os
import select
import signal
import subprocess
import sys
import time
import unittest

import roslib.packages
import rospy
import rostest
from nav_msgs.msg import Odometry

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import Latest  # noqa: E402
from test_faults import pid_of  # noqa: E402


def speed(truth):
    """From the last ground truth: in lockstep nothing goes out once no goal runs."""
    t = truth.get().twist.twist
    return abs(t.linear.x) + abs(t.angular.z)


class SenderFaultsTest(unittest.TestCase):
    def test_server_killed_while_move_base_drives_for_it(self):
        rospy.init_node("test_sender_faults")
        truth = Latest("/base_pose_ground_truth", Odometry)
        script = roslib.packages.find_node("assignment1", "client")[0]
        proc = subprocess.Popen([script, "11", "0", "0", "0", "-45", "--no-control-law"], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE)
        out, deadline = b"", time.time() + 60
        while out.count(b"Distance to Pose_B") < 3 and time.time() < deadline:  # move_base drives
            if select.select([proc.stdout], [], [], 1.0)[0]:
                out += os.read(proc.stdout.fileno(), 65536)
        self.assertGreater(speed(truth), 0.05, "driving before the kill")
        os.kill(pid_of("/server"), signal.SIGKILL)
        killed = time.time()
        _, err = proc.communicate(timeout=30)
        self.assertLess(time.time() - killed, 5.0, "the client noticed within a few seconds of wall time")
        self.assertEqual(proc.returncode, 1, err)
        self.assertIn(b"the mission server went away", err)
        self.assertNotIn(b"has stopped", err, "never claims what it did not see")
        # move_base_lite drops the goal of a sender that left the graph: the robot stands still.
        time.sleep(max(0.0, killed + 4.0 - time.time()))
        self.assertLess(speed(truth), 1e-3, "move_base_lite drove on for a node that is gone")


if __name__ == "__main__":
    rostest.rosrun("assignment1", "sender_faults", SenderFaultsTest)
