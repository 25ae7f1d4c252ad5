#!/usr/bin/python3
"""scan_self_filter through its topics: the simulator's /scan against /scan_filtered."""
import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import LaserScan

GEOMETRY = ("angle_min", "angle_max", "angle_increment", "time_increment", "scan_time", "range_min", "range_max")

CHASSIS_RETURNS = 38  # beams 0-18 and 647-665 (laser_model gazebo, config/simulator.yaml)


def same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


class ScanSelfFilterTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_scan_self_filter")
        cls.lock = threading.Lock()
        cls.raw, cls.filtered, cls.warnings = {}, [], []
        cls.subs = [rospy.Subscriber("/scan", LaserScan, cls.on_raw, queue_size=50),
                    rospy.Subscriber("/scan_filtered", LaserScan, cls.on_filtered, queue_size=50),
                    rospy.Subscriber("/rosout", Log, cls.on_log, queue_size=50)]
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        cls.radius = rospy.get_param("/scan_self_filter/radius")

    @classmethod
    def on_raw(cls, msg):
        with cls.lock:
            cls.raw[msg.header.stamp] = msg

    @classmethod
    def on_filtered(cls, msg):
        with cls.lock:
            cls.filtered.append(msg)

    @classmethod
    def on_log(cls, msg):
        if msg.name == "/scan_self_filter" and "dropping a scan" in msg.msg:
            with cls.lock:
                cls.warnings.append(msg.msg)

    def pairs(self, count, timeout=20.0):
        """`count` new filtered scans, each with the raw scan of the same stamp."""
        with self.lock:
            start = len(self.filtered)
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                got = [(self.raw.get(f.header.stamp), f) for f in self.filtered[start:]]
            got = [(r, f) for r, f in got if r is not None]
            if len(got) >= count:
                return got[:count]
            time.sleep(0.05)
        self.fail("%d filtered scans with their raw scan within %.0f s" % (count, timeout))

    def laser_in_base(self):
        t = self.tf_buffer.lookup_transform("base_footprint", "base_laser_link", rospy.Time(0), rospy.Duration(10))
        q = t.transform.rotation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        return t.transform.translation.x, t.transform.translation.y, yaw

    def check(self, raw, filtered):
        lx, ly, lyaw = self.laser_in_base()
        self.assertEqual(filtered.header.stamp, raw.header.stamp)
        self.assertEqual(filtered.header.frame_id, raw.header.frame_id)
        for field in GEOMETRY:
            self.assertEqual(getattr(filtered, field), getattr(raw, field), field)
        self.assertEqual(len(filtered.ranges), len(raw.ranges))
        self.assertEqual(list(filtered.intensities), list(raw.intensities))
        replaced = 0
        for i, (r, f) in enumerate(zip(raw.ranges, filtered.ranges)):
            a = raw.angle_min + i * raw.angle_increment + lyaw
            valid = math.isfinite(r) and raw.range_min <= r <= raw.range_max
            inside = valid and math.hypot(lx + r * math.cos(a), ly + r * math.sin(a)) <= self.radius + 1e-6
            if inside:
                self.assertTrue(math.isnan(f), "beam %d at %.3f m, within the radius, kept" % (i, r))
                replaced += 1
            else:
                self.assertTrue(same(f, r), "beam %d: %r raw, %r filtered" % (i, r, f))
        return replaced

    def test_1_no_return_within_the_radius_and_the_rest_unchanged(self):
        for raw, filtered in self.pairs(10):
            # TIAGo's base meets the laser's 19 outermost beams at each end: all of them go.
            self.assertEqual(self.check(raw, filtered), CHASSIS_RETURNS)

    def test_2_also_while_the_robot_turns(self):
        cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        twist = Twist()
        twist.angular.z = 0.8
        stop = threading.Event()

        def drive():
            while not stop.is_set():
                cmd.publish(twist)
                time.sleep(0.05)

        driver = threading.Thread(target=drive)
        driver.start()
        try:
            for raw, filtered in self.pairs(10):
                self.assertEqual(self.check(raw, filtered), CHASSIS_RETURNS)
        finally:
            stop.set()
            driver.join()
            cmd.publish(Twist())

    def test_3_a_malformed_scan_is_dropped_with_a_warning_and_the_node_lives_on(self):
        bad_pub = rospy.Publisher("/scan", LaserScan, queue_size=10)
        deadline = time.time() + 10
        while bad_pub.get_num_connections() < 2 and time.time() < deadline:  # this test's own and the filter's
            time.sleep(0.05)
        bad = LaserScan()
        bad.header.frame_id = "base_laser_link"
        bad.angle_min, bad.angle_max, bad.angle_increment = -1.9199, 1.9199, 3.8398 / 665
        bad.range_min, bad.range_max = 0.05, 25.0
        bad.ranges = [0.1] * 10  # 10 ranges for 666 angles
        # Until the warning comes: it is throttled (5 s), and tf's startup may have used it.
        deadline = time.time() + 15
        while time.time() < deadline:
            bad.header.stamp = rospy.Time.now()
            bad_pub.publish(bad)
            time.sleep(0.2)
            with self.lock:
                if any("ranges for 666 angles" in w for w in self.warnings):
                    break
        with self.lock:
            self.assertTrue(self.warnings, "no warning about the malformed scan")
            self.assertIn("dropping a scan on /scan: 10 ranges for 666 angles", self.warnings[-1])
            self.assertFalse([f for f in self.filtered if len(f.ranges) != 666], "a malformed scan went through")
        for raw, filtered in self.pairs(5):  # still filtering
            self.assertEqual(self.check(raw, filtered), CHASSIS_RETURNS)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_scan_self_filter", ScanSelfFilterTest)
