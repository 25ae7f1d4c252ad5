#!/usr/bin/python3
"""The server sends its first feedback line the moment it takes the goal: a client that sends
the goal before the server's feedback publisher has it connected loses that line. A fresh
client process per run is what opens that window; short missions, 20 in a row."""
import os
import subprocess
import sys
import time
import unittest

import roslib.packages
import rospy
import rostest
from std_srvs.srv import Empty

from assignment1.feedback import FIXED

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import json_line  # noqa: E402

RUNS = 20
POSE_B = ("0.6", "0.0", "0", "0", "0")  # in the start room, 0.6 m ahead of the start, clear of the door posts


class FirstFeedbackTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_first_feedback")
        rospy.wait_for_service("/simulator/reset", timeout=30)
        cls.reset = rospy.ServiceProxy("/simulator/reset", Empty)
        # The client's own path: rosrun would look it up again on each run (about 1 s);
        # client.test runs it through rosrun.
        cls.client = roslib.packages.find_node("assignment1", "client")[0]

    def test_every_client_gets_the_first_line(self):
        for run in range(RUNS):
            self.reset()
            start = time.time()
            proc = subprocess.run([self.client, *POSE_B, "--no-control-law", "--json"],
                                  capture_output=True, text=True, timeout=120)
            self.assertEqual(proc.returncode, 0,
                             "run %d: stderr %r, stdout %r" % (run, proc.stderr, proc.stdout[-500:]))
            out = json_line(proc.stdout)
            self.assertEqual(out["state"], "SUCCEEDED", "run %d: %s" % (run, out["text"]))
            self.assertTrue(out["feedback"], "run %d: no feedback at all" % run)
            self.assertEqual(out["feedback"][0], FIXED[2], "run %d: the first feedback line" % run)
            self.assertNotIn("warning", proc.stderr, "run %d" % run)
            rospy.loginfo("run %d: %.1f s wall", run, time.time() - start)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_first_feedback", FirstFeedbackTest)
