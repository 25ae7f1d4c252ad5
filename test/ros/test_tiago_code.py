#!/usr/bin/python3
"""Code written for TIAGo in Gazebo, run against the simulator unchanged: it reads /scan and
/robot_pose, drives /mobile_base_controller/cmd_vel itself and then calls /move_base, taking no
part in lockstep (the simulator runs paced). Every wait is in wall time, with a timeout."""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import UInt32
from std_srvs.srv import Empty

from assignment1.goal_client import GoalClient

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import Latest, quaternion_of_yaw, yaw_of  # noqa: E402

CMD = "/mobile_base_controller/cmd_vel"
CHASSIS = 25           # beams at each end that see the robot's own body: ignored
SPEED = 0.2            # m/s along the corridor
CORRIDOR_END = (7.0, 8.0)  # the seed's test on x: walls 6/7 and 15/16 end by x = 6.4
POSE_B = (11.0, 0.0, math.radians(-45.0))


def paired(a, a_type, b, b_type, timeout=10.0):
    """The first messages of topics `a` and `b` with the same stamp, subscribed together, within
    `timeout` wall s (None, None if none)."""
    got, done = ({}, {}), threading.Event()

    def on(side):
        def cb(msg):
            got[side][msg.header.stamp.to_nsec()] = msg
            if msg.header.stamp.to_nsec() in got[1 - side]:
                done.set()
        return cb
    subs = [rospy.Subscriber(a, a_type, on(0), queue_size=50), rospy.Subscriber(b, b_type, on(1), queue_size=50)]
    done.wait(timeout)
    for s in subs:
        s.unregister()
    common = sorted(set(got[0]) & set(got[1]))
    return (got[0][common[0]], got[1][common[0]]) if common else (None, None)


def collisions():
    return rospy.wait_for_message("/simulator/collisions", UInt32, timeout=10).data  # latched


class CorridorDriver:
    """A student's law: constant speed, turning towards the middle of the corridor (the wall
    distances at about +-90 deg, clamped at 1 m so an open side does not pull) and towards the
    farthest reading ahead; stops at the first /robot_pose past the corridor's end."""

    def __init__(self, since):
        self.since, self.end_x, self.min_side, self.max_y = since, None, float("inf"), 0.0  # since: ignore older
        self.done, self.lock = threading.Event(), threading.Lock()  # no drive command after the stop
        self.pub = rospy.Publisher(CMD, Twist, queue_size=1)
        self.subs = [rospy.Subscriber("/scan", LaserScan, self.on_scan, queue_size=1),
                     rospy.Subscriber("/robot_pose", PoseWithCovarianceStamped, self.on_pose, queue_size=1)]

    def side(self, scan, centre, half=math.radians(30)):
        """The nearest reading within `half` of `centre`: the wall's distance even when the
        robot is not parallel to it."""
        lo = max(CHASSIS, int((centre - half - scan.angle_min) / scan.angle_increment))
        hi = min(len(scan.ranges) - CHASSIS, int((centre + half - scan.angle_min) / scan.angle_increment) + 1)
        return min(min((r for r in scan.ranges[lo:hi] if r >= scan.range_min), default=scan.range_max), scan.range_max)

    def on_scan(self, scan):
        if self.done.is_set() or scan.header.stamp.to_sec() < self.since:
            return  # late (before the reset) or after the stop: nothing to say
        left, right = self.side(scan, math.pi / 2), self.side(scan, -math.pi / 2)
        self.min_side = min(self.min_side, left, right)
        ahead = [(min(r, scan.range_max), scan.angle_min + i * scan.angle_increment)
                 for i, r in enumerate(scan.ranges)
                 if CHASSIS <= i < len(scan.ranges) - CHASSIS and abs(scan.angle_min + i * scan.angle_increment) < 0.5]
        far = max(ahead)[1] if ahead else 0.0
        cmd = Twist()
        cmd.linear.x = SPEED
        cmd.angular.z = max(-0.5, min(0.5, 1.0 * (min(left, 1.0) - min(right, 1.0)) + 0.6 * far))
        with self.lock:
            if not self.done.is_set():
                self.pub.publish(cmd)

    def on_pose(self, msg):
        if self.done.is_set() or msg.header.stamp.to_sec() < self.since:
            return
        x = msg.pose.pose.position.x
        if 1.0 < x < 5.5:  # between both corridor walls (the left one ends at 5.6)
            self.max_y = max(self.max_y, abs(msg.pose.pose.position.y))
        if CORRIDOR_END[0] < x < CORRIDOR_END[1]:
            with self.lock:
                self.pub.publish(Twist())  # once: move_base drives nav_vel from here on
                self.end_x = x
                self.done.set()

    def close(self):
        for s in self.subs:
            s.unregister()


class TiagoCodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_tiago_code")
        rospy.wait_for_service("/simulator/reset", timeout=30)
        cls.reset_srv = rospy.ServiceProxy("/simulator/reset", Empty)
        cls.truth = Latest("/base_pose_ground_truth", Odometry)
        cls.cmd = rospy.Publisher(CMD, Twist, queue_size=1)

    def reset(self):
        """Back to the start pose; returns the sim time from which messages show it."""
        self.reset_srv()
        # this node's clock lags the simulator's: a message stamped after our "now" may still be
        # from before the reset, so wait (wall time) for the first one at the start pose
        deadline = time.time() + 10
        while time.time() < deadline:
            m = self.truth.get()
            if math.hypot(m.pose.pose.position.x, m.pose.pose.position.y) < 0.01:
                return m.header.stamp.to_sec()
            time.sleep(0.01)
        self.fail("the reset did not reach the ground truth within 10 s: %s" % m.pose.pose.position)

    # test_1_ before test_2_: the cheap checks first (unittest runs them in name order).
    def test_1_interface(self):
        scan, raw = paired("/scan", LaserScan, "/scan_raw", LaserScan)
        self.assertIsNotNone(scan, "no stamp on both /scan and /scan_raw within 10 s")
        self.assertEqual(len(scan.ranges), 666)
        self.assertEqual(len(raw.ranges), 666)
        self.assertEqual(scan.ranges, raw.ranges)

        pose, truth = paired("/robot_pose", PoseWithCovarianceStamped, "/base_pose_ground_truth", Odometry)
        self.assertIsNotNone(pose, "no stamp on both /robot_pose and /base_pose_ground_truth within 10 s")
        self.assertEqual(pose.header.frame_id, "map")
        p, t = pose.pose.pose.position, truth.pose.pose.position
        self.assertLess(math.hypot(p.x - t.x, p.y - t.y), 0.05)

        self.reset()
        go, deadline = Twist(), time.time() + 20
        go.linear.x = 0.3
        while self.truth.get().pose.pose.position.x < 0.2 and time.time() < deadline:
            self.cmd.publish(go)
            time.sleep(0.02)  # 50 Hz of wall time: 10 Hz of sim time at rtf 5
        self.cmd.publish(Twist())
        self.assertGreater(self.truth.get().pose.pose.position.x, 0.2, "cmd_vel did not drive the robot")
        self.reset()

    def test_2_corridor_then_move_base(self):
        since = self.reset()
        before = collisions()
        driver = CorridorDriver(since)
        try:
            self.assertTrue(driver.done.wait(120), "the corridor leg did not end within 120 wall s; at %s"
                            % self.truth.get().pose.pose.position)
        finally:
            driver.close()
        time.sleep(0.5)  # 2.5 s of sim time: the base has braked (8 mm at 2.5 m/s^2)
        stopped = self.truth.get().pose.pose.position.x
        rospy.loginfo("corridor leg: stop at x %.3f, at rest at %.3f, nearest side reading %.3f m, "
                      "|y| between the corridor walls at most %.3f m", driver.end_x, stopped, driver.min_side, driver.max_y)
        self.assertTrue(CORRIDOR_END[0] < stopped < CORRIDOR_END[1], stopped)
        self.assertEqual(collisions(), before, "a collision in the corridor")

        client = GoalClient("/move_base", MoveBaseAction)
        self.assertTrue(client.wait_until_ready(30), "no /move_base action server")
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = POSE_B[:2]
        goal.target_pose.pose.orientation = quaternion_of_yaw(POSE_B[2])
        finished = threading.Event()
        client.send_goal(goal, done_cb=lambda state, result: finished.set())
        # a done_cb and a wall-time wait: wait_for_result counts sim time
        self.assertTrue(finished.wait(150), "move_base did not finish within 150 wall s")
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())

        end = self.truth.get().pose.pose
        self.assertLess(math.hypot(end.position.x - POSE_B[0], end.position.y - POSE_B[1]), 0.15, end)
        yaw_error = math.atan2(math.sin(yaw_of(end.orientation) - POSE_B[2]), math.cos(yaw_of(end.orientation) - POSE_B[2]))
        self.assertLess(abs(math.degrees(yaw_error)), 5.0)
        self.assertEqual(collisions(), before, "a collision during the run")


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_tiago_code", TiagoCodeTest)
