#!/usr/bin/python3
"""Each participant's lockstep report lists as inputs every topic it subscribes to that the
simulator or another participant publishes (the master's view of the graph), except time
(/clock), the protocol's own topics and actionlib's status (a heartbeat on a wall-clock timer
that neither side counts); a topic it publishes itself and listens to (its own
actionlib feedback, counted as sent) is not an input."""
import threading
import time
import unittest

import rosgraph
import rospy
import rostest

from assignment1.msg import LockstepReport

PARTICIPANTS = ["/move_base", "/server"]
SIMULATOR = "/simulator"


class LockstepInputsTest(unittest.TestCase):
    def test_every_topic_read_is_counted(self):
        rospy.init_node("test_lockstep_inputs")
        reports, lock = {}, threading.Lock()

        def on_report(r):
            with lock:
                reports[r.node] = r

        rospy.Subscriber("/lockstep/report", LockstepReport, on_report, queue_size=100)
        deadline = time.time() + 60
        while time.time() < deadline and not all(p in reports for p in PARTICIPANTS):
            time.sleep(0.1)
        self.assertTrue(all(p in reports for p in PARTICIPANTS), "reports from %s only" % sorted(reports))
        time.sleep(2.0)  # every subscription made (the counters of library inputs come last)
        publishers, subscribers, _ = rosgraph.Master("/test_lockstep_inputs").getSystemState()
        publishers = {topic: set(nodes) for topic, nodes in publishers}
        sources = set(PARTICIPANTS) | {SIMULATOR}
        checked = 0
        for topic, nodes in subscribers:
            if topic == "/clock" or topic.startswith("/lockstep/") or topic.endswith("/status"):
                continue
            for node in set(nodes) & set(PARTICIPANTS):
                others = publishers.get(topic, set()) & sources - {node}
                # A topic the node publishes too is its own output, listened to for the count
                # (the server's move_base goals; move_base_lite's goals from RViz): checked below.
                if not others or node in publishers.get(topic, set()):
                    continue
                checked += 1
                with lock:
                    inputs = set(reports[node].input_topics)
                self.assertIn(topic, inputs, "%s reads %s (published by %s) but lockstep does not count it"
                              % (node, topic, ", ".join(sorted(others))))
        # The graph is the mission's: scans, odometry, tf, the map, move_base's action and plan.
        self.assertGreaterEqual(checked, 10)
        for node, topic in [("/move_base", "/scan"), ("/move_base", "/tf"), ("/server", "/scan"),
                            ("/server", "/move_base/result"), ("/move_base", "/move_base/goal")]:
            self.assertIn(topic, reports[node].input_topics, node)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "lockstep_inputs", LockstepInputsTest)
