#!/usr/bin/python3
"""Live tuning as a ROS user does it: dynamic_reconfigure's Python client (what dynparam and
rqt_reconfigure use) against the running server, and the corridor law's terms on
~corridor_law_terms."""
import threading
import time
import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from assignment1 import bus
from assignment1.goal_client import GoalClient
from assignment1.msg import CorridorLawTerms, InfoAction, InfoGoal

KD = 0.66  # config/server.yaml's


class ReconfigureTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_reconfigure")
        cls.tuning = dynamic_reconfigure.client.Client("/server", timeout=30)
        cls.goals = GoalClient("info", InfoAction)
        assert cls.goals.wait_until_ready(60), "no assignment1 action server"
        cls.terms, cls.lock = [], threading.Lock()
        cls.sub = rospy.Subscriber("/server/corridor_law_terms", CorridorLawTerms, cls.on_terms, queue_size=1000)

    @classmethod
    def on_terms(cls, msg):
        with cls.lock:
            cls.terms.append(msg)

    def wait_terms(self, count, timeout=30.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                if len(self.terms) >= count:
                    return list(self.terms)
            time.sleep(0.01)
        self.fail("%d of %d messages on ~corridor_law_terms within %.0f s" % (len(self.terms), count, timeout))

    def test_1_starts_from_the_parameters_it_read(self):
        config = self.tuning.get_configuration(timeout=10)
        self.assertEqual(config["kp"], 0.9, "the launch file's kp, not the .cfg's default")
        self.assertEqual(config["kd"], KD)
        self.assertEqual(config["control_law_mode"], "centering")
        self.assertEqual(config["max_table_radius"], 0.4)
        for name, value in config.items():
            if name != "groups":
                self.assertEqual(rospy.get_param("/server/" + name), value, name)

    def test_2_a_new_gain_shows_in_the_terms_at_once(self):
        new = self.tuning.update_configuration({"linear_velocity": 0.2, "max_residual": 0.004})
        self.assertEqual(new["linear_velocity"], 0.2)
        self.assertEqual(new["max_residual"], 0.004)
        self.assertEqual(new["kp"], 0.9, "the others unchanged")
        self.assertEqual(rospy.get_param("/server/linear_velocity"), 0.2)
        with self.lock:
            del self.terms[:]
        self.goals.send_goal(InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=0.0, motion_control_law=1))
        before = self.wait_terms(20)
        # kd 0 during the goal: the derivative goes, the previous error is kept (kd does not
        # change what the error means).
        self.assertEqual(self.tuning.update_configuration({"kd": 0.0})["kd"], 0.0)
        terms = self.wait_terms(len(before) + 20)
        self.goals.cancel_goal()
        self.assertTrue(self.goals.wait_for_result(rospy.Duration(30)))
        self.assertEqual(self.goals.get_state(), GoalStatus.PREEMPTED)

        # The first scan with kd 0 (the change lands at the goal's next turn after the call).
        changed = [i for i, t in enumerate(terms)
                   if i >= len(before) and t.derivative == 0.0 and t.error != t.prev_error]
        self.assertTrue(changed, "the derivative went with kd 0")
        for i, t in enumerate(terms):
            self.assertTrue(t.valid)
            self.assertEqual(t.mode, "centering")
            self.assertEqual(t.header.frame_id, "base_laser_link")
            self.assertEqual(t.linear, 0.2, "the new speed from the goal's first scan")
            self.assertAlmostEqual(t.error, t.heading + t.centering + t.z_rot_clockwise + t.z_rot_counterclockwise,
                                   places=12)
            self.assertAlmostEqual(t.proportional, 0.9 * t.error, places=12)
            kd = KD if i < changed[0] else 0.0
            self.assertAlmostEqual(t.derivative, -kd * (t.error - t.prev_error), places=12, msg=i)
            self.assertAlmostEqual(t.angular, max(-1.0, min(1.0, t.proportional + t.derivative)), places=12)
            if i > 0:
                self.assertGreater(t.header.stamp, terms[i - 1].header.stamp, "one message per scan")
                self.assertEqual(t.prev_error, terms[i - 1].error, "every scan's, in order, across the change")

    def test_3_bad_values_are_clamped_or_refused_and_the_node_lives_on(self):
        self.assertEqual(self.tuning.update_configuration({"kp": 1000.0})["kp"], 100.0, "clamped to the range")
        self.assertEqual(self.tuning.update_configuration({"eps": -1.0})["eps"], 1e-3)
        self.assertEqual(self.tuning.update_configuration({"min_points": 0})["min_points"], 1)
        got = self.tuning.update_configuration({"min_table_radius": 0.3, "max_table_radius": 0.2})
        self.assertEqual((got["min_table_radius"], got["max_table_radius"]), (0.3, 0.3), "raised to the minimum")
        self.assertEqual(self.tuning.update_configuration({"control_law_mode": "fast"})["control_law_mode"],
                         "centering", "an unknown mode is refused")
        self.assertEqual(self.tuning.update_configuration({"control_law_mode": "report"})["control_law_mode"],
                         "report")
        self.assertEqual(rospy.get_param("/server/kp"), 100.0)
        self.assertGreater(bus.pid_of("/server"), 0, "the server answers")
        self.assertEqual(self.tuning.get_configuration(timeout=5)["kp"], 100.0)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_reconfigure", ReconfigureTest)
