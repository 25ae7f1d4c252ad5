#!/usr/bin/python3
"""A stalled clock under a running mission: the simulator killed (SIGKILL, by PID) in the corridor."""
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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_faults import pid_of  # noqa: E402


class ClockFaultsTest(unittest.TestCase):
    def test_simulator_killed_in_the_corridor_ends_the_goal_saying_why(self):
        rospy.init_node("test_clock_faults")
        script = roslib.packages.find_node("assignment1", "client")[0]
        proc = subprocess.Popen([script, "11", "0", "0", "0", "-45", "--timeout", "60"], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE)
        out, deadline = b"", time.time() + 60
        while b"motion control law" not in out and time.time() < deadline:  # the goal is running
            if select.select([proc.stdout], [], [], 1.0)[0]:
                out += os.read(proc.stdout.fileno(), 65536)
        self.assertIn(b"motion control law", out)
        os.kill(pid_of("/simulator"), signal.SIGKILL)
        killed = time.time()
        _, err = proc.communicate(timeout=60)
        # The server's guard is 5 s of wall time; the client reports its reason and exits 1.
        self.assertLess(time.time() - killed, 10.0)
        self.assertEqual(proc.returncode, 1, err)
        self.assertIn(b"Sim time stood still for 5.0 s of wall time", err)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "clock_faults", ClockFaultsTest)
