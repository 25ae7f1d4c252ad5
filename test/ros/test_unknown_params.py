#!/usr/bin/python3
"""A private parameter that the node never reads gets one warning naming it; real ones none.

The server logs that warning once, at startup, a few tens of ms after it advertises /rosout,
and roscpp cannot promise that line to a /rosout subscriber: one that connects later gets only
the latched last line, and roscpp's /rosout thread may even leave startup lines queued until
the node logs again (it waits on its condition variable without checking its queue). So the
count is checked on the server's console (stderr: the same ROS_WARN lines, always complete),
and /rosout for what holds whatever it got: never a line naming the known parameter, never a
second warning, the warning's level and text as on the console when it came.
"""
import re
import os
import sys
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from watched_node import WatchedNode  # noqa: E402

UNKNOWN = "/server/kpp"  # set by unknown_params.test, like a typo in config/server.yaml
KNOWN = "/server/kp"     # set too, and one of the server's parameters


def names(name, text):
    return re.search(re.escape(name) + r"(?![\w/])", text) is not None


class UnknownParamsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_unknown_params")

    def setUp(self):
        self.server = None

    def tearDown(self):
        if self.server:
            self.server.stop()

    def lines(self):
        return self.server.lines()

    def test_one_warning_names_the_unknown_parameter_and_none_the_known_one(self):
        self.server = WatchedNode("server", "server")
        deadline = time.time() + 30
        while not any("unknown parameter" in line for line in self.lines()[0]) and time.time() < deadline:
            self.assertIsNone(self.server.proc.poll(), "the server exited:\n" + "".join(self.lines()[0]))
            time.sleep(0.1)
        time.sleep(1.0)  # a second warning, if any, would be in by now
        self.assertIsNone(self.server.proc.poll(), "the server exited:\n" + "".join(self.lines()[0]))
        console, rosout = self.lines()

        warnings = [line for line in console if "unknown parameter" in line]
        self.assertEqual(len(warnings), 1, console)
        self.assertIn("WARN", warnings[0])
        self.assertTrue(names(UNKNOWN, warnings[0]), warnings[0])
        self.assertIn("see config/server.yaml", warnings[0])
        self.assertEqual([line for line in console if names(KNOWN, line)], [])

        on_rosout = [m for m in rosout if "unknown parameter" in m.msg]
        print("/rosout brought %d line(s) of the server, the warning %d time(s)" % (len(rosout), len(on_rosout)))
        self.assertLessEqual(len(on_rosout), 1, [m.msg for m in on_rosout])
        for m in on_rosout:
            self.assertEqual(m.level, Log.WARN)
            self.assertIn(m.msg, warnings[0])
        self.assertEqual([m.msg for m in rosout if names(KNOWN, m.msg)], [])

        # The known one was read and kept; the defaults the node wrote back are not unknown.
        self.assertEqual(rospy.get_param(KNOWN), 2.5)
        self.assertTrue(rospy.has_param("/server/kd"))

    def test_a_bad_parameter_of_a_hosted_node_stops_sim_stack_with_its_reason(self):
        # The server hosted in the simulator's process, under a name of its own here.
        rospy.set_param("/simulator/host_move_base", "")
        rospy.set_param("/simulator/host_server", "hosted_server")
        rospy.set_param("/hosted_server/eps", -1.0)
        self.server = WatchedNode("sim_stack", "simulator")
        try:
            code = self.server.proc.wait(timeout=30)
        finally:
            self.server.reader.join(5)
        console = "".join(self.server.lines()[0])
        self.assertEqual(code, 1, console)
        self.assertIn("bad parameter /hosted_server/eps", console)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_unknown_params", UnknownParamsTest)
