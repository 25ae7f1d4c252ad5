#!/usr/bin/python3
"""The simulator's clock under a running mission (the simulator killed by PID, SIGKILL):
restarted at once, time jumps back; not restarted, it stands still."""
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

CLIENT = ["11", "0", "0", "0", "-45", "--timeout", "60"]


def start_client():
    script = roslib.packages.find_node("assignment1", "client")[0]
    proc = subprocess.Popen([script] + CLIENT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out, deadline = b"", time.time() + 60
    while b"motion control law" not in out and time.time() < deadline and proc.poll() is None:
        if select.select([proc.stdout], [], [], 1.0)[0]:
            out += os.read(proc.stdout.fileno(), 65536)
    return proc, out


class ClockFaultsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_clock_faults", disable_signals=True)
        cls.restarted = None

    @classmethod
    def tearDownClass(cls):
        if cls.restarted is not None and cls.restarted.poll() is None:
            cls.restarted.kill()

    def test_1_simulator_restarted_under_a_mission_aborts_it_and_the_next_goal_runs(self):
        # The first goal late enough that every goal after the restart carries an older stamp,
        # which actionlib's simple server refuses unless it is restarted.
        while rospy.get_time() < 60.0:
            time.sleep(0.1)
        proc, out = start_client()
        self.assertIn(b"motion control law", out)
        os.kill(pid_of("/simulator"), signal.SIGKILL)
        type(self).restarted = subprocess.Popen(["rosrun", "assignment1", "simulator"], stdout=subprocess.DEVNULL,
                                                stderr=subprocess.DEVNULL)
        _, err = proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 1, err)
        self.assertIn(b"Time jumped back", err)
        # The next goal is taken (not refused as older than the last one) and runs.
        proc, out = start_client()
        self.assertIn(b"motion control law", out, "the next goal after the restart")
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
        self.assertEqual(proc.returncode, 130, err)

    def test_2_simulator_killed_in_the_corridor_ends_the_goal_saying_why(self):
        proc, out = start_client()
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
