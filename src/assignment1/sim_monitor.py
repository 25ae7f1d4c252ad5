"""Prints, once per simulated second, what the simulator publishes: time, odometry, the
laser's nearest return, collisions and the map. Ends after ~duration sim seconds (0: never)."""
import math

import PyKDL
import rospy
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import UInt32


class Monitor:
    def __init__(self):
        self.odom = None
        self.scan = None
        self.scans = 0
        self.collisions = 0
        self.map = None
        # Beams that only see the robot's own chassis say nothing about the world.
        self.skip = rospy.get_param("simulator/chassis_occluded_beams", 20) \
            if rospy.get_param("simulator/chassis_occlusion", True) else 0
        rospy.Subscriber("odom", Odometry, self._set("odom"))
        rospy.Subscriber("scan", LaserScan, self._on_scan)
        rospy.Subscriber("map", OccupancyGrid, self._set("map"))
        rospy.Subscriber("simulator/collisions", UInt32, lambda m: setattr(self, "collisions", m.data))

    def _set(self, name):
        return lambda msg: setattr(self, name, msg)

    def _on_scan(self, msg):
        self.scan = msg
        self.scans += 1

    def line(self):
        parts = ["t=%7.2f s" % rospy.get_time()]
        if self.odom:
            p = self.odom.pose.pose
            q = p.orientation
            yaw = PyKDL.Rotation.Quaternion(q.x, q.y, q.z, q.w).GetRPY()[2]
            parts.append("odom (%.2f, %.2f, %+.2f rad) v=%.2f" % (p.position.x, p.position.y, yaw,
                                                                 self.odom.twist.twist.linear.x))
        if self.scan:
            n = len(self.scan.ranges)
            finite = [(r, i) for i, r in enumerate(self.scan.ranges)
                      if self.skip <= i < n - self.skip and math.isfinite(r)]
            if finite:
                r, i = min(finite)
                bearing = self.scan.angle_min + i * self.scan.angle_increment
                parts.append("scan #%d: %d beams, nearest %.2f m at %+.0f deg" % (
                    self.scans, len(self.scan.ranges), r, math.degrees(bearing)))
        if self.map:
            parts.append("map %dx%d @ %.2f m" % (self.map.info.width, self.map.info.height,
                                                 self.map.info.resolution))
        parts.append("collisions %d" % self.collisions)
        return " | ".join(parts)


def main():
    rospy.init_node("sim_monitor")
    duration = rospy.get_param("~duration", 0.0)
    # As every node of the package: a private parameter it does not read is named, once.
    own = rospy.get_name() + "/"
    for name in rospy.get_param_names():
        if name.startswith(own) and name != own + "duration":
            rospy.logwarn("unknown parameter %s (misspelt? sim_monitor reads only ~duration)", name)
    monitor = Monitor()
    rate = rospy.Rate(1.0)
    start = rospy.get_time()
    while not rospy.is_shutdown():
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break
        print(monitor.line(), flush=True)
        if duration > 0 and rospy.get_time() - start >= duration:
            break

