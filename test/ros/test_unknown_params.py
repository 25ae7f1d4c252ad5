#!/usr/bin/python3
"""A private parameter that the node never reads gets one warning naming it; real ones none."""
import re
import signal
import subprocess
import threading
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log

UNKNOWN = "/server/kpp"  # set by unknown_params.test, like a typo in config/server.yaml
KNOWN = "/server/kp"


class UnknownParamsTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_unknown_params")
        self.lines = []
        self.lock = threading.Lock()
        # /rosout itself: rostest starts no rosout node, so nothing aggregates on /rosout_agg.
        rospy.Subscriber("/rosout", Log, self.on_log, queue_size=1000)
        self.server = subprocess.Popen(["rosrun", "assignment1", "server", "__name:=server"],
                                       stdout=subprocess.DEVNULL)  # its stderr goes to the test log

    def tearDown(self):
        self.server.send_signal(signal.SIGINT)
        try:
            self.server.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            self.server.kill()
            self.server.communicate()

    def on_log(self, msg):
        if msg.name == "/server":
            with self.lock:
                self.lines.append(msg)

    def server_lines(self):
        with self.lock:
            return list(self.lines)

    def test_one_warning_names_the_unknown_parameter_and_none_the_known_one(self):
        deadline = time.time() + 30
        while not any("mission server ready" in m.msg for m in self.server_lines()) and time.time() < deadline:
            self.assertIsNone(self.server.poll(), "the server exited")
            time.sleep(0.1)
        time.sleep(0.5)  # anything still in flight
        lines = self.server_lines()
        self.assertTrue(any("mission server ready" in m.msg for m in lines), [m.msg for m in lines])

        unknown = [m for m in lines if "unknown parameter" in m.msg]
        self.assertEqual(len(unknown), 1, [m.msg for m in unknown])
        self.assertEqual(unknown[0].level, Log.WARN)
        self.assertIn(UNKNOWN + " ", unknown[0].msg)
        self.assertIn("see config/server.yaml", unknown[0].msg)
        named_known = [m.msg for m in lines if re.search(re.escape(KNOWN) + r"\b", m.msg)]
        self.assertEqual(named_known, [])
        # The known one was read and kept; the defaults the node wrote back are not unknown.
        self.assertEqual(rospy.get_param(KNOWN), 2.5)
        self.assertTrue(rospy.has_param("/server/kd"))


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_unknown_params", UnknownParamsTest)
